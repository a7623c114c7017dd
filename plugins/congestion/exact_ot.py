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
"""

from dataclasses import dataclass

import numpy as np
import ot
from scipy.spatial import cKDTree

from schemelab import hookimpl
from schemelab.errors import InfeasibleProjection, SolverError
from schemelab.neighbour_plan import (
    CAPACITY_TOL,
    OVER_TOL,
    SAT_TOL,
    attached_zone,
    saturated_components,
)
from schemelab.options import option, positive
from schemelab.steps import CongestionProjection, Plan

DUAL_TOL = 1e-9  # relative to h²: a certificate violation below this is round-off


class ExactOTProjection(CongestionProjection):
    name = "exact-ot"
    summary = "exact discrete W2 projection on {ρ ≤ 1} between cell centres (POT's emd), on a certified region"
    diagnostics = ("max_density", "region_cells", "target_cells", "rounds", "residual", "status")

    @dataclass
    class Options:
        margin: int = option(2, "rings of target cells around the source region to start with", positive)
        max_cells: int = option(20000, "largest target region before giving up (the cost matrix is dense on it)",
                                positive)

    def project(self, density, ctx):
        grid = self.grid
        info = {"max_density": float(density.max(initial=0)), "region_cells": 0, "target_cells": 0, "rounds": 0,
                "residual": 0.0, "status": "skipped"}
        over = density > 1 + OVER_TOL
        if not over.any():
            return Plan.identity(density, grid.dim, info)
        where = f"congestion projection (exact-ot) at step {ctx.step} (t = {ctx.t:g})"
        labels = saturated_components(grid, (density >= 1 - SAT_TOL) | over)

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
            cost = ot.dist(centres[sources], centres[targets]) / grid.h**2
            a = np.append(density[sources], spare)
            M = np.vstack([cost, np.zeros(targets.size)])
            plan, log = ot.emd(a, capacity, M, numItermax=10_000_000, log=True, check_marginals=False)
            if log["result_code"] != 1:
                raise SolverError(f"{where} on {sources.size} x {targets.size} cells: POT emd status "
                                  f"{log['result_code']} ({log['warning']})")
            u = (log["u"][:-1] - log["u"][-1]) * grid.h**2
            w = np.maximum(-log["u"][-1] - log["v"], 0.0) * grid.h**2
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
        moved = plan[:-1]
        rows, cols = np.nonzero(moved > 0)
        mass = moved[rows, cols]
        src, tgt = sources[rows], targets[cols]
        stay_cells = np.setdiff1d(np.flatnonzero(density > 0), sources, assume_unique=True)
        source = np.concatenate([src, stay_cells])
        target = np.concatenate([tgt, stay_cells])
        masses = np.concatenate([mass, density[stay_cells]])
        displacement = np.concatenate([centres[tgt] - centres[src], np.zeros((stay_cells.size, grid.dim))])
        projected = np.bincount(target, weights=masses, minlength=grid.size)
        if projected.max() > 1 + CAPACITY_TOL:
            raise SolverError(f"{where}: the emd plan leaves density {projected.max():.12g}")
        pressure = np.zeros(grid.size)
        pressure[targets] = w / 2
        info.update(region_cells=int(sources.size), target_cells=int(targets.size), status="optimal")
        return Plan(source, target, masses, displacement, pressure, info)


@hookimpl
def schemelab_register_steps(register):
    register(ExactOTProjection)
