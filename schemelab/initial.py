"""Initial data: patches averaged exactly over the cells.

Each patch contributes ``density * |C_i ∩ patch| / |C_i|`` to cell i, and
``velocity`` times that to its momentum. Boxes are exact products of 1D overlaps;
discs (2D) use the closed-form antiderivative of the chord length, so the averages
are exact to round-off; balls (a disc in 3D) integrate those exact slices along z by
Gauss–Legendre quadrature (:func:`ball_cells`).
"""

from __future__ import annotations

import numpy as np

from .grid import Grid

ROUND_OFF = 1e-12  # overlaps within this of 0 or 1 (in cell fractions) are round-off: snapped


def _snap(fraction: np.ndarray) -> np.ndarray:
    fraction = np.where(fraction < ROUND_OFF, 0.0, fraction)
    return np.where(fraction > 1 - ROUND_OFF, 1.0, fraction)


def _flat_indices(grid: Grid, ranges: list[np.ndarray]) -> np.ndarray:
    """Flat indices (C order, as ``grid.unflatten``) of the product of per-axis index ranges."""
    return np.ravel_multi_index(np.meshgrid(*ranges, indexing="ij"), grid.shape).reshape(-1)


def box_cells(grid: Grid, lower, upper) -> tuple[np.ndarray, np.ndarray]:
    """``(cells, fraction)``: the flat indices of the cells the box [lower, upper] may cover (its index
    bounding box) and the volume fraction of each covered, so that a patch costs its own cells, not
    the grid's (30 000 patches on Example 2's grid: 25 s of validation otherwise)."""
    overlaps, ranges = [], []
    for k, axis in enumerate(grid.axes):
        lo = np.maximum(axis - grid.h / 2, lower[k])
        hi = np.minimum(axis + grid.h / 2, upper[k])
        overlap = _snap(np.clip(hi - lo, 0.0, None) / grid.h)
        nonzero = np.flatnonzero(overlap)
        span = np.arange(nonzero[0], nonzero[-1] + 1) if nonzero.size else np.arange(0)
        overlaps.append(overlap[span])
        ranges.append(span)
    fraction = overlaps[0]
    for overlap in overlaps[1:]:
        fraction = np.multiply.outer(fraction, overlap)
    return _flat_indices(grid, ranges), np.asarray(fraction).reshape(-1)


def box_fraction(grid: Grid, lower, upper) -> np.ndarray:
    """Volume fraction of each cell covered by the box [lower, upper] (flat)."""
    cells, values = box_cells(grid, lower, upper)
    fraction = np.zeros(grid.size)
    fraction[cells] = values
    return fraction


def _chord_primitive(u: np.ndarray, r: float) -> np.ndarray:
    """S(u) = integral_0^u sqrt(r^2 - s^2) ds, extended as a constant outside [-r, r]."""
    u = np.clip(u, -r, r)
    return 0.5 * (u * np.sqrt(np.maximum(r * r - u * u, 0.0)) + r * r * np.arcsin(u / r))


def disc_fraction(grid: Grid, center, radius: float) -> np.ndarray:
    """Area fraction of each cell covered by the disc |x - center| < radius (2D, flat)."""
    cells, values = disc_cells(grid, center, radius)
    fraction = np.zeros(grid.size)
    fraction[cells] = values
    return fraction


BALL_NODES = 8  # Gauss–Legendre nodes per smooth piece of a layer of cells along z (see ball_cells)


def ball_cells(grid: Grid, center, radius: float) -> tuple[np.ndarray, np.ndarray]:
    """``(cells, fraction)``: the cells of the ball's index bounding box and the volume fraction of each
    covered by the ball |x - center| < radius (3D).

    The fraction of a cell is the mean over its height of the area fraction its cross-section at z
    has in the disc of radius ρ(z) = sqrt(r² - (z - c_z)²) (:func:`disc_cells`, exact). That area is a
    smooth function of z except where the slice's circle passes a cell edge or corner of the plane
    (ρ(z) = a distance from the centre to an edge line or a corner) and at the poles; each layer is
    cut at those heights and each piece integrated by Gauss–Legendre quadrature with
    ``BALL_NODES`` nodes. The pieces next to the poles, where ρ(z) has a square-root singularity,
    limit the accuracy: the fractions are within 1.2e-7 of a cell of a 60-node rule's with 3 cells per
    radius, 1e-9 with 6 (a test checks the first), and the ball's mass is 4πr³/3 to round-off (the
    slices' total area π ρ(z)² is a quadratic in z, which the rule integrates exactly).
    """
    if grid.dim != 3:
        raise ValueError("ball_cells needs a 3D domain")
    c, r = np.asarray(center, dtype=float), float(radius)
    plane = Grid(grid.lower[:2], grid.upper[:2], grid.h)
    edges = [plane.lower[k] + plane.h * np.arange(plane.shape[k] + 1) - c[k] for k in range(2)]
    distances = np.concatenate([np.abs(edges[0]), np.abs(edges[1]),
                                np.hypot.outer(edges[0], edges[1]).ravel()])
    distances = distances[distances < r]
    kinks = np.concatenate([c[2] - np.sqrt(r * r - distances**2), c[2] + np.sqrt(r * r - distances**2), [c[2]]])
    z_axis = grid.axes[2]
    layers = np.flatnonzero((z_axis + grid.h / 2 > c[2] - r) & (z_axis - grid.h / 2 < c[2] + r))
    nodes, weights = np.polynomial.legendre.leggauss(BALL_NODES)
    cells, values = [], []
    for layer in layers:
        lo, hi = max(z_axis[layer] - grid.h / 2, c[2] - r), min(z_axis[layer] + grid.h / 2, c[2] + r)
        cuts = np.unique(np.concatenate([[lo, hi], kinks[(kinks > lo) & (kinks < hi)]]))
        a, b = cuts[:-1], cuts[1:]
        z = ((a + b) / 2)[:, None] + nodes[None, :] * ((b - a) / 2)[:, None]
        w = weights[None, :] * ((b - a) / 2)[:, None] / grid.h
        fraction = np.zeros(plane.size)
        for zk, wk in zip(z.ravel(), w.ravel()):
            slice_cells, slice_fraction = disc_cells(plane, c[:2], np.sqrt(max(r * r - (zk - c[2]) ** 2, 0.0)))
            fraction[slice_cells] += wk * slice_fraction
        covered = np.flatnonzero(fraction > 0)
        cells.append(covered * grid.shape[2] + layer)  # flat index (i, j, k) of a C-ordered grid
        values.append(fraction[covered])
    if not cells:
        return np.zeros(0, dtype=int), np.zeros(0)
    return np.concatenate(cells), _snap(np.clip(np.concatenate(values), 0.0, 1.0))


