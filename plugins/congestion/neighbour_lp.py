"""Step 3 with the straight cost of Remark 4: min Σ_i Σ_{j~i} ζ_ij |x_i - x_j|², an LP.

The natural discretisation of the W2 projection, which the paper shows to lock the
JKO transport scheme for τ|U| < h/2 (numerical diffusion makes a move to a
neighbour cost more than it gains). Kept as the Remark 4 ablation. Solved on the
certified region of :mod:`schemelab_plugins.congestion.neighbour_problem`.
"""

from dataclasses import dataclass

import numpy as np

from schemelab import backends, hookimpl
from schemelab_plugins.congestion.neighbour_problem import NeighbourProjection


class NeighbourLPProjection(NeighbourProjection):
    name = "neighbour-lp"
    summary = "Step 3 with the straight cost ζ|x_i - x_j|² of Remark 4 (an LP), on a certified region"

    @dataclass
    class Options(NeighbourProjection.Options):
        backend: str | list[str] = backends.chain_option(
            ["scipy-highs"], "LP back-end or fallback chain: scipy-highs (scipy's linprog), highs (HiGHS "
            "through qpsolvers), cvxpy or another qpsolvers name that solves LPs", kind="lp")

    def solve_restricted(self, problem, ctx):
        sigma = problem.flux_scale  # fluxes in units of the largest excess (see NeighbourProblem)
        cost = np.sum(problem.edge_offset**2, axis=1).astype(float)
        solution = backends.solve_lp(cost, problem.G, problem.h / sigma, lb=np.zeros(cost.size),
                                     backends=self.options.backend, what="congestion projection LP", ctx=ctx)
        multipliers = None if solution.z is None else solution.z[problem.n_stay_rows:]
        return sigma * solution.x, multipliers, solution


@hookimpl
def schemelab_register_steps(register):
    register(NeighbourLPProjection)
