"""Metric ``wall-time``: the run's wall time, per step, and per step component."""

import numpy as np

from schemelab import hookimpl
from schemelab.metrics import Metric


class WallTime(Metric):
    name = "wall-time"
    in_default_study = True  # computed by a study that names no metrics
    summary = "total wall time, mean per step, and mean per step of each timed component (time_* columns)"

    def compute(self, case, reference):
        d = case.diagnostics
        steps = max(1, len(d["step"]) - 1)
        values = {"total": float(case.summary["wall_time"]), "per_step": float(case.summary["wall_time"]) / steps}
        for key, column in d.items():
            if key.startswith("time_"):
                values[key[5:]] = float(np.mean(column[1:])) if column.size > 1 else 0.0
        return values


@hookimpl
def schemelab_register_metrics(register):
    register(WallTime)
