"""Each step on random inputs: the invariants the paper states for it, and agreement between variants."""

import os

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from schemelab_plugins.congestion.neighbour_lp import NeighbourLPProjection
from schemelab_plugins.congestion.neighbour_qp import NeighbourQPProjection
from schemelab_plugins.transport.lagrangian import LagrangianTransport
from schemelab_plugins.transport.limited_downwind import LimitedDownwindTransport
from schemelab_plugins.velocity.isotonic import IsotonicVelocityProjection
from schemelab_plugins.velocity.pairwise_qp import PairwiseQPVelocityProjection

from schemelab.grid import Grid
from schemelab.initial import box_fraction
from schemelab.steps import StepContext

FACTOR = int(os.environ.get("SCHEMELAB_FUZZ_FACTOR", "1"))
CTX = StepContext(step=1, t=0.0, tau=0.05)


def random_state(rng, grid, fill=0.4, vmax=2.0):
    density = np.where(rng.random(grid.size) < fill, rng.uniform(0.05, 1.0, grid.size), 0.0)
    velocity = rng.normal(0.0, vmax, (grid.size, grid.dim)) * (density > 0)[:, None]
    return density, velocity


def all_pair_violation(grid, density, velocity, c, tau):
    """Largest relative violation of (12) over every pair of occupied cells."""
    occ = np.flatnonzero(density > 0)
    x, v = grid.flat_centres[occ], velocity[occ]
    i, j = np.triu_indices(occ.size, 1)
    dx = x[i] - x[j]
    lhs = np.einsum("kd,kd->k", v[i] - v[j], dx)
    rhs = (c - 1) / tau * np.sum(dx**2, axis=1)
    return np.max((rhs - lhs) / np.abs(rhs))


def qp_options(**kw):
    return PairwiseQPVelocityProjection.Options(**kw)


@pytest.mark.parametrize("backend", ["piqp", "clarabel", "proxqp", "cvxpy"])
def test_velocity_projection_invariants_2d(rng, backend):
    grid = Grid([-1.0, -1.0], [1.0, 1.0], 0.1)
    density, velocity = random_state(rng, grid)
    step = PairwiseQPVelocityProjection(qp_options(c=0.1, backend=backend), grid)
    result = step.project(density, velocity, CTX)
    v = result.velocity
    assert result.info["rounds"] >= 1, "random data should violate the cone"
    momentum_in = density @ velocity
    np.testing.assert_allclose(density @ v, momentum_in, atol=1e-7 * np.abs(momentum_in).max() + 1e-9)
    assert np.sum(density * np.sum(v**2, 1)) <= np.sum(density * np.sum(velocity**2, 1)) * (1 + 1e-9)
    assert all_pair_violation(grid, density, v, 0.1, CTX.tau) <= 1e-6
    # M^c = K - (1 - c)x/τ with K = {<w_i - w_j, x_i - x_j> >= 0} a cone: Moreau's <w - w̃, w̃>_ρ = 0
    shift = (1 - 0.1) / CTX.tau * grid.flat_centres
    w, w_tilde = velocity + shift, v + shift
    assert abs(np.sum(density[:, None] * (w - w_tilde) * w_tilde)) <= 1e-6 * np.sum(density[:, None] * w**2)


def test_auto_pairs_equal_all_pairs(rng):
    grid = Grid([-1.0, -1.0], [1.0, 1.0], 0.1)
    density, velocity = random_state(rng, grid, vmax=1.0)
    auto = PairwiseQPVelocityProjection(qp_options(pairs="auto"), grid).project(density, velocity, CTX)
    full = PairwiseQPVelocityProjection(qp_options(pairs="all"), grid).project(density, velocity, CTX)
    assert auto.info["pairs"] < full.info["pairs"]
    np.testing.assert_allclose(auto.velocity, full.velocity, atol=1e-6)


