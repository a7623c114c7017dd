"""Neighbour-restricted discrete projection on K = {ρ ≤ 1} (Step 3 of Section 3.1), on a certified region.

Private module of the congestion plugins (neighbour-qp, neighbour-lp, exact-ot) and of the
jko-transport model: the region certificate, the assembly of the flux constraints and the base
class of the neighbour projectors.

Unknowns are the fluxes ζ_ij ≥ 0 from an occupied cell i to each of its 3^d - 1
neighbours j; the mass that stays, ζ_ii = ρ̃_i - Σ_{j≠i} ζ_ij ≥ 0, is eliminated
(an explicit zero-cost stay variable makes the QP singular). Constraints:

    Σ_{j≠i} ζ_ij ≤ ρ̃_i                                     (stay ≥ 0)
    ρ_j = ρ̃_j - Σ_{k≠j} ζ_jk + Σ_{i≠j} ζ_ij ≤ 1             (capacity)

The cost, the paper's (13) or Remark 4's straight cost, is a subclass's :meth:`NeighbourProjection.solve_restricted`.

Region. The problem is solved only over a region R of source cells, fluxes leaving
R to R ∪ N(R), capacities on R ∪ N(R). With p_j ≥ 0 the capacity multipliers, a
flux i → j is optimal only if p_i exceeds p_j; fluxes out of cells with p = 0 vanish
at the optimum. So the restricted optimum, extended by zero fluxes, is optimal for
the full problem as soon as every cell outside R has p = 0, which complementary
slackness guarantees where its final density is below 1. R starts as the
saturated zone (ρ̃ ≥ 1 - SAT_TOL) connected to the over-congested cells, is
grown by rings until the mass of R ∪ N(R) fits its capacity and the problem is
feasible, and after each solve absorbs every cell of N(R) that ended saturated
(with the saturated zone attached to it), until none does.
"""

from __future__ import annotations

import abc
from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property
from typing import Literal

import numpy as np
import scipy.sparse as sp

from schemelab import backends
from schemelab.errors import InfeasibleProjection, SolverError
from schemelab.grid import Grid
from schemelab.options import option, positive
from schemelab.steps import CongestionProjection, Plan, StepContext

OVER_TOL = CongestionProjection.OVER_TOL
SAT_TOL = CongestionProjection.SAT_TOL
CAPACITY_TOL = CongestionProjection.CAPACITY_TOL
MAX_FAILED_GROWTHS = 3  # rings added after back-end failures before feasibility is tested


class NeedsSlack(SolverError):
    """A solver failed on a region it may solve once the region is larger; ``fallback()`` solves this
    region with the solvers left, for when the region cannot grow any more."""

    def __init__(self, message: str, fallback: Callable[[], tuple]):
        super().__init__(message)
        self.fallback = fallback


