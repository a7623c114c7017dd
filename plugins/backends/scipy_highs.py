"""Back-end ``scipy-highs``: the LP solver of ``scipy.optimize.linprog(method="highs")`` (LPs only)."""

import numpy as np

from schemelab import hookimpl
from schemelab.backend import Backend, Problem, RawResult

TOLERANCES = {"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10}


def solve(problem: Problem, tolerances: dict) -> RawResult:
    from scipy.optimize import linprog

    lb = problem.lb
    bounds = None if lb is None else np.stack([lb, np.full_like(lb, np.inf)], axis=1)
    result = linprog(problem.q, A_ub=problem.G, b_ub=problem.h, bounds=bounds, method="highs", options=tolerances)
    ok = result.status == 0
    z = -result.ineqlin.marginals if ok else None
    z_lb = result.lower.marginals if ok and lb is not None else None
    return RawResult(ok, result.x, z, z_lb, f"{result.status} ({result.message})", int(getattr(result, "nit", -1)))


BACKEND = Backend(name="scipy-highs", distribution="scipy", modules=("scipy",), solves=("lp",),
                  tolerances=TOLERANCES, summary="scipy's linprog with HiGHS (simplex or IPM), LPs only",
                  solve=solve)


@hookimpl
def schemelab_register_backends(register):
    register(BACKEND)
