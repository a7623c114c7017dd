"""Metric ``projector-benchmark``: summary of a ``projector-benchmark`` job's projections.csv."""

import numpy as np

from schemelab import hookimpl
from schemelab.metrics import Metric


class ProjectorBenchmark(Metric):
    name = "projector-benchmark"
    summary = ("total W2 cost, largest density, largest centre-of-mass shift and displacements (in cells), mean "
               "wall time and failures over the captured densities")

    def compute(self, case, reference):
        rows = case.table("projections.csv", "projector-benchmark")
        ok = [r for r in rows if r["status"] == "ok"]

        def column(key, reduce):
            values = [float(r[key]) for r in ok if r[key] not in ("", "nan")]
            return float(reduce(values)) if values else 0.0

        return {"densities": len(rows), "failed": len(rows) - len(ok), "cost": column("cost", np.sum),
                "max_density": column("max_density", np.max), "com_shift": column("com_shift", np.max),
                "disp_median": column("disp_median", np.median), "disp_p90": column("disp_p90", np.max),
                "disp_max": column("disp_max", np.max), "time": column("time", np.mean)}


@hookimpl
def schemelab_register_metrics(register):
    register(ProjectorBenchmark)
