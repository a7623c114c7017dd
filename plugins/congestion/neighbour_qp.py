"""Step 3 with the paper's cost (13): min Σ_i Σ_{j~i} (ζ_ij² / ρ̃_i) |x_i - x_j|², a sparse QP.

Remark 4: with this cost the optimal flux to the downwind neighbour of the JKO
transport problem is τUρ_i/h, the upwind scheme. Solved on the certified region of
:mod:`schemelab_plugins.congestion._neighbour`; the capacity multipliers give the impulse
pressure π = p/2 (in length², r = Id + ∇π).
"""

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from schemelab import backends, hookimpl
from schemelab.errors import SolverError
from schemelab_plugins.congestion._neighbour import NeighbourProjection
from schemelab.options import option


class NeighbourQPProjection(NeighbourProjection):
    name = "neighbour-qp"
    summary = "Step 3 with the cost (13) over neighbouring cells, a sparse QP on a certified region"

    @dataclass
    class Options(NeighbourProjection.Options):
        backend: str | list[str] = option(["piqp", "clarabel", "osqp"],
                                          "QP back-end or fallback chain, tried in order", backends.check_backend)

    def solve_restricted(self, problem, ctx):
        # Unknown y = ζ / (σ sqrt(ρ̃_i)), σ the problem's flux scale: the cost (|offset|²/ρ̃_i) ζ² (in units
        # of h²) becomes σ² |offset|² y², nearly empty sources put no 1/ρ̃ into the Hessian, and y = O(1).
        sigma = problem.flux_scale
        scale = np.sqrt(problem.density[problem.edge_source])
        offset2 = np.sum(problem.edge_offset**2, axis=1).astype(float)
        G = (problem.G @ sp.diags(scale)).tocsc()
        h = problem.h / sigma

        def solve(columns):
            solution = backends.solve_qp(sp.diags(2 * offset2[columns]), np.zeros(columns.size), G[:, columns],
                                         h, lb=np.zeros(columns.size), backends=self.options.backend,
                                         what="congestion projection QP", ctx=ctx)
            y = np.zeros(scale.size)
            y[columns] = solution.x
            return y, solution

        y, solution = solve(np.arange(scale.size))
        if solution.z is not None:
            y, solution = self._polish(G, offset2, sigma * scale, y, solution, solve)
        multipliers = None if solution.z is None else sigma * solution.z[problem.n_stay_rows:]
        return sigma * scale * y, multipliers, solution

    def _polish(self, G, offset2, flux_per_y, y, solution, solve):
        """Re-solve on the fluxes the multipliers support, so that cells that need not move do not.

        Where a flux's optimality condition is degenerate (no pressure difference), interior-point
        iterates keep it at about the square root of the tolerance, not 0. At the optimum
        y_e = max(0, -(Gᵀw)_e) / (2|offset_e|²), w the row multipliers: fluxes whose multipliers do
        not predict them are dropped and the QP solved again; an excluded flux with (Gᵀw)_e < 0
        would be optimal to open, and is put back.
        """
        predicted = np.maximum(-(G.T @ solution.z), 0.0) / (2 * offset2)
        keep = (flux_per_y * y > self.options.flux_tol) & (predicted >= 0.5 * y)
        for _ in range(4):
            try:
                polished, polished_solution = solve(np.flatnonzero(keep))
            except SolverError:
                return y, solution  # the supported fluxes alone are not feasible: keep the first solution
            reduced = G.T @ polished_solution.z
            wrong = ~keep & (reduced < -1e-9 * (1.0 + np.abs(polished_solution.z).max()))
            if not wrong.any():
                return polished, polished_solution
            keep |= wrong
        return y, solution


@hookimpl
def schemelab_register_steps(register):
    register(NeighbourQPProjection)
