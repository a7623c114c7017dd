"""Metric ``striping``: the mass in one-cell oscillations of the density along a grid axis.

Issue 14 saw alternating saturated and nearly empty rows across Example 1's saturated crescent
(h = 1.2, from t ≈ 4). A cell is a one-cell oscillation along axis a when it lies above both of its
neighbours along a, or below both; its oscillation is the smaller of the two jumps,

    z_a(i) = max(0, min(s(ρ_i - ρ_{i-e_a}), s(ρ_i - ρ_{i+e_a})))  for s = +1 or -1,

which is zero on any profile that is monotone along a (a front, however sharp) and is the
amplitude on alternating rows. The striping at an output is Σ_i max_a z_a(i) h^d / m₀, a fraction
of the initial mass; cells against a wall are not judged (their outer neighbour is missing).
``max`` over the outputs, ``final``, ``first_t`` (first output above ``threshold``, -1: none) and
``striping@t`` at the requested ``times``.
"""

from dataclasses import dataclass

import numpy as np

from schemelab import hookimpl
from schemelab.metrics import Metric, MetricError, series_summary
from schemelab.options import option, positive


def one_cell_oscillation(density: np.ndarray) -> np.ndarray:
    """max_a z_a(i) for a density of shape (*grid shape), zero on the cells against a wall."""
    result = np.zeros(density.shape)
    for axis in range(density.ndim):
        before = np.roll(density, 1, axis=axis)
        after = np.roll(density, -1, axis=axis)
        up = np.minimum(density - before, density - after)
        down = np.minimum(before - density, after - density)
        z = np.maximum(np.maximum(up, down), 0.0)
        edge = [slice(None)] * density.ndim
        for index in (0, -1):
            edge[axis] = index
            z[tuple(edge)] = 0.0
        result = np.maximum(result, z)
    return result


class Striping(Metric):
    name = "striping"
    summary = "mass in one-cell oscillations of the density along a grid axis (alternating rows), over time"

    @dataclass
    class Options:
        threshold: float = option(1e-3, "striping (fraction of the mass) above which first_t is recorded", positive)
        times: list[float] = option([-1.0], "output times to report the striping at (-1: the last output)")

    def compute(self, case, reference):
        _, density, _ = case.fields
        grid = case.grid
        mass0 = float(density[0].sum())
        if mass0 == 0:
            raise MetricError("striping needs a non-empty initial density")
        striping = np.array([one_cell_oscillation(grid.unflatten(rho)).sum() for rho in density]) / mass0
        return series_summary(case, "striping", striping, self.options.threshold, self.options.times)


@hookimpl
def schemelab_register_metrics(register):
    register(Striping)
