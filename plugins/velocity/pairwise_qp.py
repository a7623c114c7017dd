"""Step 1 as a sparse QP: the L2_ρ projection of v on the discrete cone M^c (Section 3.1, eq. (19)).

    ṽ = argmin Σ_{i∈I_ρ} ρ_i |ṽ_i - v_i|²
        s.t. ⟨ṽ_i - ṽ_j, x_i - x_j⟩ ≥ ((c - 1)/τ) |x_i - x_j|²   for the chosen pairs (i, j)

Pairs: ``all`` (the paper's formulation), ``neighbours`` (the 3^d - 1 neighbourhood)
or ``auto``: the pairs within 2τ max|ṽ - m|/(1 - c) (m the centre of the velocity
box), at least the neighbourhood. A pair farther apart satisfies its constraint
whatever the velocities in that box, so once the solution's own radius is covered
the restricted optimum is the all-pairs optimum (the radius is enlarged and the
QP solved again until it is). The QP splits over the connected components of the
pair graph; only components with a violated constraint are solved, the others
keep their velocity exactly.

With ``polish: true`` (default) the back-end's solution is refined on its active set and
kept only with a KKT certificate (:func:`schemelab.backends.polish_diagonal_qp`): interior-point
back-ends stop at a duality gap, which leaves the velocities only within about the
square root of it (2e-5 for piqp at a 1e-10 gap on the degenerate all-pairs QP); the
polished solution is the optimum to round-off.
"""

from dataclasses import dataclass
from typing import Literal

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from schemelab import backends, hookimpl, vectors
from schemelab.errors import SolverError
from schemelab.options import in_open_interval, option
from schemelab.steps import VelocityProjection, VelocityResult

VIOLATION_TOL = 1e-10  # relative to (1 - c)|x_i - x_j|/τ: below it a constraint counts as satisfied
MAX_STENCIL = 64  # grid offsets up to which the first check runs on shifted grid arrays, not on a pair list
WORKING_MARGIN = 0.5  # pairs whose relative violation at v exceeds -WORKING_MARGIN start in the working set
MAX_WORKING_SETS = 20  # working sets tried before the projection gives up


def half_stencil(dim: int, reach: float) -> np.ndarray:
    """The integer offsets o ≠ 0 with |o| ≤ reach (in cells) whose first non-zero entry is positive:
    one of o and -o, so that each pair of cells is met once."""
    n = int(np.floor(reach))
    lattice = np.stack(np.meshgrid(*[np.arange(-n, n + 1)] * dim, indexing="ij"), axis=-1).reshape(-1, dim)
    nonzero = lattice != 0
    first = lattice[np.arange(lattice.shape[0]), np.argmax(nonzero, axis=1)]
    return lattice[(np.sum(lattice**2, axis=1) <= reach**2) & (first > 0)]


def stencil_violation(grid, density: np.ndarray, velocity: np.ndarray, offsets: np.ndarray,
                      slope: float) -> tuple[float, int]:
    """The largest relative violation of (19) over the pairs of occupied cells at the given offsets, and
    their number, in one pass over the occupied cells per offset (no pair list).

    For cells i and j = i + o: -<v_i - v_j, n_ij> = <v_i - v_j, o>/|o| against (1 - c)|o|h/τ.
    """
    from ._stencil import stencil_violation as violation  # numba: imported by the runs that project

    occupied = density > 0
    cells = np.flatnonzero(occupied)
    return violation(cells, vectors.rows(grid.flat_index, cells), np.asarray(grid.shape, dtype=np.int64), grid.strides,
                     occupied, np.ascontiguousarray(velocity, dtype=float),
                     np.ascontiguousarray(offsets, dtype=np.int64), slope, grid.h)