@dataclass
class NeighbourProblem:
    """The restricted problem handed to a cost's solver; fluxes are in density units."""

    sources: np.ndarray  # occupied cells of R
    cells: np.ndarray  # R ∪ N(R): cells with a capacity row
    edge_source: np.ndarray
    edge_target: np.ndarray
    edge_offset: np.ndarray  # (m, d), in cells
    density: np.ndarray  # ρ̃ on the whole grid
    grid_shape: tuple[int, ...]  # of the grid whose flat cells the indices are (C order)
    capacity: bool = True  # with the capacity rows ρ_j ≤ 1
    edge_group: np.ndarray | None = None  # per edge, its centre-of-mass constraint Σ_{e ∈ k} ζ_e o_e = 0 (-1: none)

    @property
    def n_groups(self) -> int:
        return 0 if self.edge_group is None or self.edge_group.size == 0 else int(self.edge_group.max()) + 1

    @cached_property
    def incidence(self) -> tuple[np.ndarray, np.ndarray]:
        """Each edge's constraint coefficients, the one assembly of the problem's constraints:
        ``(columns, coefficients)``, (m, width), over the dual variables (the capacity multipliers p on
        ``cells``, then the stay multipliers q on ``sources``, then λ, d per centre-of-mass group).
        Edge e from i to j has a_e = e_{p_i} − e_{p_j} − e_{q_i} (− o_e on λ_k); an edge in no group has
        explicit zeros on λ_0, so that every row has the same width (the dual Newton's CSR layout).
        The primal's G is −Aᵀ with its rows reordered (:attr:`G`)."""
        cells, sources, m = self.cells, self.sources, self.edge_source.size
        position = np.full(self.density.size, -1, dtype=np.int64)  # -1: no capacity row (``capacity`` off)
        position[cells] = np.arange(cells.size)
        columns = np.empty((m, 3), dtype=np.int64)
        columns[:, 0] = position[self.edge_source]
        columns[:, 1] = position[self.edge_target]
        position[sources] = np.arange(cells.size, cells.size + sources.size)  # now the stay multipliers'
        columns[:, 2] = position[self.edge_source]
        coefficients = np.empty((m, 3))
        coefficients[:] = (1.0, -1.0, -1.0)
        if self.n_groups:
            d, group = self.edge_offset.shape[1], self.edge_group
            balance = cells.size + sources.size + d * np.maximum(group, 0)[:, None] + np.arange(d)
            columns = np.column_stack([columns, balance])
            coefficients = np.column_stack([coefficients, np.where((group >= 0)[:, None], -self.edge_offset, 0.0)])
        return columns, coefficients

    @cached_property
    def G(self) -> sp.csr_matrix:
        """The constraint matrix of G ζ ≤ h, −Aᵀ of :attr:`incidence` reordered: stay rows (sources),
        capacity rows (cells; empty without ``capacity``), then each centre-of-mass equality as the two
        rows ±Σ_{e ∈ k} ζ_e o_e ≤ 0."""
        columns, coefficients = self.incidence
        nc, ns, m = self.cells.size, self.sources.size, self.edge_source.size
        edge = np.broadcast_to(np.arange(m)[:, None], columns.shape)
        is_capacity, is_stay = columns < nc, (columns >= nc) & (columns < nc + ns)  # a -1 is "capacity", dropped
        is_balance = columns >= nc + ns
        if self.n_groups:
            is_balance &= (self.edge_group >= 0)[:, None]  # not the explicit zeros of ungrouped edges
        keep = is_stay | is_balance | (is_capacity if self.capacity else False)
        # row of G: stay rows first (q), then capacity (p), then the + balance rows (λ)
        row = np.where(is_stay, columns - nc, np.where(is_capacity, columns + ns, columns))
        rows, cols, values = [row[keep]], [edge[keep]], [-coefficients[keep]]
        n_rows = nc + ns
        if self.n_groups:
            n_balance = self.edge_offset.shape[1] * self.n_groups
            rows.append(row[is_balance] + n_balance)
            cols.append(edge[is_balance])
            values.append(coefficients[is_balance])
            n_rows += 2 * n_balance
        return sp.csr_matrix((np.concatenate(values), (np.concatenate(rows), np.concatenate(cols))),
                             shape=(n_rows, m))

    @cached_property
    def h(self) -> np.ndarray:
        balance = np.zeros(2 * self.edge_offset.shape[1] * self.n_groups)
        return np.concatenate([self.density[self.sources], 1.0 - self.density[self.cells], balance])

    @property
    def n_stay_rows(self) -> int:
        return self.sources.size

    @property
    def flux_scale(self) -> float:
        """The largest excess max(ρ̃ - 1): fluxes in these units are O(1), whatever the excess.

        Back-ends' tolerances are absolute; without this a problem with an excess of 1e-6 is
        "solved" at a duality gap larger than its whole objective.
        """
        return float(max(self.density[self.cells].max(initial=1.0) - 1.0, OVER_TOL))


#: solve(problem, ctx) -> (fluxes, capacity multipliers or None, QPSolution)
NeighbourSolver = Callable[[NeighbourProblem, StepContext], tuple[np.ndarray, np.ndarray | None, backends.QPSolution]]


def attached_zone(labels: np.ndarray, cells: np.ndarray) -> np.ndarray:
    """``cells`` together with every saturated component (labels of :meth:`Grid.components`) they touch."""
    touched = np.unique(labels[cells])
    zone = np.isin(labels, touched[touched >= 0])
    zone[cells] = True
    return np.flatnonzero(zone)


