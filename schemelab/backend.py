"""The QP/LP back-end interface: what a back-end is, the problems it solves and what it returns (a leaf).

Problems are posed as

    minimise ½ xᵀ P x + qᵀ x   subject to   G x ≤ h,  lb ≤ x

with sparse P (None for an LP) and G. A :class:`Backend` says which package it needs, whether
it solves QPs, LPs or both, the tolerances it is called with, and why it is unavailable when
it is; its ``solve`` returns a :class:`RawResult`, from which the registry builds a
:class:`QPSolution` carrying the residuals every back-end is judged by.
"""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from importlib.util import find_spec

import numpy as np
import scipy.sparse as sp


@dataclass
class Problem:
    P: sp.csc_matrix | None
    q: np.ndarray
    G: sp.csc_matrix
    h: np.ndarray
    lb: np.ndarray | None = None

    @property
    def is_lp(self) -> bool:
        return self.P is None


@dataclass
class RawResult:
    ok: bool
    x: np.ndarray | None
    z: np.ndarray | None  # multipliers of G x ≤ h, ≥ 0
    z_lb: np.ndarray | None  # multipliers of lb ≤ x, ≥ 0 (None: not reported)
    status: str
    iterations: int = -1


@dataclass
class QPSolution:
    x: np.ndarray
    z: np.ndarray | None  # multipliers of G x <= h (>= 0)
    backend: str
    status: str
    iterations: int
    wall_time: float
    attempts: list[str]  # "backend: status" of each back-end tried, in order
    primal_residual: float = np.nan  # max violation of G x ≤ h and lb ≤ x
    dual_residual: float = np.nan  # |P x + q + Gᵀz - z_lb|∞ (z_lb estimated where not reported)
    duality_gap: float = np.nan  # |xᵀPx + qᵀx + hᵀz - lbᵀz_lb|
    z_lb: np.ndarray | None = field(default=None, repr=False)
    exact_zeros: bool = False  # the solver's zeros are exact and its small values real (no noise to clean)


def residuals(problem: Problem, x: np.ndarray, z, z_lb) -> tuple[float, float, float]:
    """Primal residual, dual residual and duality gap of (x, z, z_lb) (see :class:`QPSolution`)."""
    p = problem
    primal = float(max((p.G @ x - p.h).max(initial=0.0), 0.0))
    if p.lb is not None:
        primal = max(primal, float((p.lb - x).max(initial=0.0)))
    if z is None:
        return primal, np.nan, np.nan
    Px = np.zeros_like(x) if p.P is None else p.P @ x
    gradient = Px + p.q + p.G.T @ z
    if p.lb is not None and z_lb is None:
        z_lb = np.maximum(gradient, 0.0)  # the bound multipliers that fit best
    stationarity = gradient - (z_lb if p.lb is not None else 0.0)
    gap = float(x @ Px + p.q @ x + p.h @ z - (p.lb @ z_lb if p.lb is not None else 0.0))
    return primal, float(np.abs(stationarity).max(initial=0.0)), abs(gap)


@contextlib.contextmanager
def quiet_stdout():
    """Discard what compiled back-ends print on file descriptor 1 (HiGHS prints its banner from C when
    its first solver object is made, whatever the options say)."""
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, OSError, ValueError):  # stdout replaced by an object without a descriptor
        yield
        return
    sys.stdout.flush()
    saved = os.dup(fd)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, fd)
        yield
    finally:
        os.dup2(saved, fd)
        os.close(saved)
        os.close(devnull)


@dataclass(frozen=True)
class Backend:
    """One solver: its name in configurations, the modules it needs, what it solves and how."""

    name: str
    distribution: str  # for the versions recorded in config.yaml
    modules: tuple[str, ...]  # import names that must be installed (found without importing them)
    solves: tuple[str, ...]  # "qp", "lp"
    tolerances: dict
    summary: str
    solve: Callable[[Problem, dict], RawResult]

    def unavailable(self) -> str | None:
        """Why the back-end cannot be used here, or None."""
        missing = [module for module in self.modules if find_spec(module) is None]
        if missing:
            return f"needs the {' and '.join(missing)} package{'s' if len(missing) > 1 else ''}"
        return None
