"""Distances between two densities on grids of the same box (possibly of different steps).

- :func:`l1_between`: the L1 distance of the piecewise-constant densities, exact (on the union of
  both grids' cell edges, per axis);
- :func:`w2_1d`: the quadratic Wasserstein distance in 1D, exact (the quantile functions are
  piecewise linear in the mass coordinate);
- :func:`w2_between`: W2 in any dimension (1D: :func:`w2_1d`; 2D/3D: POT's exact ``emd`` between cell
  centres, after summing blocks of k^d cells when there are more than ``max_cells`` occupied cells);
- :func:`remap` onto a :func:`common_grid`: both densities averaged, conservatively, onto one coarse
  grid, so that runs at several h (whose grids need not cover the same box) are compared alike.

W2 compares the densities normalised to unit mass (dust removed at the walls is not compared).
"""

from __future__ import annotations

import math

import numpy as np

from .errors import SchemelabError
from .grid import Grid


def l1_between(grid_a: Grid, rho_a, grid_b: Grid, rho_b) -> float:
    """∫|ρ_a − ρ_b| of two piecewise-constant densities (flat per cell) on grids of the same box."""
    if not (np.allclose(grid_a.lower, grid_b.lower) and np.allclose(grid_a.upper, grid_b.upper)):
        raise SchemelabError("the two densities live on different domains; L1 needs the same box")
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


def quantile_knots(grid: Grid, rho):
    """Mass and position at the ends of each occupied cell: the quantile function is linear between."""
    cells = np.flatnonzero(rho > 0)
    mass = np.concatenate([[0.0], np.cumsum(rho[cells])]) / rho.sum()
    left = grid.lower[0] + cells * grid.h
    return mass, np.concatenate([left, [left[-1] + grid.h]]), cells, left


def w2_1d(grid_a: Grid, rho_a, grid_b: Grid, rho_b) -> float:
    """The exact W2 distance of two 1D piecewise-constant densities (normalised to unit mass)."""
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


def block_means(grid: Grid, rho, k: int) -> np.ndarray:
    """The density averaged over blocks of k^d cells (the last blocks padded with empty cells), flat."""
    values = np.asarray(rho).reshape(grid.shape)
    blocks = np.pad(values, [(0, (-n) % k) for n in grid.shape])
    shape = []
    for n in blocks.shape:
        shape += [n // k, k]
    return (blocks.reshape(shape).sum(axis=tuple(range(1, 2 * grid.dim, 2))) / k**grid.dim).ravel()


def block_sums(grid: Grid, rho, max_cells: int) -> tuple[np.ndarray, np.ndarray, int]:
    """``(centres, masses, k)`` of the occupied blocks of k^d cells, k the smallest with at most
    ``max_cells`` occupied blocks; each cell's mass moves at most √d·k·h/2 to its block's centre."""
    for k in range(1, max(grid.shape) + 1):
        shape = [-(-n // k) for n in grid.shape]
        blocks = block_means(grid, rho, k).reshape(shape)
        occupied = np.argwhere(blocks > 0)
        if len(occupied) <= max_cells:
            centres = grid.lower + (occupied + 0.5) * k * grid.h
            return centres, blocks[tuple(occupied.T)] * (k * grid.h) ** grid.dim, k
    raise AssertionError("unreachable: one block holds the whole grid")


def w2_between(grid_a: Grid, rho_a, grid_b: Grid, rho_b, max_cells: int = 3000) -> tuple[float, float]:
    """``(W2, bound)``: the W2 distance of the two densities normalised to unit mass, and a bound on
    its error from the block sums (0 in 1D and when no blocks were needed; else √d·(k_a h_a + k_b h_b)/2,
    the farthest any mass moved, by the triangle inequality)."""
    if grid_a.dim == 1:
        return w2_1d(grid_a, rho_a, grid_b, rho_b), 0.0
    import ot  # imported where used: loading POT takes 0.6 s

    xa, ma, ka = block_sums(grid_a, rho_a, max_cells)
    xb, mb, kb = block_sums(grid_b, rho_b, max_cells)
    w2 = ot.emd2(ma / ma.sum(), mb / mb.sum(), ot.dist(xa, xb), numItermax=10_000_000)
    blocked = (ka > 1) * ka * grid_a.h + (kb > 1) * kb * grid_b.h
    return float(np.sqrt(max(w2, 0.0))), math.sqrt(grid_a.dim) * blocked / 2


def common_grid(grid_a: Grid, grid_b: Grid, h: float) -> Grid:
    """A grid of cells of size ``h`` covering both grids' boxes, centred on their union (grids of one
    domain at several h are centred alike, so each pair of them gets the same coarse cells)."""
    lower, upper = np.minimum(grid_a.lower, grid_b.lower), np.maximum(grid_a.upper, grid_b.upper)
    centre, half = (lower + upper) / 2, np.ceil((upper - lower) / (2 * h) - 1e-9) * h
    return Grid(centre - half, centre + half, h)


def remap(grid: Grid, rho, coarse: Grid) -> np.ndarray:
    """The density ``rho`` (flat, on ``grid``) averaged onto the cells of ``coarse``, flat: each cell's
    mass is shared among the coarse cells in proportion to their overlap, so mass is conserved where
    ``coarse`` covers ``grid``, and with aligned blocks of k^d cells this is :func:`block_means`."""
    values = np.asarray(rho, dtype=float).reshape(grid.shape)
    for k in range(grid.dim):
        fine = grid.lower[k] + grid.h * np.arange(grid.shape[k] + 1)
        edges = coarse.lower[k] + coarse.h * np.arange(coarse.shape[k] + 1)
        overlap = np.clip(np.minimum.outer(edges[1:], fine[1:]) - np.maximum.outer(edges[:-1], fine[:-1]), 0.0, None)
        values = np.moveaxis(np.tensordot(overlap / coarse.h, values, axes=([1], [k])), 0, k)
    return values.ravel()
