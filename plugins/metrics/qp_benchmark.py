"""Metric ``qp-benchmark``: summary of a ``qp-benchmark`` job's problems.csv (qpbenchmark's measures)."""

import numpy as np

from schemelab import hookimpl
from schemelab.metrics import Metric
from schemelab_plugins.jobs.capture_job import SHIFT, shifted_geometric_mean


class QPBenchmark(Metric):
    name = "qp-benchmark"
    summary = "shifted geometric mean of solve times (1 ms shift), failures, worst objective gap and violation"

    def compute(self, case, reference):
        rows = case.table("problems.csv", "qp-benchmark")
        solved = [r for r in rows if r["status"] == "solved"]
        iterations = [float(r["iterations"]) for r in solved if float(r["iterations"]) >= 0]  # -1: not reported
        values = {
            "sgm_time": shifted_geometric_mean([float(r["time"]) for r in rows], SHIFT),
            "problems": len(rows),
            "failed": len(rows) - len(solved),
            "max_gap": max((float(r["gap"]) for r in solved), default=0.0),
            "max_violation": max((float(r["violation"]) for r in solved), default=0.0),
        }
        if iterations:
            values["mean_iterations"] = float(np.mean(iterations))
        return values


@hookimpl
def schemelab_register_metrics(register):
    register(QPBenchmark)
