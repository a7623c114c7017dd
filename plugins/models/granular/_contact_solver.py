"""The per-step projection of the granular model, solved through its dual (Maury 2006).

    uⁿ⁺¹ = argmin ½|v - u|²  subject to  G v ≥ c        (unit masses; c from :mod:`._contacts`)

Its dual is the linear complementarity problem on the contact impulses λ:

    v = u + Gᵀλ,   w = G v - c ≥ 0,   λ ≥ 0,   λ·w = 0.

``pgs`` is the lab's own solver: projected Gauss–Seidel on λ (as Siconos and cromosim do), one
contact at a time, λ_k ← max(0, λ_k - w_k / |G_k|²) with v updated in place, the sweep direction
alternating (symmetric Gauss–Seidel), warm-started from the previous step's impulses of the same
contacts. The sweeps are sequential by nature: they are compiled with numba (:mod:`._pgs_kernels`,
imported on the first solve). A solution is accepted (:class:`Tolerance`) when every contact ends
at most half its target gap t_k = min(m, D_k) (plus 5e-10 r, the model's MISS) below that target,
so never overlapping beyond the verified 1e-9 r, and min(λ_k, w_k) ≤ ½m/τ: a contact that
pushes ends with a gap below t_k + m/2, and velocities are right to about m/τ. Any qpsolvers
back-end solves the primal QP instead (the fallbacks and the cross-check); its multipliers are λ
and it is held to the same tolerance.

Measured on the hardest state of the paper's Example 2 (2400 active contacts, the collision front
of step 71): Gauss–Seidel needs 14 000 sweeps (1.8 s) for m = 1e-6 r, because a rigid impulse
must cross the whole jammed cluster within one step while a sweep carries it one contact further.
Newton-type methods on the faces of λ ≥ 0 (primal–dual active set, projected Newton with a line
search, Gauss–Seidel smoothing plus a Newton correction) were tried on that state: G_S G_Sᵀ is
singular on the faces of the hyperstatic packing, the active-set iteration cycles (30 rounds, tens
of contacts in and out) and projected Newton needs 51 factorisations (0.33 s). An augmented
Lagrangian on the primal (semismooth Newton on I + σ G_Aᵀ G_A) needs either many outer rounds
(σ = 100) or many line-searched inner steps (σ ≥ 1e4: the active set flips). ``ipm``
(:mod:`._contact_ipm`) is the one that works there: 8–26 iterations on Example 2's states.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from schemelab import backends as qp_backends
from schemelab.errors import SolverError

from ._contact_apgd import APGD, solve_apgd
from ._contact_ipm import IPM, solve_ipm
from ._contacts import Contacts

PGS = "pgs"
OWN = (PGS, APGD, IPM)  # the lab's own solvers; any other name is a qpsolvers back-end


@dataclass
class Projection:
    """A solved step projection: velocities, impulses and how they were obtained."""

    v: np.ndarray
    lam: np.ndarray
    backend: str
    iterations: int
    residual: float  # the KKT residual scaled by the tolerance (≤ 1)


@dataclass
class Tolerance:
    """What a solution must satisfy: w_k ≥ -allowed_k (so that the gap ends at most τ·allowed_k below
    its target) and min(λ_k, w_k) ≤ slack (complementarity); with slack = ½m/τ, each grain's
    velocity within 2·slack = m/τ of u + Gᵀλ (stationarity, unit masses)."""

    allowed: np.ndarray
    slack: float


def kkt_residuals(contacts: Contacts, c, u, lam, v, tolerance: Tolerance) -> dict[str, float]:
    """The four KKT residuals of a step's projection, each over its tolerance (≤ 1: within it), measured
    on what a method returns, however it computed v and λ:

    - ``primal``: w_k = (G v − c)_k ≥ −allowed_k, every gap at most t_k/2 (+ the model's MISS) below
      its target;
    - ``dual``: λ ≥ 0 (any negative impulse fails);
    - ``complementarity``: min(λ_k, w_k) ≤ slack = ½m/τ;
    - ``stationarity``: |v_i − u_i − (Gᵀλ)_i| ≤ m/τ for every grain (unit masses: M(v − u) = Gᵀλ).

    Non-finite impulses or velocities give inf for all four. Primal and complementarity are the
    criterion the solvers stop on (:func:`._pgs_kernels.scaled_residual`, a test checks that the two
    agree)."""
    from ._pgs_kernels import velocities  # numba is imported on the first solve, not with the plugin

    if not (np.isfinite(lam).all() and np.isfinite(v).all()):
        return dict.fromkeys(("primal", "dual", "complementarity", "stationarity"), np.inf)
    w = contacts.apply(v) - c
    pushed = velocities(contacts.a, contacts.b, np.ascontiguousarray(contacts.normal), lam, u)  # u + Gᵀλ
    stationarity = np.linalg.norm(v - pushed, axis=1).max(initial=0.0)
    return {"primal": float(np.max(-w / tolerance.allowed, initial=0.0)),
            "dual": float(np.max(-lam, initial=0.0)) / tolerance.slack,
            "complementarity": float(np.max(np.where(w >= 0, np.minimum(lam, w), 0.0), initial=0.0)) / tolerance.slack,
            "stationarity": float(stationarity) / (2 * tolerance.slack)}


def kkt_residual(contacts: Contacts, c, u, lam, v, tolerance: Tolerance) -> float:
    """The largest of :func:`kkt_residuals` (≤ 1: the projection is within the tolerance)."""
    return max(kkt_residuals(contacts, c, u, lam, v, tolerance).values())


def solve_pgs(contacts: Contacts, c, u, lam0, tolerance: Tolerance, max_sweeps) -> tuple[Projection | None, str]:
    from ._pgs_kernels import sweeps, velocities

    lam = np.maximum(lam0, 0.0).copy()
    normal = np.ascontiguousarray(contacts.normal)
    v = velocities(contacts.a, contacts.b, normal, lam, u)
    done, _ = sweeps(contacts.a, contacts.b, normal, c, lam, v, tolerance.allowed, tolerance.slack, max_sweeps)
    v = velocities(contacts.a, contacts.b, normal, lam, u)  # v without the round-off of the in-place updates
    residual = kkt_residual(contacts, c, u, lam, v, tolerance)
    if residual <= 1:
        return Projection(v, lam, PGS, done, residual), "converged"
    return None, f"not converged (scaled residual {residual:.3g} > 1 after {done} sweeps, granular.max_sweeps)"


def solve_interior_point(contacts: Contacts, c, u, lam0, tolerance: Tolerance) -> tuple[Projection | None, str]:
    v, lam, iterations, status = solve_ipm(contacts, c, u, lam0, tolerance)
    if v is None:
        return None, status
    return Projection(v, lam, IPM, iterations, kkt_residual(contacts, c, u, lam, v, tolerance)), status


def solve_accelerated_gradient(contacts: Contacts, c, u, lam0, tolerance: Tolerance,
                               max_iterations) -> tuple[Projection | None, str]:
    v, lam, iterations, status = solve_apgd(contacts, c, u, lam0, tolerance, max_iterations)
    if v is None:
        return None, status
    return Projection(v, lam, APGD, iterations, kkt_residual(contacts, c, u, lam, v, tolerance)), status


def solve_qp(contacts: Contacts, c, u, name, tolerance: Tolerance, ctx) -> tuple[Projection | None, str]:
    n, d = u.shape
    G = contacts.matrix(n).tocsc()
    solution = qp_backends.solve_qp(sp.identity(n * d, format="csc"), -u.ravel(), -G, -c, backends=name,
                                    what="granular projection", ctx=ctx)
    lam = np.maximum(solution.z, 0.0)
    v = solution.x.reshape(n, d)
    # project() refuses it, with the back-end's status, when the residual is above 1
    return Projection(v, lam, name, solution.iterations, kkt_residual(contacts, c, u, lam, v, tolerance)), solution.status


def project(contacts: Contacts, c, u, lam0, chain, tolerance: Tolerance, max_sweeps, ctx=None,
            max_gradient_steps: int = 4000) -> Projection:
    """The step's projection by the first solver of ``chain`` within ``tolerance``; raises
    :class:`~schemelab.errors.SolverError` with every attempt's status otherwise. ``max_sweeps`` and
    ``max_gradient_steps`` bound pgs's sweeps and apgd's iterations."""
    attempts = []
    for name in chain:
        try:
            if name == PGS:
                result, status = solve_pgs(contacts, c, u, lam0, tolerance, max_sweeps)
            elif name == APGD:
                result, status = solve_accelerated_gradient(contacts, c, u, lam0, tolerance, max_gradient_steps)
            elif name == IPM:
                result, status = solve_interior_point(contacts, c, u, lam0, tolerance)
            else:
                result, status = solve_qp(contacts, c, u, name, tolerance, ctx)
        except SolverError as exc:
            result, status = None, str(exc)
        if result is not None and not result.residual <= 1:  # what a solver returns is checked here too (NaN fails)
            result, status = None, f"{status} but scaled residual {result.residual:.3g} > 1"
        attempts.append(f"{name}: {status}")
        if result is not None:
            return result
    raise SolverError(f"granular projection failed with every solver tried ({'; '.join(attempts)})")
