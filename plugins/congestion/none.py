"""Step 3 switched off: no congestion constraint (the pressureless gas, ρ may exceed 1)."""

from schemelab import hookimpl
from schemelab.steps import CongestionProjection, Plan


class NoCongestionProjection(CongestionProjection):
    name = "none"
    enforces_constraint = False
    summary = "identity plan: no maximal density constraint"

    def solve(self, density, ctx, where):
        return Plan.identity(density, self.grid.dim)


@hookimpl
def schemelab_register_steps(register):
    register(NoCongestionProjection)