def test_the_working_set_poses_only_the_colliding_pairs(rng, monkeypatch):
    """A full support at rest with two small colliding patches: the QP is posed on the pairs near the
    patches only (not on the whole connected support), and its result is the all-pairs optimum."""
    import schemelab_plugins.velocity.pairwise_qp as pairwise_qp

    grid = Grid([-1.0, -1.0], [1.0, 1.0], 0.1)
    density = rng.uniform(0.2, 1.0, grid.size)
    velocity = np.zeros((grid.size, 2))
    x = grid.flat_centres
    for centre, sign in (([-0.5, 0.3], 1.0), ([0.4, -0.6], -1.0)):
        patch = np.linalg.norm(x - centre, axis=1) < 0.2
        velocity[patch, 0] = sign * np.where(x[patch, 0] < centre[0], 3.0, -3.0)
    step = PairwiseQPVelocityProjection(qp_options(pairs="neighbours"), grid)
    posed = step.project(density, velocity, CTX)
    monkeypatch.setattr(pairwise_qp, "WORKING_MARGIN", np.inf)  # every pair in the set: the whole support
    whole = step.project(density, velocity, CTX)
    assert posed.info["qp_pairs"] * 5 < whole.info["qp_pairs"]
    assert posed.info["polished"] == whole.info["polished"] == 1
    np.testing.assert_allclose(posed.velocity, whole.velocity, atol=1e-9)


def test_a_cloud_of_dust_is_solved_with_its_cost_scaled():
    """Step 1's QP on a cloud of dust of the head-on squares at h = 0.075 (the paper's scheme, step 108;
    128 cells of density 1e-13 to 5e-3, 212 pairs; tests/data/dust-velocity-qp.npz): with its cost
    divided by its largest weight the default chain solves it and the polish certifies the optimum
    (unscaled, piqp 0.7.0, Clarabel 0.11.1 and OSQP 1.1.3 each stopped short on it)."""
    import scipy.sparse as sp

    from schemelab import backends

    data = np.load(os.path.join(os.path.dirname(__file__), "data", "dust-velocity-qp.npz"))
    G = sp.csr_matrix((data["G_data"], (data["G_row"], data["G_col"])), shape=tuple(data["G_shape"]))
    weight, h = data["weight"], data["h"]
    assert weight.max() / weight.min() > 1e9
    P = sp.diags(weight / weight.max())
    solution = backends.solve_qp(P, np.zeros(weight.size), G, h, backends=["piqp", "clarabel", "osqp"], what="dust")
    x, polished = backends.polish_diagonal_qp(P.diagonal(), G, h, solution.x, solution.z, scale=np.abs(h).max())
    assert polished and (G @ x - h).max() <= 1e-12 * np.abs(h).max()


def test_step_1_retries_a_failed_qp_with_its_cost_scaled(rng, monkeypatch):
    """When every back-end fails on Step 1's QP, the step poses it again with its cost divided by its
    largest weight, and its result is the optimum; the first attempt keeps the unscaled cost, so a run
    whose back-ends succeed is unchanged."""
    import schemelab_plugins.velocity.pairwise_qp as pairwise_qp

    from schemelab.errors import SolverError

    grid = Grid([-1.0, -1.0], [1.0, 1.0], 0.1)
    density, velocity = random_state(rng, grid)
    step = PairwiseQPVelocityProjection(qp_options(), grid)
    expected = step.project(density, velocity, CTX)
    solve, weights = pairwise_qp.backends.solve_qp, []

    def failing_unscaled(P, *args, **kwargs):
        weights.append(float(P.diagonal().max()))
        if len(weights) == 1:
            raise SolverError("every back-end failed (a test)")
        return solve(P, *args, **kwargs)

    monkeypatch.setattr(pairwise_qp.backends, "solve_qp", failing_unscaled)
    retried = step.project(density, velocity, CTX)
    assert weights[0] == pytest.approx(2 * density.max(), rel=0.5) and weights[1] == pytest.approx(1.0, rel=1e-15)
    np.testing.assert_allclose(retried.velocity, expected.velocity, atol=1e-9)


