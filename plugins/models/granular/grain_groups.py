"""Initial grains of the granular model: groups of discs (d = 2) or rods (d = 1) placed without overlap.

A ``box`` or ``disc`` group puts ``count`` grains of radius r wholly inside its shape,
reproducibly from its ``seed``: in 2D by random sequential addition (uniform candidates, each kept
when it overlaps no grain placed before, candidates drawn in batches), and when that stalls (a
fraction near RSA's jamming limit 0.547) on a jittered triangular lattice: the densest spacing s ≥ 2r
giving ``count`` sites, the sites chosen at random and each moved by at most (s - 2r)/2, which
keeps every gap ≥ 0. In 1D rods are spread evenly with the same jitter. A ``points`` group gives the
positions (and velocities) itself. Grains of different groups must not overlap either.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.spatial import cKDTree

from schemelab.shapes import Box, Disc

RSA_BATCHES = 60  # batches of candidates before random sequential addition gives way to the lattice
HEX_FRACTION = math.pi / (2 * math.sqrt(3))  # area fraction of the densest packing of discs


class PlacementError(ValueError):
    """A group that cannot be placed; the message says how many grains fit."""


def region(group: dict):
    """The shape (:mod:`schemelab.shapes`) of a validated box or disc group."""
    if group["shape"] == "box":
        return Box(np.asarray(group["lower"], float), np.asarray(group["upper"], float))
    return Disc(np.asarray(group["center"], float), float(group["radius"]))


def _inside(points: np.ndarray, group: dict, radius: float) -> np.ndarray:
    return region(group).contains(points, radius)


def _bounds(group: dict, radius: float) -> tuple[np.ndarray, np.ndarray]:
    return region(group).bounds(radius)


def _clear_of(points: np.ndarray, others: np.ndarray, radius: float) -> np.ndarray:
    """Which points overlap none of ``others``."""
    if len(others) == 0:
        return np.ones(len(points), dtype=bool)
    distance, _ = cKDTree(others).query(points, k=1)
    return distance >= 2 * radius


def _random_sequential(group, radius, count, rng, others) -> np.ndarray | None:
    lo, hi = _bounds(group, radius)
    placed = np.empty((0, lo.size))
    for _ in range(RSA_BATCHES):
        candidates = rng.uniform(lo, hi, size=(4 * (count - len(placed)) + 16, lo.size))
        candidates = candidates[_inside(candidates, group, radius)]
        candidates = candidates[_clear_of(candidates, np.concatenate([others, placed]), radius)]
        # within the batch, a candidate is kept when no earlier candidate of the batch overlaps it
        conflicts = cKDTree(candidates).query_pairs(2 * radius, output_type="ndarray")
        keep = np.ones(len(candidates), dtype=bool)
        if len(conflicts):
            keep[conflicts.max(axis=1)] = False
        placed = np.concatenate([placed, candidates[keep][: count - len(placed)]])
        if len(placed) == count:
            return placed
    return None


def _lattice_sites(group, radius, spacing) -> np.ndarray:
    lo, hi = _bounds(group, radius)
    if lo.size == 1:
        return np.arange(lo[0], hi[0] + 1e-12 * spacing, spacing)[:, None]
    rows = np.arange(lo[1], hi[1] + 1e-12 * spacing, spacing * math.sqrt(3) / 2)
    sites = []
    for k, y in enumerate(rows):
        x = np.arange(lo[0] + (k % 2) * spacing / 2, hi[0] + 1e-12 * spacing, spacing)
        sites.append(np.column_stack([x, np.full(x.size, y)]))
    sites = np.concatenate(sites) if sites else np.empty((0, 2))
    return sites[_inside(sites, group, radius)]


def _lattice(group, radius, count, rng, others, path) -> np.ndarray:
    """``count`` sites of the widest lattice that has that many, jittered by at most (s - 2r)/2."""
    lo, hi = _bounds(group, radius)
    if lo.size == 1:
        span = hi[0] - lo[0]
        spacing = span / (count - 1) if count > 1 else 2 * radius
        sites = lo[0] + spacing * np.arange(count)[:, None] if count > 1 else ((lo + hi) / 2)[None, :]
        if spacing < 2 * radius * (1 - 1e-12):
            raise PlacementError(f"{path}: {count} rods of radius {radius:g} do not fit: at most "
                                 f"{int(span / (2 * radius) + 1e-9) + 1} do")
        spacing = max(spacing, 2 * radius)
    else:
        low, high = 2 * radius, 2 * radius * 64
        if len(_lattice_sites(group, radius, low)) < count:
            fit = len(_lattice_sites(group, radius, low))
            raise PlacementError(f"{path}: {count} discs of radius {radius:g} (area fraction "
                                 f"{_area_fraction(group, radius, count):.3g}) do not fit: at most {fit} do, on a "
                                 f"triangular lattice")
        for _ in range(50):  # bisection on the spacing for the widest lattice with ≥ count sites
            mid = (low + high) / 2
            low, high = (mid, high) if len(_lattice_sites(group, radius, mid)) >= count else (low, mid)
        spacing = low
        sites = _lattice_sites(group, radius, spacing)
        sites = sites[np.sort(rng.choice(len(sites), size=count, replace=False))]
    jitter = (spacing - 2 * radius) / 2 * (1 - 1e-9)
    direction = rng.normal(size=sites.shape)
    direction /= np.maximum(np.linalg.norm(direction, axis=1, keepdims=True), 1e-300)
    moved = sites + direction * jitter * rng.uniform(size=(len(sites), 1)) ** (1 / sites.shape[1])
    sites = np.where(_inside(moved, group, radius)[:, None], moved, sites)
    if not _clear_of(sites, others, radius).all():
        raise PlacementError(f"{path}: its grains overlap those of an earlier group; move the groups apart")
    return sites


def _overlap_within(positions: np.ndarray, radius: float) -> tuple[int, int, float] | None:
    """The first pair of grains of one group closer than 2r (centres), with their distance, or None."""
    if len(positions) < 2:
        return None
    distance, index = cKDTree(positions).query(positions, k=2)
    close = np.flatnonzero(distance[:, 1] < 2 * radius * (1 - 1e-12))
    if not close.size:
        return None
    first = int(close[0])
    return first, int(index[first, 1]), float(distance[first, 1])


def _area_fraction(group: dict, radius: float, count: int) -> float:
    """The fraction of a 2D group's shape that ``count`` discs of radius r cover."""
    return count * math.pi * radius**2 / region(group).measure()


