"""What the capture jobs share (``qp-benchmark``, ``projector-benchmark``): run a source configuration
with an observer, keep an even selection of what its steps saw, measure each item, write one CSV.

A capture job subclasses :class:`CaptureJob`, declares its keys as ``Options`` (a dataclass extending
:class:`CaptureOptions`, read by the options module: ``source``, ``set``, how many captured items at
most under its ``count_key``, and its own), ``output`` (the CSV's name) and implements
:meth:`CaptureJob.check`, :meth:`CaptureJob.capture` and :meth:`CaptureJob.measure`. Public: the metrics that read these CSVs use :func:`shifted_geometric_mean`.
"""

from __future__ import annotations

import csv
import io
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar

import numpy as np

from schemelab.errors import ConfigError, SchemelabError
from schemelab.job import Job
from schemelab.options import given, option, read_options, required
from schemelab.output import write_atomic

SHIFT = 1e-3  # seconds: the shift of qpbenchmark's shifted geometric mean of solve times


def run_observed(config, overrides, observer) -> None:
    """Run ``config`` with ``observer`` (a :class:`~schemelab.steps.Observer`), writing nothing,
    without progress bar or warnings."""
    import schemelab

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        schemelab.run(config, overrides=overrides, progress=False, observer=observer)


def evenly(items: list, count: int | None) -> list:
    """At most ``count`` of ``items``, evenly spread, the first and last included."""
    if not count or len(items) <= count:
        return items
    return [items[k] for k in np.linspace(0, len(items) - 1, count).round().astype(int)]


def shifted_geometric_mean(times, shift: float = SHIFT) -> float:
    times = np.asarray(times, dtype=float)
    return float(np.exp(np.mean(np.log(times + shift))) - shift)


def write_csv(path: Path, rows: list[dict]) -> None:
    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=list(rows[0]))
    writer.writeheader()
    writer.writerows(rows)
    write_atomic(path, text.getvalue())


@dataclass
class CaptureOptions:
    """The keys every capture job takes: the source run."""

    source: str = required("the run configuration whose steps are captured (a path relative to the study file)",
                           missing="missing (the path of a run configuration)")
    set: list[str] = option([], "overrides of the source run, key.path=value")


class CaptureJob(Job):
    """A benchmark job on what a source run's steps see (its ``Options``: :class:`CaptureOptions` and its
    own keys)."""

    Options: ClassVar[type] = CaptureOptions
    count_key: ClassVar[str]  # the option saying how many captured items at most
    output: ClassVar[str]  # the CSV written into the case's directory

    @classmethod
    def check(cls, config: dict, run) -> tuple[dict, list[tuple[str, str]]]:
        """The job's own keys (parsed) resolved against the source run ``run`` (a RunConfig), and problems."""
        return config, []

    @classmethod
    def capture(cls, source: dict, count: int) -> tuple[object, list]:
        """Run the resolved ``source``: ``(context for measure, the captured items, evenly thinned)``."""
        raise NotImplementedError

    @classmethod
    def measure(cls, context, captured: list, config: dict) -> list[dict]:
        """One CSV row per captured item."""
        raise NotImplementedError

    @classmethod
    def resolve(cls, config, base_dir):
        from schemelab.config import load_config

        options = given(read_options(cls.Options, config, "", noun="key"))
        source, overrides = options.pop("source"), options.pop("set")
        path = (base_dir / source).resolve()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            run = load_config(path, overrides)
        own, problems = cls.check(options, run)
        if problems:
            raise ConfigError(problems)
        return {"job": cls.name, "source": run.resolved, "source_path": str(path), "set": overrides, **own}

    @classmethod
    def execute(cls, config, directory):
        context, captured = cls.capture(config["source"], config[cls.count_key])
        if not captured:
            raise SchemelabError(f"the source run has nothing for {cls.name} to measure")
        write_csv(directory / cls.output, cls.measure(context, captured, config))