@pytest.mark.parametrize("dim", [1, 2, 3])
def test_the_stencil_check_sees_what_the_pair_list_sees(rng, dim):
    """Step 1's first check on shifted grid arrays: the same pairs and the same largest violation as
    the pair list (k-d tree) over every radius the auto mode may use."""
    from schemelab_plugins.velocity.pairwise_qp import half_stencil, stencil_violation

    grid = Grid([-0.8] * dim, [0.8] * dim, 0.1 if dim < 3 else 0.2)
    step = PairwiseQPVelocityProjection(qp_options(), grid)
    for trial in range(5):
        density, velocity = random_state(rng, grid, fill=0.5, vmax=rng.uniform(0.1, 3.0))
        occupied = np.flatnonzero(density > 0)
        for reach in (np.sqrt(dim) * (1 + 1e-9), 2.3, 3.7):
            i, j, normal, bound = step._constraints(grid.flat_centres[occupied], reach * grid.h, 18.0)
            worst, pairs = stencil_violation(grid, density, velocity, half_stencil(dim, reach), 18.0)
            assert pairs == i.size
            expected = step._violation(velocity[occupied], i, j, normal, bound).max(initial=-np.inf)
            assert worst == pytest.approx(expected, abs=1e-12)


@pytest.mark.parametrize("dim", [1, 2, 3])
def test_grid_neighbours_match_the_multi_index_definition(rng, dim):
    grid = Grid([0.0] * dim, [1.0, 0.6, 0.8][:dim], 0.2)
    for offsets in (grid.neighbour_offsets(), grid.neighbour_offsets(faces_only=True), np.array([[2] * dim])):
        for cells in (np.arange(grid.size), np.sort(rng.choice(grid.size, 3, replace=False))):
            src, tgt, off = grid.neighbours(cells, offsets)
            index = grid.flat_index[cells][:, None, :] + offsets[None]
            inside = np.all((index >= 0) & (index < np.array(grid.shape)), axis=-1)
            assert np.array_equal(tgt, np.ravel_multi_index(tuple(index[inside].T), grid.shape))
            assert np.array_equal(src, np.broadcast_to(cells[:, None], inside.shape)[inside])
            assert np.array_equal(off, np.broadcast_to(offsets[None], index.shape)[inside])


def test_feasible_velocity_is_returned_bit_for_bit():
    grid = Grid([0.0, 0.0], [1.0, 1.0], 0.1)
    density = np.ones(grid.size) * 0.5
    velocity = np.tile([0.3, -0.2], (grid.size, 1))
    result = PairwiseQPVelocityProjection(qp_options(), grid).project(density, velocity, CTX)
    assert result.info["rounds"] == 0 and np.array_equal(result.velocity, velocity)


@settings(max_examples=40 * FACTOR, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), c=st.floats(0.05, 0.6), fill=st.floats(0.2, 1.0))
def test_isotonic_equals_all_pairs_qp(seed, c, fill):
    rng = np.random.default_rng(seed)
    grid = Grid([0.0], [1.0], 0.02)
    density, velocity = random_state(rng, grid, fill=fill, vmax=3.0)
    exact = IsotonicVelocityProjection(IsotonicVelocityProjection.Options(c=c), grid).project(density, velocity, CTX)
    qp = PairwiseQPVelocityProjection(qp_options(c=c, pairs="all"), grid).project(density, velocity, CTX)
    # The polished QP solution satisfies the KKT conditions to round-off (its certificate is checked),
    # and the QP is strictly convex: it is the isotonic solution up to the round-off of the refinement.
    assert qp.info["polished"] == qp.info["rounds"]
    np.testing.assert_allclose(qp.velocity, exact.velocity, atol=1e-10 * (1 + np.abs(velocity).max()))


@pytest.mark.parametrize("dim", [1, 2, 3])
def test_transport_conserves_mass_and_momentum(rng, dim):
    n = {1: 40, 2: 16, 3: 8}[dim]
    grid = Grid([-1.0] * dim, [1.0] * dim, 2.0 / n)
    density, velocity = random_state(rng, grid, vmax=1.0)
    density[grid.flat_index.min(1) < 3] = 0.0  # keep mass away from the walls
    density[grid.flat_index.max(1) >= n - 3] = 0.0
    velocity *= (density > 0)[:, None]
    moved = LagrangianTransport(grid=grid).transport(density, velocity, StepContext(1, 0.0, 0.1))
    assert moved.density.sum() == pytest.approx(density.sum(), rel=1e-13)
    np.testing.assert_allclose(moved.momentum.sum(0), (density[:, None] * velocity).sum(0), atol=1e-12)


