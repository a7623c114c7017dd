"""Metric ``kinetic-energy``: ½∫ρ|u|², which the scheme never increases (Lemma 2.1)."""

from schemelab import hookimpl
from schemelab.metrics import Metric


class KineticEnergy(Metric):
    name = "kinetic-energy"
    in_default_study = True  # computed by a study that names no metrics
    summary = "kinetic energy at the start and the end, their ratio, and the largest increase in one step"

    def compute(self, case, reference):
        e = case.diagnostics["kinetic_energy"]
        increase = float((e[1:] - e[:-1]).max(initial=0.0))
        return {"initial": float(e[0]), "final": float(e[-1]),
                "ratio": float(e[-1] / e[0]) if e[0] > 0 else 0.0, "largest_increase": max(increase, 0.0)}


@hookimpl
def schemelab_register_metrics(register):
    register(KineticEnergy)
