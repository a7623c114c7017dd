"""Step 3 exactly: the discrete W2 projection of ρ̃ on {ρ ≤ 1}, solved with POT's network simplex.

Source masses ρ̃_i, capacity 1 per cell (density units; the common factor h^d cancels), cost
|x_i - x_j|² between cell centres (scheme-notes §3). A dummy source holding the spare capacity
at zero cost turns the capacity inequality into a balanced problem for ``ot.emd``.

Restriction, exact. Sources are a region S (the saturated zone attached to the over-congested
cells), targets T = S grown by ``margin`` rings; every other cell keeps its mass. With emd's
potentials α, β and the dummy's α_d, u_i = α_i - α_d and w_j = -α_d - β_j ≥ 0 solve the dual
max Σ ρ̃_i u_i - Σ w_j, u_i - w_j ≤ |x_i - x_j|², w ≥ 0 of the restricted problem. Extended by
w = 0 off T and u_k = w_k for the cells that stay, they are dual feasible for the whole problem,
hence certify its optimum, when (1) u_i ≤ |x_i - y|² for every source i and every cell y outside
T, and (2) w_k - w_j ≤ |x_k - x_j|² for every occupied non-source k in T and every j in T, and
w_k ≤ |x_k - y|² for y outside T. Violations of (1) grow T, of (2) add k to S; repeat.

Ties. Between cell centres many plans are optimal (equal distances), and which one the network
simplex returned depended on the last bits of ρ̃: Example 1 at h = 1.2 (paper-examples) ended with a
momentum drift of 27.7 on one machine and 60.4 on another, and of 48.8 and 72.5 with ρ̃ multiplied by
1 + 10⁻¹⁵ and 1 + 10⁻¹³ times normal noise. So every cost is lowered by TIE_BREAK · g(i, j) h², g a
fixed pseudo-random number in [0, 1) of the pair of cells and of ``tie_break_seed``: the optimal plan
is then unique and moves continuously with ρ̃ (the same runs: 56.589966 within 2e-9 relative at 10⁻¹⁵,
6e-8 at 10⁻¹³), and another seed picks another optimal plan. The potentials are feasible for the
lowered costs, hence for the true ones, so the certificate is the same, and the plan costs at most
TIE_BREAK h² Σ ρ̃_S more than the optimum.
"""

import warnings
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.spatial import cKDTree

from schemelab import hookimpl
from schemelab.errors import InfeasibleProjection, SolverError
from schemelab_plugins.congestion.neighbour_problem import (
    OVER_TOL,
    SAT_TOL,
    attached_zone,
)
from schemelab.options import option, positive
from schemelab.steps import CongestionProjection, Plan

DUAL_TOL = 1e-9  # relative to h²: a certificate violation below this is round-off
TIE_BREAK = 1e-7  # relative to h²: the largest perturbation of a cost


def tie_break(a, b, seed: int):
    """A fixed pseudo-random number in [0, 1) for each pair of cells (a, b) (their indices in the grid)
    and ``seed``: splitmix64's finaliser of a mix of the three."""
    x = (np.asarray(a, dtype=np.uint64) * np.uint64(0x9E3779B97F4A7C15)
         ^ np.asarray(b, dtype=np.uint64) * np.uint64(0xC2B2AE3D27D4EB4F) ^ np.uint64(seed))
    x ^= x >> np.uint64(31)
    x *= np.uint64(0xBF58476D1CE4E5B9)
    x ^= x >> np.uint64(29)
    return (x >> np.uint64(11)).astype(np.float64) / 2.0**53


