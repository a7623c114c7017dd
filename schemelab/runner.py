"""The time loop: builds the model, steps it, records diagnostics and writes outputs."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path

import numpy as np
import yaml
from tqdm import tqdm

from . import checkpoint
from .config import RunConfig, load_config
from .errors import ConfigError, StepError
from .grid import Grid, State
from .output import RunWriter, read_diagnostics, read_fields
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


RESUMABLE_SECTIONS = ("model", "domain", "initial")  # must match to continue a run from a checkpoint


def default_checkpoint_every(n_steps: int, output_stride: int) -> int:
    """At every output, and at least every 200 steps."""
    return max(1, min(output_stride, 200, n_steps))


def _check_resumable(directory: Path, resolved: dict, tau: float) -> None:
    if not (directory / "config.yaml").is_file():
        raise ConfigError(("--resume", f"no run to resume in {directory}; run without --resume to start afresh"))
    previous = yaml.safe_load((directory / "config.yaml").read_text())
    changed = [key for key in RESUMABLE_SECTIONS if previous.get(key) != resolved.get(key)]
    if previous["time"]["tau"] != tau:
        changed.append("time.tau")
    if changed:
        raise ConfigError([(key, f"differs from the run in {directory}; a run can only be resumed with the same "
                                 f"{', '.join(RESUMABLE_SECTIONS)} and time.tau") for key in changed])


def run(config, output_dir=None, overrides=(), progress: bool | None = None,
        checkpoint_every: int | None = None, resume: bool = False) -> Result:
    """Run a configuration (a dict, or a path to a YAML file) and return its :class:`Result`.

    ``output_dir``: where to write config.yaml, diagnostics.csv, fields.nc, summary.json and
    checkpoint.npz (nothing is written when None). ``overrides``: ``key.path=value`` strings.
    ``progress``: show a progress bar (default: only on a terminal). ``checkpoint_every``: steps
    between checkpoints (default: every output, at least every 200 steps). ``resume``: continue
    the run in ``output_dir`` from its last checkpoint; the scheme and t_end may have changed
    (to change a back-end after a failure, or to run further), not the grid, the initial data or τ.
    """
    registry = get_registry()
    cfg: RunConfig = load_config(config, overrides, registry)
    grid = cfg.grid
    model = cfg.model_cls(grid, cfg.tau, cfg.model_settings, registry)
    columns = base_columns(grid.dim) + model.diagnostic_columns()
    resolved = dict(cfg.resolved)
    resolved["versions"] = {"schemelab": metadata.version("schemelab"), "numpy": np.__version__,
                            **model.versions()}
    every = checkpoint_every or default_checkpoint_every(cfg.n_steps, cfg.output_stride)
    directory = Path(output_dir) if output_dir is not None else None
    if resume and directory is None:
        raise ConfigError(("--resume", "needs the output directory of the run to continue"))

    if resume:
        _check_resumable(directory, resolved, cfg.tau)
        start = checkpoint.load(directory)
        model.restore(start.model_state)
        writer = RunWriter.reopen(directory, grid, columns, start.step, start.n_outputs)
        state, first, first_step = start.state, start.first, start.step + 1
        rows = [row for row in read_diagnostics(directory) if row["step"] <= start.step]
        outputs = start.n_outputs
    else:
        model.start(resolved)
        writer = RunWriter(directory, grid, columns) if directory is not None else None
        state = State(0.0, cfg.density.copy(), cfg.momentum.copy())
        first, first_step, rows, outputs = state_diagnostics(grid, state), 1, [], 0
    snapshots: list[State] = []  # kept in memory only when nothing is written
    if writer:
        writer.write_config(resolved)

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
        nonlocal outputs
        outputs += 1
        if writer:
            writer.write_fields(state)
        else:
            snapshots.append(state.copy())

    def save_checkpoint(step: int):
        if writer:
            checkpoint.save(directory, checkpoint.Checkpoint(step, state, outputs, first, model.internal_state()))

    started = time.perf_counter()
    status, error, n = "completed", None, first_step - 1
    try:
        if not resume:
            record(0, {})
            snapshot()
            save_checkpoint(0)
        bar = tqdm(total=cfg.n_steps, initial=first_step - 1, disable=(None if progress is None else not progress),
                   unit="step", desc=f"schemelab {cfg.resolved['model']}", leave=False)
        with bar:
            for n in range(first_step, cfg.n_steps + 1):
                ctx = StepContext(step=n, t=state.t, tau=cfg.tau)
                state, info = model.step(state, ctx)
                state.t = n * cfg.tau  # no accumulated round-off in t
                record(n, info)
                if n % cfg.output_stride == 0 or n == cfg.n_steps:
                    snapshot()
                if n % every == 0 or n == cfg.n_steps:
                    save_checkpoint(n)
                bar.update()
                bar.set_postfix(t=f"{state.t:.4g}", max_rho=f"{state.density.max():.4f}", refresh=False)
    except StepError as exc:
        status, error = "failed", str(exc)
        if writer:
            last = checkpoint.load(directory).step
            exc.args = (f"{exc}; outputs up to step {last} are in {directory}: change the configuration and "
                        f"continue with --resume",)
            error = str(exc)
        raise
    except KeyboardInterrupt:
        status, error = "interrupted", f"interrupted at step {n}"
        raise
    finally:
        diagnostics = {key: np.array([row.get(key, 0) for row in rows]) for key in columns}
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

    if writer:
        snapshots = read_fields(directory, grid)

    def stack(name):
        return np.stack([grid.unflatten(getattr(s, name)) for s in snapshots])

    pressure = np.stack([grid.unflatten(s.pressure if s.pressure is not None else np.zeros(grid.size))
                         for s in snapshots])
    return Result(grid, np.array([s.t for s in snapshots]), stack("density"), stack("momentum"), pressure,
                  diagnostics, resolved, summary, directory, state)
