"""Metric ``saturated-area``: the measure of the saturated zone {ρ ≥ ``saturated``} at given times.

The zone where the constraint ρ ≤ 1 is active carries the impulse pressure (Lemma 2.3); its measure
against h says whether a 2D run has resolved it (a convergence study). A cell counts with its whole
volume h^d; the threshold sits just below 1, where Step 3 leaves the saturated cells (within its
tolerance), so dust and the compression front's partly filled cells do not count.
"""

from dataclasses import dataclass

from schemelab import hookimpl
from schemelab.metrics import Metric, time_label
from schemelab.options import in_open_interval, option


class SaturatedArea(Metric):
    name = "saturated-area"
    summary = "measure of the saturated zone {rho >= saturated} at given times, and its largest over the outputs"

    @dataclass
    class Options:
        saturated: float = option(0.999, "density from which a cell counts as saturated", in_open_interval(0.0, 1.5))
        times: list[float] = option([-1.0], "output times to report at (-1: the last output)")

    def compute(self, case, reference):
        times, density, _ = case.fields
        area = (density >= self.options.saturated).sum(axis=1) * case.grid.cell_volume
        values = {"max": float(area.max())}
        for t in self.options.times:
            k = len(times) - 1 if t < 0 else case.output_index(t)
            values[f"area@{time_label(float(times[k]))}"] = float(area[k])
        return values


@hookimpl
def schemelab_register_metrics(register):
    register(SaturatedArea)