class ExactOTProjection(CongestionProjection):
    name = "exact-ot"
    summary = "exact discrete W2 projection on {ρ ≤ 1} between cell centres (POT's emd), on a certified region"
    diagnostics = ("max_density", "region_cells", "target_cells", "rounds", "arcs", "residual", "status")

    @dataclass
    class Options:
        margin: int = option(2, "rings of target cells around the source region to start with", positive)
        max_cells: int = option(50000, "largest target region before giving up", positive)
        arc_radius: int = option(2, "arcs tried first: pairs at most this many cells apart (more join as "
                                    "their reduced cost requires)", positive)
        tie_break_seed: int = option(0, "which optimal plan among equally near cells (a seed of the costs' tie-break): "
                                        "runs with other seeds show how much a result depends on that choice",
                                     lambda n: None if 0 <= n < 2**63 else "expected an integer in [0, 2**63)")

    def _emd_on_arcs(self, sources, targets, mass, spare, capacity, where):
        """emd on a sparse set of arcs, grown by column generation until no pair of S × T prices out.

        Arcs start as the pairs within ``arc_radius`` cells (doubled while they cannot carry the excess),
        plus the dummy source to every target.
        Every arc costs |x_i - x_j|²/h² + 1 - TIE_BREAK g(i, j) (see the module docstring): the shift
        (constant over the balanced problem's plans) keeps staying arcs and dummy arcs out of the sparse
        matrix's zeros. After each solve the reduced costs of all pairs of S × T are checked (in chunks);
        violated pairs join the arcs.
        Returns the plan's real entries, the potentials u (sources) and w ≥ 0 (targets) in length²,
        and the number of arcs.
        """
        import ot  # imported where used: loading POT takes 0.6 s

        h = self.grid.h
        source_x, target_x = self.grid.flat_centres[sources], self.grid.flat_centres[targets]
        n_s, n_t = len(source_x), len(target_x)
        tree, radius, seed = cKDTree(target_x), self.options.arc_radius, self.options.tie_break_seed
        extent = float(np.ptp(np.vstack([source_x, target_x]), axis=0).max()) / h + 1

        def arcs_within(radius):
            pairs = tree.query_ball_point(source_x, r=(radius + 0.5) * h)
            return (np.repeat(np.arange(n_s), [len(p) for p in pairs]),
                    np.concatenate([np.asarray(p, dtype=int) for p in pairs]))

        i, j = arcs_within(radius)
        chunk = max(1, 2_000_000 // max(n_t, 1))
        while True:
            cost = (np.sum((source_x[i] - target_x[j]) ** 2, axis=1) / h**2 + 1.0
                    - TIE_BREAK * tie_break(sources[i], targets[j], seed))
            M = sp.coo_matrix((np.concatenate([cost, np.ones(n_t)]),
                               (np.concatenate([i, np.full(n_t, n_s)]), np.concatenate([j, np.arange(n_t)]))),
                              shape=(n_s + 1, n_t))
            with warnings.catch_warnings():  # an infeasible arc set is handled below, not a warning
                warnings.simplefilter("ignore")
                plan, log = ot.emd(np.append(mass, spare), capacity, M, numItermax=10_000_000, log=True,
                                   check_marginals=False)
            if log["result_code"] == 0 and radius < extent:  # the local arcs cannot carry the excess
                radius *= 2
                i, j = arcs_within(radius)
                continue
            if log["result_code"] != 1:
                raise SolverError(f"{where} on {n_s} x {n_t} cells, {i.size} arcs: POT emd status "
                                  f"{log['result_code']} ({log['warning']})")
            alpha, beta = log["u"], log["v"] - 1.0  # beta: the potentials of the unshifted problem
            new_i, new_j = [], []
            for start in range(0, n_s, chunk):
                block = slice(start, min(start + chunk, n_s))
                reduced = (alpha[block, None] + beta[None, :]
                           - ot.dist(source_x[block], target_x) / h**2
                           + TIE_BREAK * tie_break(sources[block, None], targets[None, :], seed))
                bi, bj = np.nonzero(reduced > DUAL_TOL)
                new_i.append(bi + start)
                new_j.append(bj)
            new_i, new_j = np.concatenate(new_i), np.concatenate(new_j)
            fresh = ~np.isin(new_i * n_t + new_j, i * n_t + j)  # arcs already in price out only by round-off
            if not fresh.any():
                break
            i, j = np.concatenate([i, new_i[fresh]]), np.concatenate([j, new_j[fresh]])
        plan = sp.coo_matrix(plan)
        real = (plan.row < n_s) & (plan.data > 0)
        u = (alpha[:-1] - alpha[-1]) * h**2
        w = np.maximum(-alpha[-1] - beta, 0.0) * h**2
        return plan.row[real], plan.col[real], plan.data[real], u, w, int(i.size)

    def solve(self, density, ctx, where):
        import ot  # imported where used: loading POT takes 0.6 s

        grid = self.grid
        info = {"region_cells": 0, "target_cells": 0, "rounds": 0, "arcs": 0, "residual": 0.0}
        over = density > 1 + OVER_TOL
        labels = grid.components((density >= 1 - SAT_TOL) | over)

        sources = attached_zone(labels, np.flatnonzero(over))
        targets = sources
        for _ in range(self.options.margin):
            targets = grid.neighbourhood(targets)
        centres = grid.flat_centres
        tol = DUAL_TOL * grid.h**2
        while True:
            info["rounds"] += 1
            targets = np.union1d(targets, sources)
            fixed = np.setdiff1d(targets, sources, assume_unique=True)
            capacity = np.ones(targets.size)
            capacity[np.searchsorted(targets, fixed)] -= density[fixed]
            capacity = np.maximum(capacity, 0.0)  # a kept cell at 1 + round-off (below OVER_TOL) has no room
            spare = capacity.sum() - density[sources].sum()
            if spare < 0:
                grown = grid.neighbourhood(targets)
                if grown.size == targets.size:
                    raise InfeasibleProjection(f"{where}: the domain cannot hold the mass; enlarge the domain")
                targets = grown
                continue
            if targets.size > self.options.max_cells:
                raise SolverError(f"{where}: the certified region needs more than {self.options.max_cells} target "
                                  f"cells (congestion.max_cells)")
            rows, cols, mass, u, w, arcs = self._emd_on_arcs(sources, targets, density[sources], spare, capacity, where)
            info["arcs"] = arcs
            outside = np.setdiff1d(np.arange(grid.size), targets, assume_unique=True)
            occupied_fixed = fixed[density[fixed] > 0]
            checked = np.concatenate([sources, occupied_fixed])
            nearest_out = np.full(grid.size, np.inf)  # squared distance to the nearest cell outside T
            if outside.size:
                nearest_out[checked] = cKDTree(centres[outside]).query(centres[checked])[0] ** 2
            grow_targets = np.any(u > nearest_out[sources] + tol)
            w_fixed = w[np.searchsorted(targets, occupied_fixed)]
            reduced = (w_fixed[:, None] - w[None, :]
                       - ot.dist(centres[occupied_fixed], centres[targets])) if occupied_fixed.size else np.zeros((0, 1))
            must_move = (reduced.max(axis=1, initial=-np.inf) > tol) | (w_fixed > nearest_out[occupied_fixed] + tol)
            if not grow_targets and not must_move.any():
                # the largest violation of the dual certificate, in units of h² (≤ DUAL_TOL)
                info["residual"] = max(0.0, float((u - nearest_out[sources]).max(initial=0.0)),
                                       float(reduced.max(initial=0.0)),
                                       float((w_fixed - nearest_out[occupied_fixed]).max(initial=0.0))) / grid.h**2
                break
            if grow_targets:
                targets = grid.neighbourhood(targets)
            sources = attached_zone(labels, np.union1d(sources, occupied_fixed[must_move]))
        src, tgt = sources[rows], targets[cols]
        stay_cells = np.setdiff1d(np.flatnonzero(density > 0), sources, assume_unique=True)
        source = np.concatenate([src, stay_cells])
        target = np.concatenate([tgt, stay_cells])
        masses = np.concatenate([mass, density[stay_cells]])
        displacement = np.concatenate([centres[tgt] - centres[src], np.zeros((stay_cells.size, grid.dim))])
        pressure = np.zeros(grid.size)
        pressure[targets] = w / 2
        info.update(region_cells=int(sources.size), target_cells=int(targets.size), status="optimal")
        return Plan(source, target, masses, displacement, pressure, info)


@hookimpl
def schemelab_register_steps(register):
    register(ExactOTProjection)
