"""entropic-ot: both methods solve the same regularised problem, and tend to exact-ot as ε → 0."""

from pathlib import Path

import numpy as np
import pytest

from schemelab.errors import SolverError
from schemelab.grid import Grid
from schemelab.registry import get_registry
from schemelab.steps import StepContext

CTX = StepContext(1, 0.0, 0.01)
ROOT_DATA = Path(__file__).parent / "data"


def projector(name, grid, **options):
    cls = get_registry().get("congestion_projection", name, "congestion_projection")
    return cls(cls.Options(**options), grid)


def cost(plan, grid):
    return np.sum(plan.mass * np.sum(plan.displacement**2, axis=1)) / grid.h**2


def band_1d():
    grid = Grid([-1.0], [1.0], 0.05)
    x = grid.flat_centres[:, 0]
    return grid, np.where(np.abs(x) < 0.1, 1.6, np.where(np.abs(x) < 0.4, 0.6, 0.0))


def blob_2d():
    grid = Grid([-0.6, -0.6], [0.6, 0.6], 0.1)
    r2 = np.sum(grid.flat_centres**2, axis=1)
    return grid, np.where(r2 < 0.05, 1.5, np.where(r2 < 0.2, 0.5, 0.0))


@pytest.mark.parametrize("method", ["convolutional", pytest.param("pot", marks=pytest.mark.slow)])
def test_entropic_cost_tends_to_the_exact_cost(method):
    """ε → 0 (pot: 18 s, in -m slow; test_convolutional_and_pot_agree checks it against convolutional)."""
    grid, rho = band_1d()
    exact = cost(projector("exact-ot", grid).project(rho, CTX), grid)
    gaps = []
    for eps in (1.0, 0.3, 0.1, 0.03):
        plan = projector("entropic-ot", grid, epsilon=eps, method=method).project(rho, CTX)
        np.testing.assert_allclose(plan.first_marginal(grid.size), rho, rtol=1e-12)
        assert plan.second_marginal(grid.size).max() <= 1 + 1e-8  # the tolerance
        gaps.append(abs(cost(plan, grid) - exact))
    assert all(a > b for a, b in zip(gaps, gaps[1:])), gaps
    assert gaps[-1] < 1e-6 * exact


@pytest.mark.parametrize("instance", [band_1d, blob_2d], ids=["1d", "2d"])
def test_convolutional_and_pot_agree(instance):
    grid, rho = instance()
    plans = {m: projector("entropic-ot", grid, epsilon=0.3, method=m).project(rho, CTX)
             for m in ("convolutional", "pot")}
    costs = {m: cost(p, grid) for m, p in plans.items()}
    # both stop at marginal violations ≤ 1e-8; the cost moves by about that times the largest cost
    assert abs(costs["convolutional"] - costs["pot"]) < 1e-7 * costs["pot"], costs
    np.testing.assert_allclose(plans["convolutional"].second_marginal(grid.size),
                               plans["pot"].second_marginal(grid.size), atol=1e-8)


def test_non_convergence_is_an_error_with_the_numbers():
    grid, rho = band_1d()
    with pytest.raises(SolverError, match=r"marginals off by .* after \d+ iterations"):
        projector("entropic-ot", grid, epsilon=0.1, max_iterations=3).project(rho, CTX)


def test_the_plan_does_not_depend_on_the_blas_threads():
    """L-BFGS-B's BLAS rounds differently on one and two threads, and a solver stopping at 1e-8 then
    follows other iterates: on this density (the three-block collision of collisions-1d-projectors at
    ε = 0.1, captured) it took 141 iterations on one thread and 142 on two, and the study's kinetic
    energy moved by 4 %. The solver runs on one thread, so the plan is bitwise the same either way."""
    import scipy.optimize  # noqa: F401 (loads scipy's BLAS, so that threadpool_limits reaches it)
    from threadpoolctl import threadpool_limits

    data = np.load(ROOT_DATA / "entropic-three-blocks-density.npz")
    grid = Grid([float(data["lower"])], [float(data["upper"])], float(data["h"]))
    plans = []
    for threads in (1, 2):
        with threadpool_limits(limits=threads, user_api="blas"):
            plans.append(projector("entropic-ot", grid, epsilon=0.1).project(data["density"], CTX))
    assert plans[0].info["iterations"] == plans[1].info["iterations"]
    np.testing.assert_array_equal(plans[0].mass, plans[1].mass)
