"""Step 4 as in the paper: E_j = Σ_i ζ_ij (Ẽ_i/ρ̃_i + (x_j - x_i)/τ), u_j = E_j/ρ_j.

Mass moved from i to j carries its transported velocity plus the velocity of its
projection displacement (the plan's per-entry displacement, not the difference of
cell centres, so sub-cell projectors keep their exact displacement). With a
restitution coefficient e the projection impulse is scaled by (1 + e), the
collision law u⁺ = u⁻ - (1 + e) P_N(u⁻) of the paper's conclusion; e = 0 is (8).
"""

from schemelab import hookimpl
from schemelab_plugins.reconstruction._carry import RestitutionOptions, carry_momentum
from schemelab.steps import Reconstruction


class MomentumReconstruction(Reconstruction):
    name = "momentum"
    summary = "Step 4 of the paper: each moved mass carries its velocity plus its displacement / τ"

    Options = RestitutionOptions

    def reconstruct(self, density, momentum, plan, ctx):
        displacement = (1 + self.options.restitution) * plan.displacement
        return carry_momentum(self.grid, density, momentum, plan, displacement, ctx.tau)


@hookimpl
def schemelab_register_steps(register):
    register(MomentumReconstruction)
