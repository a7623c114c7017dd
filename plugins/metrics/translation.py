"""Metric ``translation``: transport at constant velocity U (model jko-transport, Remark 4).

Measures the speed of the centre of mass relative to U, the L1 distance to the exactly
translated initial profile and, in 1D, the L1 distance to the upwind scheme
ρᵢ ← ρᵢ - ν(ρᵢ - ρᵢ₋₁), ν = τU/h (mirrored for U < 0, no flux through the walls), run here
independently of the model.
"""

import numpy as np

from schemelab import hookimpl
from schemelab.initial import box_fraction, disc_fraction
from schemelab.metrics import Metric, MetricError


def translated_density(grid, patches, shift):
    density = np.zeros(grid.size)
    for p in patches:
        if p["shape"] == "box":
            lo, hi = np.array(p["lower"]) + shift, np.array(p["upper"]) + shift
            if np.any(lo < grid.lower - 1e-12) or np.any(hi > grid.upper + 1e-12):
                raise MetricError("the translated patch leaves the domain; shorten the run or enlarge the domain")
            density += p["density"] * box_fraction(grid, lo, hi)
        else:
            centre = np.array(p["center"]) + shift
            if np.any(centre - p["radius"] < grid.lower) or np.any(centre + p["radius"] > grid.upper):
                raise MetricError("the translated patch leaves the domain; shorten the run or enlarge the domain")
            density += p["density"] * disc_fraction(grid, centre, p["radius"])
    return density


def upwind_1d(density, nu, steps):
    rho = density.copy()
    forward = nu >= 0
    nu = abs(nu)
    for _ in range(steps):  # a time loop; each step is vectorised over the cells
        flux = nu * rho
        if forward:
            flux[-1] = 0.0
            rho = rho - flux + np.concatenate([[0.0], flux[:-1]])
        else:
            flux[0] = 0.0
            rho = rho - flux + np.concatenate([flux[1:], [0.0]])
    return rho


class Translation(Metric):
    name = "translation"
    summary = "jko-transport: centre-of-mass speed / U, L1 to the exact translate and (1D) to the upwind scheme"

    def compute(self, case, reference):
        if case.config.get("model") != "jko-transport":
            raise MetricError("translation applies to model jko-transport")
        grid, velocity = case.grid, np.array(case.config["jko"]["velocity"], dtype=float)
        times, density, _ = case.fields
        t = float(times[-1])
        centres = grid.flat_centres
        com = [d @ centres / d.sum() for d in (density[0], density[-1])]
        speed = float((com[1] - com[0]) @ velocity / (t * velocity @ velocity))
        exact = translated_density(grid, case.config["initial"], velocity * t)
        values = {"com_speed": speed, "l1_exact": float(np.abs(density[-1] - exact).sum() * grid.cell_volume)}
        if grid.dim == 1:
            tau = case.config["time"]["tau"]
            steps = int(round(t / tau))
            upwind = upwind_1d(density[0], tau * velocity[0] / grid.h, steps)
            values["l1_upwind"] = float(np.abs(density[-1] - upwind).sum() * grid.h)
        return values


@hookimpl
def schemelab_register_metrics(register):
    register(Translation)
