"""Coarse-grained fields of grains on a grid: the area (1D: length) fraction per cell, and its momentum.

Each grain deposits its own footprint exactly: a rod its segment [x - r, x + r]; a disc the square of
side r√π centred on it (the disc's area πr², its centre and, for r ≪ h, its cells), split among the
cells by the exact overlap lengths along each axis. So the fields conserve mass and momentum to
round-off, a grain touches at most (⌈s/h⌉ + 1)^d cells, and the density (fraction / max_fraction)
is the macroscopic model's ρ (scheme-notes §4: "N πr² spread over cells / h²").
"""

from __future__ import annotations

import math

import numpy as np

from schemelab import vectors
from schemelab.grid import Grid


def footprint(radius: float, dim: int) -> tuple[float, float]:
    """Side of the square (segment) a grain deposits and its area (length)."""
    side = 2 * radius if dim == 1 else radius * math.sqrt(math.pi)
    return side, side**dim


def _overlaps(x: np.ndarray, side: float, lower: float, h: float, cells: int):
    """For each grain, the cells its footprint meets along one axis and the fraction in each."""
    left = x - side / 2
    first = np.floor((left - lower) / h).astype(np.int64)
    span = int(math.ceil(side / h)) + 1
    index = first[:, None] + np.arange(span)
    cell_lower = lower + index * h
    overlap = np.minimum(cell_lower + h, (left + side)[:, None]) - np.maximum(cell_lower, left[:, None])
    overlap = np.clip(overlap, 0.0, None) / side
    inside = (index >= 0) & (index < cells)
    return np.clip(index, 0, cells - 1), np.where(inside, overlap, 0.0)


def coarse_grain(grid: Grid, positions: np.ndarray, velocities: np.ndarray, radius: float,
                 max_fraction: float) -> tuple[np.ndarray, np.ndarray]:
    """Density (fraction / max_fraction, flat per cell) and momentum (size, d) of the grains."""
    side, area = footprint(radius, grid.dim)
    index, weight = None, None
    for axis in range(grid.dim):
        i, w = _overlaps(positions[:, axis], side, grid.lower[axis], grid.h, grid.shape[axis])
        if index is None:
            index, weight = i, w
        else:  # C order of the grid's shape: flat = index_x * n_y + index_y
            index = (index[:, :, None] * grid.shape[axis] + i[:, None, :]).reshape(len(positions), -1)
            weight = (weight[:, :, None] * w[:, None, :]).reshape(len(positions), -1)
    scale = area / (grid.cell_volume * max_fraction)
    flat, mass = index.ravel(), (weight * scale).ravel()
    density = np.bincount(flat, weights=mass, minlength=grid.size)
    momentum = vectors.grouped_sums(flat, np.repeat(velocities, index.shape[1], axis=0), grid.size, weights=mass)
    return density, momentum
