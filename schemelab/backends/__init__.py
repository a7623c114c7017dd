"""The one door to the QP and LP back-ends, which are plugins (hook ``schemelab_register_backends``).

Each back-end is a :class:`~schemelab.backend.Backend` registered by a plugin module (the built-ins:
plugins/backends/, one module each, as qpsolvers has one per solver): its name in configurations, the
packages it needs (found with :func:`importlib.util.find_spec`, so that nothing is imported before a
problem is solved), whether it solves QPs, LPs or both, and the tolerances it is called with (high
accuracy: the scheme's constraints are verified after every solve). :func:`solve_qp` and :func:`solve_lp` take a name or a fallback chain tried in order; when
every back-end fails, :class:`~schemelab.errors.SolverError` reports each one's status. Every
solution carries its primal and dual residuals and duality gap.

    minimise ½ xᵀ P x + qᵀ x   subject to   G x ≤ h,  lb ≤ x
"""

from __future__ import annotations

import logging
import time
from importlib import metadata

import numpy as np
import scipy.sparse as sp

from ..backend import Backend, Problem, QPSolution, residuals
from ..errors import SolverError, did_you_mean
from ..options import option
from ..registry import BACKEND_KIND, get_registry
from .polish import polish_diagonal_qp

log = logging.getLogger(__name__)

__all__ = ["Backend", "Problem", "QPSolution", "available_backends", "as_chain", "backend_versions", "chain_option", "check_backend",
           "polish_diagonal_qp", "registered", "solve_lp", "solve_qp"]


def registered() -> dict[str, Backend]:
    """Every registered back-end by name, in registration order (installed or not)."""
    registry = get_registry()
    return {name: registry.get(BACKEND_KIND, name) for name in registry.ordered(BACKEND_KIND)}


def available_backends(kind: str = "qp") -> list[str]:
    """Installed back-ends that solve ``kind`` ("qp" or "lp"), in registration order."""
    return [name for name, b in registered().items() if kind in b.solves and b.unavailable() is None]


def check_backend(value, kind: str = "qp") -> str | None:
    """Option check for ``backend``: a name or a non-empty list of installed names solving ``kind``."""
    names = [value] if isinstance(value, str) else value
    problems = []
    table = registered()
    for name in names:
        backend = table.get(name)
        if backend is None:
            problems.append(f"unknown back-end {name!r}{did_you_mean(name, table)}")
        elif kind not in backend.solves:
            problems.append(f"{name} does not solve {kind.upper()}s")
        elif backend.unavailable():
            problems.append(f"{name} {backend.unavailable()}")
    if problems:
        return "; ".join(problems) + f"; installed for {kind.upper()}s: {', '.join(available_backends(kind))}"
    return None


def as_chain(value) -> list[str]:
    """A back-end name or fallback chain as a list (options built in code, not parsed, may hold a name)."""
    return [value] if isinstance(value, str) else list(value)


def chain_option(default, doc: str, kind: str = "qp", own: dict[str, str] | None = None):
    """An option naming a back-end or a fallback chain tried in order, checked against the registered
    back-ends that solve ``kind`` (and the step's ``own`` solvers, name -> what it is) and normalised
    to a list at parse time."""
    own = own or {}

    def check(value) -> str | None:
        names = [value] if isinstance(value, str) else value
        others = [name for name in names if name not in own]
        problem = check_backend(others, kind) if others else None
        if problem is None or not own:
            return problem
        return f"{problem}; or {', '.join(f'{name} ({what})' for name, what in own.items())}"

    return option(default, doc, check, convert=as_chain)


def backend_versions(names) -> dict[str, str]:
    """Installed versions of the given back-ends' distributions (and of qpsolvers when named)."""
    versions = {}
    table = registered()
    for name in names:
        distribution = table[name].distribution if name in table else name
        try:
            versions[name] = metadata.version(distribution)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return versions


def _run_chain(backends, problem: Problem, what: str, ctx) -> QPSolution:
    names = as_chain(backends)
    if ctx is not None and getattr(ctx, "observer", None) is not None:
        ctx.observer.qp(what, {"P": problem.P, "q": problem.q, "G": problem.G, "h": problem.h, "lb": problem.lb},
                        ctx)
    attempts = []
    registry = get_registry()
    for name in names:
        backend = registry.get(BACKEND_KIND, name)
        start = time.perf_counter()
        try:
            raw = backend.solve(problem, backend.tolerances)
        except Exception as exc:  # a back-end crash is a failed attempt, reported with its message
            raw = None
            status = f"raised {type(exc).__name__}: {exc}"
        else:
            status = raw.status
        elapsed = time.perf_counter() - start
        attempts.append(f"{name}: {status}")
        if raw is None or not raw.ok:
            log.info("%s: back-end %s failed (%s) after %.3g s", what, name, status, elapsed)
            continue
        x = np.asarray(raw.x, dtype=float)
        z = None if raw.z is None else np.asarray(raw.z, dtype=float)
        primal, dual, gap = residuals(problem, x, z, raw.z_lb)
        return QPSolution(x, z, name, status, raw.iterations, elapsed, attempts, primal, dual, gap, raw.z_lb)
    raise SolverError(f"{what} failed with every back-end tried ({'; '.join(attempts)})")


def solve_qp(P, q, G, h, lb=None, *, backends, what="QP", ctx=None) -> QPSolution:
    """Solve the QP with the first back-end of ``backends`` that succeeds.

    ``ctx``: the :class:`~schemelab.steps.StepContext` of the step posing it; its observer, if any, is
    told of the problem first.
    """
    return _run_chain(backends, Problem(sp.csc_matrix(P), np.asarray(q, float), sp.csc_matrix(G),
                                        np.asarray(h, float), lb), what, ctx)


def solve_lp(c, G, h, lb=None, *, backends, what="LP", ctx=None) -> QPSolution:
    """Solve the LP min cᵀx, Gx ≤ h, lb ≤ x with the first back-end of ``backends`` that succeeds."""
    return _run_chain(backends, Problem(None, np.asarray(c, float), sp.csc_matrix(G), np.asarray(h, float), lb),
                      what, ctx)
