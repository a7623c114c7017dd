"""Exact solutions the lab compares against.

``sticky_blocks``: 1D saturated blocks (density 1) in free flight that stick on contact, the
solution of the congested pressureless model (Proposition 3): a cluster moves rigidly at its
mass-weighted velocity, and two clusters merge when the gap between them closes.

``binary_collisions``: the same blocks colliding as rigid bodies, one pair at a time, with Newton's
law V − e (v − V) (the elastic instability of the paper's conclusion, e = 1).
"""

from __future__ import annotations

import math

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


def _next_contact(bodies: list[Block], closing_tol: float, touching: bool = False) -> tuple[int, float]:
    """``(k, dt)``: the first neighbours k, k + 1 (sorted bodies) to meet, and when (inf: none approach
    faster than ``closing_tol``); ``touching``: gaps below 0 (round-off) count as contact."""
    gaps = np.array([b.lower - a.upper for a, b in zip(bodies, bodies[1:])])
    if touching:
        gaps = np.maximum(gaps, 0.0)
    closing = np.array([a.velocity - b.velocity for a, b in zip(bodies, bodies[1:])])
    with np.errstate(divide="ignore", invalid="ignore"):
        wait = np.where(closing > closing_tol, gaps / closing, np.inf)
    k = int(np.argmin(wait)) if wait.size else -1
    return k, (wait[k] if wait.size else np.inf)


def _drift(bodies: list[Block], dt: float) -> list[Block]:
    """The bodies after a free flight of dt."""
    return [Block(b.lower + dt * b.velocity, b.upper + dt * b.velocity, b.velocity) for b in bodies]


def sticky_blocks(blocks: list[tuple[float, float, float]], t: float) -> tuple[list[Block], list[float]]:
    """The clusters at time t from saturated blocks ``(lower, upper, velocity)`` at time 0.

    Returns the clusters at t (sorted) and the times of the collisions before t.
    """
    if not math.isfinite(t):  # the loop below would never end
        raise ValueError(f"the sticky-block solution needs a finite time, got {t!r}")
    clusters = sorted((Block(lo, hi, v) for lo, hi, v in blocks), key=lambda b: b.lower)
    now, collisions = 0.0, []
    while True:
        k, dt = _next_contact(clusters, 0.0)
        if not math.isfinite(dt) or now + dt > t:
            break
        clusters = _drift(clusters, dt)
        a, b = clusters[k], clusters[k + 1]
        merged_velocity = (a.mass * a.velocity + b.mass * b.velocity) / (a.mass + b.mass)
        clusters[k : k + 2] = [Block(a.lower, a.lower + a.mass + b.mass, merged_velocity)]
        now += dt
        collisions.append(now)
    return _drift(clusters, t - now), collisions


def sticky_blocks_fields(grid: Grid, blocks, t: float) -> tuple[np.ndarray, np.ndarray]:
    """Cell averages of the exact density and momentum of :func:`sticky_blocks` on ``grid`` (1D)."""
    density, momentum = np.zeros(grid.size), np.zeros(grid.size)
    for b in sticky_blocks(blocks, t)[0]:
        fraction = box_fraction(grid, np.array([b.lower]), np.array([b.upper]))
        density += fraction
        momentum += fraction * b.velocity
    return density, momentum[:, None]


def saturated_blocks(config: dict) -> list[tuple[float, float, float]] | None:
    """``[(lower, upper, velocity), ...]`` of a 1D run made of saturated blocks, else None, as the run's
    model reads its configuration (:meth:`schemelab.model.Model.saturated_blocks`)."""
    from .registry import get_registry

    return get_registry().model_of(config).saturated_blocks(config)


def rigid_collision(mass_a: float, v_a: float, mass_b: float, v_b: float, e: float) -> tuple[float, float]:
    """Velocities after Newton's law for two rigid bodies: V − e (v − V), V the centre-of-mass velocity."""
    V = (mass_a * v_a + mass_b * v_b) / (mass_a + mass_b)
    return V - e * (v_a - V), V - e * (v_b - V)


def binary_collisions(blocks: list[tuple[float, float, float]], e: float, t: float,
                      max_events: int = 10_000) -> tuple[list[Block], list[float]]:
    """Rigid 1D blocks ``(lower, upper, velocity)`` (mass = length) colliding pairwise with restitution e,
    from time 0 to t: the blocks at t (sorted) and the collision times.

    Event driven: the next collision is the first pair whose gap closes (a pair in contact and
    approaching collides at once; pairs in contact at the same instant are resolved one after
    another, left to right, as a sequence of binary impacts). Raises ``RuntimeError`` beyond
    ``max_events`` collisions (inelastic collapse for e < 1).
    """
    bodies = sorted((Block(lo, hi, v) for lo, hi, v in blocks), key=lambda b: b.lower)
    now, collisions = 0.0, []
    while len(collisions) < max_events:
        k, dt = _next_contact(bodies, 1e-15, touching=True)
        if now + dt > t:
            return _drift(bodies, t - now), collisions
        bodies = _drift(bodies, dt)
        a, b = bodies[k], bodies[k + 1]
        va, vb = rigid_collision(a.mass, a.velocity, b.mass, b.velocity, e)
        bodies[k], bodies[k + 1] = Block(a.lower, a.upper, va), Block(b.lower, b.upper, vb)
        now += dt
        collisions.append(now)
    raise RuntimeError(f"more than {max_events} binary collisions before t = {t:g} (inelastic collapse)")
