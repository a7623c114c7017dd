"""Uniform Cartesian grids in dimension d = 1, 2, 3 and the state carried on them.

Fields are piecewise constant per cell (the space X_h of Section 3.1 of the paper).
Internally a field is stored flat, one row per cell in C order of ``Grid.shape``
(axis k of the shape is coordinate k: x, y, z); :meth:`Grid.unflatten` gives the
shaped view.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from . import vectors


@dataclass(frozen=True)
class Grid:
    """Cells of size ``h`` in every direction covering the box [lower, upper]."""

    lower: np.ndarray
    upper: np.ndarray
    h: float
    shape: tuple[int, ...] = field(init=False)

    def __post_init__(self):
        lower = np.asarray(self.lower, dtype=float)
        upper = np.asarray(self.upper, dtype=float)
        object.__setattr__(self, "lower", lower)
        object.__setattr__(self, "upper", upper)
        counts = (upper - lower) / self.h
        shape = tuple(int(n) for n in np.rint(counts))
        if np.any(np.abs(counts - shape) > 1e-9 * np.maximum(1.0, counts)) or min(shape) < 1:
            raise ValueError(f"(upper - lower) / h = {counts.tolist()} is not a positive integer")
        object.__setattr__(self, "shape", shape)

    @property
    def dim(self) -> int:
        return len(self.shape)

    @property
    def size(self) -> int:
        return int(np.prod(self.shape))

    @property
    def cell_volume(self) -> float:
        return self.h**self.dim

    @cached_property
    def axes(self) -> tuple[np.ndarray, ...]:
        """Cell-centre coordinates along each axis."""
        return tuple(self.lower[k] + self.h * (np.arange(n) + 0.5) for k, n in enumerate(self.shape))

    @cached_property
    def centres(self) -> np.ndarray:
        """Cell centres, shape (*shape, d)."""
        return np.stack(np.meshgrid(*self.axes, indexing="ij"), axis=-1)

    @cached_property
    def flat_centres(self) -> np.ndarray:
        """Cell centres, shape (size, d)."""
        return self.centres.reshape(self.size, self.dim)

    @cached_property
    def flat_index(self) -> np.ndarray:
        """Integer multi-index of every cell, shape (size, d)."""
        return np.stack(np.unravel_index(np.arange(self.size), self.shape), axis=-1)

    @cached_property
    def strides(self) -> np.ndarray:
        """Flat-index step of a unit move along each axis (C order)."""
        return np.array([int(np.prod(self.shape[k + 1:])) for k in range(self.dim)], dtype=np.int64)

    def unflatten(self, values: np.ndarray) -> np.ndarray:
        """Shape a flat field (size, ...) as (*shape, ...)."""
        return values.reshape(self.shape + values.shape[1:])

    def neighbour_offsets(self, faces_only: bool = False, reach: int = 1) -> np.ndarray:
        """The 3^d - 1 offsets of the cells sharing a face, an edge or a vertex with a cell; with
        ``faces_only`` the 2d offsets of the cells sharing a face (the "4 neighbours" in 2D); with
        ``reach`` r the offsets of |o|∞ ≤ r instead ((2r + 1)^d - 1, or 2dr along the axes only)."""
        offsets = [o for o in itertools.product(range(-reach, reach + 1), repeat=self.dim) if any(o)]
        offsets = np.array(offsets, dtype=np.int64)
        return offsets[np.count_nonzero(offsets, axis=1) == 1] if faces_only else offsets

    def neighbours(self, cells: np.ndarray, offsets: np.ndarray | None = None):
        """Neighbour pairs (i, j) of the given flat cells, j inside the grid.

        Returns ``(source, target, offset)`` arrays, one entry per existing pair,
        ``offset`` in units of cells (shape (n, d)).
        """
        offsets = self.neighbour_offsets() if offsets is None else offsets
        cells = np.asarray(cells, dtype=np.int64)
        reach = np.abs(offsets).max(axis=0, initial=0)
        coordinates = vectors.rows(self.flat_index, cells)
        near = np.zeros(cells.size, dtype=bool)
        for k, n in enumerate(self.shape):  # by axis: any(axis=1) on (n, d) is ten times slower
            near |= (coordinates[:, k] < reach[k]) | (coordinates[:, k] >= n - reach[k])
        near_edge = np.flatnonzero(near)
        target = cells[:, None] + offsets @ self.strides
        if near_edge.size == 0:  # the usual case: every neighbour exists, no masks
            return (np.repeat(cells, offsets.shape[0]), target.ravel(),
                    np.tile(offsets, (cells.size, 1)))
        shifted = coordinates[near_edge][:, None, :] + offsets[None, :, :]
        inside = np.ones(target.shape, dtype=bool)
        inside[near_edge] = np.all((shifted >= 0) & (shifted < np.array(self.shape)), axis=-1)
        tgt = target[inside]
        src = np.broadcast_to(cells[:, None], inside.shape)[inside]
        off = offsets[np.broadcast_to(np.arange(offsets.shape[0]), inside.shape)[inside]]
        return src, tgt, off

    def neighbourhood(self, cells: np.ndarray) -> np.ndarray:
        """Sorted flat indices of the given cells and all their neighbours."""
        _, tgt, _ = self.neighbours(cells)
        return self.union(cells, tgt)

    def union(self, *cells: np.ndarray) -> np.ndarray:
        """Sorted distinct flat indices found in any of ``cells`` (np.union1d's result): through a mask
        over the grid when the arrays are not much smaller than it, which costs no sort."""
        total = sum(np.size(c) for c in cells)
        if 16 * total < self.size:
            return np.unique(np.concatenate([np.asarray(c, dtype=np.int64).ravel() for c in cells]))
        mask = np.zeros(self.size, dtype=bool)
        for c in cells:
            mask[c] = True
        return np.flatnonzero(mask)

    def components(self, mask: np.ndarray) -> np.ndarray:
        """Labels 0, 1, ... of the connected components of the cells in ``mask`` (3^d - 1 adjacency), -1 off it,
        numbered in the order of their first cell."""
        from scipy import ndimage  # 0.6 s to import: paid only by the runs that label clusters

        labels, _ = ndimage.label(self.unflatten(mask), structure=np.ones((3,) * self.dim, dtype=bool))
        return labels.ravel().astype(np.int64) - 1


@dataclass
class State:
    """Time, density rho_i and momentum E_i = rho_i v_i, flat per cell."""

    t: float
    density: np.ndarray  # (size,)
    momentum: np.ndarray  # (size, d)
    pressure: np.ndarray | None = None  # impulse pressure of the last congestion projection
    extra: dict = field(default_factory=dict)  # a model's own output arrays (Model.output_variables)

    def velocity(self) -> np.ndarray:
        """v = E / rho on occupied cells, 0 elsewhere."""
        return velocity_of(self.density, self.momentum)

    def copy(self) -> State:
        pressure = None if self.pressure is None else self.pressure.copy()
        return State(self.t, self.density.copy(), self.momentum.copy(), pressure,
                     {key: np.array(value, copy=True) for key, value in self.extra.items()})


def velocity_of(density: np.ndarray, momentum: np.ndarray) -> np.ndarray:
    """Velocity E / rho where rho > 0, 0 elsewhere."""
    return vectors.divided(momentum, density, np.flatnonzero(density > 0))  # integer rows: half the time of a mask
