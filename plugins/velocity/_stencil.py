"""Step 1's first check, compiled with numba: the largest approach speed over the pairs of occupied
cells at given grid offsets.

Private module of :mod:`schemelab_plugins.velocity.pairwise_qp` (see its ``stencil_violation``).
"""

import numba
import numpy as np


@numba.njit(cache=True)
def stencil_violation(cells, coordinates, shape, strides, occupied, velocity, offsets, slope, h):
    """``(worst, pairs)``: over the pairs (i, j = i + o) of occupied cells, o among ``offsets``, the
    largest relative violation (<v_i - v_j, o>/|o| - b)/b of (19), b = slope·|o|·h, and their number.

    ``cells`` are the occupied flat cells and ``coordinates`` their multi-indices on a grid of
    ``shape`` (C order, ``strides``); ``occupied`` and ``velocity`` cover the whole grid.
    """
    worst, pairs = -np.inf, 0
    d = shape.size
    for k in range(offsets.shape[0]):
        o = offsets[k]
        length = np.sqrt(float(np.sum(o * o)))
        shift = np.sum(o * strides)
        bound = slope * length * h
        largest, found = -np.inf, 0
        for a in range(cells.size):
            inside = True
            for x in range(d):
                c = coordinates[a, x] + o[x]
                if c < 0 or c >= shape[x]:
                    inside = False
            i = cells[a]
            if not inside or not occupied[i + shift]:
                continue
            approach = 0.0
            for x in range(d):
                if o[x] != 0:
                    approach += (velocity[i, x] - velocity[i + shift, x]) * (o[x] / length)
            found += 1
            largest = max(largest, approach)
        if found:
            worst = max(worst, (largest - bound) / bound)
            pairs += found
    return worst, pairs
