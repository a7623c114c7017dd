"""The study metric interface: a named number computed from one case's outputs (and, for some, a
reference case's).

A metric subclasses :class:`Metric`, sets ``name`` and ``summary``, declares ``Options`` like a step
variant (see :mod:`schemelab.options`) and implements :meth:`Metric.compute`, returning
``{key: number}``; results.csv gets one column ``<label>.<key>`` per key (the label is the
metric's name unless the study gives ``as:``). Metrics register through the hook
``schemelab_register_metrics``; the built-ins live in plugins/metrics/. What a metric reads, a
case's outputs, is :class:`schemelab.metrics.CaseOutputs`. This module is a leaf (errors only).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from .errors import SchemelabError


class MetricError(SchemelabError):
    """A metric does not apply to a case (wrong model, dimension, missing outputs)."""


class Metric:
    name: ClassVar[str]
    summary: ClassVar[str] = ""
    needs_reference: ClassVar[bool] = False
    #: the reference selector may match several cases (the grains sampled with several seeds): compute
    #: then gets the list of every matching case's outputs, in the study's order
    multiple_references: ClassVar[bool] = False
    #: whether a study that names no metrics computes this one (in registration order)
    in_default_study: ClassVar[bool] = False
    #: raised whenever compute changes what it returns for the same outputs: a study's cached values
    #: of an earlier revision are computed again (a metric's options and cases are in the cache key)
    revision: ClassVar[int] = 0

    @dataclass
    class Options:
        pass

    def __init__(self, options=None):
        self.options = options if options is not None else self.Options()

    def reference(self):
        """Which case of the study is the reference: a case name, or parameter values to match."""
        return None

    def compute(self, case: CaseOutputs, reference: CaseOutputs | None) -> dict[str, float]:
        raise NotImplementedError