def test_integer_shift_is_an_exact_translation():
    grid = Grid([0.0, 0.0], [2.0, 2.0], 0.1)
    density = np.zeros(grid.shape)
    density[3:7, 5:9] = 0.7
    density = density.ravel()
    velocity = np.tile([2.0, -2.0], (grid.size, 1))  # τv/h = (1, -1)
    moved = LagrangianTransport(grid=grid).transport(density, velocity, StepContext(1, 0.0, 0.05))
    expected = np.zeros(grid.shape)
    expected[4:8, 4:8] = 0.7
    assert np.array_equal(moved.density, expected.ravel())


def advect(transport, density, velocity, tau, steps):
    for step in range(steps):
        moved = transport.transport(density, velocity, StepContext(step, 0.0, tau))
        density = moved.density
        velocity = np.where(density[:, None] > 0, moved.momentum / np.where(density > 0, density, 1.0)[:, None], 0.0)
    return density


@pytest.mark.parametrize("velocity", [[1.0], [-0.37], [0.3, 0.2], [-0.45, 0.8]])
@pytest.mark.parametrize("nu", [0.1, 0.37, 0.5, 0.9])
def test_limited_downwind_translates_a_box_exactly(velocity, nu):
    """A box of density 0.7 at any sub-cell position, moved at a uniform speed with τ|v|max/h = ν, is
    the exact translated box's cell averages after 40 steps (to round-off), with no cell outside its
    support; Remark 3's split is off by the numerical diffusion (its tails)."""
    dim = len(velocity)
    grid = Grid([-1.0] * dim, [5.0] * dim, 0.05)
    lower, upper = np.array([1.213, 1.6][:dim]), np.array([1.88, 2.01][:dim])
    density = 0.7 * box_fraction(grid, lower, upper)
    moving = np.where(density[:, None] > 0, np.array(velocity), 0.0)
    tau = nu * grid.h / np.abs(velocity).max()
    exact = 0.7 * box_fraction(grid, lower + 40 * tau * np.array(velocity), upper + 40 * tau * np.array(velocity))
    ours = advect(LimitedDownwindTransport(grid=grid), density, moving, tau, 40)
    assert np.abs(ours - exact).sum() * grid.cell_volume <= 1e-13
    assert np.count_nonzero(ours) == np.count_nonzero(exact)
    remark3 = advect(LagrangianTransport(grid=grid), density, moving, tau, 40)
    assert np.abs(remark3 - exact).sum() * grid.cell_volume > 1e-3


def test_limited_downwind_holds_back_no_cell_that_nothing_refills():
    """A lone cell, and a partly filled cell moving away from a resting saturated block, are split as
    in Remark 3 (upwind): the limiter holds mass back only in a cell that its upstream neighbour feeds."""
    grid = Grid([0.0], [1.0], 0.1)
    density = np.zeros(grid.size)
    velocity = np.zeros((grid.size, 1))
    density[2], velocity[2] = 0.3, 0.4  # alone
    density[5:7], density[7], velocity[7] = 1.0, 0.2, 0.5  # block at rest, then a cell leaving it
    ctx = StepContext(1, 0.0, 0.1)
    ours = LimitedDownwindTransport(grid=grid).transport(density, velocity, ctx)
    np.testing.assert_array_equal(ours.density, LagrangianTransport(grid=grid).transport(density, velocity, ctx).density)
    assert ours.density[8] == pytest.approx(0.2 * 0.5)


