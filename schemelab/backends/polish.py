"""Refinement of an interior-point solution of a QP with a diagonal Hessian (Step 1's polish)."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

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
