"""Metric ``sticky-blocks``: distance to the exact solution of saturated 1D blocks (Proposition 3).

The blocks are the run's initial boxes of density 1, or, for a granular run, its box groups of
rods that fill their box (count × 2r = its length, ``max_fraction`` 1): the 1D reference for
block collisions with e = 0.
"""

from dataclasses import dataclass

import numpy as np

from schemelab import hookimpl
from schemelab.exact import sticky_blocks, sticky_blocks_fields
from schemelab.metrics import Metric, MetricError, time_label
from schemelab.options import option, positive


def saturated_blocks(config: dict) -> list[tuple[float, float, float]] | None:
    """``[(lower, upper, velocity), ...]`` of a 1D configuration made of saturated blocks, else None."""
    if config.get("model") == "granular":
        section = config["granular"]
        r, groups = section["radius"], section["groups"]
        if section["max_fraction"] != 1.0 or section["restitution"] != 0.0 or any(
                g["shape"] != "box" or abs(g["count"] * 2 * r - (g["upper"][0] - g["lower"][0])) > 1e-9 * r
                for g in groups):
            return None
        return [(g["lower"][0], g["upper"][0], g["velocity"][0]) for g in groups]
    patches = config.get("initial") or []
    if not patches or any(p["shape"] != "box" or p["density"] != 1.0 for p in patches):
        return None
    return [(p["lower"][0], p["upper"][0], p["velocity"][0]) for p in patches]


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
                              "or a granular run of rods filling their boxes with restitution 0")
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
