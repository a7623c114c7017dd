"""Step 1 switched off: the velocity is left as it is (trajectories may cross)."""

from schemelab import hookimpl
from schemelab.steps import VelocityProjection, VelocityResult


class NoVelocityProjection(VelocityProjection):
    name = "none"
    enforces_constraint = False
    summary = "identity: no non-crossing constraint"

    def solve(self, density, velocity, ctx):
        return VelocityResult(velocity.copy())


@hookimpl
def schemelab_register_steps(register):
    register(NoVelocityProjection)
