"""The time loop: builds the model, steps it, records diagnostics and writes outputs."""

from __future__ import annotations

import contextlib
import functools
import json
import logging
import signal
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import checkpoint, rundir, vectors
from .config import RunConfig, load_config
from .errors import ConfigError, StepError
from .grid import Grid, State
from .output import RunWriter, read_diagnostics, read_fields, write_atomic
from .provenance import package_versions, provenance
from .registry import get_registry
from .resume import resume_from
from .steps import StepContext

log = logging.getLogger(__name__)


def columns_of(dim: int, model) -> list[str]:
    """diagnostics.csv's columns: the state's, the model's timings, the drifts, the model's own."""
    momentum = [f"momentum_{axis}" for axis in "xyz"[:dim]]
    return (["step", "t", "mass", *momentum, "kinetic_energy", "max_density", "active_cells",
             *model.timing_columns(), "mass_drift", "momentum_drift", *model.diagnostic_columns()])


def state_diagnostics(grid: Grid, state: State) -> dict:
    """Mass Σρh^d, momentum ΣEh^d, kinetic energy ½Σ|E|²/ρ h^d, max density, occupied cells."""
    vol = grid.cell_volume
    occupied = np.flatnonzero(state.density > 0)
    momentum = vectors.sums(state.momentum) * vol
    energy = 0.5 * np.sum(vectors.squared_norms(vectors.rows(state.momentum, occupied)) / state.density[occupied]) * vol
    row = {"t": state.t, "mass": state.density.sum() * vol, "kinetic_energy": energy,
           "max_density": state.density.max(initial=0.0), "active_cells": occupied.size}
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
    outputs: dict[str, np.ndarray] = field(default_factory=dict, repr=False)  # the model's own, (n_out, ...)
    output_dims: dict[str, tuple[str, ...]] = field(default_factory=dict, repr=False)  # their dimensions after t

    @functools.cached_property
    def dataset(self):
        """The outputs as an xarray Dataset (:func:`schemelab.dataset.run_dataset`): density, momentum,
        pressure and the model's own outputs with named dimensions; ``density``, ``momentum``,
        ``pressure`` and ``outputs`` are the very arrays it holds."""
        from .dataset import run_dataset

        return run_dataset(self.grid, self.times, self.density, self.momentum, self.pressure, self.outputs,
                           self.output_dims, attrs={"status": str(self.summary.get("status"))})

    def __getattr__(self, name: str):
        """A model's own output by name (``result.positions`` of a particle model)."""
        outputs = self.__dict__.get("outputs", {})
        if name in outputs:
            return outputs[name]
        raise AttributeError(f"{type(self).__name__} has no attribute {name!r}"
                             + (f"; the model's outputs are {', '.join(outputs)}" if outputs else ""))

    def __repr__(self) -> str:
        return (f"Result(status={self.summary.get('status')!r}, steps={self.summary.get('steps')}, "
                f"grid={self.grid.shape}, times={self.times.shape}, density={self.density.shape}, "
                f"momentum={self.momentum.shape}, output_dir={str(self.output_dir) if self.output_dir else None!r})")


class Terminated(KeyboardInterrupt):
    """SIGTERM, handled as Ctrl-C: the run stops as ``interrupted`` with its outputs flushed."""


class TerminationRequest:
    """Set by the signal handlers of :func:`sigterm_as_interrupt`; :meth:`check` raises at a safe point."""

    def __init__(self):
        self.signal: int | None = None

    def check(self) -> None:
        if self.signal == signal.SIGTERM:
            raise Terminated(f"terminated by signal {self.signal}")
        if self.signal is not None:
            raise KeyboardInterrupt


def one_blas_thread():
    """The block's BLAS calls on one thread (numpy's and scipy's OpenBLAS, loaded first).

    OpenBLAS splits a long dot product between its threads, and the partial sums' order changes the
    round-off: the granular model of paper-example2-micro (2 × 5220 discs; the interior-point
    method's dot products over 20 000 unknowns) gave velocities 9e-8 apart at t = 0.5 on one and two
    threads, and its grains' kinetic energy at t = 1.02 5617.3 against 5613.4, so a study's numbers
    depended on ``--jobs`` (its workers get the cores divided by the jobs) and on the machine. The
    steps call BLAS on vectors only, where a second thread gains nothing (Example 2 at h = 0.3 and
    0.15: the same times within this machine's spread): one thread, the same run everywhere."""
    import scipy.linalg  # noqa: F401 (loads scipy's OpenBLAS, which a limit set before it would miss)
    from threadpoolctl import threadpool_limits

    return threadpool_limits(limits=1, user_api="blas")