def disc_cells(grid: Grid, center, radius: float) -> tuple[np.ndarray, np.ndarray]:
    """``(cells, fraction)``: the cells of the disc's index bounding box and the area fraction of each
    covered by the disc |x - center| < radius (2D).

    For a cell [x0, x1] x [y0, y1] the covered area is the integral over x of
    clip(cy + s(x), y0, y1) - clip(cy - s(x), y0, y1), s(x) = sqrt(r^2 - (x - cx)^2).
    Between the breakpoints (x = cx ± r and where cy ± s(x) crosses y0 or y1) each
    clip is either a constant or cy ± s, integrated exactly with S.
    """
    if grid.dim != 2:
        raise ValueError("disc patches need a 2D domain")
    cx, cy = (float(c) for c in center)
    if radius == 0:
        return np.zeros(0, dtype=int), np.zeros(0)
    r = float(radius)
    ranges = []
    for k, axis in enumerate(grid.axes):
        inside = np.flatnonzero((axis + grid.h / 2 > (cx, cy)[k] - r) & (axis - grid.h / 2 < (cx, cy)[k] + r))
        ranges.append(np.arange(inside[0], inside[-1] + 1) if inside.size else np.arange(0))
    cells = _flat_indices(grid, ranges)
    x = grid.flat_centres[cells, 0]
    y = grid.flat_centres[cells, 1]
    half = grid.h / 2
    x0, x1, y0, y1 = x - half, x + half, y - half, y + half
    # Distances from the centre to the nearest and farthest points of each cell.
    dx_near = np.maximum(np.maximum(x0 - cx, cx - x1), 0.0)
    dy_near = np.maximum(np.maximum(y0 - cy, cy - y1), 0.0)
    dx_far = np.maximum(np.abs(x0 - cx), np.abs(x1 - cx))
    dy_far = np.maximum(np.abs(y0 - cy), np.abs(y1 - cy))
    fraction = np.zeros(cells.size)
    fraction[dx_far**2 + dy_far**2 <= r * r] = 1.0
    cut = np.flatnonzero((dx_near**2 + dy_near**2 < r * r) & (dx_far**2 + dy_far**2 > r * r))
    if cut.size == 0:
        return cells, fraction
    x0, x1, y0, y1 = x0[cut], x1[cut], y0[cut], y1[cut]
    breaks = [x0, x1, np.full_like(x0, cx - r), np.full_like(x0, cx + r)]
    for yb in (y0, y1):
        s = np.sqrt(np.maximum(r * r - (yb - cy) ** 2, 0.0))
        breaks += [cx - s, cx + s]
    points = np.sort(np.clip(np.stack(breaks, axis=1), x0[:, None], x1[:, None]), axis=1)
    a, b = points[:, :-1], points[:, 1:]
    m = 0.5 * (a + b)
    s_mid = np.sqrt(np.maximum(r * r - (m - cx) ** 2, 0.0))
    chord = _chord_primitive(b - cx, r) - _chord_primitive(a - cx, r)  # integral of s over [a, b]
    width = b - a
    lo, hi = y0[:, None], y1[:, None]

    def clipped_integral(sign: float) -> np.ndarray:
        value = cy + sign * s_mid
        return np.where(
            value >= hi, hi * width, np.where(value <= lo, lo * width, cy * width + sign * chord)
        )

    area = np.sum(clipped_integral(1.0) - clipped_integral(-1.0), axis=1)
    fraction[cut] = _snap(np.clip(area / grid.h**2, 0.0, 1.0))
    return cells, fraction
