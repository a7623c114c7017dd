"""isotonic-1d: the exact continuous 1D projection, against a fine mass discretisation and exact-ot."""

import numpy as np
import pytest
from scipy.optimize import isotonic_regression

from schemelab.grid import Grid
from schemelab.registry import get_registry
from schemelab.steps import StepContext

CTX = StepContext(1, 0.0, 0.01)


def projector(name, grid):
    cls = get_registry().get("congestion_projection", name, "congestion_projection")
    return cls(cls.Options(), grid)


def fine_reference(grid, rho, n=400_000):
    """Independent: the quantile function sampled on n equal mass elements, PAVA, clipped to the walls."""
    cells = np.flatnonzero(rho > 0)
    edges = np.concatenate([[0.0], np.cumsum(rho[cells] * grid.h)])
    total = edges[-1]
    m = (np.arange(n) + 0.5) * total / n
    c = np.searchsorted(edges, m, "right") - 1
    x = grid.lower[0] + cells[c] * grid.h + (m - edges[c]) / rho[cells[c]]
    g = np.clip(isotonic_regression(x - m).x, grid.lower[0], grid.upper[0] - total)
    return m, x - m, g, total


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("wall", [False, True])
def test_isotonic_1d_is_the_continuous_projection(seed, wall):
    grid = Grid([-1.0], [1.0], 0.05)
    rng = np.random.default_rng(seed)
    rho = np.zeros(grid.size)
    lo = 0 if wall else 3
    rho[lo:37] = rng.uniform(0.2, 1.8, 37 - lo)
    rho[15:17] = 0
    if wall:
        rho[:3] = 1.6  # piled against the left wall
    proj = projector("isotonic-1d", grid)
    p, level, kept, found = proj._pools(rho, CTX, "test")
    m, f, g_ref, total = fine_reference(grid, rho)
    k = np.searchsorted(p.start, m, "right") - 1
    g = np.where(kept[k], p.f0[k] + p.slope[k] * (m - p.start[k]), level[k])
    # the reference's own error is one element's extent in f: |df/dm| * total / n ≤ 5 * 2 / 4e5
    assert np.abs(g - g_ref).max() < 3e-5
    cost, cost_ref = np.mean((g - f) ** 2) * total, np.mean((g_ref - f) ** 2) * total
    assert abs(cost - cost_ref) < 1e-8 * cost_ref
    plan = proj.project(rho, CTX)
    assert plan.info["status"] == "converged"
    # the exact ∫|Y - X|² dm it reports, against the midpoint rule on 4e5 elements, whose error at the
    # jumps of f (the empty cells, the pool ends) is about (mass / n) × jump², 1e-9 to 6e-8 here
    # (measured 2.5e-7 to 4e-6 relative)
    assert abs(plan.info["w2_cost"] - cost_ref) < 1e-5 * cost_ref
    np.testing.assert_allclose(plan.first_marginal(grid.size), rho, atol=1e-13)
    assert plan.second_marginal(grid.size).max() <= 1 + 1e-12
    if wall:
        assert plan.mean_displacement()[0] > 1e-4  # the wall pushes mass right
    else:  # each pool keeps its centre of mass (the 1D W2 projection)
        assert abs(plan.mean_displacement()[0]) < 1e-13
    assert (plan.pressure >= 0).all() and (plan.pressure[plan.second_marginal(grid.size) == 0] == 0).all()


def test_isotonic_1d_pressure_of_a_uniform_overload():
    """ρ̃ = 2 on [-a, a] spreads to density 1 on [-2a, 2a]; the pressure has a closed form."""
    grid = Grid([-1.0], [1.0], 0.01)
    a = 0.2
    rho = np.where(np.abs(grid.flat_centres[:, 0]) < a, 2.0, 0.0)
    plan = projector("isotonic-1d", grid).project(rho, CTX)
    y = grid.flat_centres[:, 0]
    # r(y) = y/2 (the source of y), so π' = r - y = -y/2 and π = (4a² - y²)/4 on |y| < 2a
    expected = np.where(np.abs(y) < 2 * a, (4 * a**2 - y**2) / 4, 0.0)
    np.testing.assert_allclose(plan.pressure, expected, atol=1e-13)
    np.testing.assert_allclose(plan.second_marginal(grid.size), np.where(np.abs(y) < 2 * a, 1.0, 0.0), atol=1e-12)


def test_isotonic_1d_and_exact_ot_agree_as_h_goes_to_zero():
    """Same continuous ρ̃ (1.6 on a band, 0.6 around), averaged on finer grids: W2 costs converge."""
    def cost(name, h):
        grid = Grid([-1.0], [1.0], h)
        x = grid.flat_centres[:, 0]
        rho = np.where(np.abs(x) < 0.1, 1.6, np.where(np.abs(x) < 0.4, 0.6, 0.0))
        plan = projector(name, grid).project(rho, CTX)
        return np.sum(plan.mass * h * plan.displacement[:, 0] ** 2)
    gaps = [abs(cost("exact-ot", h) - cost("isotonic-1d", h)) for h in (0.02, 0.01, 0.005)]
    reference = cost("isotonic-1d", 0.005)
    assert gaps[-1] < 0.05 * reference
    assert gaps[0] / gaps[1] > 1.8 and gaps[1] / gaps[2] > 1.8, gaps
