"""What study metrics read: a finished case's outputs (:class:`CaseOutputs`), and helpers metrics share.

The metric interface itself is :class:`schemelab.metric.Metric` (re-exported here).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np
import yaml

from .grid import Grid
from .metric import Metric, MetricError
from .output import output_dimensions, read_diagnostics, read_fields, read_table

__all__ = ["CaseOutputs", "Metric", "MetricError", "series_summary", "time_label"]


@dataclass
class CaseOutputs:
    """What a finished case left in its directory, loaded on first use."""

    directory: Path
    parameters: dict = field(default_factory=dict)

    @cached_property
    def config(self) -> dict:
        return yaml.safe_load((self.directory / "config.yaml").read_text())

    @cached_property
    def model(self) -> type:
        """The run's model class (from the registry, as config.yaml names it)."""
        from .registry import get_registry

        return get_registry().model_of(self.config)

    @cached_property
    def summary(self) -> dict:
        return json.loads((self.directory / "summary.json").read_text())

    @cached_property
    def grid(self) -> Grid:
        domain = self.config["domain"]
        return Grid(domain["lower"], domain["upper"], domain["h"])

    @cached_property
    def diagnostics(self) -> dict[str, np.ndarray]:
        rows = read_diagnostics(self.directory)
        return {key: np.array([row[key] for row in rows]) for key in rows[0]}

    @cached_property
    def dataset(self):
        """The case's outputs as an xarray Dataset (:func:`schemelab.dataset.run_dataset`), read from
        fields.nc with every record's checksum verified; :attr:`fields`, :attr:`pressure` and
        :attr:`outputs` are views of its arrays."""
        from .dataset import run_dataset

        grid, states = self.grid, read_fields(self.directory, self.grid)

        def stack(name):
            return np.stack([grid.unflatten(getattr(s, name)) for s in states])

        outputs = {name: np.stack([s.extra[name] for s in states]) for name in states[0].extra}
        return run_dataset(grid, [s.t for s in states], stack("density"), stack("momentum"), stack("pressure"),
                           outputs, output_dimensions(self.directory))

    @cached_property
    def fields(self):
        """``(times, density (n, size), momentum (n, size, d))`` at the output times, flat per cell."""
        ds, n, size = self.dataset, self.dataset.sizes["t"], self.grid.size
        return (ds["t"].values, ds["density"].values.reshape(n, size),
                ds["momentum"].values.reshape(n, size, self.grid.dim))

    @cached_property
    def pressure(self) -> np.ndarray:
        """The impulse pressure π of each output's last projection, (n, size)."""
        return self.dataset["pressure"].values.reshape(self.dataset.sizes["t"], self.grid.size)

    @cached_property
    def outputs(self) -> dict[str, np.ndarray]:
        """The model's own outputs (a granular run's positions, velocities, group), (n, ...)."""
        return {name: self.dataset[name].values for name in self.dataset.data_vars
                if name not in ("density", "momentum", "pressure")}

    def diagnostic_at(self, column: str, times) -> np.ndarray:
        """A diagnostics.csv column at the given times (rows are every step; each time must have one)."""
        times = np.atleast_1d(np.asarray(times, dtype=float))
        t = np.asarray(self.diagnostics["t"], dtype=float)
        k = np.clip(np.searchsorted(t, times - 1e-9 * np.maximum(1.0, np.abs(times))), 0, t.size - 1)
        if np.any(np.abs(t[k] - times) > 1e-9 * np.maximum(1.0, np.abs(times))):
            raise MetricError(f"diagnostics.csv has no row at some output times (column {column})")
        return np.asarray(self.diagnostics[column], dtype=float)[k]

    def table(self, name: str, job: str) -> list[dict]:
        """The rows of a benchmark job's CSV output (problems.csv, projections.csv) as strings."""
        path = self.directory / name
        if not path.is_file():
            raise MetricError(f"this metric needs a case of job {job} ({name})")
        return read_table(path)

    def output_index(self, t: float) -> int:
        """The index of output time t (a negative t: the last output); t must be an output time."""
        times = self.fields[0]
        if t < 0:
            return len(times) - 1
        k = int(np.argmin(np.abs(times - t)))
        if abs(times[k] - t) > 1e-9 * max(1.0, abs(t)):
            raise MetricError(f"t = {t:g} is not an output time of {self.directory.name} (outputs: "
                              f"{', '.join(f'{s:g}' for s in times[:8])}{' ...' if len(times) > 8 else ''})")
        return k

    def at(self, t: float):
        """``(density, momentum)`` at the output time closest to t (which must be an output time)."""
        _, density, momentum = self.fields
        k = self.output_index(t)
        return density[k], momentum[k]


def time_label(t: float) -> str:
    return f"{t:g}"


def series_summary(case: CaseOutputs, name: str, series: np.ndarray, threshold: float,
                   times: list[float]) -> dict[str, float]:
    """A quantity over the outputs: ``max``, ``final``, ``first_t`` (the first output where it exceeds
    ``threshold``, -1: none) and ``<name>@t`` at each requested output time (negative: the last)."""
    output_times = case.fields[0]
    above = np.flatnonzero(series > threshold)
    values = {"max": float(series.max()), "final": float(series[-1]),
              "first_t": float(output_times[above[0]]) if above.size else -1.0}
    for t in times:
        k = case.output_index(t)
        values[f"{name}@{time_label(float(output_times[k]))}"] = float(series[k])
    return values
