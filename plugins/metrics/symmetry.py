"""Metric ``symmetry``: how far a run is from its mirror image.

For each axis a of ``axes``, M_a reflects the grid about the domain's centre plane x_a = c_a; a run
whose initial data are symmetric under M_a stays so exactly, the density even and the momentum's
a-component odd (its other components even):

    density = max_t max_i |ρ_i - ρ_{M_a i}|,   momentum = max_t max_i |E_i - R_a E_{M_a i}|

(R_a flips the sign of component a), in absolute units, maximised over the axes. The grid covers
the domain exactly, so the reflection maps cells to cells.
"""

from dataclasses import dataclass

import numpy as np

from schemelab import hookimpl
from schemelab.metrics import Metric, MetricError
from schemelab.options import option


def _check_axes(value):
    if not isinstance(value, list) or not value or not all(isinstance(a, int) and a >= 0 for a in value):
        return "a non-empty list of axis indices (0 for x, 1 for y, 2 for z)"
    return None


class Symmetry(Metric):
    name = "symmetry"
    summary = "largest difference between the run and its mirror image about the domain's centre planes"

    @dataclass
    class Options:
        axes: list[int] = option([0], "axes to mirror (0: x -> -x about the domain's centre, 1: y, 2: z)",
                                 _check_axes)

    def compute(self, case, reference):
        _, density, momentum = case.fields
        grid = case.grid
        bad = [a for a in self.options.axes if a >= grid.dim]
        if bad:
            raise MetricError(f"axes: {bad} do not exist on this {grid.dim}D grid")
        rho = density.reshape(density.shape[:1] + grid.shape)
        E = momentum.reshape(momentum.shape[:1] + grid.shape + (grid.dim,))
        worst_rho = worst_E = 0.0
        for a in self.options.axes:
            flip = np.ones(grid.dim)
            flip[a] = -1.0
            worst_rho = max(worst_rho, float(np.abs(rho - np.flip(rho, axis=a + 1)).max()))
            worst_E = max(worst_E, float(np.abs(E - flip * np.flip(E, axis=a + 1)).max()))
        return {"density": worst_rho, "momentum": worst_E}


@hookimpl
def schemelab_register_metrics(register):
    register(Symmetry)
