"""Resuming a run: what may differ from the interrupted run, and the checkpoint to continue from.

The outputs written before the checkpoint are verified by :meth:`schemelab.output.RunWriter.reopen`.
"""

from __future__ import annotations

from pathlib import Path

from . import checkpoint
from .errors import ConfigError
from .output import DamagedOutput
from .yamlio import read_yaml_file

RESUMABLE_SECTIONS = ("model", "domain", "initial")  # must match to continue a run from a checkpoint


def _at(config: dict, dotted: str):
    for part in dotted.split("."):
        config = config.get(part) if isinstance(config, dict) else None
    return config


def check_resumable(directory: Path, resolved: dict, tau: float, fixed=()) -> None:
    if not (directory / "config.yaml").is_file():
        raise ConfigError(("--resume", f"the run in {directory} has no config.yaml: it cannot be continued; start it "
                                       "afresh with --overwrite"))
    previous = read_yaml_file(directory / "config.yaml", "the run's config.yaml")
    if not isinstance(previous, dict) or not isinstance(previous.get("time"), dict):
        raise ConfigError(("--resume", f"{directory / 'config.yaml'} is not a run configuration; start afresh "
                                       "with --overwrite"))
    changed = [key for key in (*RESUMABLE_SECTIONS, *fixed) if _at(previous, key) != _at(resolved, key)]
    if previous["time"].get("tau") != tau:
        changed.append("time.tau")
    if changed:
        raise ConfigError([(key, f"differs from the run in {directory}; a run can only be resumed with the same "
                                 f"{', '.join((*RESUMABLE_SECTIONS, *fixed))} and time.tau") for key in changed])



def resume_from(directory: Path, resolved: dict, cfg, grid, run_id: str | None = None) -> checkpoint.Checkpoint:
    """The checkpoint of the run in ``directory``, after checking that ``resolved`` may continue it
    (same model, grid, initial data and τ; a t_end not before the checkpoint) and that the checkpoint
    is this run's (``run_id``, the manifest's identity)."""
    check_resumable(directory, resolved, cfg.tau, cfg.model_cls.resume_keys)
    start = checkpoint.load(directory, grid)
    if run_id is not None and start.run_id != run_id:
        other = start.run_id or "no run identity"
        raise DamagedOutput(f"{directory / checkpoint.NAME} was written by another run ({other}, this run is "
                            f"{run_id}); it cannot be continued from: start the run afresh with --overwrite")
    if start.step > cfg.n_steps:
        raise ConfigError(("time.t_end", f"got {cfg.t_end:g}, before the run's time t = {start.state.t:g} "
                                         f"(step {start.step}); resume with a later t_end, or start afresh "
                                         "with --overwrite"))
    return start
