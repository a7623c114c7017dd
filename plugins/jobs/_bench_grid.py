"""The grid scheme's half of ``schemelab bench``: the paper's Example 2 at several h, timed per step,
and the naive baseline on states captured from the same run.

Example 2 (Section 3.2): two square clouds of density 0.5 at ±10 on [-40, 40]², τ = h/40
(τ|v|/h = 1/4 at every h, the paper's τ = 0.0075 at h = 0.3), run from t = 0 to 2 with its outputs
written (fields.nc every 0.25). The collision phase is the steps whose congestion projection had
work to do. The naive baseline is Step 1 and Step 3 each posed as one generic QP over the whole
support (every occupied cell; the pairs within the same radius as the default; the fluxes (13) to
every neighbour) and handed to a back-end as is, without region, splitting, warm start or polish.
"""

from __future__ import annotations

import multiprocessing
import queue as queue_module
import time
import warnings
from pathlib import Path

import numpy as np

from schemelab import backends
from schemelab.errors import SolverError
from schemelab.grid import velocity_of
from schemelab.steps import Observer, StepContext
from schemelab.yamlio import read_yaml_file
from schemelab_plugins.congestion.neighbour_problem import assemble
from schemelab_plugins.congestion.neighbour_qp import NeighbourQPProjection
from schemelab_plugins.velocity.pairwise_qp import PairwiseQPVelocityProjection

STUDIES = Path(__file__).resolve().parents[2] / "studies"  # the bench runs from a checkout, as the gallery
STEPS = ("velocity_projection", "transport", "congestion_projection", "reconstruction")


def example2(h: float, t_end: float = 2.0) -> dict:
    """The paper's Example 2 with the default scheme (studies/paper-example2.yaml), at cell size ``h``
    and τ = h/40."""
    config = read_yaml_file(STUDIES / "paper-example2.yaml", "configuration")
    config["domain"]["h"] = h
    config["time"].update(tau=h / 40, t_end=t_end)
    return config


def balls_3d() -> dict:
    """Two balls of density 0.8 and radius 0.6 thrown head-on at ±1 in [-2, 2]³, h = 0.1, τ = h/4
    (τ|v|/h = 1/4 as in Example 2), with the recommended combination: studies/collision-3d.yaml's
    head-on case."""
    return read_yaml_file(STUDIES / "collision-3d.yaml", "study")["base"]


class _TransportedDensities(Observer):
    """Keeps ρ̃ (and the warm-start pressure) of the given steps."""

    def __init__(self, steps):
        self.steps, self.captured = set(steps), {}

    def congestion_input(self, density, ctx):
        if ctx.step in self.steps:
            self.captured[ctx.step] = (density.copy(), None if ctx.pressure is None else ctx.pressure.copy())


def run_case(h: float, directory, naive_times=(0.5,), config: dict | None = None,
             name: str = "example2") -> tuple[dict, list]:
    """Run Example 2 at ``h`` (or ``config``) into ``directory``; the per-step medians over the collision
    phase and the captured states ``(step, t, density, velocity, pressure, ρ̃)`` at ``naive_times``."""
    from schemelab.config import load_config
    from schemelab.runner import run

    config = example2(h) if config is None else config
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        cfg = load_config(config)
        output_steps = {int(round(t / cfg.tau / cfg.output_stride)) * cfg.output_stride for t in naive_times}
        observer = _TransportedDensities({n + 1 for n in output_steps})
        started = time.perf_counter()
        result = run(config, directory, progress=False, overwrite=True, observer=observer)
        wall = time.perf_counter() - started
    d = result.diagnostics
    phase = (np.asarray(d["step"]) > 0) & (np.asarray(d["congestion_projection_status"]).astype(str) != "skipped")
    times = {kind: np.asarray(d[f"time_{kind}"])[phase] for kind in STEPS}
    whole = sum(times.values())
    row = {"case": f"{name}-h{h:g}", "h": h, "tau": cfg.tau, "cells": cfg.grid.size,
           "steps": int(result.summary["steps"]), "collision_steps": int(phase.sum()),
           "wall_s": wall, "active_cells": float(np.median(np.asarray(d["active_cells"])[phase])),
           "region_cells": float(np.median(np.asarray(d["congestion_projection_region_cells"])[phase])),
           "median_step_s": float(np.median(whole)),
           **{f"median_{kind}_s": float(np.median(times[kind])) for kind in STEPS},
           "ratio_step_transport": float(np.median(whole / times["transport"])),
           "newton_iterations": float(np.median(np.asarray(d["congestion_projection_iterations"])[phase])),
           "congestion_backends": sorted(set(np.asarray(d["congestion_projection_backend"])[phase].astype(str)))}
    states = []
    steps_out = np.rint(result.times / cfg.tau).astype(int)
    for k, n in enumerate(steps_out):
        if n + 1 in observer.captured:
            density = result.density[k].reshape(-1)
            momentum = result.momentum[k].reshape(density.size, -1)
            velocity = velocity_of(density, momentum)
            transported, pressure = observer.captured[n + 1]
            states.append((n + 1, float(result.times[k]), density, velocity, pressure, transported))
    return row, states


