"""The compiled kernels of the granular projection's projected Gauss–Seidel (see :mod:`._contact_solver`).

The sweeps are sequential by nature (each contact's update uses the velocities the previous one
changed), so they are loops compiled with numba; this module is imported on the first solve, so
that loading the plugins does not import numba.
"""

import numba
import numpy as np

CHECK_EVERY = 4  # sweeps between two residual evaluations


@numba.njit(cache=True)
def scaled_residual(a, b, normal, c, lam, v, allowed, slack):
    worst = 0.0
    for k in range(a.size):
        w = -c[k]
        for x in range(normal.shape[1]):
            w += normal[k, x] * v[b[k], x]
            if a[k] >= 0:
                w -= normal[k, x] * v[a[k], x]
        r = -w / allowed[k] if w < 0 else min(lam[k], w) / slack
        if r > worst:
            worst = r
    return worst


@numba.njit(cache=True)
def sweeps(a, b, normal, c, lam, v, allowed, slack, max_sweeps):
    """Symmetric projected Gauss–Seidel sweeps on λ, updating v = u + Gᵀλ in place, until the scaled
    residual is at most 1; returns (sweeps, residual)."""
    n_contacts, d = normal.shape
    residual = np.inf
    for sweep in range(max_sweeps):
        for step in range(n_contacts):
            k = step if sweep % 2 == 0 else n_contacts - 1 - step
            w = -c[k]
            for x in range(d):
                w += normal[k, x] * v[b[k], x]
                if a[k] >= 0:
                    w -= normal[k, x] * v[a[k], x]
            new = lam[k] - w / (2.0 if a[k] >= 0 else 1.0)
            if new < 0.0:
                new = 0.0
            delta = new - lam[k]
            if delta != 0.0:
                lam[k] = new
                for x in range(d):
                    v[b[k], x] += delta * normal[k, x]
                    if a[k] >= 0:
                        v[a[k], x] -= delta * normal[k, x]
        if (sweep + 1) % CHECK_EVERY == 0 or sweep == max_sweeps - 1:
            residual = scaled_residual(a, b, normal, c, lam, v, allowed, slack)
            if residual <= 1.0:
                return sweep + 1, residual
    return max_sweeps, residual


@numba.njit(cache=True)
def velocities(a, b, normal, lam, u):
    """u + Gᵀλ (unit masses)."""
    v = u.copy()
    for k in range(a.size):
        for x in range(normal.shape[1]):
            v[b[k], x] += lam[k] * normal[k, x]
            if a[k] >= 0:
                v[a[k], x] -= lam[k] * normal[k, x]
    return v
