"""The adapter shared by the back-ends that qpsolvers drives (one module each beside this one)."""

from __future__ import annotations

import warnings

import numpy as np
import scipy.sparse as sp

from schemelab.backend import Problem, RawResult, quiet_stdout



def _status_of(solution) -> tuple[str, int]:
    extras = solution.extras or {}
    info = extras.get("info")
    status = extras.get("status", getattr(info, "status", None))
    if status is None:
        status = "solved" if solution.found else "failed"
    iterations = -1
    for name in ("iter", "iterations", "num_iters"):
        if info is not None and hasattr(info, name):
            iterations = int(getattr(info, name))
            break
    return str(status), iterations


def solver(name: str):
    """``solve(problem, tolerances)`` through qpsolvers' ``name`` (an LP is posed with P = 0)."""

    def solve(problem: Problem, tolerances: dict) -> RawResult:
        import qpsolvers

        n = problem.q.size
        P = sp.csc_matrix((n, n)) if problem.P is None else problem.P
        qp_problem = qpsolvers.Problem(P, problem.q, problem.G, problem.h, lb=problem.lb)
        with warnings.catch_warnings(), quiet_stdout():
            warnings.simplefilter("ignore")
            solution = qpsolvers.solve_problem(qp_problem, solver=name, **tolerances)
        status, iterations = _status_of(solution)
        ok = bool(solution.found) and solution.x is not None and np.all(np.isfinite(solution.x))
        z_lb = None if solution.z_box is None or problem.lb is None else -np.asarray(solution.z_box)
        return RawResult(ok, solution.x, solution.z, z_lb, status, iterations)

    return solve
