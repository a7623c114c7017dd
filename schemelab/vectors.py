"""Per-cell vectors: arrays of shape (n, d), d ≤ 3, worked on column by column (rows through np.take).

numpy's reductions and broadcasts along a last axis of length 2 or 3 run element by element: on the
71 000 × 2 velocity of Example 2 at h = 0.3, ``np.linalg.norm(v, axis=1)`` takes 6 ms and
``v.max(axis=0)`` 6 ms where the same arithmetic on the d columns takes 0.5 and 0.3 ms (numpy 2.4),
and the rows ``v[index]`` of a third of its cells 0.85 ms where ``np.take`` takes 0.11 ms.
"""

from __future__ import annotations

import numpy as np


def squared_norms(x: np.ndarray) -> np.ndarray:
    """|x_i|² for each row of ``x``."""
    squares = x[:, 0] ** 2
    for k in range(1, x.shape[1]):
        squares += x[:, k] ** 2
    return squares


def norms(x: np.ndarray) -> np.ndarray:
    """|x_i| for each row of ``x``."""
    return np.sqrt(squared_norms(x))


def rows(x: np.ndarray, index: np.ndarray) -> np.ndarray:
    """``x[index]`` for an integer ``index``, through ``np.take`` (eight times faster on (n, 2) arrays)."""
    return np.take(x, index, axis=0)


def sums(x: np.ndarray) -> np.ndarray:
    """Σ_i x_i, shape (d,)."""
    return np.array([x[:, k].sum() for k in range(x.shape[1])])


def grouped_sums(index: np.ndarray, x: np.ndarray, n: int, weights: np.ndarray | None = None) -> np.ndarray:
    """Σ_{e : index_e = i} w_e x_e for i < n (w = 1 without ``weights``), shape (n, d): one bincount per column."""
    return np.stack([np.bincount(index, weights=x[:, k] if weights is None else weights * x[:, k], minlength=n)
                     for k in range(x.shape[1])], axis=1)


def midrange(x: np.ndarray) -> np.ndarray:
    """The centre of the bounding box of the rows, ½(max + min) per column, shape (d,)."""
    return np.array([0.5 * (x[:, k].max() + x[:, k].min()) for k in range(x.shape[1])])


def divided(x: np.ndarray, by: np.ndarray, index: np.ndarray) -> np.ndarray:
    """x_i / by_i on the rows of the integer ``index``, 0 elsewhere."""
    out = np.zeros_like(x)
    divisor = by[index]
    for k in range(x.shape[1]):
        out[index, k] = x[index, k] / divisor
    return out
