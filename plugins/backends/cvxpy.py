"""Back-end ``cvxpy``: the problem modelled in cvxpy and solved by Clarabel (the naive baseline)."""

import numpy as np
import scipy.sparse as sp

from schemelab import hookimpl
from schemelab.backend import Backend, Problem, RawResult

TOLERANCES = {"solver": "CLARABEL", "tol_gap_abs": 1e-10, "tol_gap_rel": 1e-10, "tol_feas": 1e-10}


def solve(problem: Problem, tolerances: dict) -> RawResult:
    import cvxpy as cp

    options = dict(tolerances)
    x = cp.Variable(problem.q.size)
    objective = problem.q @ x
    if problem.P is not None and problem.P.nnz:
        objective = objective + 0.5 * cp.quad_form(x, cp.psd_wrap(sp.csc_matrix(problem.P)))
    constraints = [problem.G @ x <= problem.h]
    if problem.lb is not None:
        constraints.append(x >= problem.lb)
    model = cp.Problem(cp.Minimize(objective), constraints)
    try:
        model.solve(solver=options.pop("solver"), **options)
    except cp.error.SolverError as exc:
        return RawResult(False, None, None, None, f"solver error ({exc})")
    stats = model.solver_stats
    iterations = int(stats.num_iters) if stats is not None and stats.num_iters is not None else -1
    ok = model.status == cp.OPTIMAL and x.value is not None
    z = constraints[0].dual_value if ok else None
    z_lb = constraints[1].dual_value if ok and problem.lb is not None else None
    return RawResult(ok, x.value, z, None if z_lb is None else np.asarray(z_lb), str(model.status), iterations)


BACKEND = Backend(name="cvxpy", distribution="cvxpy", modules=("cvxpy",), solves=("qp", "lp"),
                  tolerances=TOLERANCES, summary="cvxpy's modelling layer calling Clarabel", solve=solve)


@hookimpl
def schemelab_register_backends(register):
    register(BACKEND)
