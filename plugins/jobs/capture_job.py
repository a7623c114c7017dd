"""What the capture jobs share (``qp-benchmark``, ``projector-benchmark``): run a source configuration
with an observer, keep an even selection of what its steps saw, measure each item, write one CSV.

A capture job subclasses :class:`CaptureJob`, sets the keys it accepts beyond ``source`` and ``set``
(``options``: key -> default), ``count_key``/``count_default`` (how many captured items at most),
``output`` (the CSV's name) and implements :meth:`CaptureJob.check`, :meth:`CaptureJob.capture` and
:meth:`CaptureJob.measure`. Public: the metrics that read these CSVs use :func:`shifted_geometric_mean`.
"""

from __future__ import annotations

import csv
import io
import warnings
from pathlib import Path
from typing import ClassVar

import numpy as np

from schemelab.errors import ConfigError, SchemelabError
from schemelab.job import Job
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


class CaptureJob(Job):
    """A benchmark job on what a source run's steps see (keys ``source``, ``set``, ``count_key`` and
    ``options``)."""

    options: ClassVar[dict[str, object]] = {}  # key -> its default (None: none, the job resolves it)
    count_key: ClassVar[str]
    count_default: ClassVar[int]
    output: ClassVar[str]  # the CSV written into the case's directory

    @classmethod
    def check(cls, config: dict, run) -> tuple[dict, list[tuple[str, str]]]:
        """The job's own keys resolved against the source run ``run`` (a RunConfig), and problems."""
        return {}, []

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

        keys = ("source", "set", cls.count_key, *cls.options)
        problems = [(key, f"unknown key of a {cls.name} job; accepted: {', '.join(keys)}")
                    for key in config if key not in keys]
        source = config.get("source")
        if not isinstance(source, str):
            problems.append(("source", f"expected the path of a run configuration, got {source!r}"))
        overrides = config.get("set", [])
        if not isinstance(overrides, list) or not all(isinstance(o, str) for o in overrides):
            problems.append(("set", f"expected a list of key.path=value strings, got {overrides!r}"))
        count = config.get(cls.count_key, cls.count_default)
        if not isinstance(count, int) or isinstance(count, bool) or count < 1:
            problems.append((cls.count_key, f"expected a positive integer, got {count!r}"))
        if any(key in ("source", "set") for key, _ in problems):
            raise ConfigError(problems)
        path = (base_dir / source).resolve()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            run = load_config(path, overrides)
        own, more = cls.check({key: config.get(key, default) for key, default in cls.options.items()}, run)
        if problems or more:
            raise ConfigError(problems + more)  # every problem of the job's own keys at once
        return {"job": cls.name, "source": run.resolved, "source_path": str(path), "set": overrides, **own,
                cls.count_key: count}

    @classmethod
    def execute(cls, config, directory):
        context, captured = cls.capture(config["source"], config[cls.count_key])
        if not captured:
            raise SchemelabError(f"the source run has nothing for {cls.name} to measure")
        write_csv(directory / cls.output, cls.measure(context, captured, config))
