"""Metric ``sticky-blocks``: distance to the exact solution of saturated 1D blocks (Proposition 3).

The blocks are those of :func:`schemelab.exact.saturated_blocks`: the run's initial boxes of
density 1, or a granular run's box groups of rods that fill their box (the 1D reference for block
collisions, with e = 0).
"""

from dataclasses import dataclass

import numpy as np

from schemelab import hookimpl
from schemelab.exact import saturated_blocks, sticky_blocks, sticky_blocks_fields
from schemelab.metrics import Metric, MetricError, time_label
from schemelab.options import option, positive


class StickyBlocks(Metric):
    name = "sticky-blocks"
    summary = ("L1 errors of density and momentum ρu against the sticky-block solution at given times, momentum "
               "error, and the outputs where the density is not exact (the collision windows)")

    @dataclass
    class Options:
        times: list[float] = option([-1.0], "output times to compare at (-1: the last output)")
        window_tol: float = option(1e-9, "an output whose L1 density error exceeds this is not exact", positive)

    def compute(self, case, reference):
        grid, blocks = case.grid, saturated_blocks(case.config)
        if grid.dim != 1 or blocks is None:
            raise MetricError("sticky-blocks needs a 1D run whose initial patches are saturated boxes (density 1), "
                              "or a granular run of rods filling their boxes")
        times_out = case.fields[0]
        values = {}
        for t in self.options.times:
            t = float(times_out[-1]) if t < 0 else t
            density, momentum = case.at(t)
            exact_density, exact_momentum = sticky_blocks_fields(grid, blocks, t)
            values[f"l1_density@{time_label(t)}"] = float(np.abs(density - exact_density).sum() * grid.h)
            values[f"l1_momentum@{time_label(t)}"] = float(np.abs(momentum - exact_momentum).sum() * grid.h)
        _, all_density, _ = case.fields
        errors = np.array([np.abs(d - sticky_blocks_fields(grid, blocks, t)[0]).sum() * grid.h
                           for t, d in zip(times_out, all_density)])
        inexact = np.flatnonzero(errors > self.options.window_tol)
        values["inexact_outputs"] = int(inexact.size)
        values["first_inexact_t"] = float(times_out[inexact[0]]) if inexact.size else -1.0
        values["last_inexact_t"] = float(times_out[inexact[-1]]) if inexact.size else -1.0
        exact_p = sum((hi - lo) * v for lo, hi, v in blocks)
        values["momentum_error"] = float(np.abs(case.diagnostics["momentum_x"] - exact_p).max())
        values["collisions"] = len(sticky_blocks(blocks, float(times_out[-1]))[1])
        return values


@hookimpl
def schemelab_register_metrics(register):
    register(StickyBlocks)
