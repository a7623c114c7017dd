"""Checkpoints: the whole state needed to continue a run, written atomically to DIR/checkpoint.npz."""

from __future__ import annotations

import os
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import rundir
from .errors import ConfigError
from .grid import Grid, State
from .output import DamagedOutput

NAME = "checkpoint.npz"


@dataclass
class Checkpoint:
    step: int
    state: State
    n_outputs: int  # output records written when the checkpoint was taken
    first: dict  # the step-0 diagnostics the drifts are measured from
    model_state: dict = field(default_factory=dict)  # Model.internal_state(), saved as model_<key>
    run_id: str | None = None  # the run's identity (schemelab.rundir); None in one written before runs had identities
    rows_crc: int | None = None  # the CRC-32 of diagnostics.csv's rows 0..step (output.rows_digest)
    wall_time: float = 0.0  # seconds of computing that produced the state, over every part of the run


def save(directory, checkpoint: Checkpoint) -> None:
    path = rundir.target(Path(directory) / NAME)
    tmp = path.with_name(rundir.temporary_name(NAME))
    state = checkpoint.state
    first_keys = sorted(checkpoint.first)
    identity = {} if checkpoint.run_id is None else {"run_id": np.array(checkpoint.run_id)}
    digest = {} if checkpoint.rows_crc is None else {"rows_crc": np.array(checkpoint.rows_crc, dtype=np.int64)}
    with rundir.open_new(tmp, "wb") as file:
        np.savez(file, step=checkpoint.step, t=state.t, density=state.density, momentum=state.momentum,
                 pressure=state.pressure if state.pressure is not None else np.array([]),
                 n_outputs=checkpoint.n_outputs, first_keys=np.array(first_keys),
                 first_values=np.array([float(checkpoint.first[k]) for k in first_keys]),
                 wall_time=checkpoint.wall_time, **identity, **digest,
                 **{f"model_{key}": value for key, value in checkpoint.model_state.items()})
    os.replace(tmp, path)


def load(directory, grid: Grid | None = None) -> Checkpoint:
    """The checkpoint of the run in ``directory``, checked to be whole (and to fit ``grid``).

    A truncated or corrupt file is a :class:`~schemelab.output.DamagedOutput` naming it: np.load of
    a cut zip archive fails on its directory or on a member's CRC, and a missing key or a field of
    the wrong shape is reported the same way.
    """
    path = Path(directory) / NAME
    if not path.is_file():
        raise ConfigError(("--resume", f"the run in {directory} has no checkpoint ({NAME}) to continue from; "
                                       "start it afresh with --overwrite"))
    try:
        with open(path, "rb") as file, np.load(file) as data:
            pressure = data["pressure"] if data["pressure"].size else None
            state = State(float(data["t"]), data["density"].copy(), data["momentum"].copy(),
                          None if pressure is None else pressure.copy())
            first = dict(zip(data["first_keys"].tolist(), data["first_values"].tolist()))
            model_state = {key[6:]: data[key].copy() for key in data.files if key.startswith("model_")}
            loaded = Checkpoint(int(data["step"]), state, int(data["n_outputs"]), first, model_state,
                                str(data["run_id"]) if "run_id" in data.files else None,
                                int(data["rows_crc"]) if "rows_crc" in data.files else None,
                                float(data["wall_time"]) if "wall_time" in data.files else 0.0)
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile) as exc:
        raise DamagedOutput(f"{path} is damaged ({type(exc).__name__}: {exc}); it cannot be continued from: "
                            "start the run afresh with --overwrite") from None
    if grid is not None and (state.density.shape != (grid.size,) or state.momentum.shape != (grid.size, grid.dim)):
        raise DamagedOutput(f"{path} holds fields of {state.density.size} cells where the grid has {grid.size}; "
                            "start the run afresh with --overwrite")
    return loaded
