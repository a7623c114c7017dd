"""Step 3 with the straight cost of Remark 4: min Σ_i Σ_{j~i} ζ_ij |x_i - x_j|², an LP.

The natural discretisation of the W2 projection, which the paper shows to lock the
JKO transport scheme for τ|U| < h/2 (numerical diffusion makes a move to a
neighbour cost more than it gains). Kept as the Remark 4 ablation. Solved on the
certified region of :mod:`schemelab.neighbour_plan`.
"""

from dataclasses import dataclass

import numpy as np

from schemelab import hookimpl, qp
from schemelab.neighbour_plan import NeighbourProjection
from schemelab.options import option


def _check_lp_backend(value):
    names = [value] if isinstance(value, str) else value
    if all(name == qp.SCIPY_HIGHS for name in names):
        return None
    return qp.check_backend([n for n in names if n != qp.SCIPY_HIGHS])


class NeighbourLPProjection(NeighbourProjection):
    name = "neighbour-lp"
    summary = "Step 3 with the straight cost ζ|x_i - x_j|² of Remark 4 (an LP), on a certified region"

    @dataclass
    class Options(NeighbourProjection.Options):
        backend: str | list[str] = option(
            "highs", "LP back-end or fallback chain: highs (scipy's HiGHS), cvxpy or a qpsolvers name",
            _check_lp_backend)

    def solve(self, problem):
        sigma = problem.flux_scale  # fluxes in units of the largest excess (see NeighbourProblem)
        cost = np.sum(problem.edge_offset**2, axis=1).astype(float)
        solution = qp.solve_lp(cost, problem.G, problem.h / sigma, lb=np.zeros(cost.size),
                               backends=self.options.backend, what="congestion projection LP")
        multipliers = None if solution.z is None else solution.z[problem.n_stay_rows:]
        return sigma * solution.x, multipliers, solution


@hookimpl
def schemelab_register_steps(register):
    register(NeighbourLPProjection)
