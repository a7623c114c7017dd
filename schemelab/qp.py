"""One door to the QP and LP back-ends: qpsolvers' solvers, cvxpy, and scipy's HiGHS for LPs.

Problems are posed as

    minimise ½ xᵀ P x + qᵀ x   subject to   G x ≤ h,  lb ≤ x

with sparse P and G. ``backends`` is a name or a fallback chain tried in order; when
every back-end fails, :class:`~schemelab.errors.SolverError` reports each one's
status. Back-ends are asked for high accuracy (the scheme's constraints are
verified to 1e-9 after every solve).
"""

from __future__ import annotations

import contextlib
import logging
import os
import sys
import time
import warnings
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from .errors import SolverError

log = logging.getLogger(__name__)

CVXPY = "cvxpy"
SCIPY_HIGHS = "highs"

#: Tolerances each back-end is called with (qpsolvers passes them to the solver).
HIGH_ACCURACY: dict[str, dict] = {
    "piqp": {"eps_abs": 1e-10, "eps_rel": 1e-10, "eps_duality_gap_abs": 1e-10, "eps_duality_gap_rel": 1e-10, "max_iter": 500},
    "proxqp": {"eps_abs": 1e-11, "eps_rel": 0.0},
    "osqp": {"eps_abs": 1e-11, "eps_rel": 1e-11, "polishing": True, "max_iter": 100000},
    "clarabel": {"tol_gap_abs": 1e-11, "tol_gap_rel": 1e-11, "tol_feas": 1e-11},
    "scs": {"eps_abs": 1e-10, "eps_rel": 1e-10, "max_iters": 100000},
    "highs": {"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10, "output_flag": False},
}
CVXPY_SOLVER = ("CLARABEL", {"tol_gap_abs": 1e-10, "tol_gap_rel": 1e-10, "tol_feas": 1e-10})


#: qpsolvers' sparse back-ends and the module each needs (found without importing it).
QPSOLVERS_SPARSE = {"clarabel": "clarabel", "cvxopt": "cvxopt", "gurobi": "gurobipy", "highs": "highspy",
                    "kvxopt": "kvxopt", "mosek": "mosek", "osqp": "osqp", "piqp": "piqp", "proxqp": "proxsuite",
                    "qpalm": "qpalm", "scs": "scs"}


def available_backends() -> list[str]:
    """Installed back-ends: qpsolvers' sparse solvers whose package is installed, then cvxpy.

    Found with :func:`importlib.util.find_spec`, so that validating a configuration or listing the
    plugins does not import the solvers (qpsolvers imports every installed one, about 1 s).
    """
    from importlib.util import find_spec

    if find_spec("qpsolvers") is None:
        names = []
    else:
        names = [name for name, module in QPSOLVERS_SPARSE.items() if find_spec(module) is not None]
    if find_spec("cvxpy") is not None:
        names.append(CVXPY)
    return names


def check_backend(value) -> str | None:
    """Option check for ``backend``: a name or a non-empty list of installed names."""
    names = [value] if isinstance(value, str) else value
    known = available_backends()
    unknown = [n for n in names if n not in known]
    if unknown:
        return f"unknown or uninstalled back-end {', '.join(unknown)}; installed: {', '.join(known)}"
    return None


def backend_versions(names) -> dict[str, str]:
    """Installed versions of the given back-ends' Python packages."""
    from importlib import metadata

    packages = {"piqp": "piqp", "proxqp": "proxsuite", "osqp": "osqp", "clarabel": "clarabel",
                "highs": "highspy", "scs": "scs", "cvxpy": "cvxpy", "qpsolvers": "qpsolvers"}
    versions = {}
    for name in names:
        try:
            versions[name] = metadata.version(packages.get(name, name))
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return versions


@dataclass
class QPSolution:
    x: np.ndarray
    z: np.ndarray | None  # multipliers of G x <= h (>= 0)
    backend: str
    status: str
    iterations: int
    wall_time: float
    attempts: list[str]  # "backend: status" of each back-end tried, in order


def _status_of(solution) -> tuple[str, int]:
    extras = solution.extras or {}
    info = extras.get("info")
    status = extras.get("status", getattr(info, "status", None))
    if status is None:
        status = "solved" if solution.found else "failed"
    iterations = -1
    for name in ("iter", "iterations", "num_iters"):
        if info is not None and hasattr(info, name):
            iterations = int(getattr(info, name))
            break
    return str(status), iterations


@contextlib.contextmanager
def _quiet_stdout():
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


def _solve_qpsolvers(P, q, G, h, lb, backend):
    import qpsolvers

    problem = qpsolvers.Problem(P, q, G, h, lb=lb)
    with warnings.catch_warnings(), _quiet_stdout():
        warnings.simplefilter("ignore")
        solution = qpsolvers.solve_problem(problem, solver=backend, **HIGH_ACCURACY.get(backend, {}))
    status, iterations = _status_of(solution)
    ok = bool(solution.found) and solution.x is not None and np.all(np.isfinite(solution.x))
    return ok, solution.x, solution.z, status, iterations


def _solve_cvxpy(P, q, G, h, lb, backend):
    import cvxpy as cp

    x = cp.Variable(q.size)
    objective = q @ x
    if P is not None and P.nnz:
        objective = objective + 0.5 * cp.quad_form(x, cp.psd_wrap(sp.csc_matrix(P)))
    constraints = [G @ x <= h]
    if lb is not None:
        constraints.append(x >= lb)
    problem = cp.Problem(cp.Minimize(objective), constraints)
    try:
        problem.solve(solver=CVXPY_SOLVER[0], **CVXPY_SOLVER[1])
    except cp.error.SolverError as exc:
        return False, None, None, f"solver error ({exc})", -1
    stats = problem.solver_stats
    iterations = int(stats.num_iters) if stats is not None and stats.num_iters is not None else -1
    ok = problem.status == cp.OPTIMAL and x.value is not None
    z = constraints[0].dual_value if ok else None
    return ok, x.value, z, str(problem.status), iterations


def _solve_scipy_lp(c, G, h, lb, backend):
    from scipy.optimize import linprog

    bounds = None if lb is None else np.stack([lb, np.full_like(lb, np.inf)], axis=1)
    result = linprog(c, A_ub=G, b_ub=h, bounds=bounds, method="highs",
                     options={"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10})
    z = -result.ineqlin.marginals if result.status == 0 else None
    iterations = int(getattr(result, "nit", -1))
    return result.status == 0, result.x, z, f"{result.status} ({result.message})", iterations


def _run_chain(backends, solve_one, what: str) -> QPSolution:
    names = [backends] if isinstance(backends, str) else list(backends)
    attempts = []
    for name in names:
        start = time.perf_counter()
        try:
            ok, x, z, status, iterations = solve_one(name)
        except Exception as exc:  # a back-end crash is a failed attempt, reported with its message
            ok, x, z, status, iterations = False, None, None, f"raised {type(exc).__name__}: {exc}", -1
        elapsed = time.perf_counter() - start
        attempts.append(f"{name}: {status}")
        if not ok:
            log.info("%s: back-end %s failed (%s) after %.3g s", what, name, status, elapsed)
        if ok:
            return QPSolution(np.asarray(x, dtype=float), None if z is None else np.asarray(z, dtype=float),
                              name, status, iterations, elapsed, attempts)
    raise SolverError(f"{what} failed with every back-end tried ({'; '.join(attempts)})")


def solve_qp(P, q, G, h, lb=None, backends="piqp", what="QP") -> QPSolution:
    """Solve the QP with the first back-end of ``backends`` that succeeds."""
    P = sp.csc_matrix(P)
    G = sp.csc_matrix(G)

    def solve_one(name):
        if name == CVXPY:
            return _solve_cvxpy(P, q, G, h, lb, name)
        return _solve_qpsolvers(P, q, G, h, lb, name)

    return _run_chain(backends, solve_one, what)


def solve_lp(c, G, h, lb=None, backends=SCIPY_HIGHS, what="LP") -> QPSolution:
    """Solve the LP min cᵀx, Gx ≤ h, lb ≤ x; ``highs`` is scipy's HiGHS (simplex/IPM)."""
    G = sp.csc_matrix(G)

    def solve_one(name):
        if name == SCIPY_HIGHS:
            return _solve_scipy_lp(c, G, h, lb, name)
        if name == CVXPY:
            return _solve_cvxpy(None, c, G, h, lb, name)
        return _solve_qpsolvers(sp.csc_matrix((c.size, c.size)), c, G, h, lb, name)

    return _run_chain(backends, solve_one, what)


POLISH_ACTIVE = 1e-6  # slack, relative to the constraints' scale, below which a constraint is taken as active
POLISH_FEASIBLE = 1e-12  # violation, relative to that scale, the polished point may keep


def _solve_on_face(d: np.ndarray, GA: sp.csr_matrix, hA: np.ndarray) -> np.ndarray:
    """argmin ½ xᵀ diag(d) x subject to G_A x = h_A: x = -D⁻¹G_Aᵀz with (G_A D⁻¹ G_Aᵀ) z = -h_A.

    Redundant active constraints make the Schur complement singular (in 1D every pair of a
    pooled block is active); it is factorised with a 1e-13 relative shift and the shift is
    removed by iterative refinement, which converges on the consistent singular system.
    """
    S = (GA @ sp.diags(1 / d) @ GA.T).tocsc()
    shift = 1e-13 * max(S.diagonal().max(), np.finfo(float).tiny)
    lu = spla.splu((S + shift * sp.identity(S.shape[0], format="csc")).tocsc())
    z = lu.solve(-hA)
    for _ in range(20):
        residual = -hA - S @ z
        if np.abs(residual).max() <= 1e-15 * np.abs(hA).max():
            break
        z = z + lu.solve(residual)
    return -(GA.T @ z) / d


def polish_diagonal_qp(d, G, h, x, z, scale: float, rounds: int = 4):
    """Refine an interior-point solution of min ½ xᵀ diag(d) x, G x ≤ h (d > 0) to round-off.

    Interior-point back-ends stop at a duality gap ε; by strong convexity that leaves the
    primal point only within √(2ε/min d) of the optimum (about 1e-5 for ε = 1e-10 on the
    degenerate all-pairs QP of Step 1). The polish takes the constraints whose slack is below
    ``POLISH_ACTIVE·scale`` as active, solves the equality-constrained problem on them
    (adding any constraint the result violates, at most ``rounds`` times), and accepts the
    result only with a certificate: a multiplier λ ≥ 0 on the active set with
    diag(d) x + G_Aᵀλ = 0 to 1e-10, found by moving the back-end's multipliers ``z`` (which
    an interior-point method leaves strictly positive on the optimal face) the least onto
    that affine set. The KKT conditions then hold to round-off, so x is the unique optimum.

    Returns
    -------
    (x, polished): the refined point and True, or the given ``x`` and False when no
    certificate was found (the caller keeps the back-end's accuracy).
    """
    if z is None:
        return x, False
    G = sp.csr_matrix(G)
    active = h - G @ x <= POLISH_ACTIVE * scale
    if not active.any():
        return x, False
    for _ in range(rounds):
        GA = G[active]
        candidate = _solve_on_face(d, GA, h[active])
        violated = G @ candidate - h > POLISH_FEASIBLE * scale
        if not violated.any():
            break
        active |= violated
    else:
        return x, False
    lam = np.maximum(z[active], 0.0)
    lam = lam + spla.lsqr(GA.T.tocsr(), -d * candidate - GA.T @ lam, atol=1e-15, btol=1e-15,
                          iter_lim=10 * GA.shape[0])[0]
    stationarity = np.abs(GA.T @ lam + d * candidate).max()
    certified = (lam.min() >= -1e-12 * max(lam.max(), np.finfo(float).tiny)
                 and stationarity <= 1e-10 * max(np.abs(d * candidate).max(), np.finfo(float).tiny))
    return (candidate, True) if certified else (x, False)
