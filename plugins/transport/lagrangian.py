"""Step 2, the projected Lagrangian scheme of Remark 3.

The mass ρ_i h^d of cell i is translated rigidly by τṽ_i; the translated cell
overlaps at most 2^d cells, and its mass and momentum ρ_i ṽ_i h^d are split among
them in proportion to the overlapped volume (the ℓ² projection of the pushed-forward
density on piecewise-constant functions). Exact when τṽ_i/h is an integer.

Repeated splitting leaves tails that decay geometrically (densities of 1e-200 after a few
dozen steps of Example 2), physically nothing but weights of 1e-200 in Step 1's QP, which
defeat interior-point back-ends. Cells left below ``DUST`` are emptied and their mass is
counted in ``mass_removed`` with the mass that left the domain.
"""

import itertools
from dataclasses import dataclass
from typing import Literal

import numpy as np

from schemelab import hookimpl
from schemelab.errors import DomainExit
from schemelab.options import option
from schemelab.steps import Transport, TransportResult

SNAP = 1e-10  # sub-cell shifts within SNAP (in cells) of an integer are round-off: snapped
ROUND_OFF_OUTFLOW = 1e-12  # outflow below this fraction of the mass is dust or round-off: removed in any mode
DUST = 1e-14  # a cell left with a density below this (round-off next to ρ ≤ 1) is emptied


class LagrangianTransport(Transport):
    name = "lagrangian"
    summary = "rigid translation of each cell by τṽ_i, mass and momentum split over 2^d cells (Remark 3)"
    diagnostics = ("mass_removed",)

    @dataclass
    class Options:
        outflow: Literal["error", "remove"] = option(
            "error", "mass leaving the domain: error (stop the run) or remove (recorded as mass_removed)")

    def transport(self, density, velocity, ctx, carried=None):
        grid = self.grid
        occupied = np.flatnonzero(density > 0)
        shift = ctx.tau * velocity[occupied] / grid.h
        base = np.floor(shift)
        frac = shift - base
        up = frac > 1 - SNAP
        base[up] += 1
        frac[up | (frac < SNAP)] = 0.0
        origin = grid.flat_index[occupied] + base.astype(np.int64)
        mass = density[occupied]
        values = velocity[occupied] if carried is None else np.concatenate([velocity, carried], axis=1)[occupied]
        targets, weights, sources = [], [], []
        for corner in itertools.product((0, 1), repeat=grid.dim):
            corner = np.array(corner)
            weight = np.prod(np.where(corner, frac, 1 - frac), axis=1)
            used = weight > 0
            targets.append(origin[used] + corner)
            weights.append(weight[used] * mass[used])
            sources.append(np.flatnonzero(used))
        target = np.concatenate(targets)
        moved = np.concatenate(weights)
        source = np.concatenate(sources)
        outside = np.any((target < 0) | (target >= np.array(grid.shape)), axis=1)
        removed = moved[outside].sum() * grid.cell_volume
        if removed > ROUND_OFF_OUTFLOW * mass.sum() * grid.cell_volume and self.options.outflow == "error":
            first = grid.flat_centres[occupied[source[outside][np.argmax(moved[outside])]]]
            raise DomainExit(
                f"transport at step {ctx.step} (t = {ctx.t:g}): mass {removed:.3g} leaves the domain "
                f"(most from the cell at x = {first.tolist()}); enlarge domain.lower/upper, or set "
                f"scheme.transport.outflow: remove to discard it"
            )
        target, moved, source = target[~outside], moved[~outside], source[~outside]
        flat = np.ravel_multi_index(tuple(target.T), grid.shape)
        new_density = np.bincount(flat, weights=moved, minlength=grid.size)
        pushed = np.stack(
            [np.bincount(flat, weights=moved * values[source, k], minlength=grid.size) for k in range(values.shape[1])],
            axis=1,
        )
        dust = (new_density > 0) & (new_density < DUST)
        removed += new_density[dust].sum() * grid.cell_volume
        new_density[dust] = 0.0
        pushed[dust] = 0.0
        new_momentum, others = pushed[:, :grid.dim], pushed[:, grid.dim:]
        return TransportResult(new_density, new_momentum, {"mass_removed": removed},
                               None if carried is None else others)


@hookimpl
def schemelab_register_steps(register):
    register(LagrangianTransport)
