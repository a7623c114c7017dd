"""Sparse LDLᵀ of symmetric quasi-definite matrices, ordered by geometric nested dissection.

Step 3's Newton systems (:mod:`schemelab_plugins.congestion._dual_newton`) are graph Laplacians whose
unknowns sit at cells and couple only cells within a distance ``reach``. Such a graph is cut
by a slab of width ``reach``: the points on either side of it never touch. Ordering the two halves
first (recursively) and the slab last (George 1973, nested dissection) bounds the fill of the factor,
and costs a partition of the points instead of a graph elimination. On Step 3's systems of the
paper's Example 2 (h = 0.3, 1 900–4 800 unknowns) the factor has 31 000–99 000 entries where qdldl
(AMD, with the zero couplings in its pattern) has 36 000–119 000. It is no good for disc packings:
there the slab one contact wide holds too many discs, and the factor of the granular normal
equations had twice AMD's entries and three times its flops.

The factorisation is QDLDL's up-looking algorithm (Goulart, Stellato et al., the factoriser of OSQP),
compiled with numba, with its symbolic analysis (elimination tree and column counts) redone on
every call from the entries that are not exactly zero: a Newton system whose inactive couplings are
zeros is factorised without their fill, and no pattern has to be kept in step with the active set.
Indices are unsigned in the kernels (numba then indexes without the negative-index test: 1.6 times
faster, on a par with qdldl's C).
"""

from __future__ import annotations

import numba
import numpy as np

from schemelab.errors import SolverError

LEAF = 4  # a box at most LEAF·reach wide along every axis is not cut further
_INDEX = np.uint64


@numba.njit(cache=True)
def _dissect(points, reach, leaf):
    """The nested-dissection order of ``points`` (n, d): position -> point."""
    n, d = points.shape
    index = np.arange(n)
    order = np.empty(n, np.int64)
    end = n  # order is filled from its end: slab, right half, then left half (reversed post-order)
    if n == 0:
        return order
    lower, upper = np.empty((n, d)), np.empty((n, d))  # a stack of boxes [lower, upper)
    start, stop = np.empty(n + 1, np.int64), np.empty(n + 1, np.int64)
    for x in range(d):
        lower[0, x] = points[:, x].min()
        upper[0, x] = points[:, x].max() + reach
    start[0], stop[0] = 0, n
    top = 1
    while top:
        top -= 1
        lo, hi, first, last = lower[top].copy(), upper[top].copy(), start[top], stop[top]
        axis, width = 0, hi[0] - lo[0]
        for x in range(1, d):
            if hi[x] - lo[x] > width:
                axis, width = x, hi[x] - lo[x]
        if width <= leaf * reach or last - first <= 1:
            for k in range(last - 1, first - 1, -1):
                end -= 1
                order[end] = index[k]
            continue
        cut = lo[axis] + 0.5 * (width - reach)  # the slab [cut, cut + reach)
        # three-way partition of index[first:last]: left (< cut), slab, right (≥ cut + reach)
        below, k, above = first, first, last
        while k < above:
            c = points[index[k], axis]
            if c < cut:
                index[below], index[k] = index[k], index[below]
                below += 1
                k += 1
            elif c >= cut + reach:
                above -= 1
                index[above], index[k] = index[k], index[above]
            else:
                k += 1
        for k in range(above - 1, below - 1, -1):
            end -= 1
            order[end] = index[k]
        for part in range(2):  # pushed left then right: the right half is ordered after the slab's place
            lower[top], upper[top] = lo, hi
            if part == 0:
                upper[top, axis], start[top], stop[top] = cut, first, below
            else:
                lower[top, axis], start[top], stop[top] = cut + reach, above, last
            if stop[top] > start[top]:
                top += 1
    return order


def nested_dissection(points: np.ndarray, reach: float, leaf: int = LEAF) -> np.ndarray:
    """A fill-reducing order of unknowns located at ``points``.

    Parameters
    ----------
    points : ndarray, shape (n, d)
        Where each unknown sits.
    reach : float
        The largest distance along any axis between two coupled unknowns.
    leaf : int
        Boxes at most ``leaf·reach`` wide are not cut further.

    Returns
    -------
    ndarray, shape (n,)
        ``order[k]`` is the unknown eliminated k-th.
    """
    if not reach > 0:
        raise ValueError(f"nested_dissection: reach must be positive, got {reach}")
    return _dissect(np.ascontiguousarray(points, dtype=float), float(reach), int(leaf))


