"""Metric ``dust``: mass flying off faster than anything in the initial data, and mass lost through the walls.

The grid scheme's Step 4 gives the mass that Step 3 moves into a nearly empty neighbour the
velocity h/τ (README, "What the scheme does"); such dust outruns the flow and reaches the walls. With
U₀ the largest initial speed (over occupied cells of the first output), the dust at an output is the
mass of the cells whose speed |E|/ρ exceeds ``factor`` · U₀, as a fraction of the initial mass:

    dust(t) = Σ_{i: |E_i|/ρ_i > factor·U₀} ρ_i h^d / m₀

``walls`` is the fraction of the initial mass missing at the end (what ``outflow: remove`` discarded;
with ``outflow: error`` a run stops at the first loss), ``max_speed`` the largest speed over every
output in units of U₀, ``first_t`` the first output with dust above ``threshold`` (-1: none), and
``dust@t`` the dust at the requested ``times``.
"""

from dataclasses import dataclass

import numpy as np

from schemelab import hookimpl
from schemelab.metrics import Metric, MetricError, series_summary
from schemelab.options import option, positive


class Dust(Metric):
    name = "dust"
    summary = ("mass moving faster than factor × the largest initial speed (largest over outputs, at the end, at "
               "given times, first time), mass lost through the walls, largest speed / initial largest speed")

    @dataclass
    class Options:
        factor: float = option(1.5, "a cell is dust when its speed exceeds factor × the largest initial speed",
                               positive)
        threshold: float = option(1e-12, "dust fraction above which first_t is recorded", positive)
        times: list[float] = option([-1.0], "output times to report the dust at (-1: the last output)")

    def compute(self, case, reference):
        _, density, momentum = case.fields
        vol = case.grid.cell_volume
        occupied = density > 0
        speed = np.zeros(density.shape)
        speed[occupied] = np.linalg.norm(momentum[occupied], axis=-1) / density[occupied]
        u0 = float(speed[0].max(initial=0.0))
        if u0 == 0:
            raise MetricError("dust needs initial data that moves (the largest initial speed is 0)")
        mass0 = float(density[0].sum() * vol)
        dust = np.where(speed > self.options.factor * u0, density, 0.0).sum(axis=1) * vol / mass0
        values = series_summary(case, "dust", dust, self.options.threshold, self.options.times)
        values.update(walls=max(0.0, 1.0 - float(case.diagnostics["mass"][-1]) / float(case.diagnostics["mass"][0])),
                      max_speed=float(speed.max() / u0))
        return values


@hookimpl
def schemelab_register_metrics(register):
    register(Dust)
