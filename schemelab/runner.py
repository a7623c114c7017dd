"""The time loop: builds the model, steps it, records diagnostics and writes outputs."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path

import numpy as np
from tqdm import tqdm

from .config import RunConfig, load_config
from .errors import StepError
from .grid import Grid, State
from .output import RunWriter
from .registry import get_registry
from .steps import StepContext

STEP_TIMES = ("time_velocity_projection", "time_transport", "time_congestion_projection", "time_reconstruction")


def base_columns(dim: int) -> list[str]:
    momentum = [f"momentum_{axis}" for axis in "xyz"[:dim]]
    return ["step", "t", "mass", *momentum, "kinetic_energy", "max_density", "active_cells", *STEP_TIMES,
            "mass_drift", "momentum_drift"]


def state_diagnostics(grid: Grid, state: State) -> dict:
    """Mass Σρh^d, momentum ΣEh^d, kinetic energy ½Σ|E|²/ρ h^d, max density, occupied cells."""
    vol = grid.cell_volume
    occupied = state.density > 0
    momentum = state.momentum.sum(axis=0) * vol
    energy = 0.5 * np.sum(np.sum(state.momentum[occupied] ** 2, axis=1) / state.density[occupied]) * vol
    row = {"t": state.t, "mass": state.density.sum() * vol, "kinetic_energy": energy,
           "max_density": state.density.max(initial=0.0), "active_cells": int(occupied.sum())}
    row.update({f"momentum_{axis}": momentum[k] for k, axis in enumerate("xyz"[: grid.dim])})
    return row


@dataclass
class Result:
    """What a run returns; arrays over output times have the grid's shape after the first axis."""

    grid: Grid
    times: np.ndarray
    density: np.ndarray  # (n_out, *shape)
    momentum: np.ndarray  # (n_out, *shape, d)
    pressure: np.ndarray  # (n_out, *shape), the impulse pressure of each output's last projection
    diagnostics: dict[str, np.ndarray]
    config: dict
    summary: dict
    output_dir: Path | None = None
    final_state: State | None = field(default=None, repr=False)


def run(config, output_dir=None, overrides=(), progress: bool | None = None) -> Result:
    """Run a configuration (a dict, or a path to a YAML file) and return its :class:`Result`.

    ``output_dir``: where to write config.yaml, diagnostics.csv, fields.nc and
    summary.json (nothing is written when None). ``overrides``: ``key.path=value``
    strings. ``progress``: show a progress bar (default: only on a terminal).
    """
    registry = get_registry()
    cfg: RunConfig = load_config(config, overrides, registry)
    grid = cfg.grid
    model = cfg.model_cls(grid, cfg.tau, cfg.model_settings, registry)
    columns = base_columns(grid.dim) + model.diagnostic_columns()
    resolved = dict(cfg.resolved)
    resolved["versions"] = {"schemelab": metadata.version("schemelab"), "numpy": np.__version__,
                            **model.versions()}
    writer = RunWriter(output_dir, grid, columns) if output_dir is not None else None
    if writer:
        writer.write_config(resolved)

    state = State(0.0, cfg.density.copy(), cfg.momentum.copy())
    first = state_diagnostics(grid, state)
    rows: list[dict] = []
    snapshots: list[State] = []

    def record(step: int, info: dict):
        row = {column: 0 for column in columns}
        row.update(state_diagnostics(grid, state), step=step, **info)
        row["mass_drift"] = abs(row["mass"] - first["mass"]) / first["mass"]
        row["momentum_drift"] = float(np.linalg.norm(
            [row[f"momentum_{a}"] - first[f"momentum_{a}"] for a in "xyz"[: grid.dim]]))
        rows.append(row)
        if writer:
            writer.write_row(row)

    def snapshot():
        snapshots.append(state.copy())
        if writer:
            writer.write_fields(state)

    started = time.perf_counter()
    status, error = "completed", None
    try:
        record(0, {})
        snapshot()
        bar = tqdm(total=cfg.n_steps, disable=(None if progress is None else not progress), unit="step",
                   desc=f"schemelab {cfg.resolved['model']}", leave=False)
        with bar:
            for n in range(1, cfg.n_steps + 1):
                ctx = StepContext(step=n, t=state.t, tau=cfg.tau)
                state, info = model.step(state, ctx)
                state.t = n * cfg.tau  # no accumulated round-off in t
                record(n, info)
                if n % cfg.output_stride == 0 or n == cfg.n_steps:
                    snapshot()
                bar.update()
                bar.set_postfix(t=f"{state.t:.4g}", max_rho=f"{state.density.max():.4f}", refresh=False)
    except StepError as exc:
        status, error = "failed", str(exc)
        raise
    finally:
        diagnostics = {key: np.array([row[key] for row in rows]) for key in columns}
        summary = {
            "status": status,
            "error": error,
            "wall_time": time.perf_counter() - started,
            "steps": len(rows) - 1,
            "final": {key: value for key, value in rows[-1].items()} if rows else {},
            "largest_mass_drift": float(diagnostics["mass_drift"].max(initial=0.0)),
            "largest_momentum_drift": float(diagnostics["momentum_drift"].max(initial=0.0)),
            "largest_max_density": float(diagnostics["max_density"].max(initial=0.0)),
        }
        if writer:
            writer.write_summary(summary)
            writer.close()

    def stack(name):
        return np.stack([grid.unflatten(getattr(s, name)) for s in snapshots])

    pressure = np.stack([grid.unflatten(s.pressure if s.pressure is not None else np.zeros(grid.size))
                         for s in snapshots])
    return Result(grid, np.array([s.t for s in snapshots]), stack("density"), stack("momentum"), pressure,
                  diagnostics, resolved, summary, Path(output_dir) if output_dir is not None else None, state)