def test_limited_downwind_is_continuous_in_the_upstream_velocity():
    """Velocities that vanish by symmetry come out of the other steps as ±1e-17. The limiter's weight on
    the upstream neighbour is continuous in its velocity, so the sign of such round-off changes the
    transported density by round-off only (a yes/no test on the direction changed it by O(1) and broke
    Example 2's mirror symmetry)."""
    grid = Grid([-0.5, -0.5], [0.5, 0.5], 0.1)
    density = np.zeros(grid.shape)
    density[3:7, 5] = 1.0  # the centre row
    density[3:7, 6] = 0.3  # the partly filled row above it, moving up
    velocity = np.zeros((*grid.shape, 2))
    velocity[3:7, 6, 1] = 0.8
    moved = []
    for centre in (1e-17, -1e-17):
        velocity[3:7, 5, 1] = centre
        moved.append(LimitedDownwindTransport(grid=grid).transport(density.ravel(), velocity.reshape(-1, 2),
                                                                   StepContext(1, 0.0, 0.05)).density)
    assert np.abs(moved[0] - moved[1]).max() <= 1e-14
    assert moved[0].reshape(grid.shape)[3:7, 7].min() > 0.1  # the upper row is not fed: it moves on


def test_limited_downwind_keeps_a_front_behind_which_mass_follows():
    """A partly filled front cell fed by a saturated one sends nothing into the empty cell ahead until
    the translation overfills it (Després–Lagoutière's bounds), and then only the overflow."""
    grid = Grid([0.0], [1.0], 0.1)
    density = np.zeros(grid.size)
    density[2:5], density[5] = 1.0, 0.4
    velocity = np.where(density[:, None] > 0, 1.0, 0.0)
    for tau, overflow in ((0.05, 0.0), (0.07, 0.1)):  # ν = 0.5: 0.4 + 0.5 < 1; ν = 0.7: 0.1 over
        moved = LimitedDownwindTransport(grid=grid).transport(density, velocity, StepContext(1, 0.0, tau))
        assert moved.density[6] == pytest.approx(overflow, abs=1e-15)
        assert moved.density[7:].sum() == 0.0


def over_congested(rng, grid):
    density = np.zeros(grid.size)
    inner = np.all(np.abs(grid.flat_centres) < 0.5, axis=1)
    density[inner] = rng.uniform(0.6, 1.4, inner.sum())
    return density


@pytest.mark.parametrize("projector,backend", [(NeighbourQPProjection, "clarabel"), (NeighbourQPProjection, "piqp"),
                                               (NeighbourLPProjection, "scipy-highs")])
def test_congestion_plan_marginals(rng, projector, backend):
    grid = Grid([-1.0, -1.0], [1.0, 1.0], 0.1)
    density = over_congested(rng, grid)
    plan = projector(projector.Options(backend=backend), grid).project(density, CTX)
    np.testing.assert_allclose(plan.first_marginal(grid.size), density, atol=1e-12)
    assert plan.second_marginal(grid.size).max() <= 1 + 1e-9
    assert np.all(plan.mass > 0)
    moved = plan.source != plan.target
    assert np.all(np.abs(plan.displacement[moved]).max(1) <= grid.h * (1 + 1e-12))


def plan_cost_qp(plan, density, grid):
    moved = plan.source != plan.target
    return np.sum(plan.mass[moved] ** 2 / density[plan.source[moved]] * np.sum(plan.displacement[moved] ** 2, 1))


@pytest.mark.parametrize("seed", range(3))
def test_restricted_region_equals_full_problem(seed):
    rng = np.random.default_rng(seed)
    grid = Grid([-1.0, -1.0], [1.0, 1.0], 0.1)
    density = over_congested(rng, grid)
    density[rng.random(grid.size) < 0.05] += 0.3 * (density[rng.random(grid.size) < 0.05].size > 0)
    restricted = NeighbourQPProjection(grid=grid).project(density, CTX)
    full = NeighbourQPProjection(NeighbourQPProjection.Options(region="full"), grid).project(density, CTX)
    assert restricted.info["region_cells"] < full.info["region_cells"]
    np.testing.assert_allclose(restricted.second_marginal(grid.size), full.second_marginal(grid.size), atol=1e-7)
    assert plan_cost_qp(restricted, density, grid) == pytest.approx(plan_cost_qp(full, density, grid), rel=1e-7)