_active: TerminationRequest | None = None  # the request of the outermost block in this process
signalled: int | None = None  # the first signal any block of this process received


@contextlib.contextmanager
def sigterm_as_interrupt():
    """Within the block, SIGTERM raises :class:`Terminated` and Ctrl-C (SIGINT) KeyboardInterrupt (in
    the main thread only, where Python delivers signals); the previous handlers are restored afterwards.

    An exception raised by a signal handler is lost when it lands in a finaliser (``__del__``, a
    weakref callback: "Exception ignored in ...": seen once in 4 SIGTERMs and once in a few Ctrl-Cs of a
    study under load, which then ran to the end), so the handlers also record the request, and the
    time loop and the study loop check it after every step and case (:meth:`TerminationRequest.check`).
    SIGINT is taken over only from Python's default handler. Nested blocks (a study's runs) share
    the outer block's request, so a signal lost inside a run still stops the study. A signal repeated
    after the first is recorded only: it would otherwise cut short the writing of the run's records
    (a killed study's workers received SIGTERM twice, the second during summary.json).
    """
    global _active
    if _active is not None:
        yield _active
        return
    request = TerminationRequest()
    if threading.current_thread() is not threading.main_thread():
        yield request
        return

    def handler(signum, frame):
        global signalled
        if request.signal is not None:  # already stopping: a repeated signal must not cut the records short
            return
        request.signal = signalled = signum
        request.check()

    previous = {signal.SIGTERM: signal.signal(signal.SIGTERM, handler)}
    if signal.getsignal(signal.SIGINT) is signal.default_int_handler:
        previous[signal.SIGINT] = signal.signal(signal.SIGINT, handler)
    _active = request
    try:
        yield request
    finally:
        _active = None
        for signum, old in previous.items():
            signal.signal(signum, old)


def default_checkpoint_every(n_steps: int, output_stride: int) -> int:
    """At every output, and at least every 200 steps."""
    return max(1, min(output_stride, 200, n_steps))


def _fields_bytes(cfg: RunConfig) -> float:
    """Size of fields.nc at the end of the run: density, momentum, pressure and time per output."""
    outputs = cfg.n_steps // cfg.output_stride + 2
    return outputs * cfg.grid.size * (cfg.grid.dim + 2) * 8.0


def run(config, output_dir=None, overrides=(), progress: bool | None = None,
        checkpoint_every: int | None = None, resume: bool = False, overwrite: bool = False,
        command_line: list[str] | None = None, observer=None) -> Result:
    """Run a configuration (a dict, or a path to a YAML file) and return its :class:`Result`.

    Parameters
    ----------
    config : dict or path
        The run configuration (see the README's configuration reference).
    output_dir : path, optional
        Where to write config.yaml, diagnostics.csv, fields.nc, summary.json and checkpoint.npz
        (nothing is written when None). A directory that already holds a run is refused unless
        ``overwrite`` or ``resume``; a directory in use by another run is refused.
    overrides : sequence of str
        ``key.path=value`` strings, values read as YAML.
    progress : bool, optional
        Show a progress bar (default: only on a terminal).
    checkpoint_every : int, optional
        Steps between checkpoints (default: every output, at least every 200 steps).
    resume : bool
        Continue the run in ``output_dir`` from its last checkpoint, after verifying it and the
        outputs written before it; the scheme and t_end may have changed (to change a back-end after
        a failure, or to run further), not the grid, the initial data or τ.
    overwrite : bool
        Remove the run already in ``output_dir`` (its pictures included) and start afresh.
    command_line : list of str, optional
        Recorded in config.yaml (default: ``sys.argv``).
    observer : schemelab.steps.Observer, optional
        Told of the problems the steps pose (each over-congested ρ̃, each QP and LP), e.g. to capture
        them for a benchmark; it is put in every step's :class:`~schemelab.steps.StepContext`.

    Returns
    -------
    Result
        Fields at the output times, per-step diagnostics, the resolved configuration and the summary.
        Whatever ends the run early (a step error, any other exception, Ctrl-C or SIGTERM) is recorded
        in summary.json (``failed`` with the error, or ``interrupted``) and raised again.
    """
    registry = get_registry()
    if checkpoint_every is not None and (isinstance(checkpoint_every, bool) or not isinstance(checkpoint_every, int)
                                         or checkpoint_every < 1):
        raise ConfigError(("--checkpoint-every", f"got {checkpoint_every!r}; expected a positive whole number of steps"))
    if output_dir is not None:
        output_dir = rundir.output_directory(output_dir)
    cfg: RunConfig = load_config(config, overrides, registry)
    if resume and output_dir is None:
        raise ConfigError(("--resume", "needs the output directory of the run to continue"))
    if resume and overwrite:
        raise ConfigError(("--overwrite", "and --resume exclude each other: continue the run or replace it"))
    model = cfg.model_cls(cfg.grid, cfg.tau, cfg.model_settings, registry)
    model.restitution = cfg.restitution
    resolved = dict(cfg.resolved)
    resolved["versions"] = {**package_versions(), **model.versions()}
    resolved["provenance"] = provenance(overrides, command_line)
    if output_dir is None:
        return _Controller(cfg, model, resolved, None, checkpoint_every, observer).run(progress, resume=False)
    directory = Path(output_dir)
    with rundir.claim(directory, "resume" if resume else "overwrite" if overwrite else "new") as lock:
        if not resume:
            rundir.check_room(directory, _fields_bytes(cfg), "fields.nc")
        return _Controller(cfg, model, resolved, directory, checkpoint_every, observer,
                           lock.run_id).run(progress, resume)