def naive_velocity(grid, c, density, velocity, tau, backend):
    """Step 1 as one QP over every occupied cell with a pair, solved by ``backend`` as is (pairwise-qp's
    own assembly, without its violated-component selection, first check or polish)."""
    projector = PairwiseQPVelocityProjection(PairwiseQPVelocityProjection.Options(c=c, backend=[backend], polish=False),
                                             grid)
    occupied = np.flatnonzero(density > 0)
    x, v, rho = grid.flat_centres[occupied], velocity[occupied], density[occupied]
    radius = max(np.sqrt(grid.dim) * grid.h, projector._velocity_radius(v, tau)) * (1 + 1e-9)
    i, j, normal, bound = projector._constraints(x, radius, (1 - c) / tau)
    info = {"iterations": 0, "polished": 0}
    started = time.perf_counter()
    solved = projector._solve(v, rho, i, j, normal, bound, np.ones(i.size, dtype=bool), info, StepContext(0, 0.0, tau))
    seconds = time.perf_counter() - started
    result = velocity.copy()
    result[occupied] = solved
    return result, seconds, {"variables": int(info["solved_cells"] * grid.dim), "constraints": int(i.size)}


def naive_congestion(grid, transported, backend):
    """Step 3's QP (13) over every occupied cell, solved by ``backend`` as is; the projected density."""
    problem = assemble(grid, transported, np.flatnonzero(transported > 0))
    P, G, h, flux_per_y = NeighbourQPProjection.scaled_qp(problem)
    started = time.perf_counter()
    solution = backends.solve_qp(P.tocsc(), np.zeros(G.shape[1]), G, h, lb=np.zeros(G.shape[1]), backends=backend,
                                 what="naive congestion projection")
    seconds = time.perf_counter() - started
    flux = flux_per_y * np.maximum(solution.x, 0.0)
    projected = (transported - np.bincount(problem.edge_source, flux, grid.size)
                 + np.bincount(problem.edge_target, flux, grid.size))
    return projected, seconds, {"variables": int(G.shape[1]), "constraints": int(G.shape[0])}


def _naive_worker(queue, what, args):
    try:
        solve = naive_velocity if what == "velocity" else naive_congestion
        queue.put(solve(*args))
    except SolverError as exc:
        queue.put(exc)


def within_limit(what, args, limit_s: float):
    """Run a naive solve in a child process: ``(result, seconds, size)``, or None past ``limit_s``
    (the child is killed), or the back-end's SolverError."""
    context = multiprocessing.get_context("spawn")
    queue = context.Queue()
    child = context.Process(target=_naive_worker, args=(queue, what, args), daemon=True)
    child.start()
    try:
        outcome = queue.get(timeout=limit_s + 30)  # the child's own start-up (imports) is not timed
    except queue_module.Empty:
        outcome = None
    finally:
        child.kill()
        child.join()
    if isinstance(outcome, tuple) and outcome[1] > limit_s:
        return None
    return outcome


def compare_with_naive(h: float, states, naive_backends, limit_s: float = 60.0) -> dict:
    """Default path against each naive back-end on the captured states: times, speed-up, agreement
    (the largest ρ|Δv| after Step 1 and |Δρ| after Step 3, density units × speed, density units).

    A naive solve that takes longer than ``limit_s`` is stopped; its time counts as ``limit_s`` and
    the speed-up is then a lower bound (``speedup_is_lower_bound``).
    """
    from schemelab.config import load_config

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        grid = load_config(example2(h, 0.25)).grid
    tau = h / 40
    velocity_step = PairwiseQPVelocityProjection(PairwiseQPVelocityProjection.Options(c=0.1), grid)
    congestion_step = NeighbourQPProjection(grid=grid)
    ours = {"velocity_s": 0.0, "congestion_s": 0.0}
    reference = []
    for step, t, density, velocity, pressure, transported in states:
        ctx = StepContext(step, t, tau, pressure=pressure)
        started = time.perf_counter()
        projected_velocity = velocity_step.project(density, velocity, ctx).velocity
        ours["velocity_s"] += time.perf_counter() - started
        started = time.perf_counter()
        plan = congestion_step.project(transported, ctx)
        ours["congestion_s"] += time.perf_counter() - started
        reference.append((projected_velocity, plan.second_marginal(grid.size)))
    out = {"states_t": [t for _, t, *_ in states], "default": ours, "limit_s": limit_s}
    for backend in naive_backends:
        theirs = {"velocity_s": 0.0, "congestion_s": 0.0, "max_abs_diff_momentum": None, "max_abs_diff_density": None,
                  "speedup_is_lower_bound": False}
        failed = None
        for (step, t, density, velocity, pressure, transported), (v_ref, rho_ref) in zip(states, reference):
            for what, args, key in (("velocity", (grid, 0.1, density, velocity, tau, backend), "velocity_s"),
                                    ("congestion", (grid, transported, backend), "congestion_s")):
                outcome = within_limit(what, args, limit_s)
                if isinstance(outcome, SolverError):  # the naive formulation defeats this back-end
                    failed = str(outcome)
                    break
                if outcome is None:
                    theirs[key] += limit_s
                    theirs["speedup_is_lower_bound"] = True
                    continue
                solved, seconds, size = outcome
                theirs[key] += seconds
                theirs[f"{what}_size"] = size
                if what == "velocity":  # ρ|Δv|: a near-empty cell's velocity weighs nothing in Step 1's cost
                    diff, name = float((density[:, None] * np.abs(solved - v_ref)).max()), "max_abs_diff_momentum"
                else:
                    diff, name = float(np.abs(solved - rho_ref).max()), "max_abs_diff_density"
                theirs[name] = max(theirs[name] or 0.0, diff)
            if failed:
                break
        if failed:
            out[backend] = {"failed": failed}
            continue
        theirs["speedup"] = (theirs["velocity_s"] + theirs["congestion_s"]) / (ours["velocity_s"] + ours["congestion_s"])
        theirs["speedup_step3"] = theirs["congestion_s"] / ours["congestion_s"]
        out[backend] = theirs
    return out
