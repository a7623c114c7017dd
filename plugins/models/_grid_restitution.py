"""The restitution law of the grid scheme (paper's conclusion, u⁺ = u⁻ − (1 + e) P_N(u⁻)), made discrete.

The impulse of one step on a material particle is its whole velocity change from the collision:

    J = (ṽ − v) + d/τ

Step 1's change (the velocity projection removes the approach velocity before the gap closes) plus
the velocity of its Step 3 displacement d. In this scheme a collision is spread over one or more
steps (Step 1 slows the bodies as they approach, Step 3 stops them), so scaling each step's J by
1 + e would not give the law: a body slowed in two steps would bounce off half of its approach
velocity. Instead each particle's impulses are summed over the collision, a = Σ J (a field carried
with the mass: transported by Step 2 and moved by Step 3's plan, mass-weighted, like the
velocity), and the collision is over for a connected cluster of occupied cells (8- or 26-
neighbours) on the first step in which its mass receives almost no impulse: Σ ρ|J| ≤ QUIET Σ ρ|a|
over the cluster (mass-weighted, since the transport's geometric tails carry densities of 1e-8
whose velocities Step 1 changes by O(1); relative to the collision's own impulse, since the grid's
diffusion keeps giving impulses of a few % of it for many steps). Then its velocity gets e·a
once, and a is reset,

    u⁺ = V + e·a = V − e (v⁻ − V)    for a body of velocity v⁻ that left the collision at V.

So two blocks merge inelastically, move together for one step, then leave with the rigid law
(a position error O(τ|v|) from the step of delay, as in lagrangian-1d). The law keeps the energy
for e = 1 only when the inelastic velocity is orthogonal to the impulse, u·a = 0 (Moreau's
decomposition, exact for one projection); the scheme's impulses also carry the congested flow
that follows the impact (in 2D the mass squirting sideways keeps being pushed), u·a > 0, and
e·a would create energy (measured: 0.48 from 0.25 for two squares, e = 1). So e is capped per
cluster at the largest value that does not raise its energy above the energy before the
collision, Σρ|u − a|²: e ≤ 1 − 2 Σρ u·a / Σρ|a|² (``restitution_capped`` counts the clusters).
Momentum: a cluster's impulses are internal, Σ ρ a = 0 over it, so releasing e·a keeps the total (to the projections'
own centre-of-mass shift, ``projection_com_shift``, which the release scales by 1 + e); at a wall
the impulse is the wall's and the body leaves at −e v. Kinetic energy for e = 1: kept to the grid
scheme's numerical diffusion (the interface cells mix the two blocks' mass, and their averaged a
gives them an intermediate velocity), not to round-off.
"""

from __future__ import annotations

import numpy as np

from schemelab import vectors
from schemelab.grid import Grid

QUIET = 1e-2  # a cluster's collision is over when its step impulse Σρ|J| is below QUIET times Σρ|a|


def push_per_mass(grid: Grid, plan, density: np.ndarray, carried: np.ndarray) -> np.ndarray:
    """Σ_i ζ_ij C̃_i / ρ̃_i: Step 3's plan moving a mass-weighted field C̃ (size, k) with the mass."""
    per_mass = vectors.divided(carried, density, np.flatnonzero(density > 0))
    return vectors.grouped_sums(plan.target, vectors.rows(per_mass, plan.source), grid.size, weights=plan.mass)


def release(grid: Grid, density: np.ndarray, momentum: np.ndarray, impulse: np.ndarray, accumulated: np.ndarray,
            restitution: float) -> tuple[np.ndarray, np.ndarray, int, int]:
    """``(momentum, accumulated, clusters released, of which capped)`` after the law: ``impulse`` and
    ``accumulated`` are ρJ and ρa of this step (size, d), a already including J."""
    from scipy import ndimage  # 0.1–0.6 s to import: not with the plugin

    occupied = density > 0
    labels, count = ndimage.label(occupied.reshape(grid.shape), structure=np.ones((3,) * grid.dim))
    labels = labels.ravel()
    if count == 0:
        return momentum, accumulated, 0
    index = np.arange(1, count + 1)
    kick = ndimage.sum(np.linalg.norm(impulse, axis=1), labels, index)  # Σ ρ|J| over each cluster
    total = ndimage.sum(np.linalg.norm(accumulated, axis=1), labels, index)  # Σ ρ|a|
    quiet = (total > 0) & (kick <= QUIET * total)
    # the largest e that does not raise the cluster's energy above its energy before the collision
    # (u - a): ρ|u + e a|² ≤ ρ|u - a|² summed  <=>  e ≤ 1 - 2 Σρ u·a / Σρ|a|²
    mass = np.where(occupied, density, 1.0)
    along = ndimage.sum(np.einsum("kd,kd->k", momentum, accumulated) / mass, labels, index)
    size = ndimage.sum(np.einsum("kd,kd->k", accumulated, accumulated) / mass, labels, index)
    cap = np.clip(1.0 - 2.0 * np.divide(along, size, out=np.zeros_like(along), where=size > 0), 0.0, None)
    applied = np.zeros(count + 1)
    applied[1:] = np.where(quiet, np.minimum(restitution, cap), 0.0)
    released = np.zeros(count + 1, dtype=bool)
    released[1:] = quiet
    cells = released[labels] & occupied
    momentum = momentum.copy()
    accumulated = accumulated.copy()
    momentum[cells] += applied[labels][cells, None] * accumulated[cells]
    accumulated[cells] = 0.0
    return momentum, accumulated, int(quiet.sum()), int((quiet & (cap < restitution)).sum())
