"""Step 4 with sub-cell displacements estimated from the plan (issue 14, candidate 1).

The paper's Step 4 gives the mass ζ_ij that Step 3 moves from cell i to a neighbour j the
displacement x_j - x_i of the cell centres, a whole cell: mass pushed into a nearly empty
neighbour leaves at h/τ and flies off as dust. Read at the sub-cell level, the mass that
crosses comes from the layer of cell i next to the face it crosses, of thickness ζ_ij/ρ̃_i (in
units of the offset), and fills the layer of j next to that face at the saturated density, of
thickness ζ_ij; its centre moves by

    f_ij (x_j - x_i),   f_ij = min(1, ζ_ij (1 + 1/ρ̃_i) / 2),

a fraction of the offset that tends to 0 with the flux and is the whole offset when a full cell
moves. In 1D this is the exact W2 projection's displacement of that mass when cell i is the only
over-full cell next to an empty one (ρ̃_i ≤ 2).

The estimate ignores the motion of the mass that stays (in the exact projection it spreads to
make room), so Σ ζ_ij f_ij (x_j - x_i) is not the plan's centre-of-mass shift Σ ζ_ij (x_j - x_i):
alone it would create or destroy momentum (measured: +68 % on two unequal blocks). The
difference is given back as a common velocity to each cluster k of cells that send mass (a
connected component, 3^d - 1 adjacency), over all of its mass M_k:

    δ_k = Σ_{i ∈ k} Σ_j ζ_ij (1 - f_ij)(x_j - x_i) / (τ M_k),
    E_j = Σ_i ζ_ij (Ẽ_i/ρ̃_i + f_ij (x_j - x_i)/τ + δ_k(i)),

so that Step 4 adds the same momentum as the paper's (exactly the plan's shift / τ per cluster:
none with ``neighbour-qp-com`` off the walls). Restitution: as with ``momentum``.

What it costs: inside a cluster the impulse no longer goes where the pressure pushes. In a head-on
collision the deficit of each block is the opposite of the other's, so the cluster's common
velocity gets nothing back and each block keeps part of its approach velocity: the projections of
the next steps must stop it, and the impulse pressure summed over the collision is 3.3 (1D) and
5.3 (2D) times the exact one, where the paper's Step 4 gives 0.96 and 0.91 (paper-fig1-collision-2d,
README *Fidelity in 2D*). A dust-free Step 4 whose impulse is the pressure's is open.
"""

import numpy as np

from schemelab import hookimpl, vectors
from schemelab_plugins.reconstruction._momentum_transfer import carry_momentum
from schemelab.steps import Reconstruction


def subcell_fraction(mass: np.ndarray, source_density: np.ndarray) -> np.ndarray:
    """min(1, ζ (1 + 1/ρ̃_i) / 2): the fraction of its offset that a flux ζ out of a cell of density ρ̃_i moves."""
    return np.minimum(1.0, 0.5 * mass * (1.0 + 1.0 / source_density))


class SubcellReconstruction(Reconstruction):
    name = "subcell"
    summary = ("Step 4 with each flux's sub-cell displacement, min(1, ζ(1 + 1/ρ̃_i)/2) of its offset, and the "
               "momentum this leaves out given back to its cluster")

    def reconstruct(self, density, momentum, plan, ctx):
        grid = self.grid
        moving = plan.source != plan.target
        fraction = np.ones(plan.mass.size)
        fraction[moving] = subcell_fraction(plan.mass[moving], density[plan.source[moving]])
        displacement = plan.displacement * fraction[:, None]
        sending = np.zeros(grid.size, dtype=bool)
        sending[plan.source[moving]] = True
        cluster = grid.components(sending)[plan.source]
        if moving.any():
            n = int(cluster.max()) + 1
            inside = cluster >= 0
            deficit = vectors.grouped_sums(cluster[inside], plan.displacement[inside], n,
                                           weights=(plan.mass * (1.0 - fraction))[inside])
            cluster_mass = np.bincount(cluster[inside], plan.mass[inside], n)
            displacement[inside] += deficit[cluster[inside]] / cluster_mass[cluster[inside], None]
        return carry_momentum(grid, density, momentum, plan, displacement, ctx.tau)


@hookimpl
def schemelab_register_steps(register):
    register(SubcellReconstruction)
