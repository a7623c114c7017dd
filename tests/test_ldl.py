"""The sparse LDLᵀ of the dual Newton (schemelab_plugins.congestion._ldl) against scipy's sparse LU and by the properties of nested dissection."""

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from schemelab.errors import SolverError
from schemelab_plugins.congestion import _ldl as ldl


def grid_laplacian(k: int, rng, diagonal_neighbours: bool = True):
    """A weighted graph Laplacian plus a small shift on a k × k grid (8 or 4 neighbours), and the
    cells' integer coordinates."""
    points = np.stack(np.unravel_index(np.arange(k * k), (k, k)), axis=1)
    offsets = [(1, 0), (0, 1)] + ([(1, 1), (1, -1)] if diagonal_neighbours else [])
    rows, cols = [], []
    for dx, dy in offsets:
        x, y = points[:, 0] + dx, points[:, 1] + dy
        inside = (x >= 0) & (x < k) & (y >= 0) & (y < k)
        rows.append(np.flatnonzero(inside))
        cols.append(x[inside] * k + y[inside])
    rows, cols = np.concatenate(rows), np.concatenate(cols)
    w = rng.uniform(0.1, 2.0, rows.size)
    W = sp.coo_matrix((w, (rows, cols)), shape=(k * k,) * 2)
    W = W + W.T
    return (sp.diags(np.asarray(W.sum(axis=1)).ravel() + 1e-3) - W).tocsc(), points


def factor_of(A: sp.spmatrix, order: np.ndarray) -> ldl.Factor:
    upper = sp.triu(A.tocsc()[order][:, order], format="csc")
    upper.sort_indices()
    return ldl.Factor(upper.indptr, upper.indices, upper.data)


@pytest.mark.parametrize("diagonal_neighbours", [True, False])
def test_the_factor_solves_a_grid_laplacian_as_scipy_does(diagonal_neighbours):
    rng = np.random.default_rng(3)
    A, points = grid_laplacian(30, rng, diagonal_neighbours)
    order = ldl.nested_dissection(points, reach=1)
    assert np.array_equal(np.sort(order), np.arange(A.shape[0]))
    b = rng.normal(size=A.shape[0])
    x = np.empty_like(b)
    x[order] = factor_of(A, order).solve(b[order])
    reference = spla.spsolve(A, b)
    # the shift 1e-3 bounds the condition number by about 16/1e-3: round-off near 1e-12 relative
    assert np.abs(x - reference).max() <= 1e-10 * np.abs(reference).max()


def test_a_quasi_definite_matrix_is_factorised_with_negative_pivots():
    rng = np.random.default_rng(4)
    P, _ = grid_laplacian(8, rng)
    A = sp.random(20, P.shape[0], density=0.1, random_state=5)
    K = sp.bmat([[P, A.T], [A, -1e-2 * sp.identity(20)]], format="csc")
    order = np.arange(K.shape[0])
    factor = factor_of(K, order)
    assert (factor.D[:P.shape[0]] > 0).all() and (factor.D[P.shape[0]:] < 0).all()
    b = rng.normal(size=K.shape[0])
    assert np.allclose(K @ factor.solve(b), b, rtol=0, atol=1e-10 * np.abs(b).max())


def test_nested_dissection_has_less_fill_than_the_natural_order():
    rng = np.random.default_rng(6)
    A, points = grid_laplacian(60, rng)
    natural = factor_of(A, np.arange(A.shape[0])).nnz  # banded: up to 61 entries per column
    dissected = factor_of(A, ldl.nested_dissection(points, reach=1)).nnz
    assert natural > 55 * A.shape[0]
    assert dissected < 0.5 * natural


