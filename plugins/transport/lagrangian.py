"""Step 2, the projected Lagrangian scheme of Remark 3.

The mass ρ_i h^d of cell i is translated rigidly by τṽ_i; the translated cell
overlaps at most 2^d cells, and its mass and momentum ρ_i ṽ_i h^d are split among
them in proportion to the overlapped volume (the ℓ² projection of the pushed-forward
density on piecewise-constant functions). Exact when τṽ_i/h is an integer.

Repeated splitting leaves tails that decay geometrically (densities of 1e-200 after a few
dozen steps of Example 2), physically nothing but weights of 1e-200 in Step 1's QP, which
defeat interior-point back-ends. Cells left below ``DUST`` are emptied and their mass is
counted in ``mass_removed`` with the mass that left the domain (``_remap.DUST``).
"""

import numpy as np

from schemelab import hookimpl, vectors
from schemelab.steps import Transport

from schemelab_plugins.transport._remap import OutflowOptions, remap, split_shift


class LagrangianTransport(Transport):
    name = "lagrangian"
    summary = "rigid translation of each cell by τṽ_i, mass and momentum split over 2^d cells (Remark 3)"
    diagnostics = ("mass_removed",)

    Options = OutflowOptions

    def transport(self, density, velocity, ctx, carried=None):
        occupied = np.flatnonzero(density > 0)
        base, frac = split_shift(ctx.tau * vectors.rows(velocity, occupied) / self.grid.h)
        return remap(self.grid, density, velocity, carried, occupied, base, frac, ctx, self.options.outflow)


@hookimpl
def schemelab_register_steps(register):
    register(LagrangianTransport)
