"""Step 1 in 1D, exact: the all-pairs projection on M^c as a weighted isotonic regression.

In 1D, for x_i > x_j the constraint of (12) reads
ṽ_i + (1 - c) x_i / τ ≥ ṽ_j + (1 - c) x_j / τ, so with w = v + (1 - c) x / τ
the projection is the L2_ρ-closest non-decreasing w̃ (scheme-notes §3), computed
exactly in O(N) by the pool-adjacent-violators algorithm; ṽ = w̃ - (1 - c) x / τ.
"""

from dataclasses import dataclass

import numpy as np

from schemelab import hookimpl
from schemelab.options import in_open_interval, option
from schemelab.steps import VelocityProjection, VelocityResult


class IsotonicVelocityProjection(VelocityProjection):
    name = "isotonic"
    summary = "exact all-pairs Step 1 in 1D by weighted isotonic regression (PAVA), O(N)"
    dimensions = (1,)
    diagnostics = ("pooled_cells",)

    @dataclass
    class Options:
        c: float = option(0.1, "minimal relative distance kept between particles, in (0, 1)", in_open_interval(0, 1))

    def solve(self, density, velocity, ctx):
        from scipy.optimize import isotonic_regression  # scipy.optimize takes 0.4 s to import

        occupied = np.flatnonzero(density > 0)
        x = self.grid.flat_centres[occupied, 0]
        slope = (1 - self.options.c) / ctx.tau
        w = velocity[occupied, 0] + slope * x
        w_iso = isotonic_regression(w, weights=density[occupied], increasing=True).x
        pooled = w_iso != w  # untouched cells keep their velocity bit for bit
        projected = velocity.copy()
        projected[occupied[pooled], 0] = w_iso[pooled] - slope * x[pooled]
        return VelocityResult(projected, {"pooled_cells": int(pooled.sum())})


@hookimpl
def schemelab_register_steps(register):
    register(IsotonicVelocityProjection)
