"""Step 4's formula, shared by the reconstruction variants (a private module of the reconstruction plugins)."""

from __future__ import annotations

import numpy as np

from schemelab import vectors
from schemelab.grid import Grid, velocity_of
from schemelab.steps import Plan, ReconstructionResult


def carry_momentum(grid: Grid, density: np.ndarray, momentum: np.ndarray, plan: Plan,
                   displacement: np.ndarray, tau: float) -> ReconstructionResult:
    """ρ_j = Σ_i ζ_ij and E_j = Σ_i ζ_ij (Ẽ_i/ρ̃_i + d_k/τ), d_k the given displacement of plan entry k."""
    velocity = vectors.rows(velocity_of(density, momentum), plan.source) + displacement / tau
    new_density = np.bincount(plan.target, weights=plan.mass, minlength=grid.size)
    new_momentum = vectors.grouped_sums(plan.target, velocity, grid.size, weights=plan.mass)
    return ReconstructionResult(new_density, new_momentum)