def assemble(grid: Grid, density: np.ndarray, region: np.ndarray, offsets: np.ndarray | None = None,
             capacity: bool = True) -> NeighbourProblem:
    """Assemble the restricted problem for the source region ``region`` (sorted flat cells).

    ``offsets``: the neighbours a flux may go to (default the 3^d - 1 neighbourhood);
    ``capacity``: with the capacity rows ρ_j ≤ 1 (without, only the stay rows: the JKO transport).
    """
    sources = region[density[region] > 0]
    src, tgt, off = grid.neighbours(sources, offsets)
    cells = grid.union(grid.neighbourhood(region), tgt) if capacity else np.zeros(0, int)  # tgt: wider offsets
    return NeighbourProblem(sources, cells, src, tgt, off, density, grid.shape, capacity)


def feasible(problem: NeighbourProblem) -> bool:
    """Whether any plan satisfies the restricted constraints (an independent LP with HiGHS).

    Posed in the same flux units as the cost solvers see (see ``flux_scale``).
    """
    try:
        backends.solve_lp(np.zeros(problem.edge_source.size), problem.G, problem.h / problem.flux_scale,
                          lb=np.zeros(problem.edge_source.size), backends="scipy-highs")
        return True
    except SolverError:
        return False


def project_on_neighbours(grid: Grid, density: np.ndarray, ctx: StepContext, solve: NeighbourSolver,
                          region_mode: str = "auto", flux_tol: float = 1e-11, where: str = "projection",
                          offsets: np.ndarray | None = None, seed: np.ndarray | None = None,
                          prepare: Callable[[NeighbourProblem], NeighbourProblem] | None = None) -> Plan:
    """The discrete projection of an over-congested ``density`` as a :class:`Plan` (see the module
    docstring); the caller (:class:`CongestionProjection`) verifies it.

    ``seed``: cells to put in the first region besides the over-congested ones (the previous step's
    pressure support, which saves region rounds); any region is certified the same way.
    ``prepare``: adds constraints to each restricted problem (the centre-of-mass ones).
    """
    from . import _plan as plan_kernels  # numba: imported by the runs that project

    info = {"region_cells": 0, "rounds": 0, "iterations": 0, "residual": 0.0}
    over = density > 1 + OVER_TOL
    occupied = density > 0
    saturated = (density >= 1 - SAT_TOL) | over
    labels = grid.components(saturated)

    def with_attached_zone(cells: np.ndarray) -> np.ndarray:
        return attached_zone(labels, cells)

    def context(extra=""):
        excess = (density[over] - 1).sum() * grid.cell_volume
        return f"{where}: max ρ̃ = {density.max():.6g}, excess mass {excess:.4g}{extra}"

    if region_mode == "full":
        region = np.flatnonzero(occupied)
    else:
        region = with_attached_zone(np.flatnonzero(over) if seed is None else grid.union(np.flatnonzero(over), seed))

    def grow(region):
        bigger = with_attached_zone(grid.neighbourhood(region))
        if bigger.size == region.size:
            raise InfeasibleProjection(context(
                "; the mass cannot be redistributed moving at most one cell per step inside the domain "
                "(is the congested zone against the domain boundary?); enlarge the domain or reduce time.tau"))
        return bigger

    failures = 0
    while True:
        info["rounds"] += 1
        problem = assemble(grid, density, region, offsets)
        if prepare is not None:
            problem = prepare(problem)
        if density[problem.cells].sum() > problem.cells.size * (1 + CAPACITY_TOL):
            region = grow(region)
            continue
        try:
            fluxes, multipliers, solution = solve(problem, ctx)
        except SolverError as exc:
            # A barely feasible region (capacity matched exactly) defeats interior-point back-ends
            # and Newton: a larger region gives them slack and is certified the same way.
            failures += 1
            if failures <= MAX_FAILED_GROWTHS:
                try:
                    region = grow(region)
                    continue
                except InfeasibleProjection:
                    pass
            try:
                if not isinstance(exc, NeedsSlack):
                    raise exc
                fluxes, multipliers, solution = exc.fallback()  # the solvers left, on this region
            except SolverError as last:
                if feasible(problem):
                    raise SolverError(context(f" on {problem.sources.size} cells: {last}")) from None
                region = grow(region)
                continue
        info["iterations"] += max(solution.iterations, 0)
        if not solution.exact_zeros:  # interior-point noise; Newton's small fluxes are real, and dropping
            fluxes = np.where(fluxes > flux_tol, fluxes, 0.0)  # them would move the centres of mass kept
        out = np.bincount(problem.edge_source, weights=fluxes, minlength=grid.size)
        over_spent = out > density  # a source cannot send more than it holds: scale its fluxes down
        if over_spent.any():
            scale = np.ones(grid.size)
            scale[over_spent] = density[over_spent] / out[over_spent]
            fluxes = fluxes * scale[problem.edge_source]
            out = np.bincount(problem.edge_source, weights=fluxes, minlength=grid.size)
        projected = plan_kernels.projected_density(density, out, problem.edge_target, fluxes)
        if region_mode == "full":
            break
        rim = np.setdiff1d(problem.cells, region, assume_unique=True)
        newly_saturated = rim[projected[rim] >= 1 - SAT_TOL]
        if newly_saturated.size == 0:
            break
        region = with_attached_zone(grid.union(region, newly_saturated))

    worst = projected.max()
    info.update(region_cells=int(problem.sources.size), backend=solution.backend, status=solution.status,
                residual=max(float(worst) - 1.0, 0.0))
    source, target, mass, displacement = plan_kernels.plan_arrays(
        problem.edge_source, problem.edge_target, problem.edge_offset, fluxes, density, out, grid.h)
    pressure = None
    if multipliers is not None:
        pressure = np.zeros(grid.size)
        pressure[problem.cells] = np.maximum(multipliers, 0.0) * grid.h**2 / 2
    return Plan(source, target, mass, displacement, pressure, info)


