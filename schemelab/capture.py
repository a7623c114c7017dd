"""Capturing what a run's steps see, for the benchmarks: run quietly, keep an even selection."""

from __future__ import annotations

import warnings

import numpy as np


def run_quietly(config, overrides=()) -> None:
    """Run ``config`` without writing anything, without progress bar or warnings."""
    import schemelab

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        schemelab.run(config, overrides=overrides, progress=False)


def evenly(items: list, count: int | None) -> list:
    """At most ``count`` of ``items``, evenly spread, the first and last included."""
    if not count or len(items) <= count:
        return items
    return [items[k] for k in np.linspace(0, len(items) - 1, count).round().astype(int)]
