"""Exact solutions the lab compares against.

``sticky_blocks``: 1D saturated blocks (density 1) in free flight that stick on contact, the
solution of the congested pressureless model (Proposition 3): a cluster moves rigidly at its
mass-weighted velocity, and two clusters merge when the gap between them closes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .grid import Grid
from .initial import box_fraction


@dataclass
class Block:
    lower: float
    upper: float
    velocity: float

    @property
    def mass(self) -> float:
        return self.upper - self.lower


def sticky_blocks(blocks: list[tuple[float, float, float]], t: float) -> tuple[list[Block], list[float]]:
    """The clusters at time t from saturated blocks ``(lower, upper, velocity)`` at time 0.

    Returns the clusters at t (sorted) and the times of the collisions before t.
    """
    clusters = sorted((Block(lo, hi, v) for lo, hi, v in blocks), key=lambda b: b.lower)
    now, collisions = 0.0, []
    while True:
        gaps = np.array([b.lower - a.upper for a, b in zip(clusters, clusters[1:])])
        closing = np.array([a.velocity - b.velocity for a, b in zip(clusters, clusters[1:])])
        with np.errstate(divide="ignore", invalid="ignore"):
            wait = np.where(closing > 0, gaps / closing, np.inf)
        k = int(np.argmin(wait)) if wait.size else -1
        dt = wait[k] if wait.size else np.inf
        if now + dt > t:
            break
        clusters = [Block(b.lower + dt * b.velocity, b.upper + dt * b.velocity, b.velocity) for b in clusters]
        a, b = clusters[k], clusters[k + 1]
        merged_velocity = (a.mass * a.velocity + b.mass * b.velocity) / (a.mass + b.mass)
        clusters[k : k + 2] = [Block(a.lower, a.lower + a.mass + b.mass, merged_velocity)]
        now += dt
        collisions.append(now)
    dt = t - now
    return [Block(b.lower + dt * b.velocity, b.upper + dt * b.velocity, b.velocity) for b in clusters], collisions


def sticky_blocks_fields(grid: Grid, blocks, t: float) -> tuple[np.ndarray, np.ndarray]:
    """Cell averages of the exact density and momentum of :func:`sticky_blocks` on ``grid`` (1D)."""
    density, momentum = np.zeros(grid.size), np.zeros(grid.size)
    for b in sticky_blocks(blocks, t)[0]:
        fraction = box_fraction(grid, np.array([b.lower]), np.array([b.upper]))
        density += fraction
        momentum += fraction * b.velocity
    return density, momentum[:, None]