class NeighbourProjection(CongestionProjection):
    """Base of the neighbour-restricted projectors; a subclass supplies the cost through
    :meth:`solve_restricted`."""

    diagnostics = ("max_density", "region_cells", "rounds", "iterations", "residual", "backend", "status")

    @dataclass
    class Options:
        region: Literal["auto", "full"] = option(
            "auto", "auto: the certified region around the congestion; full: every occupied cell")
        flux_tol: float = option(1e-11, "fluxes of a QP back-end below this (density units) are its noise and "
                                        "dropped (newton's zeros are exact)", positive)
        neighbourhood: Literal[4, 8] = option(
            8, "8: fluxes to the 3^d - 1 cells sharing a face, an edge or a vertex (the paper's); 4: to the 2d "
               "cells sharing a face only (4 in 2D, 6 in 3D; the same 2 in 1D)")

    @abc.abstractmethod
    def solve_restricted(self, problem: NeighbourProblem, ctx: StepContext):
        """Return (fluxes, capacity multipliers or None, QPSolution) for the restricted problem."""

    def prepare(self, problem: NeighbourProblem) -> NeighbourProblem:
        """The restricted problem as this projector poses it (by default as assembled)."""
        return problem

    def solve(self, density, ctx, where):
        seed = None if ctx.pressure is None else self.grid.neighbourhood(np.flatnonzero(ctx.pressure > 0))
        return self.project_on_stencil(density, ctx, where, reach=1, seed=seed)

    def project_on_stencil(self, density, ctx, where, reach: int, seed: np.ndarray | None = None) -> Plan:
        """:func:`project_on_neighbours` with this projector's cost and options, fluxes to the cells
        of the ``neighbourhood`` within ``reach`` cells (1: the paper's)."""
        offsets = self.grid.neighbour_offsets(faces_only=self.options.neighbourhood == 4, reach=reach)
        return project_on_neighbours(self.grid, density, ctx, self.solve_restricted, self.options.region,
                                     self.options.flux_tol, where=where, offsets=offsets, seed=seed,
                                     prepare=self.prepare)
