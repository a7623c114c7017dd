"""Step 3 with the paper's cost (13): min Σ_i Σ_{j~i} (ζ_ij² / ρ̃_i) |x_i - x_j|², a sparse QP.

Remark 4: with this cost the optimal flux to the downwind neighbour of the JKO
transport problem is τUρ_i/h, the upwind scheme. Solved on the certified region of
:mod:`schemelab_plugins.congestion.neighbour_problem`; the capacity multipliers give the impulse
pressure π = p/2 (in length², r = Id + ∇π).

Solvers, tried in the order of ``backend``: ``newton``, the projected semismooth Newton method on
the dual (:mod:`._dual_newton`), warm-started from the previous step's pressure and from the
previous region round, and any QP back-end of :mod:`schemelab.backends`, which solves the primal.
The QP is strictly convex, so every solver returns the same fluxes.
"""

import itertools
import logging
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from schemelab import backends, hookimpl
from schemelab.errors import SolverError
from schemelab_plugins.congestion._dual_newton import RestrictedInfeasible, solve_dual_newton
from schemelab_plugins.congestion.neighbour_problem import NeedsSlack, NeighbourProjection

log = logging.getLogger(__name__)

NEWTON = "newton"
QP_WHAT = "congestion projection QP"


class NeighbourQPProjection(NeighbourProjection):
    name = "neighbour-qp"
    summary = "Step 3 with the cost (13) over neighbouring cells, a sparse QP on a certified region"

    @dataclass
    class Options(NeighbourProjection.Options):
        backend: str | list[str] = backends.chain_option(
            [NEWTON, "piqp", "clarabel", "osqp"], "solver or fallback chain, tried in order: newton (semismooth Newton "
            "on the dual) or QP back-ends", own={NEWTON: "the dual Newton method"})

    _guess: np.ndarray | None = None  # capacity multipliers p = 2π/h² to start Newton from

    def solve(self, density, ctx, where):
        self._guess = None if ctx.pressure is None else 2 * ctx.pressure / self.grid.h**2
        return super().solve(density, ctx, where)

    def solve_restricted(self, problem, ctx):
        """Walk the ``backend`` chain: ``newton`` on its own, each run of QP back-ends as one chain of
        :func:`schemelab.backends.solve_qp`. A dual proof of infeasibility ends the walk, and so does a
        Newton failure while solvers are left (:class:`NeedsSlack`): the region grows first, the
        solvers left take over only on a region that cannot."""
        chain = backends.as_chain(self.options.backend)
        return self._walk(problem, ctx, chain, [])

    def _walk(self, problem, ctx, chain, attempts):
        k = 0
        while k < len(chain):
            if chain[k] == NEWTON:
                k += 1
                if ctx is not None and ctx.observer is not None and ctx.observer.listens_to_qp:  # for benchmarks
                    P, G, h, _ = self.scaled_qp(problem)
                    ctx.observer.qp(QP_WHAT, {"P": P.tocsc(), "q": np.zeros(G.shape[1]), "G": G, "h": h,
                                              "lb": np.zeros(G.shape[1])}, ctx)
                try:
                    return self._solve_newton(problem, attempts)
                except RestrictedInfeasible:
                    raise
                except SolverError as exc:
                    attempts = attempts + [f"{NEWTON}: {exc}"]
                    if k < len(chain):
                        rest = chain[k:]
                        raise NeedsSlack("; ".join(attempts),
                                         lambda: self._walk(problem, ctx, rest, attempts)) from None
                    continue
            run = list(itertools.takewhile(lambda name: name != NEWTON, chain[k:]))
            k += len(run)
            try:
                fluxes, multipliers, solution = self._solve_qp(problem, run, ctx)
            except SolverError as exc:
                attempts = attempts + [str(exc)]
                continue
            if attempts:
                log.warning("%s: %s; solved by %s", ctx.where("congestion projection (neighbour-qp)") if ctx else
                            "congestion projection (neighbour-qp)", "; ".join(attempts), solution.backend)
            solution.attempts = attempts + solution.attempts
            return fluxes, multipliers, solution
        raise SolverError("; ".join(attempts))

    def _solve_newton(self, problem, attempts):
        guess = None if self._guess is None else self._guess[problem.cells]
        try:
            result = solve_dual_newton(problem, guess)
        except RestrictedInfeasible:
            raise
        except SolverError:
            if guess is None:
                raise
            # a warm start far from this step's optimum (the pressure of a collision's first step)
            # can defeat Newton where a cold start does not
            result = solve_dual_newton(problem, None)
        if self._guess is None:
            self._guess = np.zeros(self.grid.size)
        self._guess[problem.cells] = result.capacity_multipliers  # the next region round starts here
        solution = backends.QPSolution(result.fluxes, None, NEWTON, "converged", result.iterations, result.wall_time,
                                       attempts + [f"{NEWTON}: converged"], primal_residual=result.residual,
                                       exact_zeros=True)
        return result.fluxes, result.capacity_multipliers, solution

    @staticmethod
    def scaled_qp(problem):
        """The restricted QP as the back-ends see it: ``(P, G, h, scale)``, unknown y = ζ / scale.

        y = ζ / (σ sqrt(ρ̃_i)), σ the problem's flux scale: the cost (|offset|²/ρ̃_i) ζ² (in units of h²)
        becomes σ² |offset|² y², nearly empty sources put no 1/ρ̃ into the Hessian, and y = O(1).
        """
        sigma = problem.flux_scale
        scale = sigma * np.sqrt(problem.density[problem.edge_source])
        offset2 = np.sum(problem.edge_offset**2, axis=1).astype(float)
        G = (problem.G @ sp.diags(scale / sigma)).tocsc()
        return sp.diags(2 * offset2), G, problem.h / sigma, scale

    def _solve_qp(self, problem, chain, ctx):
        P, G, h, flux_per_y = self.scaled_qp(problem)
        offset2 = P.diagonal() / 2

        def solve(columns):
            solution = backends.solve_qp(sp.diags(2 * offset2[columns]), np.zeros(columns.size), G[:, columns],
                                         h, lb=np.zeros(columns.size), backends=chain,
                                         what=QP_WHAT, ctx=ctx)
            y = np.zeros(flux_per_y.size)
            y[columns] = solution.x
            return y, solution

        y, solution = solve(np.arange(flux_per_y.size))
        if solution.z is not None:
            y, solution = self._polish(G, offset2, flux_per_y, y, solution, solve)
        capacity_rows = slice(problem.n_stay_rows, problem.n_stay_rows + problem.cells.size)
        multipliers = None if solution.z is None else problem.flux_scale * solution.z[capacity_rows]
        return flux_per_y * y, multipliers, solution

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