def test_backends_agree_on_the_congestion_qp(rng):
    grid = Grid([-1.0, -1.0], [1.0, 1.0], 0.1)
    density = over_congested(rng, grid)
    costs = {}
    for backend in ["clarabel", "piqp", "cvxpy"]:
        plan = NeighbourQPProjection(NeighbourQPProjection.Options(backend=backend), grid).project(density, CTX)
        costs[backend] = plan_cost_qp(plan, density, grid)
    assert max(costs.values()) - min(costs.values()) <= 1e-7 * max(costs.values())


def test_projection_skipped_when_admissible():
    grid = Grid([0.0], [1.0], 0.1)
    density = np.linspace(0, 1, 10)
    plan = NeighbourQPProjection(grid=grid).project(density, CTX)
    assert np.all(plan.source == plan.target) and plan.info["status"] == "skipped"


@pytest.mark.parametrize("projector", [NeighbourQPProjection, NeighbourLPProjection])
def test_infeasible_projection_says_so(projector):
    from schemelab.errors import InfeasibleProjection

    grid = Grid([0.0], [1.0], 0.1)
    density = np.ones(grid.size)
    density[9] = 1.5  # against the wall of a full domain: nowhere to go
    with pytest.raises(InfeasibleProjection, match=r"step 1 \(t = 0\).*cannot be redistributed.*enlarge"):
        projector(grid=grid).project(density, CTX)


def test_one_cell_per_step_limit_is_infeasible_not_a_solver_failure():
    from schemelab.errors import InfeasibleProjection

    grid = Grid([0.0], [1.0], 0.1)
    density = np.zeros(grid.size)
    density[:3] = [3.0, 0.0, 0.0]  # 2 units of excess, but only the next cell is reachable
    with pytest.raises(InfeasibleProjection):
        NeighbourQPProjection(grid=grid).project(density, CTX)


def test_neighbour_pairs_are_exact_in_1d_on_a_connected_support(rng):
    """In 1D, adjacent pairs imply all pairs (w non-decreasing), when no empty cell splits the support."""
    grid = Grid([0.0], [1.0], 0.02)
    density = rng.uniform(0.1, 1.0, grid.size)
    velocity = rng.normal(0, 3.0, (grid.size, 1))
    exact = IsotonicVelocityProjection(grid=grid).project(density, velocity, CTX)
    near = PairwiseQPVelocityProjection(qp_options(pairs="neighbours"), grid).project(density, velocity, CTX)
    assert near.info["pairs"] == grid.size - 1
    np.testing.assert_allclose(near.velocity, exact.velocity, atol=1e-6 * np.abs(velocity).max())


@pytest.mark.parametrize("projector", [NeighbourQPProjection, NeighbourLPProjection])
def test_four_neighbour_projection_moves_along_the_axes_only(rng, projector):
    """neighbourhood: 4 keeps only the face neighbours (issue 14: the 8-neighbour cost is twice as mobile)."""
    grid = Grid([-1.0, -1.0], [1.0, 1.0], 0.1)
    density = over_congested(rng, grid)
    plans = {n: projector(projector.Options(neighbourhood=n), grid).project(density, CTX) for n in (4, 8)}
    for plan in plans.values():
        np.testing.assert_allclose(plan.first_marginal(grid.size), density, atol=1e-12)
        assert plan.second_marginal(grid.size).max() <= 1 + 1e-9
    moved = lambda plan: plan.displacement[plan.mass > 0]  # noqa: E731
    assert np.all(np.count_nonzero(moved(plans[4]), axis=1) <= 1)
    assert np.any(np.count_nonzero(moved(plans[8]), axis=1) == 2)


def test_neighbourhood_accepts_4_or_8_only():
    from schemelab.options import parse_options

    _, problems = parse_options(NeighbourQPProjection.Options, {"neighbourhood": 6}, "scheme.congestion_projection")
    assert problems and "4 | 8" in problems[0][1]
