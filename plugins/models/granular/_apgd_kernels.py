"""The compiled kernels of the granular projection's accelerated projected gradient (see :mod:`._contact_apgd`).

Each iteration is two passes over the contacts (v = u + Gᵀy, then w = G v - c and the projected
step), written as loops compiled with numba over the two components of the normals and velocities
(a problem in one dimension passes a zero second component): on (K, d) arrays the same loops ran
three times slower. Imported on the first solve, so that loading the plugins does not import numba.
"""

import numba
import numpy as np

CHECK_EVERY = 20  # iterations between two residual evaluations


@numba.njit(cache=True)
def _push(a, b, nx, ny, lam, ux, uy, vx, vy):
    """v = u + Gᵀλ."""
    vx[:] = ux
    vy[:] = uy
    for k in range(a.size):
        bk, ak, lk = b[k], a[k], lam[k]
        vx[bk] += lk * nx[k]
        vy[bk] += lk * ny[k]
        if ak >= 0:
            vx[ak] -= lk * nx[k]
            vy[ak] -= lk * ny[k]


@numba.njit(cache=True)
def largest_eigenvalue(a, b, nx, ny, n_bodies, start, iterations):
    """The power method's estimate of the largest eigenvalue of G Gᵀ (from below), from ``start``
    (not λ = 1: on a square lattice between walls Gᵀ1 = 0)."""
    k = a.size
    x = start / np.sqrt(max(start @ start, 1e-300))
    zero = np.zeros(n_bodies)
    vx, vy = np.empty(n_bodies), np.empty(n_bodies)
    estimate = 0.0
    for _ in range(iterations):
        _push(a, b, nx, ny, x, zero, zero, vx, vy)
        norm = 0.0
        for j in range(k):
            bj, aj = b[j], a[j]
            x[j] = nx[j] * vx[bj] + ny[j] * vy[bj]
            if aj >= 0:
                x[j] -= nx[j] * vx[aj] + ny[j] * vy[aj]
            norm += x[j] * x[j]
        norm = np.sqrt(norm)
        if norm == 0.0:
            return 0.0
        estimate = norm
        for j in range(k):
            x[j] /= norm
    return estimate


@numba.njit(cache=True)
def _scaled_residual(a, b, nx, ny, c, lam, vx, vy, allowed, slack):
    """The residual of :func:`._pgs_kernels.scaled_residual`: max over the contacts of -w/allowed
    where w = G v - c < 0, min(λ, w)/slack elsewhere."""
    worst = 0.0
    for k in range(a.size):
        bk, ak = b[k], a[k]
        w = nx[k] * vx[bk] + ny[k] * vy[bk] - c[k]
        if ak >= 0:
            w -= nx[k] * vx[ak] + ny[k] * vy[ak]
        r = -w / allowed[k] if w < 0 else min(lam[k], w) / slack
        if r > worst:
            worst = r
    return worst


@numba.njit(cache=True)
def accelerated_gradient(a, b, nx, ny, c, lam, ux, uy, allowed, slack, step, max_iterations, goal):
    """Nesterov's projected gradient on the dual min_{λ ≥ 0} ½|u + Gᵀλ|² - cᵀλ, restarted when the
    generalised gradient and the last move disagree; ``lam`` is the start and is updated in place.
    After the first iteration (a warm start that was already a solution ends there) and every
    CHECK_EVERY iterations the scaled residual of (λ, u + Gᵀλ) against (c, allowed, slack) is
    evaluated; returns (iterations, residual) once it is at most ``goal`` (1: within the tolerance) or
    after ``max_iterations``."""
    k = a.size
    y = lam.copy()
    vx, vy = np.empty(ux.size), np.empty(ux.size)
    theta = 1.0
    residual = np.inf
    for iteration in range(max_iterations):
        _push(a, b, nx, ny, y, ux, uy, vx, vy)
        theta_next = 0.5 * (1.0 + np.sqrt(1.0 + 4.0 * theta * theta))
        beta = (theta - 1.0) / theta_next
        disagreement = 0.0
        for j in range(k):
            bj, aj = b[j], a[j]  # (G v)_j written out: through a compiled helper this loop ran three times slower
            w = nx[j] * vx[bj] + ny[j] * vy[bj]
            if aj >= 0:
                w -= nx[j] * vx[aj] + ny[j] * vy[aj]
            new = y[j] - step * (w - c[j])
            if new < 0.0:
                new = 0.0
            disagreement += (y[j] - new) * (new - lam[j])
            y[j] = new + beta * (new - lam[j])
            lam[j] = new
        if not np.isfinite(disagreement):
            return iteration + 1, np.inf
        if disagreement > 0.0:  # O'Donoghue & Candès's gradient restart: drop the momentum
            theta = 1.0
            y[:] = lam
        else:
            theta = theta_next
        if iteration == 0 or (iteration + 1) % CHECK_EVERY == 0 or iteration == max_iterations - 1:
            _push(a, b, nx, ny, lam, ux, uy, vx, vy)
            residual = _scaled_residual(a, b, nx, ny, c, lam, vx, vy, allowed, slack)
            if residual <= goal:
                return iteration + 1, residual
    return max_iterations, residual