def test_the_slab_cuts_the_graph():
    # the last slab eliminated first in reverse: the final |slab| unknowns of the order separate
    # what comes before them into halves that no coupling joins
    rng = np.random.default_rng(7)
    A, points = grid_laplacian(41, rng)
    order = ldl.nested_dissection(points, reach=1)
    slab = order[-41:]  # the first cut of a 41 × 41 box is one column of 41 cells
    assert np.unique(points[slab, 0]).size == 1
    x = points[slab[0], 0]
    left, right = np.flatnonzero(points[:, 0] < x), np.flatnonzero(points[:, 0] > x)
    assert A[left][:, right].nnz == 0
    position = np.argsort(order)
    assert position[left].max() < position[right].min()  # one half, then the other, then the slab


def test_exact_zeros_off_the_diagonal_are_left_out():
    rng = np.random.default_rng(8)
    A, points = grid_laplacian(20, rng)
    order = ldl.nested_dissection(points, reach=1)
    upper = sp.triu(A[order][:, order], format="csc")
    upper.sort_indices()
    cut = upper.copy()
    cut.data[rng.random(cut.data.size) < 0.3] = 0.0
    cut.setdiag(upper.diagonal())
    kept = cut.copy()
    kept.eliminate_zeros()
    with_zeros = ldl.Factor(cut.indptr, cut.indices, cut.data)
    without = ldl.Factor(kept.indptr, kept.indices, kept.data)
    assert with_zeros.nnz == without.nnz < ldl.Factor(upper.indptr, upper.indices, upper.data).nnz
    b = rng.normal(size=A.shape[0])
    assert np.array_equal(with_zeros.solve(b), without.solve(b))


def test_a_zero_pivot_is_an_error_naming_its_column():
    upper = sp.csc_matrix(np.array([[1.0, 1.0], [0.0, 1.0]]))  # [[1, 1], [1, 1]]: singular
    with pytest.raises(SolverError, match="zero pivot in column 1 of 2"):
        ldl.Factor(upper.indptr, upper.indices, upper.data)


def test_upper_pattern_sums_the_contributions_as_a_coo_matrix_does():
    rng = np.random.default_rng(9)
    n, k = 50, 400
    a, b = rng.integers(0, n, k), rng.integers(0, n, k)
    row, col = np.minimum(a, b), np.maximum(a, b)
    coefficient, value = rng.normal(size=k), rng.normal(size=k)
    indptr, indices, by_entry, order = ldl.upper_pattern(row, col, n)
    entries = sp.csr_matrix((coefficient[order], order, by_entry), shape=(indices.size, k)) @ value
    assembled = sp.csc_matrix((entries, indices, indptr), shape=(n, n))
    reference = sp.coo_matrix((coefficient * value, (row, col)), shape=(n, n)).toarray()
    assert np.allclose(assembled.toarray(), reference, rtol=0, atol=1e-14)
    for j in range(n):  # rows sorted, the diagonal present and last
        column = indices[indptr[j]:indptr[j + 1]]
        assert np.all(np.diff(column) > 0) and column[-1] == j


def test_nested_dissection_needs_a_positive_reach():
    with pytest.raises(ValueError, match="reach must be positive, got 0"):
        ldl.nested_dissection(np.zeros((2, 2)), reach=0)


def test_a_lower_triangle_or_a_right_hand_side_of_the_wrong_length_is_refused():
    full = sp.csc_matrix(np.array([[2.0, 1.0], [1.0, 2.0]]))
    with pytest.raises(ValueError, match="below the diagonal"):
        ldl.Factor(full.indptr, full.indices, full.data)
    upper = sp.triu(full, format="csc")
    with pytest.raises(ValueError, match=r"b has shape \(3,\), the matrix is 2 × 2"):
        ldl.Factor(upper.indptr, upper.indices, upper.data).solve(np.ones(3))


def test_upper_pattern_refuses_a_contribution_below_the_diagonal():
    with pytest.raises(ValueError, match="not in the upper triangle"):
        ldl.upper_pattern(np.array([1]), np.array([0]), 2)
    with pytest.raises(ValueError, match="not in the upper triangle"):
        ldl.upper_pattern(np.array([0]), np.array([2]), 2)
