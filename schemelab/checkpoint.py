"""Checkpoints: the whole state needed to continue a run, written atomically to DIR/checkpoint.npz."""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import ConfigError
from .grid import State

NAME = "checkpoint.npz"


@dataclass
class Checkpoint:
    step: int
    state: State
    n_outputs: int  # output records written when the checkpoint was taken
    first: dict  # the step-0 diagnostics the drifts are measured from
    model_state: dict = field(default_factory=dict)  # Model.internal_state(), saved as model_<key>


def save(directory, checkpoint: Checkpoint) -> None:
    path = Path(directory) / NAME
    tmp = path.with_name("checkpoint.tmp.npz")
    state = checkpoint.state
    first_keys = sorted(checkpoint.first)
    np.savez(tmp, step=checkpoint.step, t=state.t, density=state.density, momentum=state.momentum,
             pressure=state.pressure if state.pressure is not None else np.array([]),
             n_outputs=checkpoint.n_outputs, first_keys=np.array(first_keys),
             first_values=np.array([float(checkpoint.first[k]) for k in first_keys]),
             **{f"model_{key}": value for key, value in checkpoint.model_state.items()})
    os.replace(tmp, path)


def load(directory) -> Checkpoint:
    path = Path(directory) / NAME
    if not path.is_file():
        raise ConfigError(("--resume", f"no checkpoint in {directory}; run without --resume to start afresh"))
    with np.load(path) as data:
        pressure = data["pressure"] if data["pressure"].size else None
        state = State(float(data["t"]), data["density"].copy(), data["momentum"].copy(),
                      None if pressure is None else pressure.copy())
        first = dict(zip(data["first_keys"].tolist(), data["first_values"].tolist()))
        model_state = {key[6:]: data[key].copy() for key in data.files if key.startswith("model_")}
        return Checkpoint(int(data["step"]), state, int(data["n_outputs"]), first, model_state)
