"""The granular projection by a primal–dual interior-point method on its normal equations (``ipm``).

The step's projection (unit masses, :mod:`._contact_solver`)

    min ½|v - u|²   subject to   G v - s = c,   s ≥ 0,

with multipliers λ ≥ 0 (the contact impulses), is solved by Mehrotra's predictor–corrector
(Nocedal & Wright, Algorithm 16.4, for this QP) with up to two of Gondzio's centrality correctors
(Colombo & Gondzio 2008): each aims at a longer step by pushing the complementarity products that
would leave [0.1 σμ, 10 σμ] back into it, and is kept if the step grows; they reuse the iteration's
factorisation (a quarter fewer iterations on Example 2's jam). Eliminating the slacks and the
impulses from the Newton system leaves the normal equations

    (I + Gᵀ W G) δv = r,   W = diag(λ / s),

symmetric positive definite with eigenvalues ≥ 1 whatever the contact graph: the redundant contacts of
a hyperstatic (jammed) packing, which make the dual's Hessian G Gᵀ singular and stall active-set and
projected Newton methods on λ, cost nothing here. The pattern of I + GᵀG is fixed for a solve, so it is
built once with the slot of every contact's entries and factorised by sparse LDLᵀ (qdldl: one symbolic
analysis, then numeric refactorisations). The iteration count does not grow with the size of the
jammed cluster the impulses must cross within a step (Gauss–Seidel's weakness): 9–21 iterations on
states of the paper's Example 2 with 4 500 to 19 900 contacts in the working set (32 when a second
working set is needed), where Gauss–Seidel needs 80–9000 sweeps.

The constraints solved are relaxed by half what the tolerance allows, G v ≥ c - ½·allowed: the
relaxed set has an interior (v = 0 is strictly inside it when c ≤ 0), so the impulses stay bounded,
whereas on a hyperstatic packing whose gaps are all at their targets (a jammed lattice) the exact
set has none and its optimal impulses are unbounded (any self-stress can be added), which drives
an interior point to infinity. An active contact then ends ½·allowed·τ below its target gap, within
what every solution may miss it by.

Only a working set of contacts enters the problem: those that pushed in the previous step and those
the free flight would close if their approach were faster by ``WORKING_SPEED`` times the largest speed;
the discs they touch are the unknowns. The restricted problem is a relaxation, so its solution is the
projection as soon as it satisfies every candidate contact; the contacts it violates join the set and
the problem is solved again. After each iteration the impulses' velocities u + Gᵀλ are tested against
the model's tolerance (:class:`~._contact_solver.Tolerance`) with the impulses on the inactive side
of complementarity set to exact zeros, as Gauss–Seidel leaves them, so the solution returned is
consistent to round-off: v = u + Gᵀλ, λ ≥ 0.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from ._contacts import Contacts

IPM = "ipm"
MAX_ITERATIONS = 80  # interior-point iterations of one working set
MAX_ROUNDS = 10  # working sets tried before the method gives up
WORKING_SPEED = 0.4  # the working set's margin on the approach speed, in units of max|u|
RELAXATION = 0.5  # the constraints solved are G v ≥ c - RELAXATION·allowed (see the module docstring)
TO_BOUNDARY = 0.99  # fraction of the step to the boundary of s, λ ≥ 0
MAX_CORRECTORS = 2  # Gondzio's correctors per iteration (Colombo & Gondzio 2008)
CORRECTOR_REACH = 0.4  # how much longer a step the correctors aim at (0.1: 247, 0.2: 227, 0.4: 222, 0.7: 240
# iterations on 14 states of Example 2, 292 without correctors)
WARM_FLOOR = 0.1  # the start's smallest impulse and slack, in units of max(|u|, |c|): 13 iterations instead
# of 16 from λ = s = max(|u|, |c|) on Example 2's jam, not fewer with a lower floor (poorly centred)


class NormalEquations:
    """I + Gᵀ diag(w) G restricted to the discs the contacts touch, its upper triangle in CSC form with
    the slot of every contact's entries, factorised by qdldl (symbolic analysis on the first call)."""

    def __init__(self, contacts: Contacts, n_bodies: int):
        a, b, normal = contacts.a, contacts.b, contacts.normal
        k, d = normal.shape
        self.bodies = np.unique(np.concatenate([a[a >= 0], b]))
        local = np.full(n_bodies, -1)
        local[self.bodies] = np.arange(self.bodies.size)
        m = self.size = self.bodies.size * d
        self.columns = (self.bodies[:, None] * d + np.arange(d)).ravel()  # in the flattened velocities
        axes = np.arange(d)
        var = np.concatenate([local[b][:, None] * d + axes,
                              np.where(a[:, None] >= 0, local[np.maximum(a, 0)][:, None] * d + axes, -1)], axis=1)
        coef = np.concatenate([normal, -normal], axis=1)  # G_k on its (up to) 2d unknowns
        rows, cols = var[:, :, None], var[:, None, :]
        keep = (rows >= 0) & (cols >= 0) & (rows <= cols)
        rows, cols = np.broadcast_to(rows, keep.shape)[keep], np.broadcast_to(cols, keep.shape)[keep]
        self.values = (coef[:, :, None] * coef[:, None, :])[keep]
        self.contact = np.broadcast_to(np.arange(k)[:, None, None], keep.shape)[keep]
        key = np.concatenate([cols, np.arange(m)]).astype(np.int64) * m + np.concatenate([rows, np.arange(m)])
        entries, slot = np.unique(key, return_inverse=True)  # sorted by column, then row: CSC order
        self.slot, self.diagonal_slot = slot[:-m], slot[-m:]
        self.indices = (entries % m).astype(np.int64)
        self.indptr = np.concatenate([[0], np.cumsum(np.bincount(entries // m, minlength=m))])
        self.nnz = entries.size
        touched = var.ravel() >= 0
        self.G = sp.csr_matrix((coef.ravel()[touched], (np.repeat(np.arange(k), 2 * d)[touched], var.ravel()[touched])),
                               shape=(k, m))
        self.Gt = self.G.T.tocsr()
        self._solver = None

    def factorise(self, w: np.ndarray):
        import qdldl

        data = np.bincount(self.slot, self.values * w[self.contact], self.nnz)
        data[self.diagonal_slot] += 1.0
        H = sp.csc_matrix((data, self.indices, self.indptr), shape=(self.size, self.size))
        if self._solver is None:
            self._solver = qdldl.Solver(H, upper=True)
        else:
            self._solver.update(H, upper=True)
        return self._solver


def _to_boundary(x: np.ndarray, dx: np.ndarray) -> float:
    """The largest α ≤ 1 with x + α dx ≥ 0."""
    shrinking = dx < 0
    return min(1.0, float(np.min(-x[shrinking] / dx[shrinking]))) if shrinking.any() else 1.0


def interior_point(contacts: Contacts, c, u, lam0, accept) -> tuple[np.ndarray | None, int]:
    """Mehrotra's predictor–corrector on the contacts given, started from the impulses ``lam0`` (the
    previous step's) raised to at least WARM_FLOOR·scale, v = u + Gᵀλ and s = max(G v - c, that floor);
    ``accept(lam)`` says whether the impulses are a solution. Returns (λ, iterations), λ None when
    ``MAX_ITERATIONS`` did not reach one or an iterate is not finite."""
    normal_eq = NormalEquations(contacts, u.shape[0])
    G, Gt = normal_eq.G, normal_eq.Gt
    u_local = u.ravel()[normal_eq.columns]
    k = contacts.size
    scale = max(float(np.abs(u_local).max(initial=0.0)), float(np.abs(c).max(initial=0.0)), 1e-12)
    floor = WARM_FLOOR * scale  # the previous impulses, kept off the boundary
    lam = np.maximum(lam0, floor)
    v = u_local + Gt @ lam
    s = np.maximum(G @ v - c, floor)
    for iteration in range(MAX_ITERATIONS):
        dual = v - u_local - Gt @ lam
        primal = G @ v - s - c
        mu = lam @ s / k
        w = lam / s
        solver = normal_eq.factorise(w)

        def direction(complementarity):
            dv = solver.solve(-dual - Gt @ (w * primal + complementarity / s))
            dlam = -w * (primal + G @ dv) - complementarity / s
            return dv, dlam, -(complementarity + s * dlam) / lam

        dv, dlam, ds = direction(lam * s)  # the affine-scaling predictor
        mu_affine = (s + _to_boundary(s, ds) * ds) @ (lam + _to_boundary(lam, dlam) * dlam) / k
        target = (mu_affine / mu) ** 3 * mu
        rhs = lam * s + ds * dlam - target
        dv, dlam, ds = direction(rhs)
        alpha = min(_to_boundary(s, ds), _to_boundary(lam, dlam))
        for _ in range(MAX_CORRECTORS):  # Gondzio's centrality correctors, on the same factorisation
            if alpha >= 1.0:
                break
            wanted = min(1.0, alpha + CORRECTOR_REACH)
            products = (s + wanted * ds) * (lam + wanted * dlam)
            rhs_corrected = rhs - (np.clip(products, 0.1 * target, 10.0 * target) - products).clip(-10.0 * target)
            trial = direction(rhs_corrected)
            alpha_trial = min(_to_boundary(s, trial[2]), _to_boundary(lam, trial[1]))
            if alpha_trial < alpha + 0.1 * CORRECTOR_REACH:
                break
            (dv, dlam, ds), alpha, rhs = trial, alpha_trial, rhs_corrected
        step = TO_BOUNDARY * alpha
        v += step * dv
        s += step * ds
        lam += step * dlam
        if not np.isfinite(step) or not np.isfinite(lam).all():
            return None, iteration + 1
        if accept(lam):
            return lam, iteration + 1
    return None, MAX_ITERATIONS


def _without_interior_impulses(contacts, c, lam, u, normal):
    """λ with exact zeros on the inactive side of complementarity (λ_k < w_k at v = u + Gᵀλ).

    An interior point keeps every λ_k > 0; left so, a disc leaving a wall or a neighbour would be
    pushed by up to the complementarity slack at every step (a drift that adds up over the steps),
    and the next step's working set, which takes the contacts that pushed, would grow to every
    contact once seen. An iterate is accepted only once these zeros keep it within the tolerance."""
    from ._pgs_kernels import velocities

    gap_residual = contacts.apply(velocities(contacts.a, contacts.b, normal, lam, u)) - c
    return np.where(lam < gap_residual, 0.0, lam)


def working_set(contacts: Contacts, c, u, lam0) -> np.ndarray:
    """The contacts that pushed in the previous step or that an approach faster by WORKING_SPEED max|u|
    would close below their target within the step."""
    margin = WORKING_SPEED * float(np.abs(u).max(initial=0.0))
    return (lam0 > 0) | (contacts.apply(u) - margin < c)


def near_violation(contacts: Contacts, c, v, tolerance) -> np.ndarray:
    """The contacts that ``v`` violates, or leaves within half their allowed undershoot of it: what
    joins a working set after a round."""
    return contacts.apply(v) - c < 0.5 * tolerance.allowed


def solve_ipm(contacts: Contacts, c, u, lam0, tolerance) -> tuple[np.ndarray | None, np.ndarray | None, int, str]:
    """The projection on every candidate contact: (v, λ, iterations, status), v and λ None on failure.

    ``tolerance`` (:class:`~._contact_solver.Tolerance`) is what the impulses must satisfy, tested
    on v = u + Gᵀλ after every iteration; λ = 0 outside the working set."""
    from ._pgs_kernels import scaled_residual, velocities

    def residual(lam, mask=slice(None)):  # the scaled KKT residual on the contacts ``mask``, and v
        v = velocities(contacts.a, contacts.b, normal, lam, u)
        return scaled_residual(contacts.a[mask], contacts.b[mask], normal[mask], c[mask], lam[mask], v,
                               tolerance.allowed[mask], tolerance.slack), v

    normal = np.ascontiguousarray(contacts.normal)
    work = working_set(contacts, c, u, lam0)
    relaxed = c - RELAXATION * tolerance.allowed
    iterations = 0
    start = lam0  # then the previous round's impulses
    for _ in range(MAX_ROUNDS):
        lam = np.zeros(contacts.size)
        index = np.flatnonzero(work)
        if index.size:
            def accept(candidate):
                lam[index] = np.maximum(candidate, 0.0)
                cleaned = _without_interior_impulses(contacts, c, lam, u, normal)
                if residual(cleaned, work)[0] > 1:
                    return False
                lam[:] = cleaned
                return True

            found, done = interior_point(contacts.subset(index), relaxed[index], u, start[index], accept)
            iterations += done
            if found is None:
                return None, None, iterations, (f"not converged (scaled residual {residual(lam, work)[0]:.3g} > 1 "
                                                f"after {done} iterations on {index.size} contacts, or an iterate "
                                                f"not finite)")
        worst, v = residual(lam)
        if worst <= 1:
            return v, lam, iterations, "converged"
        work |= near_violation(contacts, c, v, tolerance)
        start = lam
    return None, None, iterations, f"the working set kept growing ({MAX_ROUNDS} rounds)"
