"""Metric ``reference-distance``: L1 and W2 distances of the density to a reference case of the study.

The two cases may use different grids (refinement studies); the distances are those of
:mod:`schemelab.distances`: L1 exact, W2 exact in 1D and POT's exact emd between cell centres in
2D and 3D, with blocks of cells summed beyond ``max_cells`` occupied cells (``w2_bound`` is then
the bound on the error that adds). With ``coarse_h`` both densities are first averaged onto one
grid of cells that size (:func:`schemelab.distances.remap`): grids of one domain at several h
need not cover the same box, and a coarse grid common to every pair measures the distance between
successive resolutions on one scale (``reference: {next: domain.h}``, a convergence study).
"""

from dataclasses import dataclass

from schemelab import hookimpl
from schemelab.distances import common_grid, l1_between, remap, w2_between
from schemelab.metrics import Metric, time_label
from schemelab.options import option, positive


def _times(value):
    times = value if isinstance(value, list) else [value]
    return None if all(t == -1 or t >= 0 for t in times) else "expected output times (t >= 0), or -1 for the last output"


class ReferenceDistance(Metric):
    name = "reference-distance"
    summary = "L1 and W2 distances of the density to a reference case (another grid allowed)"
    needs_reference = True

    @dataclass
    class Options:
        reference: str | dict = option("", "the reference case: its name, parameter values (dotted keys), or "
                                           "{next: <parameter>}, the case at that parameter's next value")
        time: float | list[float] = option(-1.0, "output time(s) to compare at (-1: the last output)", _times)
        coarse_h: float | None = option(None, "compare on a common grid of cells this size, both densities "
                                              "averaged onto it (null: each on its own grid)", positive)
        max_cells: int = option(3000, "2D/3D W2 (dense emd): most occupied cells; beyond, blocks of k^d cells "
                                      "are summed and w2_bound gives the error bound", positive)

    def reference(self):
        return self.options.reference

    def compute(self, case, reference):
        times = self.options.time if isinstance(self.options.time, list) else [self.options.time]
        values = {}
        for t in times:
            t = float(case.fields[0][-1]) if t < 0 else t
            (grid, rho), (grid_ref, rho_ref) = (case.grid, case.at(t)[0]), (reference.grid, reference.at(t)[0])
            if self.options.coarse_h is not None:
                coarse = common_grid(grid, grid_ref, self.options.coarse_h)
                (grid, rho), (grid_ref, rho_ref) = (coarse, remap(grid, rho, coarse)), (coarse, remap(grid_ref, rho_ref, coarse))
            w2, bound = w2_between(grid, rho, grid_ref, rho_ref, self.options.max_cells)
            values[f"l1@{time_label(t)}"] = l1_between(grid, rho, grid_ref, rho_ref)
            values[f"w2@{time_label(t)}"] = w2
            if bound:
                values[f"w2_bound@{time_label(t)}"] = bound
        if len(times) > 1:
            values["l1_max"] = max(v for k, v in values.items() if k.startswith("l1@"))
            values["w2_max"] = max(v for k, v in values.items() if k.startswith("w2@"))
        return values


@hookimpl
def schemelab_register_metrics(register):
    register(ReferenceDistance)