@numba.njit(cache=True)
def _upper_pattern(row, col, n):
    """The CSC pattern of the upper triangle summing the contributions (row_k ≤ col_k): see
    :func:`upper_pattern`. The contributions are put in (column, row) order by two stable counting
    sorts, by row then by column: linear in their number (a centre-of-mass multiplier's column holds
    a contribution of every edge of its cluster, which a sort within each column made quadratic)."""
    for k in range(col.size):
        if not 0 <= row[k] <= col[k] < n:
            raise ValueError("upper_pattern: a contribution is not in the upper triangle (0 <= row <= col < n)")
    by_row = np.empty(col.size, np.int64)
    fill = np.zeros(n + 1, np.int64)
    for k in range(row.size):
        fill[row[k] + 1] += 1
    for j in range(n):
        fill[j + 1] += fill[j]
    for k in range(row.size):
        by_row[fill[row[k]]] = k
        fill[row[k]] += 1
    starts = np.zeros(n + 1, np.int64)
    for k in range(col.size):
        starts[col[k] + 1] += 1
    for j in range(n):
        starts[j + 1] += starts[j]
    order = np.empty(col.size, np.int64)  # the contributions by column, then by row (ties as given)
    fill = starts[:n].copy()
    for a in range(col.size):
        k = by_row[a]
        order[fill[col[k]]] = k
        fill[col[k]] += 1
    indptr = np.empty(n + 1, np.int64)
    indices = np.empty(col.size + n, np.int64)
    by_entry = np.empty(col.size + n + 1, np.int64)
    nnz = 0
    by_entry[0] = 0
    for j in range(n):
        first, last = starts[j], starts[j + 1]
        indptr[j] = nnz
        a = first
        while a < last:
            r = row[order[a]]
            while a < last and row[order[a]] == r:
                a += 1
            indices[nnz] = r
            by_entry[nnz + 1] = a
            nnz += 1
        if nnz == indptr[j] or indices[nnz - 1] != j:  # a diagonal with no contribution
            indices[nnz] = j
            by_entry[nnz + 1] = last
            nnz += 1
    indptr[n] = nnz
    return indptr, indices[:nnz], by_entry[:nnz + 1], order


