"""Step 3 with entropic regularisation: the W2 projection on {ρ ≤ 1} smoothed by ε KL(γ).

    min_γ  Σ γ_ij |x_i - x_j|²/h² + ε Σ γ_ij (log γ_ij - 1)   s.t.  Σ_j γ_ij = ρ̃_i,  Σ_i γ_ij ≤ 1

(density units, costs and ``epsilon`` in units of h²). Its dual, with γ_ij = exp((φ_i + ψ_j - C_ij)/ε)
and ψ ≤ 0 (the cap), is maximised in φ exactly, φ_i = ε log ρ̃_i - ε LSE_j((ψ_j - C_ij)/ε), leaving
the concave semi-dual S(ψ) = Σ ρ̃_i φ_i(ψ) + Σ ψ_j with ∇S = 1 - Σ_i γ_ij. ``solver: lbfgs``
maximises S by L-BFGS-B (bounds ψ ≤ 0); ``sinkhorn`` alternates the exact maximisations
(Sinkhorn with a capped marginal, Peyré 2015 / Chizat et al. 2018: ψ_j = min(0, -ε LSE_i((φ_i -
C_ij)/ε)), the KL proximal step of the cap), which is very slow on saturated regions: the dual
crosses a saturated chain of L cells in about (L/√ε)² sweeps (measured: no convergence in 10^5
iterations on the merged blocks of a 1D collision, where L-BFGS-B needs 60 to 500). -ψ is the
capacity potential, the analogue of exact-ot's w. As ε → 0 the cost tends to exact-ot's (tested). The regularised plan is not
sparse: in each projection every occupied cell spreads a little (variance ≈ ε h²/2), congested or not.

Methods, same problem:
- ``convolutional``: the Gaussian kernel exp(-|x_i - x_j|²/(εh²)) is separable, so each LSE is a
  sequence of 1D log-domain convolutions along the axes of the occupied cells' bounding box grown
  by R (no mass can go farther), on a stencil of R cells
  per axis: O(N R d) per iteration, log-stabilised, ε-scaling from ε = 1 down. R is doubled until
  the plan on the stencil's edge is below 1e-15 of its row (the reported ``kernel_radius``).
- ``pot``: POT's ``ot.partial.entropic_partial_wasserstein`` (log domain, Bregman projections),
  from the occupied cells to the cells within ``pot_rings`` of them (dense: for small problems
  and as an independent check of the convolutional method).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Literal

import numpy as np

from schemelab import hookimpl
from schemelab.errors import InfeasibleProjection, SolverError
from schemelab.options import option, positive
from schemelab.steps import CongestionProjection, Plan

KERNEL_FLOOR = 69.0  # exp(-69) ≈ 1e-30: the kernel alone is negligible beyond √(69ε) cells
PLAN_FLOOR = 1e-15  # plan entries below this fraction of their row's mass are dropped (rows renormalised)


def log_convolve(values: np.ndarray, axis: int, epsilon: float, radius: int) -> np.ndarray:
    """LSE_k (values[.., j + k, ..] - k²/ε) for |k| ≤ radius along ``axis`` (outside the grid: -inf)."""
    from scipy.special import logsumexp  # scipy.special takes 0.3 s to import

    moved = np.moveaxis(values, axis, -1)
    n = moved.shape[-1]
    padded = np.full(moved.shape[:-1] + (n + 2 * radius,), -np.inf)
    padded[..., radius : radius + n] = moved
    k = np.arange(-radius, radius + 1)
    windows = np.lib.stride_tricks.sliding_window_view(padded, 2 * radius + 1, axis=-1)
    with np.errstate(invalid="ignore"):
        out = logsumexp(windows - (k**2 / epsilon), axis=-1)
    return np.moveaxis(out, -1, axis)


class EntropicOTProjection(CongestionProjection):
    name = "entropic-ot"
    summary = "entropic W2 projection on {ρ ≤ 1}: semi-dual L-BFGS-B or Sinkhorn with a capped marginal, or POT"
    diagnostics = ("max_density", "iterations", "residual", "status", "kernel_radius")

    @dataclass
    class Options:
        epsilon: float = option(0.1, "entropic regularisation ε, in units of h²", positive)
        method: Literal["convolutional", "pot"] = option(
            "convolutional", "convolutional: separable log-domain kernel on the grid; pot: POT on occupied cells")
        solver: Literal["lbfgs", "sinkhorn"] = option(
            "lbfgs", "convolutional: L-BFGS-B on the semi-dual (then Sinkhorn if needed) or Sinkhorn alone")
        tolerance: float = option(1e-8, "largest violation of the capacity marginal accepted (density units)",
                                  positive)
        max_iterations: int = option(20_000, "L-BFGS-B or Sinkhorn iterations before giving up", positive)
        pot_rings: int = option(6, "method pot: target cells within this many rings of the occupied ones", positive)
        max_entries: int = option(20_000_000, "largest dense cost matrix for method pot", positive)

    def kernel_radius(self, epsilon: float) -> int:
        """Cells beyond which the kernel alone is below exp(-69) ≈ 1e-30."""
        return int(np.ceil(np.sqrt(KERNEL_FLOOR * epsilon)))

    @property
    def capacity_tolerance(self) -> float:
        return max(self.CAPACITY_TOL, self.options.tolerance)

    @property
    def admissible_tolerance(self) -> float:  # what the last projection left
        return max(self.OVER_TOL, self.options.tolerance)

    def where(self, ctx):
        return ctx.where(f"congestion projection (entropic-ot, {self.options.method})")

    def solve(self, density, ctx, where):
        grid = self.grid
        info = {"iterations": 0, "residual": 0.0, "kernel_radius": 0}
        if density.sum() > grid.size * (1 + self.OVER_TOL):
            raise InfeasibleProjection(f"{where}: the domain cannot hold the mass; enlarge the domain")
        solve = self._convolutional if self.options.method == "convolutional" else self._pot
        source, target, mass, potential, found = solve(density, where)
        info.update(found)
        if info["residual"] > self.options.tolerance:
            raise SolverError(f"{where}: marginals off by {info['residual']:.3g} > tolerance "
                              f"{self.options.tolerance:g} after {info['iterations']} iterations; raise "
                              f"congestion.max_iterations or epsilon")
        info["status"] = "converged"
        centres = grid.flat_centres
        pressure = None if potential is None else np.maximum(-potential, 0.0) * grid.h**2 / 2  # as exact-ot's
        return Plan(source, target, mass, centres[target] - centres[source], pressure, info)

    def _convolutional(self, density, where):
        """The dual on a stencil of radius R, R doubled until the plan vanishes at its edge.

        The kernel alone cannot set R: the potentials move mass as far as the projection needs
        (several cells), where exp(-|δ|²/ε) is tiny. R starts at max(4, 2 × the kernel radius).
        """
        grid, eps = self.grid, self.options.epsilon
        a = density.reshape(grid.shape)
        log_a = np.full(grid.shape, -np.inf)
        log_a[a > 0] = np.log(a[a > 0])
        occupied = grid.flat_index[density > 0]
        radius = max(4, 2 * self.kernel_radius(eps))
        phi, psi = np.full(grid.shape, -np.inf), np.zeros(grid.shape)
        total = 0
        while True:
            # only the occupied cells' bounding box grown by R can receive mass: solve there
            lo = np.maximum(occupied.min(axis=0) - radius, 0)
            hi = np.minimum(occupied.max(axis=0) + radius + 1, grid.shape)
            box = tuple(slice(l, u) for l, u in zip(lo, hi))
            phi[box], psi[box], iterations, residual = self._solve_dual(log_a[box], psi[box], radius, a[box], where)
            total += iterations
            source, target, mass, edge = self._stencil_plan(phi.reshape(-1), psi.reshape(-1), density, radius)
            if edge <= PLAN_FLOOR or 2 * radius + 1 >= 2 * max(grid.shape):
                break
            radius *= 2
        return source, target, mass, psi.reshape(-1), {"iterations": total, "residual": residual,
                                                       "kernel_radius": radius}

    def _solve_dual(self, log_a, psi, radius, a, where):
        """Maximise the semi-dual over ψ ≤ 0 with ε-scaling; returns φ (rows exact), ψ, iterations, residual.

        The residual is the columns' violation: max(Σ_i γ_ij - 1)₊, and |Σ_i γ_ij - 1| where ψ_j < 0
        (complementary slackness).
        """
        eps_final, shape, budget = self.options.epsilon, log_a.shape, self.options.max_iterations
        schedule = [eps_final * 2.0**k for k in range(int(np.ceil(np.log2(max(1.0, 1.0 / eps_final)))), 0, -1)]
        schedule.append(eps_final)  # from ε = 1 (in h²) down, each stage warm-starting the next

        def lse(values, eps):  # LSE_j (values_j - |i - j|²/ε) on the stencil, axis by axis
            for axis in range(len(shape)):
                values = log_convolve(values, axis, eps, radius)
            return values

        def rows_then_columns(psi, eps):
            phi = eps * log_a - eps * lse(psi / eps, eps)
            return phi, np.exp(psi / eps + lse(phi / eps, eps))

        def violation(psi, column):
            return float(max((column - 1).max(), np.abs(column - 1)[psi < 0].max(initial=0.0)))

        iterations, residual = 0, np.inf
        for stage, eps in enumerate(schedule):
            final = stage == len(schedule) - 1
            tolerance = self.options.tolerance if final else 1e-5
            limit = budget if final else iterations + 2000
            if self.options.solver == "lbfgs":
                psi, used = self._lbfgs(psi, eps, tolerance, lse, log_a, a, limit - iterations)
                iterations += used
            phi, column = rows_then_columns(psi, eps)
            residual = violation(psi, column)
            while residual > tolerance and iterations < limit:  # Sinkhorn: the solver, or a polish after L-BFGS-B
                for _ in range(10):
                    phi = eps * log_a - eps * lse(psi / eps, eps)
                    psi = np.minimum(0.0, -eps * lse(phi / eps, eps))
                iterations += 10
                phi, column = rows_then_columns(psi, eps)
                residual = violation(psi, column)
                if not np.isfinite(residual):
                    raise SolverError(f"{where}: non-finite potentials after {iterations} iterations (ε = {eps})")
        return phi, psi, iterations, residual

    @staticmethod
    def _lbfgs(psi, eps, tolerance, lse, log_a, a, budget):
        """L-BFGS-B on -S(ψ), S(ψ) = Σ_i ρ̃_i φ_i(ψ) + Σ_j ψ_j (φ eliminated), bounds ψ ≤ 0; ∇S = 1 - columns.

        S is evaluated relative to the starting point (so that its changes, tiny near the optimum,
        are not lost to round-off in the line search), and restarted from the new point when the
        line search stalls before the columns are within ``tolerance``.
        """
        from scipy.optimize import minimize  # scipy.optimize takes 0.4 s to import
        from threadpoolctl import threadpool_limits

        occupied, shape = np.isfinite(log_a), psi.shape

        def centred_at(reference):
            reference_lse = lse(reference / eps, eps)

            def objective(x):
                p = x.reshape(shape)
                row_lse = lse(p / eps, eps)
                phi = eps * log_a - eps * row_lse
                value = eps * np.sum(a[occupied] * (reference_lse[occupied] - row_lse[occupied])) + np.sum(p - reference)
                column = np.exp(p / eps + lse(phi / eps, eps))
                return -value, (column - 1.0).ravel()

            return objective

        used = 0
        for _ in range(8):
            objective = centred_at(psi.copy())
            # L-BFGS-B's BLAS rounds differently on 1 and 2 threads; stopping at 1e-8, the iterates then
            # differ (141 and 142 iterations on one captured density) and a run's kinetic energy by 4 %
            with threadpool_limits(limits=1, user_api="blas"):
                result = minimize(objective, psi.ravel(), jac=True, method="L-BFGS-B",
                                  bounds=[(None, 0.0)] * psi.size,
                                  options={"maxiter": max(1, budget - used), "maxcor": 20, "gtol": tolerance,
                                           "ftol": 1e-15})
            psi, used = result.x.reshape(psi.shape), used + result.nit
            if (result.status == 0 and "PROJECTED GRADIENT" in str(result.message)) or used >= budget:
                break
        return np.minimum(psi, 0.0), used

    def _stencil_plan(self, phi, psi, density, radius):
        """γ_ij = exp((φ_i + ψ_j - |i - j|²)/ε) for occupied i, j within ``radius`` (per axis).

        Also returns the largest entry on the stencil's edge relative to its row's mass.
        """
        grid, eps = self.grid, self.options.epsilon
        occupied = np.flatnonzero(density > 0)
        offsets = np.array(list(itertools.product(range(-radius, radius + 1), repeat=grid.dim)))
        src, tgt, off = grid.neighbours(occupied, offsets)
        mass = np.exp((phi[src] + psi[tgt] - np.sum(off**2, axis=1)) / eps)
        on_edge = np.abs(off).max(axis=1) == radius
        edge = float((mass[on_edge] / density[src[on_edge]]).max(initial=0.0))
        keep = mass > PLAN_FLOOR * density[src]
        src, tgt, mass = src[keep], tgt[keep], mass[keep]
        mass *= density[src] / np.bincount(src, weights=mass, minlength=grid.size)[src]
        return src, tgt, mass, edge

    def _pot(self, density, where):
        """All occupied cells to all cells within ``pot_rings`` of them (dense): POT's log-domain solver."""
        import ot  # imported where used: loading POT takes 0.6 s

        grid, eps = self.grid, self.options.epsilon
        sources = np.flatnonzero(density > 0)
        targets = sources
        for _ in range(self.options.pot_rings):
            targets = grid.neighbourhood(targets)
        if sources.size * targets.size > self.options.max_entries:
            raise SolverError(f"{where}: method pot needs a dense {sources.size} x {targets.size} cost matrix "
                              f"(> congestion.max_entries = {self.options.max_entries}); use method: convolutional")
        centres = grid.flat_centres
        cost = ot.dist(centres[sources], centres[targets]) / grid.h**2
        a, b = density[sources], np.ones(targets.size)
        plan, log = ot.partial.entropic_partial_wasserstein(
            a, b, cost, eps, m=a.sum(), method="sinkhorn_log", numItermax=self.options.max_iterations,
            stopThr=self.options.tolerance * 1e-2, log=True)
        residual = float(max(np.abs(plan.sum(axis=1) - a).max(), (plan.sum(axis=0) - b).max(initial=0)))
        iterations = 10 * len(log["err"])
        rows, cols = np.nonzero(plan > PLAN_FLOOR * a[:, None])
        mass = plan[rows, cols]
        mass *= a[rows] / np.bincount(rows, weights=mass, minlength=sources.size)[rows]
        # POT does not return the dual of its Bregman iterations: no pressure
        return sources[rows], targets[cols], mass, None, {"iterations": iterations, "residual": residual,
                                                          "kernel_radius": self.options.pot_rings}


@hookimpl
def schemelab_register_steps(register):
    register(EntropicOTProjection)
