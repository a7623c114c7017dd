"""Run outputs in a directory: config.yaml, diagnostics.csv, fields.nc, summary.json.

diagnostics.csv gets one row per step, flushed as it is written; fields.nc is
appended one output time at a time (unlimited ``t`` dimension) and synced, so an
interrupted run keeps everything written before. config.yaml and summary.json
are written to a temporary name and renamed.
"""

from __future__ import annotations

import csv
import json
import os
from pathlib import Path

import netCDF4
import numpy as np
import yaml

from .grid import Grid, State

AXIS_NAMES = ("x", "y", "z")


def write_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


class RunWriter:
    """Writes one run's outputs into ``directory`` as the run goes."""

    def __init__(self, directory, grid: Grid, columns: list[str]):
        self.directory = Path(directory)
        self.directory.mkdir(parents=True, exist_ok=True)
        self.grid = grid
        self.columns = columns
        self._csv_file = open(self.directory / "diagnostics.csv", "w", newline="")
        self._csv = csv.DictWriter(self._csv_file, fieldnames=columns, extrasaction="ignore")
        self._csv.writeheader()
        self._fields = self._open_fields()

    def _open_fields(self) -> netCDF4.Dataset:
        grid = self.grid
        ds = netCDF4.Dataset(self.directory / "fields.nc", "w", format="NETCDF4")
        ds.createDimension("t", None)
        ds.createVariable("t", "f8", ("t",))
        axes = AXIS_NAMES[: grid.dim]
        for name, coords in zip(axes, grid.axes):
            ds.createDimension(name, coords.size)
            ds.createVariable(name, "f8", (name,))[:] = coords
        ds.createDimension("component", grid.dim)
        ds.createVariable("component", str, ("component",))[:] = np.array(axes, dtype=object)
        spatial = ("t",) + axes[::-1]  # density(t, y, x)
        ds.createVariable("density", "f8", spatial).long_name = "density rho"
        ds.createVariable("momentum", "f8", spatial + ("component",)).long_name = "momentum rho u"
        pressure = ds.createVariable("pressure", "f8", spatial)
        pressure.long_name = "impulse pressure pi of the last congestion projection (r = Id + grad pi)"
        pressure.units = "length^2"
        ds.h = grid.h
        return ds

    def _spatial(self, values: np.ndarray) -> np.ndarray:
        """Flat (size, ...) field as (nz, ny, nx, ...)."""
        shaped = self.grid.unflatten(values)
        axes = tuple(range(self.grid.dim))[::-1] + tuple(range(self.grid.dim, shaped.ndim))
        return np.transpose(shaped, axes)

    def write_fields(self, state: State) -> None:
        ds = self._fields
        k = ds.dimensions["t"].size
        ds["t"][k] = state.t
        ds["density"][k] = self._spatial(state.density)
        ds["momentum"][k] = self._spatial(state.momentum)
        pressure = state.pressure if state.pressure is not None else np.zeros(self.grid.size)
        ds["pressure"][k] = self._spatial(pressure)
        ds.sync()

    def write_row(self, row: dict) -> None:
        self._csv.writerow(row)
        self._csv_file.flush()

    def write_config(self, config: dict) -> None:
        write_atomic(self.directory / "config.yaml", yaml.safe_dump(config, sort_keys=False))

    def write_summary(self, summary: dict) -> None:
        write_atomic(self.directory / "summary.json", json.dumps(summary, indent=2, default=float))

    def close(self) -> None:
        self._csv_file.close()
        if self._fields.isopen():
            self._fields.close()
