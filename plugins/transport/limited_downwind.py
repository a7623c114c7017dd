"""Step 2 with sharp fronts: Remark 3's cell translation, its sub-cell split limited downwind.

Remark 3's transport splits the translated cell i over its neighbours in proportion to the
overlapped volume: along axis k it sends the fraction ν = τ|ṽ_ik|/h of its mass to its
downstream neighbour whatever that neighbour holds. Repeated, this gives every front a
geometric tail that advances one cell per step, at h/τ, whatever the flow's speed: at h = 0.1,
τ = 0.05 the two head-on squares of issue 14 (with the subcell Step 4, whose mass squirts
sideways at speed ≤ 1) put 2.5e-10 of mass on walls by t = 0.85 that the mass itself is still
0.5 from.

This variant chooses the fraction as the limited downwind scheme of Després and Lagoutière
(2001) does for u_t + a u_x = 0: the mass sent is ν u* h^d, with the interface value u* as close
to the downstream density u_d as two bounds allow,

    u* ∈ [min(u, u_d), max(u, u_d)]                      (consistency: between up- and downwind)
    u* ∈ [M − (M − u)/ν, m + (u − m)/ν]                  (u's update stays within [m, M])

with u the cell's density, u_u its upstream neighbour's, m = min(u_u, u), M = max(u_u, u); both
intervals contain u (the upwind choice, Remark 3's split), so the fraction ν u*/u lies in [0, 1].
A partly filled front cell behind a full one (u_u = 1, u_d = 0) sends nothing until the
translation overfills it, so mass enters an empty cell only when the material reaches it: a
front moves at the flow's speed, and a box translates exactly (the cell averages of the
translated box, to round-off, in 1D and 2D for ν up to 0.9: tests). Inside a uniform region
u_u = u = u_d and the split is Remark 3's.

The bounds assume the upstream neighbour feeds the cell at the cell's own speed. With cell
velocities that vary it may not: u_u is weighted by clip(ν_u/ν, 0, 1), ν_u the upstream's
shift towards the cell (0 if it is empty, at rest or moving away along k, where the cell sends
at least Remark 3's share, more when the cell ahead is denser: the trailing edge of a body stays
sharp), so a cell that nothing refills is never held back. The weight is continuous in the
velocities: a yes/no test on the upstream's direction turned the round-off signs of velocities
that vanish by symmetry into O(1) differences (Example 2 at h = 0.3 lost its mirror symmetry,
density differences 0.6).

Each axis is limited on its own and the 2^d weights are the products of the axes' fractions.
Shifts of one cell or more along an axis keep Remark 3's split along it. Mass and momentum are
conserved exactly (every parcel keeps its velocity), but the mass no longer moves by exactly τṽ
in each step (a lone cell at ν = 0.3 spreads over three cells and lags by 0.08 h after 200
steps); like any anti-dissipative scheme it steepens smooth slopes into steps.
"""

import numpy as np

from schemelab import hookimpl
from schemelab.steps import Transport

from schemelab_plugins.transport._remap import OutflowOptions, remap, split_shift


def limited_fraction(u, upstream, downstream, nu):
    """Fraction ν u*/u of a cell's mass sent downstream (Després–Lagoutière's limited u*).

    Parameters
    ----------
    u, upstream, downstream : ndarray
        The cell's density (> 0) and its upstream and downstream neighbours' along the axis.
    nu : ndarray
        τ|ṽ_k|/h, in (0, 1).
    """
    low, high = np.minimum(upstream, u), np.maximum(upstream, u)
    lo = np.maximum(np.minimum(u, downstream), high - (high - u) / nu)
    hi = np.minimum(np.maximum(u, downstream), low + (u - low) / nu)
    interface = np.minimum(np.maximum(downstream, lo), hi)
    return np.clip(nu * interface / u, 0.0, 1.0)


class LimitedDownwindTransport(Transport):
    name = "limited-downwind"
    summary = ("Remark 3's translation with its sub-cell split limited downwind (Després–Lagoutière): "
               "fronts move at the flow's speed, no geometric tails")
    diagnostics = ("mass_removed",)

    Options = OutflowOptions

    def transport(self, density, velocity, ctx, carried=None):
        grid = self.grid
        occupied = np.flatnonzero(density > 0)
        shift = ctx.tau * velocity[occupied] / grid.h
        base, frac = split_shift(shift)
        padded = np.pad(density.reshape(grid.shape), 1)
        moving = np.pad(velocity.reshape(*grid.shape, grid.dim), [(1, 1)] * grid.dim + [(0, 0)])
        cells = grid.flat_index[occupied] + 1
        for k in range(grid.dim):
            limited = np.flatnonzero((np.abs(shift[:, k]) < 1) & (frac[:, k] > 0))
            sign = np.sign(shift[limited, k]).astype(np.int64)
            up, down = cells[limited].copy(), cells[limited].copy()
            up[:, k] -= sign
            down[:, k] += sign
            nu = np.abs(shift[limited, k])
            feed = np.clip(sign * ctx.tau * moving[(*up.T, np.full(len(limited), k))] / grid.h / nu, 0.0, 1.0)
            u = density[occupied[limited]]
            sent = limited_fraction(u, feed * padded[tuple(up.T)], padded[tuple(down.T)], nu)
            frac[limited, k] = np.where(sign > 0, sent, 1.0 - sent)
        return remap(grid, density, velocity, carried, occupied, base, frac, ctx, self.options.outflow)


@hookimpl
def schemelab_register_steps(register):
    register(LimitedDownwindTransport)
