"""Contacts of rigid discs (d = 2) or rods (d = 1) of radius r between walls (scheme-notes §4).

A contact k joins bodies a_k and b_k (a_k = -1: a wall) along the unit normal n_k from a to b (for
a wall: the wall's inward normal). Its gap is D_k(q) = |q_b - q_a| - 2r (pairs) or the distance
from the disc to the wall minus r, and its gradient G_k = ∇_q D_k acts on the velocities (of unit
mass) as

    G_k·v = n_k·(v_b - v_a).

Maury's time step keeps the gaps non-negative at the end of the step: D_k + τ G_k·v ≥ 0, i.e.
G_k·v ≥ c_k = -D_k/τ; the lab asks for a small target gap t_k = min(m, D_k) instead of 0, so that
an approximate solution cannot overlap (see :mod:`._contact_solver`). Newton's impact law with restitution e (eq. (4), applied at velocity level
as Siconos does) replaces c_k on every contact that the free flight would close within the step
(D_k + τ G_k·u < t_k) by max((t_k - D_k)/τ, -e G_k·u): the pair leaves with at least e times its approach
speed, which keeps its gap positive too.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.spatial import cKDTree


@dataclass
class Contacts:
    """The candidate contacts of one step (see the module docstring)."""

    a: np.ndarray  # (K,) int, -1 for a wall
    b: np.ndarray  # (K,) int
    normal: np.ndarray  # (K, d)
    gap: np.ndarray  # (K,) D_k(qⁿ)
    key: np.ndarray  # (K,) int64, the same for the same pair or disc-wall contact on every step (sorted)

    @property
    def size(self) -> int:
        return self.a.size

    def apply(self, v: np.ndarray) -> np.ndarray:
        """G v: the normal relative velocities n_k·(v_b - v_a)."""
        pair, a = self.a >= 0, np.maximum(self.a, 0)
        out = np.zeros(self.size)
        for x in range(self.normal.shape[1]):  # by component: 6 times faster than on (K, d) arrays
            component = v[:, x]
            out += self.normal[:, x] * (component[self.b] - np.where(pair, component[a], 0.0))
        return out

    def subset(self, index: np.ndarray) -> "Contacts":
        """The contacts ``index`` (an integer array, in order)."""
        return Contacts(self.a[index], self.b[index], self.normal[index], self.gap[index], self.key[index])

    def matrix(self, n_bodies: int) -> sp.csr_matrix:
        """G as a sparse (K, N·d) matrix on the flattened velocities."""
        k, d = self.normal.shape
        rows = np.repeat(np.arange(k), d)
        cols_b = (self.b[:, None] * d + np.arange(d)).ravel()
        pairs = np.repeat(self.a >= 0, d)
        cols_a = (np.maximum(self.a, 0)[:, None] * d + np.arange(d)).ravel()
        values = self.normal.ravel()
        return sp.csr_matrix((np.concatenate([values, -values[pairs]]),
                              (np.concatenate([rows, rows[pairs]]), np.concatenate([cols_b, cols_a[pairs]]))),
                             shape=(k, n_bodies * d))

    def targets(self, margin: float) -> np.ndarray:
        """The gap each contact is asked to keep at the end of the step: min(m, D), never below 0 (a
        contact already closer than m is not pushed apart, only kept from approaching)."""
        return np.clip(self.gap, 0.0, margin)

    def rhs(self, u: np.ndarray, tau: float, restitution: float, margin: float = 0.0) -> np.ndarray:
        """c with G v ≥ c: (t - D)/τ for the target gap t = min(m, D), and Newton's law
        max((t - D)/τ, -e G u) on the contacts the free flight would close below t within the step."""
        target = self.targets(margin)
        c = (target - self.gap) / tau
        if restitution > 0:
            approach = self.apply(u)
            impacting = self.gap + tau * approach < target
            c[impacting] = np.maximum(c[impacting], -restitution * approach[impacting])
        return c


def find_contacts(q: np.ndarray, radius: float, lower: np.ndarray, upper: np.ndarray, reach: float) -> Contacts:
    """Pairs whose centres are closer than 2r + reach (scipy's cKDTree) and discs closer than r + reach
    to a wall; ``reach`` is τ times the largest relative speed that can occur in the step."""
    n, d = q.shape
    pairs = cKDTree(q).query_pairs(2 * radius + reach, output_type="ndarray")
    i, j = pairs[:, 0].astype(np.int64), pairs[:, 1].astype(np.int64)
    delta = q[j] - q[i]
    distance = np.linalg.norm(delta, axis=1)
    normal = delta / distance[:, None]
    gap = distance - 2 * radius
    keys = [i * (n + 2 * d) + j]
    a, b, normals, gaps = [i], [j], [normal], [gap]
    for axis in range(d):
        for side, (wall, sign) in enumerate(((lower[axis], 1.0), (upper[axis], -1.0))):
            wall_gap = sign * (q[:, axis] - wall) - radius
            near = np.flatnonzero(wall_gap < reach)
            wall_normal = np.zeros((near.size, d))
            wall_normal[:, axis] = sign
            a.append(np.full(near.size, -1, dtype=np.int64))
            b.append(near)
            normals.append(wall_normal)
            gaps.append(wall_gap[near])
            keys.append(near * (n + 2 * d) + n + 2 * axis + side)
    key = np.concatenate(keys)
    order = np.argsort(key)  # by disc, then partner: neighbouring contacts touch neighbouring memory
    return Contacts(np.concatenate(a)[order], np.concatenate(b)[order], np.concatenate(normals)[order],
                    np.concatenate(gaps)[order], key[order])


def wall_gaps(q: np.ndarray, radius: float, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """Smallest gap of each disc to the walls."""
    return np.minimum(q - lower, upper - q).min(axis=1) - radius
