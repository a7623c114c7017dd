"""The scheme's own QPs as a benchmark: capture the Step 1 and Step 3 problems of a run, solve each
with a back-end, and compare with a high-accuracy reference solve (qpbenchmark's measures).

Used by the study job ``qp-benchmark`` (studies/qp-backends.yaml) and benchmarks/backends.py.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from . import qp
from .capture import evenly, run_quietly
from .errors import SolverError

SHIFT = 1e-3  # seconds: the shift of qpbenchmark's shifted geometric mean of solve times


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


def capture(config, overrides=(), max_problems: int | None = None) -> list[Problem]:
    """Run ``config`` and keep every QP its steps solve (evenly thinned to ``max_problems``)."""
    problems: list[Problem] = []
    original = qp.solve_qp

    def recording(P, q, G, h, lb=None, backends="piqp", what="QP"):
        problems.append(Problem(what, sp.csc_matrix(P), q.copy(), sp.csc_matrix(G), h.copy(),
                                None if lb is None else lb.copy()))
        return original(P, q, G, h, lb=lb, backends=backends, what=what)

    qp.solve_qp = recording
    try:
        run_quietly(config, overrides)
    finally:
        qp.solve_qp = original
    return evenly(problems, max_problems)


def solve_all(problems: list[Problem], backend: str, reference: list[float] | None = None) -> list[dict]:
    """One row per problem: size, time, iterations, status, objective gap to ``reference``, violation."""
    rows = []
    for n, p in enumerate(problems):
        start = time.perf_counter()
        try:
            solution = qp.solve_qp(p.P, p.q, p.G, p.h, lb=p.lb, backends=backend, what=p.what)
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


def shifted_geometric_mean(times, shift: float = SHIFT) -> float:
    times = np.asarray(times, dtype=float)
    return float(np.exp(np.mean(np.log(times + shift))) - shift)
