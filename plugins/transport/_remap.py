"""The remap shared by the cell-translating transports (a private module of the transport plugins).

Each occupied cell i sends its mass ρ_i h^d, with its velocity and carried fields, to the 2^d
cells ``origin_i + c``, c ∈ {0, 1}^d, with weights Π_k (frac_ik if c_k else 1 − frac_ik): the
rigid translation of Remark 3 when frac is the fractional part of τṽ_i/h, a limited variant of it
otherwise. Mass that leaves the domain stops the run or is removed, per ``outflow``.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Literal

import numpy as np

from schemelab import vectors
from schemelab.errors import DomainExit
from schemelab.options import option
from schemelab.steps import TransportResult

SNAP = 1e-10  # sub-cell shifts within SNAP (in cells) of an integer are round-off: snapped
ROUND_OFF_OUTFLOW = 1e-12  # outflow below this fraction of the mass is dust or round-off: removed in any mode
DUST = 1e-14  # a cell left with a density below this (round-off next to ρ ≤ 1) is emptied


@dataclass
class OutflowOptions:
    outflow: Literal["error", "remove"] = option(
        "error", "mass leaving the domain: error (stop the run) or remove (recorded as mass_removed)")


def split_shift(shift: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Integer part and fraction of a shift in cells, fractions within SNAP of 0 or 1 snapped."""
    base = np.floor(shift)
    frac = shift - base
    up = frac > 1 - SNAP
    base[up] += 1
    frac[up | (frac < SNAP)] = 0.0
    return base.astype(np.int64), frac


def remap(grid, density, velocity, carried, occupied, base, frac, ctx, outflow) -> TransportResult:
    """Send the occupied cells' mass and momentum to ``origin + c`` with the weights above.

    ``occupied`` are the flat indices of the cells with mass, ``base`` and ``frac`` their (n, d)
    integer shifts and fractions; ``outflow`` is ``"error"`` or ``"remove"``.
    """
    origin = vectors.rows(grid.flat_index, occupied) + base
    mass = density[occupied]
    values = vectors.rows(velocity if carried is None else np.concatenate([velocity, carried], axis=1), occupied)
    shape, strides = grid.shape, grid.strides
    corner_weights = [(1 - frac[:, k], frac[:, k]) for k in range(grid.dim)]
    corner_inside = [((origin[:, k] >= 0) & (origin[:, k] < shape[k]),
                      (origin[:, k] >= -1) & (origin[:, k] < shape[k] - 1)) for k in range(grid.dim)]
    origin_flat = origin @ strides
    kept, moved, source, lost, lost_source = [], [], [], [], []
    for corner in itertools.product((0, 1), repeat=grid.dim):  # entries in corner order, then cell order
        weight = corner_weights[0][corner[0]]
        inside = corner_inside[0][corner[0]]
        for k in range(1, grid.dim):
            weight = weight * corner_weights[k][corner[k]]
            inside = inside & corner_inside[k][corner[k]]
        used = weight > 0
        keep, out = np.flatnonzero(used & inside), np.flatnonzero(used & ~inside)
        kept.append(origin_flat[keep] + np.dot(corner, strides))
        moved.append(weight[keep] * mass[keep])
        source.append(keep)
        lost.append(weight[out] * mass[out])
        lost_source.append(out)
    lost, lost_source = np.concatenate(lost), np.concatenate(lost_source)
    removed = lost.sum() * grid.cell_volume
    if removed > ROUND_OFF_OUTFLOW * mass.sum() * grid.cell_volume and outflow == "error":
        first = grid.flat_centres[occupied[lost_source[np.argmax(lost)]]]
        raise DomainExit(
            f"transport at step {ctx.step} (t = {ctx.t:g}): mass {removed:.3g} leaves the domain "
            f"(most from the cell at x = {first.tolist()}); enlarge domain.lower/upper, or set "
            f"scheme.transport.outflow: remove to discard it"
        )
    flat, moved, source = np.concatenate(kept), np.concatenate(moved), np.concatenate(source)
    new_density = np.bincount(flat, weights=moved, minlength=grid.size)
    pushed = vectors.grouped_sums(flat, vectors.rows(values, source), grid.size, weights=moved)
    dust = (new_density > 0) & (new_density < DUST)
    removed += new_density[dust].sum() * grid.cell_volume
    new_density[dust] = 0.0
    pushed[dust] = 0.0
    new_momentum, others = pushed[:, :grid.dim], pushed[:, grid.dim:]
    return TransportResult(new_density, new_momentum, {"mass_removed": removed},
                           None if carried is None else others)
