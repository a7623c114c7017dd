"""Metric ``max-density``: the congestion constraint ρ ≤ 1, over the run and at the end."""

from schemelab import hookimpl
from schemelab.metrics import Metric


class MaxDensity(Metric):
    name = "max-density"
    in_default_study = True  # computed by a study that names no metrics
    summary = "largest density over every step, and at the last step"

    def compute(self, case, reference):
        rho = case.diagnostics["max_density"]
        return {"max": float(rho.max()), "final": float(rho[-1])}


@hookimpl
def schemelab_register_metrics(register):
    register(MaxDensity)
