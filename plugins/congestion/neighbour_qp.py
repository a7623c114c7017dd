"""Step 3 with the paper's cost (13): min Σ_i Σ_{j~i} (ζ_ij² / ρ̃_i) |x_i - x_j|², a sparse QP.

Remark 4: with this cost the optimal flux to the downwind neighbour of the JKO
transport problem is τUρ_i/h, the upwind scheme. Solved on the certified region of
:mod:`schemelab.neighbour_plan`; the capacity multipliers give the impulse
pressure π = p/2 (in length², r = Id + ∇π).
"""

from dataclasses import dataclass
from typing import Literal

import numpy as np
import scipy.sparse as sp

from schemelab import hookimpl, qp
from schemelab.neighbour_plan import project_on_neighbours
from schemelab.options import option, positive
from schemelab.steps import CongestionProjection


class NeighbourQPProjection(CongestionProjection):
    name = "neighbour-qp"
    summary = "Step 3 with the cost (13) over neighbouring cells, a sparse QP on a certified region"
    diagnostics = ("max_density", "region_cells", "rounds", "iterations", "backend", "status")

    @dataclass
    class Options:
        backend: str | list[str] = option("clarabel", "QP back-end or fallback chain (qpsolvers name or cvxpy)",
                                          qp.check_backend)
        region: Literal["auto", "full"] = option(
            "auto", "auto: the certified region around the congestion; full: every occupied cell")
        flux_tol: float = option(1e-11, "fluxes below this (density units) are solver noise and dropped", positive)

    def _solve(self, problem):
        # Cost in units of h², in the variable y = ζ / sqrt(ρ̃_i): (|offset|²/ρ̃_i) ζ² = |offset|² y², so
        # that nearly empty sources do not put 1/ρ̃ into the Hessian.
        scale = np.sqrt(problem.density[problem.edge_source])
        offset2 = np.sum(problem.edge_offset**2, axis=1).astype(float)
        solution = qp.solve_qp(sp.diags(2 * offset2), np.zeros(scale.size), problem.G @ sp.diags(scale),
                               problem.h, lb=np.zeros(scale.size), backends=self.options.backend,
                               what="congestion projection QP")
        multipliers = None if solution.z is None else solution.z[problem.n_stay_rows:]
        return scale * solution.x, multipliers, solution

    def project(self, density, ctx):
        return project_on_neighbours(self.grid, density, ctx, self._solve, self.options.region,
                                     self.options.flux_tol, what="congestion projection (neighbour-qp)")


@hookimpl
def schemelab_register_steps(register):
    register(NeighbourQPProjection)