def upper_pattern(row: np.ndarray, col: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Assemble the pattern of a symmetric n × n matrix from contributions to its upper triangle.

    Parameters
    ----------
    row, col : ndarray of int, shape (K,)
        Where each contribution goes, ``row ≤ col``; repeated positions are summed.
    n : int

    Returns
    -------
    indptr, indices : ndarray
        The upper triangle in CSC form, rows sorted in each column, every diagonal present (last).
    by_entry, order : ndarray
        Entry e sums the contributions ``order[by_entry[e]:by_entry[e + 1]]`` (none for a diagonal
        no contribution reached), so that ``scipy.sparse.csr_matrix((c[order], x[order], by_entry))``
        maps the values x of contributions with coefficients c to the entries.
    """
    return _upper_pattern(np.asarray(row, dtype=np.int64), np.asarray(col, dtype=np.int64), int(n))


@numba.njit(cache=True)
def _factorise(Ap, Ai, Ax):
    """QDLDL's elimination tree, column counts and up-looking factorisation of the upper triangle
    (Ap, Ai, Ax), exact zeros off the diagonal left out. Returns (Lp, Li, Lx, D, status): status -1, or
    the column of the first zero pivot, or -2 when an entry lies below the diagonal.

    Every index is unsigned (a root of the elimination tree has the parent n)."""
    n = Ap.size - 1
    root = np.uint64(n)
    keep = np.empty(Ap[n], np.bool_)  # the entries kept: the diagonal and the non-zeros above it
    for j in range(root):
        for p in range(Ap[j], Ap[j + 1]):
            if Ai[p] > j:  # the factorisation would write past the columns it sized
                return Ap, Ai, Ax, np.zeros(n), np.int64(-2)
            keep[p] = Ai[p] == j or Ax[p] != 0.0
    etree = np.full(n, root)
    counts = np.zeros(n, _INDEX)
    visited = np.empty(n, _INDEX)
    for j in range(root):
        visited[j] = j
        for p in range(Ap[j], Ap[j + 1]):
            if not keep[p]:
                continue
            i = Ai[p]
            while visited[i] != j:
                if etree[i] == root:
                    etree[i] = j
                counts[i] += 1
                visited[i] = j
                i = etree[i]
    Lp = np.empty(n + 1, _INDEX)
    Lp[0] = 0
    for j in range(root):
        Lp[j + 1] = Lp[j] + counts[j]
    Li = np.empty(Lp[n], _INDEX)
    Lx = np.empty(Lp[n])
    D = np.zeros(n)
    used = np.zeros(n, np.bool_)
    pattern = np.empty(n, _INDEX)
    path = np.empty(n, _INDEX)
    next_free = Lp[:n].copy()
    y = np.zeros(n)
    for k in range(root):
        # the pattern of row k of L: the elimination-tree paths from the entries of column k
        size = 0
        diagonal = 0.0
        for p in range(Ap[k], Ap[k + 1]):
            if not keep[p]:
                continue
            b = Ai[p]
            if b == k:
                diagonal = Ax[p]
                continue
            y[b] = Ax[p]
            if used[b]:
                continue
            used[b] = True
            path[0] = b
            length = 1
            parent = etree[b]
            while parent < k and not used[parent]:  # a root's parent n is never < k
                used[parent] = True
                path[length] = parent
                length += 1
                parent = etree[parent]
            while length:
                length -= 1
                pattern[size] = path[length]
                size += 1
        for t in range(size - 1, -1, -1):  # y = L(:k, :k)⁻¹ a_k, then row k of L and D_k
            c = pattern[t]
            yc = y[c]
            end = next_free[c]
            for p in range(Lp[c], end):
                y[Li[p]] -= Lx[p] * yc
            entry = yc / D[c]
            Li[end] = k
            Lx[end] = entry
            diagonal -= yc * entry
            next_free[c] = end + 1
            y[c] = 0.0
            used[c] = False
        D[k] = diagonal
        if diagonal == 0.0:
            return Lp, Li, Lx, D, np.int64(k)
    return Lp, Li, Lx, D, np.int64(-1)


@numba.njit(cache=True)
def _solve(Lp, Li, Lx, D, x):
    n = D.size
    for i in range(n):
        value = x[i]
        for p in range(Lp[i], Lp[i + 1]):
            x[Li[p]] -= Lx[p] * value
    for i in range(n):
        x[i] /= D[i]
    for i in range(n - 1, -1, -1):
        value = x[i]
        for p in range(Lp[i], Lp[i + 1]):
            value -= Lx[p] * x[Li[p]]
        x[i] = value


def _unsigned(index: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(index, dtype=np.int64).view(_INDEX)


class Factor:
    """L D Lᵀ = A of a symmetric quasi-definite A, given by its upper triangle in CSC form.

    Parameters
    ----------
    indptr, indices : ndarray
        The pattern of the upper triangle (every column holds its diagonal), already in the order
        of elimination (see :func:`nested_dissection`).
    data : ndarray
        Its values; off-diagonal zeros are left out of the factor.

    Raises
    ------
    SolverError
        When a pivot D_k is exactly zero (A singular on the pattern).
    ValueError
        When an entry lies below the diagonal.
    """

    def __init__(self, indptr: np.ndarray, indices: np.ndarray, data: np.ndarray):
        self.n = indptr.size - 1
        self.Lp, self.Li, self.Lx, self.D, failed = _factorise(
            _unsigned(indptr), _unsigned(indices),
            np.ascontiguousarray(data, dtype=float))
        if failed == -2:
            raise ValueError("ldl.Factor: an entry lies below the diagonal; give the upper triangle only")
        if failed >= 0:
            raise SolverError(f"sparse LDLᵀ: zero pivot in column {failed} of {self.n}")

    @property
    def nnz(self) -> int:
        """Entries of L below the diagonal."""
        return int(self.Li.size)

    def solve(self, b: np.ndarray) -> np.ndarray:
        """A⁻¹ b."""
        x = np.array(b, dtype=float)
        if x.shape != (self.n,):
            raise ValueError(f"ldl.Factor.solve: b has shape {x.shape}, the matrix is {self.n} × {self.n}")
        _solve(self.Lp, self.Li, self.Lx, self.D, x)
        return x
