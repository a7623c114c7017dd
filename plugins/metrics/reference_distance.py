"""Metric ``reference-distance``: L1 and W2 distances of the density to a reference case of the study.

The two cases may use different grids (refinement studies); the distances are those of
:mod:`schemelab.distances`: L1 exact, W2 exact in 1D and POT's exact emd between cell centres in
2D and 3D, with blocks of cells summed beyond ``max_cells`` occupied cells (``w2_bound`` is then
the bound on the error that adds).
"""

from dataclasses import dataclass

from schemelab import hookimpl
from schemelab.distances import l1_between, w2_between
from schemelab.metrics import Metric, time_label
from schemelab.options import option, positive


class ReferenceDistance(Metric):
    name = "reference-distance"
    summary = "L1 and W2 distances of the density to a reference case (another grid allowed)"
    needs_reference = True

    @dataclass
    class Options:
        reference: str | dict = option("", "the reference case: its name, or parameter values (dotted keys)")
        time: float = option(-1.0, "output time to compare at (-1: the last output)")
        max_cells: int = option(3000, "2D/3D W2 (dense emd): most occupied cells; beyond, blocks of k^d cells "
                                      "are summed and w2_bound gives the error bound", positive)

    def reference(self):
        return self.options.reference

    def compute(self, case, reference):
        t = float(case.fields[0][-1]) if self.options.time < 0 else self.options.time
        rho, _ = case.at(t)
        rho_ref, _ = reference.at(t)
        w2, bound = w2_between(case.grid, rho, reference.grid, rho_ref, self.options.max_cells)
        values = {f"l1@{time_label(t)}": l1_between(case.grid, rho, reference.grid, rho_ref),
                  f"w2@{time_label(t)}": w2}
        if bound:
            values[f"w2_bound@{time_label(t)}"] = bound
        return values


@hookimpl
def schemelab_register_metrics(register):
    register(ReferenceDistance)
