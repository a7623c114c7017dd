"""Job ``bench`` (and ``schemelab bench``): the lab's speed, side by side in one process.

Cases, each a row of DIR/bench.json and of the printed table:

1. the paper's Example 2 at h ∈ {1.2, 0.6, 0.3} (0.15 and 0.075 with ``large``), from t = 0 to 2 with its outputs
   (:mod:`._bench_grid`): medians over the collision phase of each step and of the whole step, their
   ratio to the transport (the O(N) floor every scheme pays), the active cells;
2. the naive baseline on the state of the same run at t = 0.5: Step 1 and Step 3 each one generic QP
   over the whole support, through cvxpy and through OSQP (piqp, the fastest back-end on the small
   QPs of studies/qp-backends.yaml, stops at its iteration limit on these); the default path's
   speed-up over each and the largest difference of the solutions (ρ|Δv| after Step 1, |Δρ| after
   Step 3). A naive solve is stopped after ``naive_limit_s`` (60 s): the speed-up is then a lower
   bound, marked ``>``. Below h = 0.15 it is not run (every naive solve would reach the limit);
3. two balls colliding head-on in 3D (h = 0.1, 40³ cells, the recommended combination; the head-on
   case of studies/collision-3d.yaml), with the same columns;
4. the granular model (:mod:`._bench_granular`) at N ∈ {10³, 10⁴, 10⁵} discs, and with ``large`` the
   paper's Example 2 with 2 × 5220 discs to t = 1.

Top level: ``exponent``, the fitted growth of the time per step with the active cells over the
Example 2 cases with h ≤ 0.3 (over h ≤ 0.6 while fewer than two have h ≤ 0.3; ``exponent_cases``
names them; at h ≥ 0.6 the dust fills the coarse domains and the active cells are not monotonic in
h), ``region_exponent``, the same fit of Step 3's time against its region, ``granular_exponent``
against N, and the machine. bench.json is rewritten after every case, so an interrupted bench
keeps what it measured.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
import json
import os
import platform
import resource
import sys
from pathlib import Path

import numpy as np

from schemelab import backends, hookimpl
from schemelab.job import Job
from schemelab.options import option, positive, read_options
from schemelab.output import write_atomic

from . import _bench_granular, _bench_grid



@dataclass
class BenchOptions:
    """What the bench measures (``base`` of a study with ``job: bench``, or schemelab bench's flags)."""

    large: bool = option(False, "also h = 0.15 and 0.075 and the granular Example 2 (2 x 5220 discs)")
    h: list[float] | None = option(None, "the Example 2 resolutions (default 1.2, 0.6, 0.3; with large also 0.15 "
                                         "and 0.075)",
                                   lambda hs: None if hs is None or all(h > 0 for h in hs) else "every h must be positive")
    sizes: list[int] = option([1000, 10_000, 100_000], "numbers of discs of the granular packings",
                              lambda ns: None if all(n > 0 for n in ns) else "every size must be positive")
    naive: list[str] = option(["cvxpy", "osqp"], "the back-ends of the naive baseline (one QP over the support)",
                              backends.check_backend)
    naive_limit_s: float = option(60.0, "seconds after which a naive solve is stopped", positive)
    granular_steps: int = option(12, "granular steps timed per size", positive)
    granular_warmup: int = option(4, "granular steps run before the timing (numba's compilation)",
                                  lambda n: None if n >= 0 else "must be at least 0")
    balls_3d: bool = option(True, "also the two balls colliding in 3D (h = 0.1)")
H = [1.2, 0.6, 0.3]
H_LARGE = [1.2, 0.6, 0.3, 0.15, 0.075]
NAIVE_MIN_H = 0.15  # finer, the naive QPs over the whole support only measure naive_limit_s
COLUMNS = ("case", "h|N", "active", "step s", "transport s", "step/transport", "x naive cvxpy", "x naive osqp",
           "max |diff|")


def peak_memory_mb() -> float:
    """The largest resident set of this process so far (cases run in order of size, so it is the
    largest case's peak)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def fit_exponent(x, y) -> float | None:
    return float(np.polyfit(np.log(x), np.log(y), 1)[0]) if len(x) > 1 else None


def grid_exponents(rows: list[dict]) -> dict:
    """The fitted growth of the Example 2 cases' time per step with their active cells, and of Step 3's
    time with its region, over the cases with h ≤ 0.3 (h ≤ 0.6 while fewer than two have h ≤ 0.3)."""
    grid_rows = [r for r in rows if r.get("case", "").startswith("example2-h")]
    fine = [r for r in grid_rows if r["h"] <= 0.3 + 1e-12]
    used = fine if len(fine) > 1 else [r for r in grid_rows if r["h"] <= 0.6 + 1e-12]
    return {"exponent": fit_exponent([r["active_cells"] for r in used], [r["median_step_s"] for r in used]),
            "exponent_cases": [r["case"] for r in used],
            "region_exponent": fit_exponent([r["region_cells"] for r in used],
                                            [r["median_congestion_projection_s"] for r in used])}


def machine() -> dict:
    import numpy

    return {"platform": platform.platform(), "processor": platform.processor() or platform.machine(),
            "cpus": os.cpu_count(), "python": sys.version.split()[0], "numpy": numpy.__version__}


class BenchJob(Job):
    name = "bench"
    summary = "the speed benchmark of schemelab bench: Example 2 per h, the naive QP baseline, the granular model"
    command = "bench"
    command_help = ("the speed benchmark (Example 2 per h against the naive QP baseline, the granular model): "
                    "a table and DIR/bench.json")

    @classmethod
    def add_arguments(cls, parser):
        parser.add_argument("--large", action="store_true",
                            help="also h = 0.15 and 0.075 and the granular Example 2 (2 x 5220 discs; half an hour)")

    @classmethod
    def config_from_arguments(cls, args):
        return {"large": args.large}

    @classmethod
    def resolve(cls, config, base_dir):
        resolved = dataclasses.asdict(read_options(BenchOptions, config, "bench"))
        if resolved["h"] is None:
            resolved["h"] = H_LARGE if resolved["large"] else H
        return resolved

    @classmethod
    def execute(cls, config, directory):
        directory = Path(directory)
        directory.mkdir(parents=True, exist_ok=True)
        report = {"machine": machine(), "exponent": None, "exponent_cases": [], "region_exponent": None,
                  "granular_exponent": None, "cases": []}

        def save(row):
            report["cases"].append(row)
            write_atomic(directory / "bench.json", json.dumps(report, indent=1))
            print(table_row(row), flush=True)

        print(" | ".join(COLUMNS), flush=True)
        for h in sorted(config["h"], reverse=True):
            row, states = _bench_grid.run_case(h, directory / "runs" / f"example2-h{h:g}")
            naive = (_bench_grid.compare_with_naive(h, states, config["naive"], config["naive_limit_s"])
                     if states and h >= NAIVE_MIN_H - 1e-12 else {})
            row["naive"] = naive
            cvxpy = naive.get("cvxpy", {})
            row["speedup_vs_naive"] = cvxpy.get("speedup")
            diffs = [v[key] for name, v in naive.items() if isinstance(v, dict) and name != "default"
                     for key in ("max_abs_diff_momentum", "max_abs_diff_density") if v.get(key) is not None]
            row["max_abs_diff"] = max(diffs, default=None)
            row["peak_memory_mb"] = peak_memory_mb()
            report.update(grid_exponents(report["cases"] + [row]))
            save(row)
        if config["balls_3d"]:
            row, _ = _bench_grid.run_case(0.1, directory / "runs" / "balls-3d-h0.1", (), _bench_grid.balls_3d(),
                                          "balls-3d")
            save({**row, "naive": {}, "speedup_vs_naive": None, "max_abs_diff": None, "peak_memory_mb": peak_memory_mb()})
        granular_rows = []
        for n in config["sizes"]:
            q, u, half = _bench_granular.packing(n)
            measured = _bench_granular.time_steps(q, u, half, "pgs", config["granular_steps"], config["granular_warmup"])
            row = {"case": "granular-packing", "n_particles": n, "active_cells": None,
                   "active_contacts": measured["median_active"], "median_step_s": measured["median_step_s"],
                   "median_transport_s": None, "ratio_step_transport": None, "speedup_vs_naive": None,
                   "max_abs_diff": None, "median_projection_s": measured["median_projection_s"],
                   "median_sweeps": measured["median_iterations"], "peak_memory_mb": peak_memory_mb()}
            granular_rows.append(row)
            report["granular_exponent"] = fit_exponent([r["n_particles"] for r in granular_rows],
                                                       [r["median_step_s"] for r in granular_rows])
            save(row)
        if config["large"]:
            measured = _bench_granular.example2()
            save({**measured, "active_cells": None, "median_step_s": measured["wall_s"] / measured["steps"],
                  "median_transport_s": None, "ratio_step_transport": None, "speedup_vs_naive": None,
                  "max_abs_diff": None, "peak_memory_mb": peak_memory_mb()})
        print(f"time per step ~ active cells^{_format(report['exponent'], '.2f')} over "
              f"{', '.join(report['exponent_cases']) or '-'}; Step 3 ~ region^{_format(report['region_exponent'], '.2f')}; "
              f"granular ~ N^{_format(report['granular_exponent'], '.2f')}; wrote {directory / 'bench.json'}")


def _format(value, spec) -> str:
    return "-" if value is None else format(value, spec)


def _speedup(entry) -> str:
    if entry is None:
        return "-"
    if "failed" in entry:
        return "failed"
    return (">" if entry["speedup_is_lower_bound"] else "") + format(entry["speedup"], ".0f")


def table_row(row: dict) -> str:
    naive = row.get("naive") or {}
    size = row.get("h", row.get("n_particles"))
    active = row.get("active_cells") if row.get("active_cells") is not None else row.get("active_contacts")
    return " | ".join([row["case"], _format(size, "g"), _format(active, ".0f"), _format(row["median_step_s"], ".4f"),
                       _format(row.get("median_transport_s"), ".4f"), _format(row.get("ratio_step_transport"), ".1f"),
                       *[_speedup(naive.get(name)) for name in ("cvxpy", "osqp")], _format(row.get("max_abs_diff"), ".1e")])


@hookimpl
def schemelab_register_jobs(register):
    register(BenchJob)
