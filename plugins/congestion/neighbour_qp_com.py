"""Step 3 with the cost (13) and the centre of mass of each congested cluster kept (issue 14, candidate 2).

The neighbour QP (13) moves the centre of mass: Step 4 then gives the plan's mean displacement
as a velocity, and the momentum error of a step is exactly mass × that shift / τ (README, "What the
scheme does"). The exact W2 projection on K = {ρ ≤ 1} keeps the centre of mass of a saturated
zone away from the walls: its map is Id - ∇π with π = 0 on the zone's boundary, so
∫_zone ∇π = ∮ π n = 0. This projector adds that property to (13) as d linear constraints per
cluster k (a connected component of the region's occupied cells):

    Σ_{e ∈ E_k} ζ_e (x_j - x_i) = 0,

E_k the fluxes out of the cluster's cells. A cluster with a cell on the domain's boundary is
pushed by the wall, and the exact projection moves its centre of mass too: its constraint is
dropped, and counted in the diagnostic ``wall_clusters``. The constraints can also be infeasible
with one-cell moves: the flux across any cut of a saturated block is at most the mass of the
cell before it, so an overlap that the exact projection resolves by pushing more than one cell's
mass out of one end of the block has no neighbour plan that keeps the centre of mass (two unequal
blocks at τ|v|/h = 1: the overlap is two cells, the short block's end would have to send 1.35).
Then (the restricted problem is infeasible with the constraints, feasible without, by HiGHS) the
step is solved again with moves of up to two cells (``widen``: offsets |o|∞ ≤ 2, the same cost
|o|² ζ²/ρ̃_i, so a cut passes two cells' mass; counted in ``widened``), and what is still
infeasible is dropped for that step and counted in ``infeasible_clusters``. With Step 4 (``momentum``) a step then
conserves momentum to the solver's tolerance whenever no wall is touched: Σ_j E_j = Σ_i Ẽ_i +
Σ_e ζ_e (x_j - x_i)/τ. The dual Newton method takes the constraints as free multipliers λ_k
(:mod:`._dual_newton`); a QP back-end of the fallback chain gets each equality as two inequalities.
The capacity multipliers still give the impulse pressure π = p/2 (λ_k·x adds an affine part to the
pressure that the region's rim does not see, so π is the cost's pressure, not the map's potential).
"""

import dataclasses
from dataclasses import dataclass

import numpy as np

from schemelab import hookimpl, vectors
from schemelab.errors import SolverError
from schemelab.options import option
from schemelab_plugins.congestion.neighbour_problem import feasible
from schemelab_plugins.congestion.neighbour_qp import NeighbourQPProjection


class CentreOfMassNeighbourQPProjection(NeighbourQPProjection):
    name = "neighbour-qp-com"
    summary = "Step 3 with the cost (13) and each congested cluster's centre of mass kept (off walls)"
    diagnostics = NeighbourQPProjection.diagnostics + ("clusters", "wall_clusters", "infeasible_clusters",
                                                       "widened", "balance_residual")

    @dataclass
    class Options(NeighbourQPProjection.Options):
        widen: bool = option(True, "solve a step again with moves of up to two cells when no one-cell plan keeps "
                                   "a cluster's centre of mass")
    _counts: dict = {}  # this step's diagnostics, replaced (never mutated) as the solve goes

    def prepare(self, problem):
        """Group the edges by the cluster of their source; a cluster touching a wall gets no group."""
        grid = self.grid
        mask = np.zeros(grid.size, dtype=bool)
        mask[problem.sources] = True
        labels = grid.components(mask)
        index = grid.flat_index[problem.sources]
        on_wall = np.any((index == 0) | (index == np.array(grid.shape) - 1), axis=1)
        n = int(labels.max(initial=-1)) + 1
        walled = np.zeros(n, dtype=bool)
        walled[labels[problem.sources[on_wall]]] = True
        group = np.full(n, -1)
        group[~walled] = np.arange(int((~walled).sum()))
        self._counts = dict(self._counts, clusters=int((~walled).sum()), wall_clusters=int(walled.sum()),
                            infeasible_clusters=0)
        return dataclasses.replace(problem, edge_group=group[labels[problem.edge_source]])

    def solve_restricted(self, problem, ctx):
        try:
            fluxes, multipliers, solution = super().solve_restricted(problem, ctx)
        except SolverError:
            if not problem.n_groups or feasible(problem):
                raise
            plain = dataclasses.replace(problem, edge_group=None)
            if not feasible(plain):
                raise  # the region is too small for any plan: it grows
            fluxes, multipliers, solution = super().solve_restricted(plain, ctx)
            self._counts = dict(self._counts, clusters=0, infeasible_clusters=problem.n_groups)
        self._counts = dict(self._counts, balance_residual=_balance_residual(problem, fluxes))
        return fluxes, multipliers, solution

    def solve(self, density, ctx, where):
        self._counts = {"clusters": 0, "wall_clusters": 0, "infeasible_clusters": 0, "widened": 0,
                        "balance_residual": 0.0}
        plan = super().solve(density, ctx, where)
        if self._counts["infeasible_clusters"] and self.options.widen:
            self._counts = dict(self._counts, widened=1)
            plan = self.project_on_stencil(density, ctx, where, reach=2)
        plan.info.update(self._counts)
        return plan


def _balance_residual(problem, fluxes) -> float:
    """max_k |Σ_{e ∈ E_k} ζ_e o_e|∞ (density units × cells): how far the solve kept the centres of mass."""
    if not problem.n_groups:
        return 0.0
    grouped = problem.edge_group >= 0
    shift = vectors.grouped_sums(problem.edge_group[grouped], problem.edge_offset[grouped], problem.n_groups,
                                 weights=fluxes[grouped])
    return float(np.abs(shift).max())


@hookimpl
def schemelab_register_steps(register):
    register(CentreOfMassNeighbourQPProjection)
