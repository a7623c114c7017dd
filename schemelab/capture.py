"""Capturing what a run's steps see, for the benchmark jobs: run with an observer, keep an even selection."""

from __future__ import annotations

import warnings

import numpy as np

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
