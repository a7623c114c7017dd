"""Job ``qp-benchmark``: the scheme's own QPs as a benchmark. Capture the Step 1 and Step 3 problems of a
run, solve each with a back-end, and compare with a high-accuracy reference solve (qpbenchmark's
measures). Used by studies/qp-backends.yaml and benchmarks/backends.py.

Keys: ``source`` (a run configuration, path relative to the study file), ``set`` (overrides),
``backend``, ``reference`` (the high-accuracy back-end the objective gaps are measured against,
default clarabel), ``max_problems`` (default 20, evenly spread over the run). The problems are
captured through an :class:`~schemelab.steps.Observer` that the back-end layer tells of every QP.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from schemelab import backends, hookimpl
from schemelab.errors import SolverError
from schemelab.options import option, positive
from schemelab.steps import Observer

from .capture_job import CaptureJob, CaptureOptions, evenly, run_observed


@dataclass
class Problem:
    what: str
    P: sp.csc_matrix
    q: np.ndarray
    G: sp.csc_matrix
    h: np.ndarray
    lb: np.ndarray | None

    def objective(self, x):
        return float(0.5 * x @ (self.P @ x) + self.q @ x)

    def violation(self, x):
        """Largest violation of G x ≤ h and lb ≤ x, relative to max(1, |h|∞)."""
        worst = float((self.G @ x - self.h).max(initial=0.0))
        if self.lb is not None:
            worst = max(worst, float((self.lb - x).max(initial=0.0)))
        return max(worst, 0.0) / max(1.0, float(np.abs(self.h).max(initial=0.0)))


class _QPRecorder(Observer):
    def __init__(self):
        self.problems: list[Problem] = []

    def qp(self, what, problem, ctx):
        if problem["P"] is None:  # an LP
            return
        lb = problem["lb"]
        self.problems.append(Problem(what, sp.csc_matrix(problem["P"]), problem["q"].copy(),
                                     sp.csc_matrix(problem["G"]), problem["h"].copy(),
                                     None if lb is None else np.array(lb, dtype=float)))


def capture(config, overrides=(), max_problems: int | None = None) -> list[Problem]:
    """Run ``config`` and keep every QP its steps solve (evenly thinned to ``max_problems``)."""
    recorder = _QPRecorder()
    run_observed(config, overrides, recorder)
    return evenly(recorder.problems, max_problems)


def solve_all(problems: list[Problem], backend: str, reference: list[float] | None = None) -> list[dict]:
    """One row per problem: size, time, iterations, status, objective gap to ``reference``, violation."""
    rows = []
    for n, p in enumerate(problems):
        start = time.perf_counter()
        try:
            solution = backends.solve_qp(p.P, p.q, p.G, p.h, lb=p.lb, backends=backend, what=p.what)
            x, status, iterations = solution.x, "solved", solution.iterations
        except SolverError as exc:
            x, status, iterations = None, f"failed: {exc}", -1
        elapsed = time.perf_counter() - start
        row = {"problem": n, "what": p.what, "unknowns": p.q.size, "constraints": p.h.size, "time": elapsed,
               "iterations": iterations, "status": status, "objective": np.nan, "gap": np.nan,
               "violation": np.nan}
        if x is not None:
            row["objective"] = p.objective(x)
            row["violation"] = p.violation(x)
            if reference is not None:
                row["gap"] = abs(row["objective"] - reference[n]) / max(1.0, abs(reference[n]))
        rows.append(row)
    return rows


@dataclass
class QPBenchmarkOptions(CaptureOptions):
    backend: str | list[str] = backends.chain_option("piqp", "the back-end (or chain) measured")
    reference: str | list[str] = backends.chain_option("clarabel", "the high-accuracy back-end the objective "
                                                                   "gaps are measured against")
    max_problems: int = option(20, "the captured QPs at most, evenly spread over the run", positive)


class QPBenchmarkJob(CaptureJob):
    """Capture the QPs of a run (``source`` with ``set`` overrides), solve them with ``backend``."""

    name = "qp-benchmark"
    summary = "the QPs of a source run solved by a back-end, against a high-accuracy reference"
    Options = QPBenchmarkOptions
    count_key, output = "max_problems", "problems.csv"

    @classmethod
    def capture(cls, source, count):
        return None, capture(source, max_problems=count)

    @classmethod
    def measure(cls, context, captured, config):
        reference = [row["objective"] for row in solve_all(captured, config["reference"])]
        return solve_all(captured, config["backend"], reference)


@hookimpl
def schemelab_register_jobs(register):
    register(QPBenchmarkJob)
