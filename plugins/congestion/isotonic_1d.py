"""Step 3 in 1D, exactly and continuously: the W2 projection of the piecewise-constant ρ̃ on {ρ ≤ 1}.

With X(m) the quantile function of ρ̃ (m the mass coordinate; X is linear with slope 1/ρ̃_i on
the mass interval of cell i and jumps over empty cells), the projected quantile function is
Y = m + g with g the L2(dm) isotonic regression of f = X - m, clipped to keep Y in the domain
(scheme-notes §3). f is piecewise linear, so g is f where it is kept and constant on pools whose
ends are where f = g (or inside a jump of f, or at a wall): not at cell boundaries in general,
which is why PAVA on the cells alone is not exact.

Algorithm: PAVA (scipy) on the pieces of f with their means, then each pool end that does not
satisfy f = g splits the piece it should end in at the point where f = g, and PAVA again. Once
every pool ends at a piece boundary with f = g, the piecewise PAVA is the continuous optimum; the
pool level depends on an end only to second order (d level / d end = (f - g)/length = 0), so
the iteration converges quadratically (a few rounds; the count is the ``iterations`` column).

Plan: the monotone map m ↦ (X(m), Y(m)) cut at the cell edges of both, with the exact mean
displacement Y - X of each piece. Pressure: r = Id + π', r(Y(m)) = X(m), so on a pool
π(Y(m)) = ∫_{m_a}^{m} (f - g) dm' (= F - its convex minorant, ≥ 0), and π = 0 elsewhere.
"""

from dataclasses import dataclass

import numpy as np

from schemelab import hookimpl
from schemelab.errors import InfeasibleProjection, SolverError
from schemelab.options import option, positive
from schemelab.steps import CongestionProjection, Plan

F_TOL = 1e-12  # relative to the domain length: a pool end with |f - g| below this is where it should be
M_TOL = 1e-14  # relative to the mass: ... or one that is this close (in mass) to where it should be


@dataclass
class Pieces:
    """The linear pieces of f = X - m between ``knots`` (mass coordinates, length units)."""

    start: np.ndarray  # m at the start of each piece
    mass: np.ndarray
    cell: np.ndarray  # the source cell
    f0: np.ndarray  # f at the start
    slope: np.ndarray  # df/dm = 1/ρ̃ - 1

    @property
    def end_value(self):
        return self.f0 + self.slope * self.mass

    @property
    def mean(self):
        return self.f0 + self.slope * self.mass / 2


def pieces_of(density: np.ndarray, lower: float, h: float, knots: np.ndarray) -> Pieces:
    cells = np.flatnonzero(density > 0)
    cell_start = np.concatenate([[0.0], np.cumsum(density[cells] * h)])[:-1]
    start, mass = knots[:-1], np.diff(knots)
    parent = np.clip(np.searchsorted(cell_start, start, side="right") - 1, 0, cells.size - 1)
    cell = cells[parent]
    x0 = lower + cell * h + (start - cell_start[parent]) / density[cell]
    return Pieces(start, mass, cell, x0 - start, 1 / density[cell] - 1)


def crossings(pieces: Pieces, index: np.ndarray, level: np.ndarray) -> np.ndarray:
    """The mass coordinates inside pieces ``index`` where f = level (increasing pieces only)."""
    ok = (index >= 0) & (index < pieces.mass.size)
    index, level = index[ok], level[ok]
    rising = pieces.slope[index] > 0
    index, level = index[rising], level[rising]
    offset = (level - pieces.f0[index]) / pieces.slope[index]
    inside = (offset > 1e-15 * pieces.mass[index]) & (offset < pieces.mass[index] * (1 - 1e-15))
    return pieces.start[index[inside]] + offset[inside]