class _Controller:
    """The time loop of one run: steps the model, records each step, writes outputs and checkpoints."""

    def __init__(self, cfg: RunConfig, model, resolved: dict, directory: Path | None, checkpoint_every,
                 observer=None, run_id: str | None = None):
        self.cfg, self.model, self.resolved, self.directory = cfg, model, resolved, directory
        self.observer, self.run_id = observer, run_id
        self.earlier_wall_time = 0.0  # computing time of the parts before a resume, from the checkpoint
        self.resumed_at: int | None = None
        self.resuming = False
        self.grid = cfg.grid
        self.columns = columns_of(self.grid.dim, model)
        self.every = checkpoint_every or default_checkpoint_every(cfg.n_steps, cfg.output_stride)
        self.writer: RunWriter | None = None
        self.rows: list[dict] = []
        self.snapshots: list[State] = []  # kept in memory only when nothing is written
        self.outputs = 0

    def _attributes(self) -> dict:
        from .yamlio import dump_yaml

        return {"source": f"schemelab {self.resolved['versions']['schemelab']}",
                "schemelab_version": self.resolved["versions"]["schemelab"],
                "schemelab_config": dump_yaml({k: v for k, v in self.resolved.items() if k != "versions"})}

    def _start(self, resume: bool) -> int:
        """Set up the state, the writer and the rows; returns the first step to compute."""
        cfg, directory = self.cfg, self.directory
        if resume:
            start = resume_from(directory, self.resolved, cfg, self.grid, self.run_id)
            self.model.restore(start.model_state)
            self.writer = RunWriter.reopen(directory, self.grid, self.columns, start.step, start.n_outputs,
                                           self._attributes(), self.model.output_variables(), self.run_id,
                                           start.rows_crc)
            self.earlier_wall_time, self.resumed_at = start.wall_time, start.step
            self.state, self.first, self.outputs = start.state, start.first, start.n_outputs
            self.rows = [row for row in read_diagnostics(directory) if row["step"] <= start.step]
            log.info("resuming %s from step %d (t = %g)", directory, start.step, start.state.t)
            self.writer.write_config(self.resolved)
            return start.step + 1
        self.model.start(self.resolved)
        own = self.model.initial_fields()
        density, momentum = (cfg.density, cfg.momentum) if own is None else own
        self.state = State(0.0, density.copy(), momentum.copy())
        self.first = state_diagnostics(self.grid, self.state)
        if directory is not None:
            self.writer = RunWriter(directory, self.grid, self.columns, self._attributes(),
                                    self.model.output_variables(), self.run_id)
            self.writer.write_config(self.resolved)
        self.record(0, self.model.initial_diagnostics())
        self.snapshot()
        self.save_checkpoint(0)
        return 1

    def record(self, step: int, info: dict) -> None:
        row = {column: 0 for column in self.columns}
        row.update(state_diagnostics(self.grid, self.state), step=step, **info)
        row["mass_drift"] = abs(row["mass"] - self.first["mass"]) / self.first["mass"]
        row["momentum_drift"] = float(np.linalg.norm(
            [row[f"momentum_{a}"] - self.first[f"momentum_{a}"] for a in "xyz"[: self.grid.dim]]))
        self.rows.append(row)
        if self.writer:
            self.writer.write_row(row)

    def snapshot(self) -> None:
        self.state.extra = self.model.outputs(self.state)
        self.outputs += 1
        if self.writer:
            self.writer.write_fields(self.state)
        else:
            self.snapshots.append(self.state.copy())

    def save_checkpoint(self, step: int) -> None:
        if self.writer:
            wall_time = self.earlier_wall_time + time.perf_counter() - self.started
            checkpoint.save(self.directory, checkpoint.Checkpoint(step, self.state, self.outputs, self.first,
                                                                  self.model.internal_state(), self.run_id,
                                                                  self.writer.rows_crc, wall_time))

    def run(self, progress, resume: bool) -> Result:
        cfg = self.cfg
        self.resuming = resume
        self.started = started = time.perf_counter()
        status, error, n = "completed", None, 0
        termination = None
        try:
            with sigterm_as_interrupt() as termination, one_blas_thread():
                first_step = self._start(resume)
                n = first_step - 1
                bar = _progress_bar(cfg, first_step, progress)
                with bar:
                    for n in range(first_step, cfg.n_steps + 1):
                        ctx = StepContext(step=n, t=self.state.t, tau=cfg.tau, observer=self.observer,
                                          pressure=self.state.pressure)
                        state, info = self.model.step(self.state, ctx)
                        state.t = n * cfg.tau  # no accumulated round-off in t
                        self.state = state
                        self.record(n, info)
                        if n % cfg.output_stride == 0 or n == cfg.n_steps:
                            self.snapshot()
                        if n % self.every == 0 or n == cfg.n_steps:
                            self.save_checkpoint(n)
                        bar.update()
                        bar.set_postfix(t=f"{state.t:.4g}", max_rho=f"{state.density.max():.4f}", refresh=False)
                        termination.check()
        except KeyboardInterrupt as exc:
            status, error = "interrupted", f"interrupted at step {n}" + (f" ({exc})" if str(exc) else "")
            raise
        except StepError as exc:
            status, error = "failed", str(exc)
            if self.writer and (self.directory / checkpoint.NAME).is_file():
                last = checkpoint.load(self.directory, self.grid).step
                exc.args = (f"{exc}; outputs up to step {last} are in {self.directory}: change the configuration "
                            f"and continue with --resume",)
                error = str(exc)
            raise
        except BaseException as exc:  # any other failure, a plugin's bug or a MemoryError included
            if termination is not None and termination.signal is not None:
                # a signal that landed in compiled code (numba) surfaces as SystemError: an interruption
                status, error = "interrupted", f"interrupted at step {n} (signal {termination.signal})"
                termination.check()
            status, error = "failed", f"{type(exc).__name__} at step {n}: {exc}"
            raise
        finally:
            summary = self._finish(status, error, time.perf_counter() - started)
        return self._result(summary)

    def _finish(self, status: str, error: str | None, part: float) -> dict:
        """summary.json: ``wall_time`` is the computing time of the whole run (every part of it, up to
        the checkpoint each resume continued from), ``wall_time_this_part`` this process's."""
        diagnostics = {key: np.array([row.get(key, 0) for row in self.rows]) for key in self.columns}
        self.diagnostics = diagnostics
        summary = {
            "status": status,
            "error": error,
            "wall_time": self.earlier_wall_time + part,
            "wall_time_this_part": part,
            "resumed_from_step": self.resumed_at,
            "steps": max(len(self.rows) - 1, 0),
            "final": dict(self.rows[-1]) if self.rows else {},
            "largest_mass_drift": float(diagnostics["mass_drift"].max(initial=0.0)),
            "largest_momentum_drift": float(diagnostics["momentum_drift"].max(initial=0.0)),
            "largest_max_density": float(diagnostics["max_density"].max(initial=0.0)),
        }
        if self.writer:
            self.writer.write_summary(summary)
            self.writer.close()
        elif self.directory is not None and not self.resuming:  # stopped while its files were being created
            write_atomic(self.directory / "summary.json", json.dumps(summary, indent=2, default=float))
        # (a resume that failed its checks writes none: the interrupted run's summary stays)
        return summary

    def _result(self, summary: dict) -> Result:
        grid = self.grid
        snapshots = read_fields(self.directory, grid) if self.writer else self.snapshots

        def stack(name):
            return np.stack([grid.unflatten(getattr(s, name)) for s in snapshots])

        pressure = np.stack([grid.unflatten(s.pressure if s.pressure is not None else np.zeros(grid.size))
                             for s in snapshots])
        declared = self.model.output_variables()
        own = {name: np.stack([s.extra[name] for s in snapshots]) for name in declared}
        return Result(grid, np.array([s.t for s in snapshots]), stack("density"), stack("momentum"), pressure,
                      self.diagnostics, self.resolved, summary, self.directory, self.state, own,
                      {name: tuple(dim for dim, _ in dims) for name, dims in declared.items()})


def _progress_bar(cfg: RunConfig, first_step: int, progress):
    from tqdm import tqdm

    return tqdm(total=cfg.n_steps, initial=first_step - 1, disable=(None if progress is None else not progress),
                unit="step", desc=f"schemelab {cfg.resolved['model']}", leave=False)
