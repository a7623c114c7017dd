"""Metric ``reference-distance``: L1 and W2 distances of the density to a reference case of the study.

The two cases may use different grids (refinement studies): L1 is computed exactly between
the piecewise-constant densities on the union of both grids' cell edges, per axis. W2: in 1D
exactly, from the quantile functions (piecewise linear in the mass coordinate); in 2D and 3D
with POT's exact emd between cell centres, for at most ``max_cells`` occupied cells each.
Both densities are normalised to unit mass for W2 (dust removed at the walls is not compared).
"""

from dataclasses import dataclass

import numpy as np

from schemelab import hookimpl
from schemelab.metrics import Metric, MetricError, time_label
from schemelab.options import option, positive


def l1_between(grid_a, rho_a, grid_b, rho_b) -> float:
    if not (np.allclose(grid_a.lower, grid_b.lower) and np.allclose(grid_a.upper, grid_b.upper)):
        raise MetricError("the reference case has another domain; L1 needs the same box")
    values_a, values_b, volume = rho_a.reshape(grid_a.shape), rho_b.reshape(grid_b.shape), 1.0
    for k in range(grid_a.dim):
        edges_a = grid_a.lower[k] + grid_a.h * np.arange(grid_a.shape[k] + 1)
        edges_b = grid_b.lower[k] + grid_b.h * np.arange(grid_b.shape[k] + 1)
        edges = np.union1d(edges_a, edges_b)
        mid, width = (edges[1:] + edges[:-1]) / 2, np.diff(edges)
        keep = width > 1e-12 * grid_a.h
        mid, width = mid[keep], width[keep]
        ia = np.clip(np.searchsorted(edges_a, mid) - 1, 0, grid_a.shape[k] - 1)
        ib = np.clip(np.searchsorted(edges_b, mid) - 1, 0, grid_b.shape[k] - 1)
        values_a, values_b = np.take(values_a, ia, axis=k), np.take(values_b, ib, axis=k)
        shape = [1] * grid_a.dim
        shape[k] = -1
        volume = volume * width.reshape(shape)
    return float(np.sum(np.abs(values_a - values_b) * volume))


def quantile_knots(grid, rho):
    """Mass and position at the ends of each occupied cell: the quantile function is linear between."""
    cells = np.flatnonzero(rho > 0)
    mass = np.concatenate([[0.0], np.cumsum(rho[cells])]) / rho.sum()
    left = grid.lower[0] + cells * grid.h
    return mass, np.concatenate([left, [left[-1] + grid.h]]), cells, left


def w2_1d(grid_a, rho_a, grid_b, rho_b) -> float:
    def position(grid, rho, m):
        mass, _, cells, left = quantile_knots(grid, rho)
        k = np.clip(np.searchsorted(mass, m, side="right") - 1, 0, cells.size - 1)
        width = mass[k + 1] - mass[k]  # 0 for a cell whose dust vanishes next to the total mass
        return left[k] + np.divide(m - mass[k], width, out=np.zeros_like(m), where=width > 0) * grid.h

    knots = np.union1d(quantile_knots(grid_a, rho_a)[0], quantile_knots(grid_b, rho_b)[0])
    lo, hi = knots[:-1], knots[1:]
    mid = (lo + hi) / 2
    # on each piece both quantile functions are linear: Simpson's rule is exact for the square
    diff = [position(grid_a, rho_a, m) - position(grid_b, rho_b, m) for m in (lo, mid, hi)]
    integral = np.sum((hi - lo) * (diff[0] ** 2 + 4 * diff[1] ** 2 + diff[2] ** 2) / 6)
    return float(np.sqrt(max(integral, 0.0)))


class ReferenceDistance(Metric):
    name = "reference-distance"
    summary = "L1 and W2 distances of the density to a reference case (another grid allowed)"
    needs_reference = True

    @dataclass
    class Options:
        reference: str | dict = option("", "the reference case: its name, or parameter values (dotted keys)")
        time: float = option(-1.0, "output time to compare at (-1: the last output)")
        max_cells: int = option(3000, "2D/3D W2 (dense emd): largest number of occupied cells", positive)

    def reference(self):
        return self.options.reference

    def compute(self, case, reference):
        import ot  # imported where used: loading POT takes 0.6 s

        t = float(case.fields[0][-1]) if self.options.time < 0 else self.options.time
        rho, _ = case.at(t)
        rho_ref, _ = reference.at(t)
        values = {f"l1@{time_label(t)}": l1_between(case.grid, rho, reference.grid, rho_ref)}
        if case.grid.dim == 1:
            values[f"w2@{time_label(t)}"] = w2_1d(case.grid, rho, reference.grid, rho_ref)
        else:
            a, b = np.flatnonzero(rho > 0), np.flatnonzero(rho_ref > 0)
            if max(a.size, b.size) <= self.options.max_cells:
                cost = ot.dist(case.grid.flat_centres[a], reference.grid.flat_centres[b])
                w2 = ot.emd2(rho[a] / rho[a].sum(), rho_ref[b] / rho_ref[b].sum(), cost, numItermax=10_000_000)
                values[f"w2@{time_label(t)}"] = float(np.sqrt(max(w2, 0.0)))
        return values


@hookimpl
def schemelab_register_metrics(register):
    register(ReferenceDistance)
