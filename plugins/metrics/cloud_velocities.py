"""Metric ``cloud-velocities``: the centre-of-mass velocity of the mass on each side of a line.

For two clouds thrown against each other along x (the head-on squares, Example 2): the velocity
Σ ρu / Σ ρ of the cells with centres left and right of x = ``split``, at the given times, and the
restitution the separation implies, e_eff = -(u_right - u_left) / (u_right0 - u_left0) (the 1D
law for two bodies: 1 for an elastic impact, 0 when they stick). A cell whose centre lies on the
line belongs to neither side: it holds both clouds' edges (Example 2's grids at h = 1.2, 0.3 and
0.075 have an odd number of cells across [-40, 40], so a column sits on x = 0), its average
velocity is theirs mixed, and counted on one side it made a symmetric collision asymmetric (3.628
and -3.021 at h = 1.2, t = 0.96); left out, the clouds move at exactly ±10 at t = 0 and opposite
velocities whenever the flow is symmetric.
"""

from dataclasses import dataclass

import numpy as np

from schemelab import hookimpl
from schemelab.metrics import Metric, time_label
from schemelab.options import option


def cloud_velocities(grid, density, momentum, split: float) -> dict[str, np.ndarray]:
    """Centre-of-mass velocity of the cells left and right of x = split, per output: (n, d) each."""
    x = grid.flat_centres[:, 0]
    on_line = np.abs(x - split) <= 1e-6 * grid.h
    out = {}
    for side, cells in (("left", (x < split) & ~on_line), ("right", (x > split) & ~on_line)):
        mass = density[:, cells].sum(axis=1)
        flow = momentum[:, cells].sum(axis=1)
        out[side] = np.divide(flow, mass[:, None], out=np.full(flow.shape, np.nan), where=mass[:, None] > 0)
    return out


class CloudVelocities(Metric):
    name = "cloud-velocities"
    revision = 1  # the cells centred on the line belong to neither side
    summary = "centre-of-mass velocity of the mass left and right of x = split, and the restitution it implies"

    @dataclass
    class Options:
        split: float = option(0.0, "x of the line between the two clouds")
        times: list[float] = option([-1.0], "output times to report at (-1: the last output)")

    def compute(self, case, reference):
        times, density, momentum = case.fields
        clouds = cloud_velocities(case.grid, density, momentum, self.options.split)
        approach = clouds["right"][0, 0] - clouds["left"][0, 0]
        values = {}
        for t in self.options.times:
            k = len(times) - 1 if t < 0 else int(np.argmin(np.abs(times - t)))
            label = time_label(float(times[k]))
            for side in ("left", "right"):
                for n, axis in enumerate("xyz"[: case.grid.dim]):
                    values[f"u{axis}_{side}@{label}"] = float(clouds[side][k, n])
            values[f"e_effective@{label}"] = float(-(clouds["right"][k, 0] - clouds["left"][k, 0]) / approach)
        return values


@hookimpl
def schemelab_register_metrics(register):
    register(CloudVelocities)
