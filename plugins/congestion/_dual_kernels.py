"""The dual Newton method's evaluations over the edges, compiled with numba.

Private module of :mod:`schemelab_plugins.congestion._dual_newton`. Every quantity of that method is a
sum over the edges e of the constraint row a_e, given as ``(columns, coefficients)`` (m, width)
(:attr:`NeighbourProblem.incidence`; a column -1 is no variable): the slacks s = A x, the
gradient Aᵀ(w s₊) + c, the curvature (A∘A)ᵀ weight and the Newton matrix Σ_e weight_e a_e a_eᵀ.
Written as one pass over the edges each, in the order of scipy's CSR and CSC products they replace
(the same sums, term by term), they spare the temporaries of a dozen array expressions per Newton
iteration: on Example 2's regions at h = 0.3 (35 000 edges) those expressions cost as much as the
Newton systems' factorisations.
"""

from __future__ import annotations

import numba
import numpy as np

from ._ldl import _solve, _upper_pattern


@numba.njit(cache=True)
def evaluate(columns, coefficients, w, linear, x):
    """``(f, s)``: the slacks s = A x and the dual objective f = ½ Σ_e w_e (s_e)₊² + linear·x."""
    m, width = columns.shape
    s = np.empty(m)
    quadratic = 0.0
    for e in range(m):
        value = 0.0
        for k in range(width):
            c = columns[e, k]
            if c >= 0:
                value += coefficients[e, k] * x[c]
        s[e] = value
        if value > 0.0:
            quadratic += w[e] * value * value
    f = 0.0
    for i in range(x.size):
        f += linear[i] * x[i]
    return 0.5 * quadratic + f, s


@numba.njit(cache=True)
def derivatives(columns, coefficients, w, s, linear):
    """``(gradient, curvature, weight)`` at the slacks ``s``: ∇f = Aᵀ(w s₊) + linear, the generalised
    Hessian's edge weights weight_e = w_e · (1 if s_e > 0, ½ if s_e = 0, else 0) (exact ties count half)
    and its diagonal Σ_e weight_e a_e²."""
    m, width = columns.shape
    n = linear.size
    gradient = np.zeros(n)
    curvature = np.zeros(n)
    weight = np.empty(m)
    for e in range(m):
        flux = w[e] * s[e] if s[e] > 0.0 else 0.0
        weight[e] = w[e] if s[e] > 0.0 else (0.5 * w[e] if s[e] == 0.0 else 0.0)
        for k in range(width):
            c = columns[e, k]
            if c >= 0:
                a = coefficients[e, k]
                gradient[c] += a * flux
                curvature[c] += a * a * weight[e]
    for i in range(n):
        gradient[i] += linear[i]
    return gradient, curvature, weight


@numba.njit(cache=True)
def arc_point(x, step, alpha, n_bounded, gradient):
    """``(x(α), ∇f·(x(α) - x))``: the point x(α) = P(x + α step) of the projection arc (the first
    ``n_bounded`` variables kept ≥ 0) and the decrease the gradient predicts along it."""
    trial = np.empty(x.size)
    predicted = 0.0
    for i in range(x.size):
        value = x[i] + alpha * step[i]
        if i < n_bounded and value < 0.0:
            value = 0.0
        trial[i] = value
        predicted += gradient[i] * (value - x[i])
    return trial, predicted


@numba.njit(cache=True)
def newton_pattern(columns, coefficients, index, n):
    """The pattern of the Newton matrix Σ_e weight_e a_e a_eᵀ on the n variables that ``index`` places
    (a variable's position in the system, -1 for none), and how its entries sum the edge weights:
    ``(indptr, indices, by_entry, edge, sign)``, the upper triangle in CSC form (:func:`._ldl.upper_pattern`)
    with entry t receiving Σ sign[q] · weight[edge[q]] over q in by_entry[t]:by_entry[t + 1]."""
    m, width = columns.shape
    size = m * (width * (width - 1) // 2)
    row = np.empty(size, np.int64)
    col = np.empty(size, np.int64)
    edge = np.empty(size, np.int64)
    sign = np.empty(size)
    k = 0
    for a in range(width):  # by pair of columns, then by edge: the order of the contributions' sums
        for b in range(a + 1, width):
            for e in range(m):
                ca, cb = columns[e, a], columns[e, b]
                if ca < 0 or cb < 0:
                    continue
                u, v = index[ca], index[cb]
                if u < 0 or v < 0 or u == v:
                    continue
                product = coefficients[e, a] * coefficients[e, b]
                if product != 0.0:
                    row[k], col[k], edge[k], sign[k] = min(u, v), max(u, v), e, product
                    k += 1
    indptr, indices, by_entry, order = _upper_pattern(row[:k], col[:k], n)
    return indptr, indices, by_entry, edge[order], sign[order]


@numba.njit(cache=True)
def newton_values(indptr, indices, by_entry, sign, edge, weight, free, diagonal, rhs_full, variables):
    """The values of a Newton system on its upper-triangle pattern and its right-hand side.

    Entry t sums sign·weight over its contributions ``by_entry[t]:by_entry[t + 1]`` where both its
    variables are free (a held variable keeps a unit diagonal and no coupling); the diagonal of a
    free variable is ``diagonal`` (curvature + regularisation). The right-hand side is ``rhs_full``
    at the free variables, 0 at the held ones."""
    n = indptr.size - 1
    data = np.empty(indices.size)
    rhs = np.empty(n)
    for j in range(n):
        for t in range(indptr[j], indptr[j + 1]):
            i = indices[t]
            if i == j:
                data[t] = diagonal[variables[j]] if free[j] else 1.0
            elif free[i] and free[j]:
                value = 0.0
                for q in range(by_entry[t], by_entry[t + 1]):
                    value += sign[q] * weight[edge[q]]
                data[t] = value
            else:
                data[t] = 0.0
        rhs[j] = rhs_full[variables[j]] if free[j] else 0.0
    return data, rhs


@numba.njit(cache=True)
def _symmetric_product(indptr, indices, data, x):
    """A x for the symmetric A given by its upper triangle in CSC form."""
    y = np.zeros(x.size)
    for j in range(indptr.size - 1):
        for t in range(indptr[j], indptr[j + 1]):
            i = indices[t]
            y[i] += data[t] * x[j]
            if i != j:
                y[j] += data[t] * x[i]
    return y


@numba.njit(cache=True)
def preconditioned_cg(indptr, indices, data, rhs, Lp, Li, Lx, D, tol, max_iterations):
    """``(x, converged)``: conjugate gradients on A x = rhs (A by its upper triangle in CSC form),
    preconditioned by the LDLᵀ factor (Lp, Li, Lx, D) of a nearby matrix, to ‖r‖∞ ≤ tol ‖rhs‖∞."""
    target = tol * np.abs(rhs).max()
    x = rhs.copy()
    _solve(Lp, Li, Lx, D, x)
    r = rhs - _symmetric_product(indptr, indices, data, x)
    if np.abs(r).max() <= target:
        return x, True
    z = r.copy()
    _solve(Lp, Li, Lx, D, z)
    p = z.copy()
    rz = r @ z
    for _ in range(max_iterations):
        q = _symmetric_product(indptr, indices, data, p)
        alpha = rz / (p @ q)
        x += alpha * p
        r -= alpha * q
        if np.abs(r).max() <= target:
            return x, True
        z[:] = r
        _solve(Lp, Li, Lx, D, z)
        previous, rz = rz, r @ z
        p = z + (rz / previous) * p
    return x, False
