"""Step 4's formula, shared by the reconstruction variants."""

from __future__ import annotations

import numpy as np

from .grid import Grid, velocity_of
from .steps import Plan, ReconstructionResult


def carry_momentum(grid: Grid, density: np.ndarray, momentum: np.ndarray, plan: Plan,
                   displacement: np.ndarray, tau: float) -> ReconstructionResult:
    """ρ_j = Σ_i ζ_ij and E_j = Σ_i ζ_ij (Ẽ_i/ρ̃_i + d_k/τ), d_k the given displacement of plan entry k."""
    velocity = velocity_of(density, momentum)[plan.source] + displacement / tau
    new_density = np.bincount(plan.target, weights=plan.mass, minlength=grid.size)
    new_momentum = np.stack(
        [np.bincount(plan.target, weights=plan.mass * velocity[:, k], minlength=grid.size)
         for k in range(grid.dim)], axis=1)
    return ReconstructionResult(new_density, new_momentum)