def place_group(group: dict, radius: float, others: np.ndarray, path: str) -> tuple[np.ndarray, np.ndarray]:
    """Positions (count, d) and velocities (count, d) of one validated group."""
    if group["shape"] == "points":
        positions = np.asarray(group["positions"], float)
        velocities = np.asarray(group["velocities"], float)
        pair = _overlap_within(positions, radius)
        if pair is not None:
            i, j, distance = pair
            raise PlacementError(f"{path}: grains {i} and {j} overlap (their centres are {distance:.6g} apart, less "
                                 f"than 2r = {2 * radius:g}); grains must not overlap at t = 0")
        if not _clear_of(positions, others, radius).all():
            raise PlacementError(f"{path}: its grains overlap those of an earlier group")
        return positions, velocities
    rng = np.random.default_rng(group["seed"])
    count = group["count"]
    positions = None
    # beyond the densest packing's fraction random addition is not tried: its batch of 4·count candidates
    # would conflict pairwise (10⁵ discs in a small box: ~10⁹ pairs, std::bad_alloc after 80 s); the
    # lattice refuses at once, saying how many fit
    if len(group.get("lower", group.get("center"))) == 2 and _area_fraction(group, radius, count) <= HEX_FRACTION:
        positions = _random_sequential(group, radius, count, rng, others)
    if positions is None:
        positions = _lattice(group, radius, count, rng, others, path)
    return positions, np.tile(np.asarray(group["velocity"], float), (count, 1))
