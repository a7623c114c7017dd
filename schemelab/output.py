"""Run outputs in a directory: config.yaml, diagnostics.csv, fields.nc, summary.json, checkpoint.npz.

Nothing already written is lost when a run is interrupted:

- diagnostics.csv gets one row per step, each appended with a single write() call, so a killed
  process leaves whole rows only;
- fields.nc (netCDF classic, 64-bit offsets) is appended one output time at a time along its
  unlimited ``t`` dimension and synced. Each record's ``t`` is written last, so a record cut short
  by a crash has ``t`` = NaN (its fill value), and :meth:`RunWriter.reopen` drops it; the records
  before it are intact, since appending never rewrites them;
- config.yaml, summary.json and the checkpoint are written to a temporary name and renamed.
"""

from __future__ import annotations

import csv
import io
import json
import os
from pathlib import Path

import netCDF4
import numpy as np
import yaml

from .grid import Grid, State

AXIS_NAMES = ("x", "y", "z")
FIELDS = "fields.nc"
DIAGNOSTICS = "diagnostics.csv"


def write_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


def _create_fields(path: Path, grid: Grid) -> netCDF4.Dataset:
    ds = netCDF4.Dataset(path, "w", format="NETCDF3_64BIT_OFFSET")
    ds.createDimension("t", None)
    ds.createVariable("t", "f8", ("t",), fill_value=np.nan)
    axes = AXIS_NAMES[: grid.dim]
    for name, coords in zip(axes, grid.axes):
        ds.createDimension(name, coords.size)
        ds.createVariable(name, "f8", (name,))[:] = coords
    ds.createDimension("component", grid.dim)
    ds.createDimension("name_length", 1)
    component = ds.createVariable("component", "S1", ("component", "name_length"))
    component[:] = netCDF4.stringtochar(np.array(axes, dtype="S1"))
    component._Encoding = "utf-8"
    spatial = ("t",) + axes[::-1]  # density(t, y, x)
    ds.createVariable("density", "f8", spatial).long_name = "density rho"
    ds.createVariable("momentum", "f8", spatial + ("component",)).long_name = "momentum rho u"
    pressure = ds.createVariable("pressure", "f8", spatial)
    pressure.long_name = "impulse pressure pi of the last congestion projection (r = Id + grad pi)"
    pressure.units = "length^2"
    ds.h = grid.h
    return ds


def _to_file_layout(grid: Grid, values: np.ndarray) -> np.ndarray:
    """Flat (size, ...) field as (nz, ny, nx, ...)."""
    shaped = grid.unflatten(values)
    return np.transpose(shaped, tuple(range(grid.dim))[::-1] + tuple(range(grid.dim, shaped.ndim)))


def _from_file_layout(grid: Grid, values: np.ndarray) -> np.ndarray:
    """(nz, ny, nx, ...) as a flat (size, ...) field."""
    shaped = np.transpose(values, tuple(range(grid.dim))[::-1] + tuple(range(grid.dim, values.ndim)))
    return shaped.reshape((grid.size,) + values.shape[grid.dim:])


def read_fields(directory, grid: Grid) -> list[State]:
    """The complete output records of fields.nc, as states (a record cut short by a crash is skipped)."""
    with netCDF4.Dataset(Path(directory) / FIELDS) as ds:
        times = np.ma.filled(ds["t"][:], np.nan)
        states = []
        for k in np.flatnonzero(np.isfinite(times)):
            states.append(State(float(times[k]), _from_file_layout(grid, np.asarray(ds["density"][k])),
                                _from_file_layout(grid, np.asarray(ds["momentum"][k])),
                                _from_file_layout(grid, np.asarray(ds["pressure"][k]))))
    return states


def read_diagnostics(directory) -> list[dict]:
    """diagnostics.csv rows with numbers parsed (floats round-trip exactly through the CSV)."""
    def parse(value):
        try:
            return float(value)
        except ValueError:
            return value

    with open(Path(directory) / DIAGNOSTICS, newline="") as f:
        return [{key: parse(value) for key, value in row.items()} for row in csv.DictReader(f)]


class RunWriter:
    """Writes one run's outputs into ``directory`` as the run goes."""

    def __init__(self, directory, grid: Grid, columns: list[str], _fields=None, _append=False):
        self.directory = Path(directory)
        self.directory.mkdir(parents=True, exist_ok=True)
        self.grid = grid
        self.columns = columns
        flags = os.O_WRONLY | os.O_APPEND | os.O_CREAT | (0 if _append else os.O_TRUNC)
        self._csv_fd = os.open(self.directory / DIAGNOSTICS, flags, 0o644)
        if not _append:
            self._write_line(dict(zip(columns, columns)))
        self._fields = _fields if _fields is not None else _create_fields(self.directory / FIELDS, grid)

    def _write_line(self, row: dict) -> None:
        line = io.StringIO()
        csv.DictWriter(line, fieldnames=self.columns, extrasaction="ignore").writerow(row)
        os.write(self._csv_fd, line.getvalue().encode())

    @classmethod
    def reopen(cls, directory, grid: Grid, columns: list[str], last_step: int, n_outputs: int) -> RunWriter:
        """Continue the outputs of an interrupted run from a checkpoint taken after ``last_step``.

        Rows after ``last_step`` and output records beyond the first ``n_outputs`` were written after
        the checkpoint: they are dropped (both files are rewritten under a temporary name first).
        """
        directory = Path(directory)
        with open(directory / DIAGNOSTICS, newline="") as f:
            rows = [row for row in csv.DictReader(f)  # kept as written; a torn last line has missing fields
                    if None not in row.values() and int(row["step"]) <= last_step]
        tmp = directory / (DIAGNOSTICS + ".tmp")
        with open(tmp, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
            writer.writeheader()
            writer.writerows(rows)
        os.replace(tmp, directory / DIAGNOSTICS)
        states = read_fields(directory, grid)[:n_outputs]
        tmp = directory / (FIELDS + ".tmp")
        ds = _create_fields(tmp, grid)
        for state in states:
            _append(ds, grid, state)
        ds.close()
        os.replace(tmp, directory / FIELDS)
        return cls(directory, grid, columns, netCDF4.Dataset(directory / FIELDS, "a"), _append=True)

    def write_fields(self, state: State) -> None:
        _append(self._fields, self.grid, state)
        self._fields.sync()

    def write_row(self, row: dict) -> None:
        self._write_line(row)

    def write_config(self, config: dict) -> None:
        write_atomic(self.directory / "config.yaml", yaml.safe_dump(config, sort_keys=False))

    def write_summary(self, summary: dict) -> None:
        write_atomic(self.directory / "summary.json", json.dumps(summary, indent=2, default=float))

    def close(self) -> None:
        os.close(self._csv_fd)
        if self._fields.isopen():
            self._fields.close()


def _append(ds: netCDF4.Dataset, grid: Grid, state: State) -> None:
    k = ds.dimensions["t"].size
    ds["density"][k] = _to_file_layout(grid, state.density)
    ds["momentum"][k] = _to_file_layout(grid, state.momentum)
    pressure = state.pressure if state.pressure is not None else np.zeros(grid.size)
    ds["pressure"][k] = _to_file_layout(grid, pressure)
    ds["t"][k] = state.t  # last: a record without its time was cut short
