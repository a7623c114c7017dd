"""exact-ot against the same LP solved independently (scipy's HiGHS on the full dense problem)."""

import numpy as np
import pytest
import scipy.sparse as sp
from schemelab_plugins.congestion.exact_ot import TIE_BREAK, ExactOTProjection
from scipy.optimize import linprog

from schemelab.grid import Grid
from schemelab.steps import StepContext

CTX = StepContext(step=1, t=0.0, tau=0.01)


def dense_lp_cost(grid, density):
    """min Σ ζ_ij |x_i - x_j|², Σ_j ζ_ij = ρ̃_i, Σ_i ζ_ij ≤ 1, over every occupied i and every cell j."""
    src = np.flatnonzero(density > 0)
    n, m = src.size, grid.size
    cost = np.sum((grid.flat_centres[src][:, None, :] - grid.flat_centres[None, :, :]) ** 2, axis=-1)
    rows = sp.kron(sp.eye(n), np.ones((1, m)))
    cols = sp.kron(np.ones((1, n)), sp.eye(m))
    result = linprog(cost.ravel(), A_eq=rows, b_eq=density[src], A_ub=cols, b_ub=np.ones(m), bounds=(0, None),
                     method="highs", options={"primal_feasibility_tolerance": 1e-10})
    assert result.status == 0
    return result.fun


def plan_cost(plan):
    return float(np.sum(plan.mass * np.sum(plan.displacement**2, axis=1)))


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("dim", [1, 2])
def test_exact_ot_equals_the_dense_lp(seed, dim):
    rng = np.random.default_rng(seed)
    grid = Grid([0.0] * dim, [1.0] * dim, 1 / (24 if dim == 1 else 14))
    # mass in the middle half of the box only, so that a region smaller than the grid can be certified
    middle = np.flatnonzero(np.all(np.abs(grid.flat_centres - 0.5) < 0.25, axis=1))
    density = np.zeros(grid.size)
    density[middle] = np.where(rng.random(middle.size) < 0.6, rng.uniform(0.2, 1.0, middle.size), 0.0)
    hot = rng.choice(middle, size=3, replace=False)
    density[hot] = rng.uniform(1.2, 2.0, 3)
    plan = ExactOTProjection(grid=grid).project(density, CTX)
    np.testing.assert_allclose(plan.first_marginal(grid.size), density, atol=1e-12)
    assert plan.second_marginal(grid.size).max() <= 1 + 1e-9
    # optimal up to the tie-break's bound (the module docstring) and the LP solvers' round-off
    bound = TIE_BREAK * grid.h**2 * density.sum() + 1e-9
    assert plan_cost(plan) == pytest.approx(dense_lp_cost(grid, density), abs=bound, rel=1e-9)
    assert plan.info["target_cells"] < grid.size  # restricted, yet optimal


def plan_matrix(plan, n):
    return sp.coo_matrix((plan.mass, (plan.source, plan.target)), shape=(n, n)).toarray()


def test_the_plan_among_equally_near_cells_does_not_depend_on_round_off():
    """A 5 × 5 block at 1.5 in a square at 0.9: every cell of the block has equally near targets. Without
    the tie-break, ρ̃ multiplied by 1 + 10⁻¹⁵ noise moved the plan by up to 0.5 in three of five draws;
    with it, by at most 1.2e-14 (1e-12 allowed: round-off of the marginals, a factor 10¹⁰ below a jump)."""
    grid = Grid([0.0, 0.0], [1.0, 1.0], 1 / 16)
    centres = grid.flat_centres
    density = np.where(np.all(np.abs(centres - 0.5) < 0.25, axis=1), 0.9, 0.0)
    density[np.all(np.abs(centres - 0.5) < 0.1, axis=1)] = 1.5
    plan = ExactOTProjection(grid=grid).project(density, CTX)
    reference = plan_matrix(plan, grid.size)
    rng = np.random.default_rng(0)
    for _ in range(5):
        noisy = density * (1 + 1e-15 * rng.standard_normal(grid.size))
        moved = plan_matrix(ExactOTProjection(grid=grid).project(noisy, CTX), grid.size) - reference
        assert np.abs(moved).max() <= 1e-12
    other = ExactOTProjection(ExactOTProjection.Options(tie_break_seed=1), grid).project(density, CTX)
    assert np.abs(plan_matrix(other, grid.size) - reference).max() > 0.01  # another optimal plan ...
    assert plan_cost(other) == pytest.approx(plan_cost(plan), abs=2 * TIE_BREAK * grid.h**2 * density.sum())  # as cheap


def test_exact_ot_resolves_the_symmetric_collision_exactly():
    import schemelab
    from tests.conftest import blocks_1d

    config = blocks_1d([(-0.5, -0.1, 1.0, 1.0), (0.1, 0.5, 1.0, -1.0)], tau=0.0025, t_end=0.4,
                       output_every=0.1, scheme={"congestion_projection": "exact-ot"})
    result = schemelab.run(config)
    x = result.grid.axes[0]
    exact = ((x > -0.4) & (x < 0.4)).astype(float)
    assert np.abs(result.density[-1] - exact).sum() * result.grid.h <= 1e-10  # measured 4.6e-12
    assert np.abs(result.diagnostics["momentum_x"]).max() <= 1e-12
