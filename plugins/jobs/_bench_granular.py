"""The granular model's half of ``schemelab bench`` (and of benchmarks/granular.py).

Each case is a square packing of N discs of radius 0.1 at area fraction 0.5 (random sequential
addition) between walls, compressed uniformly: u = -5 (q - centre) / L (L the half side, so the
speeds are the same for every N) plus a random velocity of size 0.5. Collisions happen
everywhere (1.4 to 3 % of the discs in an active contact at each step), so the work per step
grows with N. It is not a jam: a jammed packing compressed from all sides is the hard case of
Gauss-Seidel; the paper's Example 2 with 2 × 5220 discs (:func:`example2`) is the paper's jam.
The first ``warmup`` steps are not timed; the median wall time of the others is reported.
"""

from __future__ import annotations

import copy
import math
import time

import numpy as np

from schemelab import run
from schemelab_plugins.jobs._bench_grid import STUDIES
from schemelab_plugins.models.granular.grain_groups import place_group

RADIUS = 0.1
FRACTION = 0.5


def packing(n: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray, float]:
    """``(positions, velocities, half side)`` of the compressed square packing of n discs."""
    half = 0.5 * math.sqrt(n * math.pi * RADIUS**2 / FRACTION)
    group = {"shape": "box", "lower": [-half, -half], "upper": [half, half], "count": n, "velocity": [0.0, 0.0],
             "seed": seed}
    q, _ = place_group(group, RADIUS, np.empty((0, 2)), "benchmark")
    rng = np.random.default_rng(seed)
    u = -5.0 * q / half + rng.normal(scale=0.5, size=q.shape)
    return q, u, half


def time_steps(q, u, half, backend, steps: int, warmup: int, tau: float = 0.003) -> dict:
    """Run the packing ``steps`` steps with the projection solver ``backend``; medians after ``warmup``."""
    wall = half + 2 * RADIUS
    config = {"model": "granular", "domain": {"lower": [-wall, -wall], "upper": [wall, wall], "h": 2 * wall / 8},
              "time": {"tau": tau, "t_end": steps * tau, "output_every": steps * tau},
              "granular": {"radius": RADIUS, "backend": backend, "max_sweeps": 5000,  # pgs alone: no fallback
                           "groups": [{"shape": "points", "positions": q.tolist(), "velocities": u.tolist()}]}}
    result = run(config, progress=False)
    d = result.diagnostics
    per_step = (d["time_contacts"] + d["time_projection"] + d["time_fields"])[1 + warmup:]
    return {"median_step_s": float(np.median(per_step)),
            "median_projection_s": float(np.median(d["time_projection"][1 + warmup:])),
            "median_iterations": float(np.median(d["granular_iterations"][1 + warmup:])),
            "median_active": float(np.median(d["granular_active"][1 + warmup:])),
            "final_velocities": result.velocities[-1]}


def example2(backend: str | list[str] | None = None, **granular) -> dict:
    """The paper's Example 2 with 2 × 5220 discs of radius 0.1 (τ = 0.003; paper-example2-micro's first
    seed) to t = 1, timed, with the
    projection's solver chain ``backend`` (the model's default when None) and other ``granular`` options."""
    from schemelab.study.spec import load_study

    micro = next(case for case in load_study(STUDIES / "paper-example2-micro.yaml").cases if case.name == "micro")
    config = copy.deepcopy(micro.config)
    config["time"].update(t_end=1.0, output_every=0.25)
    config["granular"].update(({} if backend is None else {"backend": backend}) | granular)
    start = time.perf_counter()
    result = run(config, progress=False)
    d = result.diagnostics
    return {"case": "example2-granular", "n_particles": 10440, "backend": backend or "default",
            "steps": int(result.summary["steps"]),
            "wall_s": time.perf_counter() - start, "projection_s": float(d["time_projection"].sum()),
            "max_iterations": float(d["granular_iterations"].max()), "max_active": float(d["granular_active"].max()),
            "steps_by_solver": np.bincount(np.asarray(d["granular_solver"], dtype=int)).tolist()}