class Isotonic1DProjection(CongestionProjection):
    name = "isotonic-1d"
    summary = "exact continuous 1D W2 projection on {ρ ≤ 1}: quantile function, isotonic regression of X(m) - m"
    dimensions = (1,)
    diagnostics = ("max_density", "pools", "iterations", "residual", "w2_cost", "status")

    @dataclass
    class Options:
        max_iterations: int = option(60, "rounds of PAVA and pool-end refinement before giving up", positive)

    def _pools(self, density: np.ndarray, ctx, where: str):
        """The refined pieces, the level g at both ends of each piece, and the diagnostics."""
        from scipy.optimize import isotonic_regression  # scipy.optimize takes 0.4 s to import

        grid = self.grid
        lower, upper, h = float(grid.lower[0]), float(grid.upper[0]), grid.h
        total = density.sum() * h
        if total > upper - lower + self.CAPACITY_TOL * h:
            raise InfeasibleProjection(f"{where}: mass {total:.12g} does not fit in the domain of length "
                                       f"{upper - lower:g}")
        knots = np.unique(np.concatenate([[0.0], np.cumsum(density[density > 0] * h)]))  # dust: no width in m
        tol_f, tol_m = F_TOL * (upper - lower), M_TOL * total
        for iteration in range(1, self.options.max_iterations + 1):
            p = pieces_of(density, lower, h, knots)
            free = isotonic_regression(p.mean, weights=p.mass).x
            level = np.clip(free, lower, upper - total)
            run_start = np.concatenate([[True], level[1:] != level[:-1]])
            run_id = np.cumsum(run_start) - 1
            run_size = np.bincount(run_id)
            kept = (run_size[run_id] == 1) & (p.slope > 0) & (level == free)
            first = np.flatnonzero(run_start & ~kept)
            last = np.concatenate([np.flatnonzero(run_start)[1:] - 1, [level.size - 1]])[run_id[first]]
            g = level[first]
            f_end = p.end_value
            # each end: f just inside and just outside (end of previous / start of next piece; ±inf at the
            # walls) must bracket g; a violation names the piece to cut and how far the end is off, in f and m
            before = np.where(first > 0, f_end[np.maximum(first - 1, 0)], -np.inf)
            after = np.where(last < level.size - 1, p.f0[np.minimum(last + 1, level.size - 1)], np.inf)
            wall_lower = (first == 0) & (g == lower)
            wall_upper = (last == level.size - 1) & (g == upper - total)
            off_f = np.concatenate([np.where(wall_lower, 0, g - p.f0[first]), before - g,
                                    np.where(wall_upper, 0, f_end[last] - g), g - after])
            piece = np.clip(np.concatenate([first, first - 1, last, last + 1]), 0, level.size - 1)
            off_m = np.minimum(np.abs(off_f) / np.maximum(np.abs(p.slope[piece]), 1e-300), p.mass[piece])
            significant = (off_f > tol_f) & (off_m > tol_m)
            residual = float(off_f[significant].max(initial=0.0))
            if not significant.any():
                return p, level, kept, {"pools": int(first.size), "iterations": iteration, "residual": residual}
            cuts = np.concatenate([
                crossings(p, first, g), crossings(p, first - 1, g),
                crossings(p, last, g), crossings(p, last + 1, g)])
            new_knots = np.union1d(knots, cuts)
            if new_knots.size == knots.size:
                break
            knots = new_knots
        raise SolverError(f"{where}: pool ends not matched after {iteration} iterations (|f - g| = {residual:.3g} at an end); "
                          f"raise congestion.max_iterations")

    def solve(self, density, ctx, where):
        grid = self.grid
        info = {"pools": 0, "iterations": 0, "residual": 0.0, "w2_cost": 0.0}
        p, level, kept, found = self._pools(density, ctx, where)
        info.update(found, status="converged")
        lower, h = float(grid.lower[0]), grid.h
        g0 = np.where(kept, p.f0, level)
        g1 = np.where(kept, p.end_value, level)
        y0 = p.start + g0
        y1 = p.start + p.mass + g1
        d0, d1 = g0 - p.f0, g1 - p.end_value  # Y - X at both ends, linear in between
        info["w2_cost"] = float(np.sum(p.mass * (d0**2 + d0 * d1 + d1**2) / 3))  # exact ∫|Y - X|² dm
        # cut every piece where Y crosses a cell edge (X crosses none: a piece lies in one cell)
        edges = lower + h * np.arange(grid.size + 1)
        k0 = np.searchsorted(edges, y0, side="right")
        k1 = np.searchsorted(edges, y1, side="left")
        n_cuts = np.maximum(k1 - k0, 0)
        owner = np.repeat(np.arange(p.mass.size), n_cuts)
        edge = edges[np.arange(n_cuts.sum()) - np.repeat(np.cumsum(n_cuts) - n_cuts, n_cuts) + np.repeat(k0, n_cuts)]
        cut_m = p.start[owner] + (edge - y0[owner]) / (y1[owner] - y0[owner]) * p.mass[owner]
        bounds_m = np.concatenate([p.start, p.start + p.mass, cut_m])
        bounds_owner = np.concatenate([np.arange(p.mass.size), np.arange(p.mass.size), owner])
        order = np.lexsort((bounds_m, bounds_owner))
        bounds_m, bounds_owner = bounds_m[order], bounds_owner[order]
        same = bounds_owner[1:] == bounds_owner[:-1]
        lo, hi, own = bounds_m[:-1][same], bounds_m[1:][same], bounds_owner[:-1][same]
        sub_mass = hi - lo
        keep = sub_mass > 0
        lo, sub_mass, own = lo[keep], sub_mass[keep], own[keep]
        mid = lo + sub_mass / 2
        frac = (mid - p.start[own]) / p.mass[own]
        y_mid = y0[own] + frac * (y1[own] - y0[own])
        x_mid = mid + p.f0[own] + p.slope[own] * (mid - p.start[own])
        target = np.clip(np.floor((y_mid - lower) / h).astype(int), 0, grid.size - 1)
        source = p.cell[own]
        key, inverse = np.unique(source * grid.size + target, return_inverse=True)
        mass = np.bincount(inverse, weights=sub_mass) / h
        displacement = np.bincount(inverse, weights=sub_mass * (y_mid - x_mid)) / (mass * h)
        source, target = key // grid.size, key % grid.size
        lost = np.setdiff1d(np.flatnonzero(density > 0), source)  # dust below the resolution of m: stays
        source, target = np.concatenate([source, lost]), np.concatenate([target, lost])
        mass = np.concatenate([mass, density[lost]])
        displacement = np.concatenate([displacement, np.zeros(lost.size)])
        return Plan(source, target, mass, displacement[:, None], self.pressure(p, level, kept, y0, y1), info)

    def pressure(self, p: Pieces, level, kept, y0, y1):
        """π at the cell centres lying on pools: ∫ (f - g) dm from the pool's start (Lemma 2.3)."""
        grid = self.grid
        pooled = ~kept
        integral = np.where(pooled, p.mass * (p.mean - level), 0.0)
        pool_start = pooled & np.concatenate([[True], (level[1:] != level[:-1]) | kept[:-1]])
        cumulative = np.cumsum(integral)
        before = cumulative - integral
        start_value = np.maximum.accumulate(np.where(pool_start, np.arange(level.size), 0))
        before = before - before[start_value]
        centres = grid.flat_centres[:, 0]
        piece = np.searchsorted(y0, centres, side="right") - 1
        on = (piece >= 0) & (centres < y1[np.maximum(piece, 0)]) & pooled[np.maximum(piece, 0)]
        k = piece[on]
        dm = centres[on] - y0[k]  # dY/dm = 1 on a pool
        pressure = np.zeros(grid.size)
        pressure[on] = np.maximum(before[k] + (p.f0[k] - level[k]) * dm + p.slope[k] * dm**2 / 2, 0.0)
        return pressure


@hookimpl
def schemelab_register_steps(register):
    register(Isotonic1DProjection)