class PairwiseQPVelocityProjection(VelocityProjection):
    name = "pairwise-qp"
    summary = "Step 1 as a sparse QP over pairs of occupied cells (all, neighbours or auto)"
    diagnostics = ("pairs", "qp_pairs", "solved_cells", "rounds", "iterations", "max_violation", "backend",
                   "polished")

    @dataclass
    class Options:
        c: float = option(0.1, "minimal relative distance kept between particles, in (0, 1)", in_open_interval(0, 1))
        pairs: Literal["auto", "neighbours", "all"] = option(
            "auto", "constrained pairs: auto (exact, by radius), neighbours (3^d - 1 cells) or all")
        backend: str | list[str] = backends.chain_option(["piqp", "clarabel", "osqp"],
                                                         "QP back-end or fallback chain, tried in order")
        polish: bool = option(True, "refine the back-end's solution on its active set, kept with a KKT certificate")

    def _pairs(self, x: np.ndarray, radius: float):
        if self.options.pairs == "all":
            i, j = np.triu_indices(len(x), 1)
            return i, j
        found = cKDTree(x).query_pairs(radius, output_type="ndarray")
        return found[:, 0], found[:, 1]

    def _velocity_radius(self, v: np.ndarray, tau: float) -> float:
        return 2 * tau * vectors.norms(v - vectors.midrange(v)).max() / (1 - self.options.c)

    def _constraints(self, x, radius, slope):
        """Pairs (i, j), unit normals n_ij and bounds (1 - c)|x_i - x_j|/τ of -<ṽ_i - ṽ_j, n_ij>."""
        i, j = self._pairs(x, radius)
        dx = x[i] - x[j]
        dist = np.linalg.norm(dx, axis=1)
        return i, j, dx / dist[:, None], slope * dist

    @staticmethod
    def _violation(v, i, j, normal, bound):
        """Relative violation of each pair's constraint (<= 0 when satisfied)."""
        return (-np.einsum("kd,kd->k", v[i] - v[j], normal) - bound) / bound

    def solve(self, density, velocity, ctx):
        occupied = np.flatnonzero(density > 0)
        info = {key: 0 for key in self.diagnostics} | {"max_violation": 0.0, "backend": ""}
        x, v, rho = vectors.rows(self.grid.flat_centres, occupied), vectors.rows(velocity, occupied), density[occupied]
        slope = (1 - self.options.c) / ctx.tau
        neighbour_radius = np.sqrt(self.grid.dim) * self.grid.h * (1 + 1e-9)
        radius = neighbour_radius
        if self.options.pairs == "auto":
            radius = max(radius, self._velocity_radius(v, ctx.tau) * (1 + 1e-9))
        result = v
        if self.options.pairs != "all":
            offsets = half_stencil(self.grid.dim, radius / self.grid.h)
            if offsets.shape[0] <= MAX_STENCIL:
                worst, info["pairs"] = stencil_violation(self.grid, density, velocity, offsets, slope)
                if worst <= VIOLATION_TOL:
                    return VelocityResult(velocity.copy(), info)
        while True:
            i, j, normal, bound = self._constraints(x, radius, slope)
            info["pairs"] = int(i.size)
            at_v = self._violation(v, i, j, normal, bound)
            if not (at_v > VIOLATION_TOL).any():
                break
            result = self._solve(v, rho, i, j, normal, bound, at_v, info, ctx)
            info["rounds"] += 1
            violation = float(max(self._violation(result, i, j, normal, bound).max(), 0.0))
            info["max_violation"] = violation
            if violation > self.VERIFY_TOL:
                raise SolverError(
                    f"velocity projection at step {ctx.step} (t = {ctx.t:g}): the {self.options.backend} solution "
                    f"violates the non-crossing constraints by {violation:.2e} (relative) > {self.VERIFY_TOL:g}")
            if self.options.pairs != "auto":
                break
            needed = self._velocity_radius(result, ctx.tau) * (1 + 1e-9)
            if needed <= radius:
                break  # every pair farther apart is satisfied: the all-pairs optimum
            radius = needed
            i, j, normal, bound = self._constraints(x, radius, slope)
            if self._violation(result, i, j, normal, bound).max() <= self.VERIFY_TOL:
                info["pairs"] = int(i.size)
                break  # feasible for the enlarged set and optimal for a relaxation of it
        projected = velocity.copy()
        projected[occupied] = result
        return VelocityResult(projected, info)

    def _solve(self, v, rho, i, j, normal, bound, at_v, info, ctx):
        """The optimum for the pairs (i, j), by working sets: the QP is posed on the violated pairs and
        those within WORKING_MARGIN of their bound (at v), on the components of their graph that hold
        a violated pair; it is a relaxation, so its solution is the optimum as soon as it satisfies
        every pair, and the pairs it violates join the set otherwise. Where pairs are many and
        collisions local (the paper's Example 1 at h = 0.3: 117 000 pairs over one connected support),
        the QP shrinks to the colliding zones."""
        violated = at_v > VIOLATION_TOL  # at_v: each pair's relative violation at v
        work = violated | (at_v > -WORKING_MARGIN)
        for _ in range(MAX_WORKING_SETS):
            result, polished = self._solve_set(v, rho, i[work], j[work], normal[work], bound[work],
                                               violated[work], info, ctx)
            missed = (self._violation(result, i, j, normal, bound) > VIOLATION_TOL) & ~work
            if not missed.any():
                info["polished"] += int(polished)  # rounds whose solution carries a KKT certificate
                return result
            work |= missed
        raise SolverError(f"velocity projection at step {ctx.step} (t = {ctx.t:g}): the working set of pairs "
                          f"kept growing ({MAX_WORKING_SETS} sets, {int(work.sum())} of {i.size} pairs)")

    def _solve_set(self, v, rho, i, j, normal, bound, violated, info, ctx):
        """Solve for δ = ṽ - v on the components of the pair graph that hold a violated pair."""
        n, d = v.shape
        graph = sp.coo_matrix((np.ones(i.size), (i, j)), shape=(n, n))
        _, labels = connected_components(graph, directed=False)
        active_labels = np.unique(labels[i[violated]])
        active = np.isin(labels, active_labels)
        cells = np.flatnonzero(active)
        keep = active[i]
        i, j, normal, bound = i[keep], j[keep], normal[keep], bound[keep]
        local = np.full(n, -1)
        local[cells] = np.arange(cells.size)
        li, lj = local[i], local[j]
        rows = np.repeat(np.arange(i.size), d)
        comps = np.tile(np.arange(d), i.size)
        # -<δ_i - δ_j, n> <= bound + <v_i - v_j, n>
        G = sp.coo_matrix(
            (np.concatenate([-normal.ravel(), normal.ravel()]),
             (np.concatenate([rows, rows]), np.concatenate([li.repeat(d) * d + comps, lj.repeat(d) * d + comps]))),
            shape=(i.size, cells.size * d),
        )
        h = bound + np.einsum("kd,kd->k", v[i] - v[j], normal)
        P = sp.diags(np.repeat(2 * rho[cells], d))
        try:
            solution = backends.solve_qp(P, np.zeros(cells.size * d), G, h, backends=self.options.backend,
                                         what="velocity projection QP", ctx=ctx)
        except SolverError as exc:
            # The back-ends' tolerances are absolute: a cloud of dust (ρ from 1e-13 to 5e-3, the head-on
            # squares at h = 0.075) failed in piqp, Clarabel and OSQP, and each solves it with the cost
            # divided by its largest weight (the same minimiser; the polish's certificate is relative).
            # Only then: scaled, the back-ends stop elsewhere within their tolerances, which moves the
            # runs whose Step 1 is not polished to an exact optimum.
            P = P / P.diagonal().max()
            try:
                solution = backends.solve_qp(P, np.zeros(cells.size * d), G, h, backends=self.options.backend,
                                             what="velocity projection QP (cost scaled to 1)", ctx=ctx)
            except SolverError as scaled:
                raise SolverError(f"velocity projection at step {ctx.step} (t = {ctx.t:g}) on {cells.size} cells "
                                  f"and {i.size} pairs: {exc}; {scaled}") from None
        info["backend"] = solution.backend
        delta, polished = solution.x, False
        if self.options.polish:
            delta, polished = backends.polish_diagonal_qp(P.diagonal(), G, h, delta, solution.z, scale=bound.max())
        info["solved_cells"], info["qp_pairs"] = int(cells.size), int(i.size)
        info["iterations"] += max(solution.iterations, 0)
        result = v.copy()
        result[cells] += delta.reshape(cells.size, d)
        return result, polished


@hookimpl
def schemelab_register_steps(register):
    register(PairwiseQPVelocityProjection)
