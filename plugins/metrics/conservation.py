"""Metric ``conservation``: how far mass and momentum drift over a run (Proposition 2)."""

from schemelab import hookimpl
from schemelab.metrics import Metric


class Conservation(Metric):
    name = "conservation"
    in_default_study = True  # computed by a study that names no metrics
    summary = "largest relative mass drift, largest momentum drift (absolute) and mass removed as dust"

    def compute(self, case, reference):
        d = case.diagnostics
        values = {"mass_drift": float(d["mass_drift"].max()), "momentum_drift": float(d["momentum_drift"].max())}
        if "transport_mass_removed" in d:
            values["mass_removed"] = float(d["transport_mass_removed"].sum())
        return values


@hookimpl
def schemelab_register_metrics(register):
    register(Conservation)
