"""Job ``projector-benchmark``: Step 3 as a benchmark. Capture the over-congested densities ρ̃ a run
hands to its congestion projection, apply another projector to each, and measure the plan it returns.

Measures per density: W2 cost of the plan Σ ζ_ij h^d |d_ij|² (d: the plan's displacements, the
exact sub-cell ones for isotonic-1d), the largest density after, the centre-of-mass shift
|Σ ζ d| / Σ ζ (zero for the exact continuous projection away from walls), the mass-weighted
distribution of |d| (median, 90th percentile, largest, in cells), the mass moved and wall time.
Used by studies/projector-comparison.yaml. Keys: ``source``, ``set``, ``projector`` (a
congestion_projection entry: plugin and options), ``max_densities`` (default 10, evenly spread
over the run's congested steps). The densities are captured through an
:class:`~schemelab.steps.Observer`, which Step 3 tells of every over-congested ρ̃.
"""

from __future__ import annotations

import time
import warnings
from dataclasses import dataclass

import numpy as np

from schemelab import hookimpl
from schemelab.errors import ConfigError, SchemelabError
from schemelab.registry import get_registry
from schemelab.options import option, positive
from schemelab.steps import Observer, StepContext
from schemelab.variants import parse_variant_entry

from .capture_job import CaptureJob, CaptureOptions, evenly, run_observed

KIND = "congestion_projection"


class _DensityRecorder(Observer):
    def __init__(self):
        self.captured = []

    def congestion_input(self, density, ctx):
        self.captured.append((ctx.step, ctx.t, density.copy()))


def capture(config, overrides=(), max_densities: int = 10):
    """Run ``config``; return its grid, τ and the over-congested ρ̃ of (evenly chosen) steps."""
    from schemelab.config import load_config

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        cfg = load_config(config, overrides)
    recorder = _DensityRecorder()
    run_observed(config, overrides, recorder)
    return cfg.grid, cfg.tau, evenly(recorder.captured, max_densities)


def weighted_quantile(values, weights, q):
    order = np.argsort(values)
    cumulative = np.cumsum(weights[order])
    return float(values[order][min(np.searchsorted(cumulative, q * cumulative[-1]), values.size - 1)])


def measure(grid, tau, captured, entry: dict) -> list[dict]:
    """Apply the projector ``entry`` ({plugin, options...}) to each captured density."""
    cls, options, _, problems = parse_variant_entry(KIND, entry, grid, get_registry(), "projector", "neighbour-qp")
    if problems:
        raise ConfigError(problems)
    projector = cls(options, grid)
    rows = []
    for n, (step, t, density) in enumerate(captured):
        row = {"density": n, "step": step, "t": t, "max_tilde": float(density.max()), "status": "ok",
               "cost": np.nan, "max_density": np.nan, "com_shift": np.nan, "disp_median": np.nan,
               "disp_p90": np.nan, "disp_max": np.nan, "moved_mass": np.nan}
        start = time.perf_counter()
        try:
            plan = projector.project(density, StepContext(step, t, tau))  # no observer: nothing recorded
        except SchemelabError as exc:
            row.update(status=f"failed: {exc}", time=time.perf_counter() - start)
            rows.append(row)
            continue
        row["time"] = time.perf_counter() - start
        length = np.linalg.norm(plan.displacement, axis=1)
        moved = length > 1e-12 * grid.h
        # the plan's cost with its per-entry mean displacements; a projector that knows the exact
        # (sub-cell) W2 cost reports it as info["w2_cost"] (isotonic-1d), which is larger (Jensen)
        plan_cost = float(np.sum(plan.mass * length**2) * grid.cell_volume)
        row.update(cost=float(plan.info.get("w2_cost", plan_cost)),
                   max_density=float(plan.second_marginal(grid.size).max()),
                   com_shift=float(np.linalg.norm(plan.mean_displacement()) / grid.h),
                   moved_mass=float(plan.mass[moved].sum() * grid.cell_volume))
        if moved.any():
            row.update(disp_median=weighted_quantile(length[moved] / grid.h, plan.mass[moved], 0.5),
                       disp_p90=weighted_quantile(length[moved] / grid.h, plan.mass[moved], 0.9),
                       disp_max=float(length[moved].max() / grid.h))
        rows.append(row)
    return rows


@dataclass
class ProjectorBenchmarkOptions(CaptureOptions):
    projector: str | dict | None = option(None, "the congestion projection applied: a variant's name or "
                                                "{plugin, options} (default neighbour-qp)")
    max_densities: int = option(10, "the captured densities at most, evenly spread over the run", positive)


class ProjectorBenchmarkJob(CaptureJob):
    """Capture the over-congested ρ̃ of a run (``source`` with ``set``), project each with ``projector``."""

    name = "projector-benchmark"
    summary = "the over-congested densities of a source run projected by a congestion projector"
    Options = ProjectorBenchmarkOptions
    count_key, output = "max_densities", "projections.csv"

    @classmethod
    def check(cls, config, run):
        _, _, entry, problems = parse_variant_entry(KIND, config.get("projector"), run.grid, get_registry(),
                                                    "projector", "neighbour-qp")
        return {**config, "projector": entry}, problems

    @classmethod
    def capture(cls, source, count):
        grid, tau, captured = capture(source, max_densities=count)
        return (grid, tau), captured

    @classmethod
    def measure(cls, context, captured, config):
        return measure(*context, captured, config["projector"])


@hookimpl
def schemelab_register_jobs(register):
    register(ProjectorBenchmarkJob)
