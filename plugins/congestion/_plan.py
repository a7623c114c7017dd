"""The plan of a restricted solution and the density it projects to, compiled with numba.

Private module of :mod:`schemelab_plugins.congestion.neighbour_problem`: one pass over the edges
or the grid each, in the order of the ``np.bincount`` and array expressions they replace (the same
sums, term by term). On Example 2's states at h = 0.3 (35 000 edges, 71 000 cells) those
expressions, each allocating grid-sized temporaries, took 2.3 ms a projection.
"""

import numba
import numpy as np


@numba.njit(cache=True)
def projected_density(density, out, edge_target, fluxes):
    """ρ = ρ̃ - out + in, ``in`` the fluxes' sums by target (``out`` by source, given)."""
    incoming = np.zeros(density.size)
    for e in range(edge_target.size):
        incoming[edge_target[e]] += fluxes[e]
    projected = np.empty(density.size)
    for c in range(density.size):
        projected[c] = density[c] - out[c] + incoming[c]
    return projected


@numba.njit(cache=True)
def plan_arrays(edge_source, edge_target, edge_offset, fluxes, density, out, h):
    """``(source, target, mass, displacement)`` of the plan: the moving fluxes (edge order), displaced
    by their offsets times h, then the mass that stays in each occupied cell (ρ̃ - out > 0, cell
    order), displaced by 0."""
    moving = 0
    for e in range(fluxes.size):
        if fluxes[e] > 0:
            moving += 1
    staying = 0
    for c in range(density.size):
        if density[c] > 0 and density[c] - out[c] > 0:
            staying += 1
    n, d = moving + staying, edge_offset.shape[1]
    source = np.empty(n, np.int64)
    target = np.empty(n, np.int64)
    mass = np.empty(n)
    displacement = np.zeros((n, d))
    k = 0
    for e in range(fluxes.size):
        if fluxes[e] > 0:
            source[k], target[k], mass[k] = edge_source[e], edge_target[e], fluxes[e]
            for x in range(d):
                displacement[k, x] = edge_offset[e, x] * h
            k += 1
    for c in range(density.size):
        if density[c] > 0:
            stay = density[c] - out[c]
            if stay > 0:
                source[k], target[k], mass[k] = c, c, stay
                k += 1
    return source, target, mass, displacement
