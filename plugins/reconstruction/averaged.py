"""Step 4 ablation: each source cell's mean projection displacement shared by all of its mass.

D_i = Σ_j ζ_ij d_ij / ρ̃_i, then E_j = Σ_i ζ_ij (Ẽ_i/ρ̃_i + D_i/τ). Total
momentum is the same as with ``momentum``; only how the impulse is distributed
between the mass that moves and the mass that stays differs. Restitution (the top-level key) is
applied by the grid scheme across steps, as with ``momentum``.
"""

import numpy as np

from schemelab import hookimpl, vectors
from schemelab_plugins.reconstruction._momentum_transfer import carry_momentum
from schemelab.steps import Reconstruction


class AveragedReconstruction(Reconstruction):
    name = "averaged"
    summary = "Step 4 with each source cell's mean projection displacement given to all its mass"

    def reconstruct(self, density, momentum, plan, ctx):
        grid = self.grid
        total = vectors.grouped_sums(plan.source, plan.displacement, grid.size, weights=plan.mass)
        held = np.bincount(plan.source, weights=plan.mass, minlength=grid.size)
        mean = np.zeros_like(total)
        mean[held > 0] = total[held > 0] / held[held > 0, None]
        return carry_momentum(grid, density, momentum, plan, vectors.rows(mean, plan.source), ctx.tau)


@hookimpl
def schemelab_register_steps(register):
    register(AveragedReconstruction)
