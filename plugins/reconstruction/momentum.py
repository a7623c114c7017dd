"""Step 4 as in the paper: E_j = Σ_i ζ_ij (Ẽ_i/ρ̃_i + (x_j - x_i)/τ), u_j = E_j/ρ_j.

Mass moved from i to j carries its transported velocity plus the velocity of its
projection displacement (the plan's per-entry displacement, not the difference of
cell centres, so sub-cell projectors keep their exact displacement). Restitution (the
top-level key ``restitution``, e) is applied by the grid scheme across its steps, whichever Step 4 is
configured, not here: a collision's impulse comes from Step 1 and Step 3 over one or more steps
(schemelab_plugins/models/_grid_restitution.py).
"""

from schemelab import hookimpl
from schemelab_plugins.reconstruction._momentum_transfer import carry_momentum
from schemelab.steps import Reconstruction


class MomentumReconstruction(Reconstruction):
    name = "momentum"
    summary = "Step 4 of the paper: each moved mass carries its velocity plus its displacement / τ"

    def reconstruct(self, density, momentum, plan, ctx):
        return carry_momentum(self.grid, density, momentum, plan, plan.displacement, ctx.tau)


@hookimpl
def schemelab_register_steps(register):
    register(MomentumReconstruction)
