"""Issue 14's variants against exact properties: neighbour-qp-com keeps the centre of mass off the
walls (so the scheme conserves momentum: Σ_j E_j = Σ_i Ẽ_i + Σ ζ (x_j - x_i)/τ), its dual Newton
solve equals an independent QP solver's, and subcell's displacement is the exact W2 projection's
where the estimate is exact, adds the paper's Step 4 momentum and throws no dust in the head-on
squares."""

import os

import cvxpy as cp
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import schemelab
from schemelab.grid import Grid
from schemelab.steps import StepContext
from schemelab_plugins.congestion._dual_newton import solve_dual_newton
from schemelab_plugins.congestion.neighbour_problem import assemble
from schemelab_plugins.congestion.isotonic_1d import Isotonic1DProjection
from schemelab_plugins.congestion.neighbour_qp import NeighbourQPProjection
from schemelab_plugins.congestion.neighbour_qp_com import CentreOfMassNeighbourQPProjection
from schemelab_plugins.reconstruction.momentum import MomentumReconstruction
from schemelab_plugins.reconstruction.subcell import SubcellReconstruction, subcell_fraction
from tests.conftest import blocks_1d

FACTOR = int(os.environ.get("SCHEMELAB_FUZZ_FACTOR", "1"))
CTX = StepContext(step=1, t=0.0, tau=0.05)
GRID = Grid([-1.0, -1.0], [1.0, 1.0], 0.1)


def interior_patches(seed, grid=GRID):
    """Over-congested patches at least three cells from every wall."""
    rng = np.random.default_rng(seed)
    density = np.zeros(grid.size)
    inner = np.all(np.abs(grid.flat_centres) < 0.45, axis=1)
    density[inner] = rng.uniform(0.5, 1.4, inner.sum())
    spots = inner & (rng.random(grid.size) < 0.1)
    density[spots] += rng.uniform(0.0, 1.0, spots.sum())
    return density


def centre_of_mass_shift(plan):
    return plan.mass @ plan.displacement


@pytest.mark.parametrize("seed", range(4))
def test_centred_newton_equals_an_independent_qp_solve(seed):
    """The restricted QP (13) with Σ ζ_e o_e = 0 by Clarabel through cvxpy (equality constraints as such)."""
    density = interior_patches(seed)
    projector = CentreOfMassNeighbourQPProjection(grid=GRID)
    problem = projector.prepare(assemble(GRID, density, np.flatnonzero(density > 0)))
    assert problem.n_groups >= 1
    result = solve_dual_newton(problem)
    cost = np.sum(problem.edge_offset**2, axis=1) / density[problem.edge_source]
    zeta = cp.Variable(problem.edge_source.size)
    rows = problem.sources.size + problem.cells.size
    G, h = problem.G, problem.h
    qp = cp.Problem(cp.Minimize(cost @ cp.square(zeta)),
                    [G[:rows] @ zeta <= h[:rows], G[rows:rows + 2 * problem.n_groups] @ zeta == 0, zeta >= 0])
    qp.solve(solver="CLARABEL")
    assert qp.status == "optimal"
    ours = cost @ result.fluxes**2
    assert ours == pytest.approx(qp.value, rel=1e-7)  # Clarabel's gap; the QP is strictly convex
    np.testing.assert_allclose(result.fluxes, zeta.value, atol=1e-4)
    shift = np.stack([np.bincount(problem.edge_group, result.fluxes * problem.edge_offset[:, a], problem.n_groups)
                      for a in range(2)], axis=1)
    assert np.abs(shift).max() <= 1e-12


@pytest.mark.parametrize("seed", range(3))
def test_centred_projection_keeps_the_centre_of_mass_off_the_walls(seed):
    density = interior_patches(seed)
    plan = CentreOfMassNeighbourQPProjection(grid=GRID).project(density, CTX)
    assert plan.info["clusters"] >= 1 and plan.info["wall_clusters"] == 0 and plan.info["infeasible_clusters"] == 0
    np.testing.assert_allclose(plan.first_marginal(GRID.size), density, atol=1e-12)
    assert plan.second_marginal(GRID.size).max() <= 1 + 1e-9
    assert np.abs(centre_of_mass_shift(plan)).max() <= 1e-12 * GRID.h
    plain = NeighbourQPProjection(grid=GRID).project(density, CTX)
    assert np.abs(centre_of_mass_shift(plain)).max() > 1e-6 * GRID.h  # what the constraint removes


@pytest.mark.parametrize("seed", range(3))
def test_centred_projection_keeps_its_tiny_fluxes(seed):
    """Saturated patches with a few cells over by up to 1e-9: most of Newton's fluxes are below 1e-11,
    the QP back-ends' noise level. Dropping them (as the projection did for every solver) moved the
    centre of mass by 7e-13 to 4e-12, the 1e-8 momentum drift of Example 2 with the limited-downwind
    transport; kept, it stays within the constraint's tolerance."""
    rng = np.random.default_rng(seed)
    density = np.minimum(interior_patches(seed), 1.0)
    spots = rng.choice(np.flatnonzero(density == 1.0), 5, replace=False)
    density[spots] += rng.uniform(0.0, 1e-9, 5)
    plan = CentreOfMassNeighbourQPProjection(grid=GRID).project(density, CTX)
    moved = plan.mass[plan.source != plan.target]
    assert np.count_nonzero(moved < 1e-11) > moved.size / 3
    assert np.abs(centre_of_mass_shift(plan)).max() <= 1e-12 * GRID.h


@pytest.mark.parametrize("backend", ["clarabel", "piqp"])
def test_centred_projection_through_a_qp_back_end_equals_newton(backend):
    """The back-ends see each equality as two inequalities and neighbour-qp's polish re-solves on the
    supported fluxes: measured densities within 4e-9 of Newton's, centre of mass kept to 5e-16 h."""
    density = interior_patches(0)
    newton = CentreOfMassNeighbourQPProjection(grid=GRID).project(density, CTX)
    theirs = CentreOfMassNeighbourQPProjection(CentreOfMassNeighbourQPProjection.Options(backend=backend), GRID).project(
        density, CTX)
    assert theirs.info["backend"] == backend and theirs.info["clusters"] >= 1
    assert theirs.second_marginal(GRID.size).max() <= 1 + 1e-9
    np.testing.assert_allclose(theirs.second_marginal(GRID.size), newton.second_marginal(GRID.size), atol=1e-7)
    assert np.abs(centre_of_mass_shift(theirs)).max() <= 1e-10 * GRID.h


def test_a_cluster_on_a_wall_keeps_no_constraint_and_says_so():
    density = np.zeros(GRID.size)
    low = GRID.flat_index[:, 0] <= 3
    density[low] = 1.0
    density[low & (GRID.flat_index[:, 0] == 0)] = 1.3  # the wall column over-full: only inward is free
    plan = CentreOfMassNeighbourQPProjection(grid=GRID).project(density, CTX)
    assert plan.info["wall_clusters"] == 1 and plan.info["clusters"] == 0
    assert plan.second_marginal(GRID.size).max() <= 1 + 1e-9


def unequal_blocks(tau, **scheme):
    """A (length 0.4, v = 1) meets B (length 0.2, v = -1): the merged block moves at 0.2 / 0.6 = 1/3."""
    config = blocks_1d([(-0.6, -0.2, 1.0, 1.0), (0.1, 0.3, 1.0, -1.0)], tau=tau, t_end=0.6, output_every=tau,
                       scheme={"transport": {"outflow": "remove"}, "congestion_projection": {"plugin": "neighbour-qp-com"},
                               **scheme})
    return schemelab.run(config)


@pytest.mark.parametrize("reconstruction", ["momentum", "averaged", "subcell"])
def test_unequal_blocks_keep_their_momentum_with_the_centred_projection(reconstruction):
    """τ|v|/h = 1/2. The paper's projection: P_end/P_0 = 1.019, speed 0.3396 (test_collisions)."""
    result = unequal_blocks(0.005, reconstruction={"plugin": reconstruction})
    d = result.diagnostics
    assert np.abs(d["momentum_x"] - d["momentum_x"][0]).max() <= 1e-10 * abs(d["momentum_x"][0])
    assert d["congestion_projection_infeasible_clusters"].max() == 0
    x = result.grid.axes[0]
    centre = (result.density * x).sum(axis=1) / result.density.sum(axis=1)
    late = result.times >= 0.3
    assert np.polyfit(result.times[late], centre[late], 1)[0] == pytest.approx(1 / 3, abs=1e-9)


def test_unequal_blocks_at_one_cell_per_step_keep_their_momentum_with_two_cell_moves():
    """τ|v|/h = 1: the overlap is two cells and the short block's end would have to pass 1.35 cells of
    mass in one step, more than a one-cell cut carries: that step is solved again with moves of up
    to two cells (measured drift 1.9e-13, merged block at 1/3 to 1e-13)."""
    result = unequal_blocks(0.01)
    d = result.diagnostics
    assert d["congestion_projection_widened"].sum() >= 1 and d["congestion_projection_infeasible_clusters"].max() == 0
    assert np.abs(d["momentum_x"] - d["momentum_x"][0]).max() <= 1e-10 * abs(d["momentum_x"][0])
    assert d["max_density"].max() <= 1 + 1e-9
    x = result.grid.axes[0]
    centre = (result.density * x).sum(axis=1) / result.density.sum(axis=1)
    late = result.times >= 0.3
    assert np.polyfit(result.times[late], centre[late], 1)[0] == pytest.approx(1 / 3, abs=1e-9)


def test_without_two_cell_moves_the_dropped_constraint_is_recorded():
    """widen: false: no one-cell plan keeps the centre of mass at the collision step; the constraint
    is dropped there and counted, and the momentum is lost as with the paper's projection."""
    result = unequal_blocks(0.01, congestion_projection={"plugin": "neighbour-qp-com", "widen": False})
    d = result.diagnostics
    dropped = d["congestion_projection_infeasible_clusters"] > 0
    assert dropped.any() and d["congestion_projection_widened"].max() == 0
    jumps = np.abs(np.diff(d["momentum_x"]))
    assert jumps[~dropped[1:]].max() <= 1e-10  # conserved on every other step
    assert jumps[dropped[1:]].max() > 0.1


def random_patch(draw, dim, side):
    """A box on one side of x = 0 within 0.1 of it, moving towards it."""
    size = [draw(st.floats(0.15, 0.4)) for _ in range(dim)]
    gap = draw(st.floats(0.0, 0.1))
    lower = [gap if side > 0 else -gap - size[0]] + [draw(st.floats(-0.3, 0.0)) for _ in range(dim - 1)]
    velocity = [-side * draw(st.floats(0.5, 1.0))] + [draw(st.floats(-0.5, 0.5)) for _ in range(dim - 1)]
    return {"shape": "box", "lower": lower, "upper": [c + s for c, s in zip(lower, size)],
            "density": draw(st.floats(0.7, 1.0)), "velocity": velocity}


@st.composite
def colliding_patches(draw):
    """τ|v|/h ≤ 1/4; 12 steps: the transport's geometric front (one cell per step) stays 2 cells off the walls."""
    dim = draw(st.sampled_from([1, 2]))
    h = 0.05 if dim == 1 else 0.1
    return {"domain": {"lower": [-2.0] * dim, "upper": [2.0] * dim, "h": h},
            "time": {"tau": 0.25 * h, "t_end": 12 * 0.25 * h, "output_every": 12 * 0.25 * h},
            "initial": [random_patch(draw, dim, -1), random_patch(draw, dim, 1)],
            "scheme": {"congestion_projection": {"plugin": "neighbour-qp-com"},
                       "reconstruction": {"plugin": draw(st.sampled_from(["momentum", "averaged", "subcell"]))}}}


@settings(max_examples=12 * FACTOR, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(config=colliding_patches())
def test_centred_projection_conserves_momentum_off_the_walls(config):
    """Momentum to 1e-10 relative to Σρ|v| (Step 1's pairwise QP is solved to ~1e-12)."""
    result = schemelab.run(config)
    d = result.diagnostics
    assert d["congestion_projection_wall_clusters"].max() == 0 and d["congestion_projection_infeasible_clusters"].max() == 0
    assert d["max_density"].max() <= 1 + 1e-9
    assert np.abs(d["mass"] - d["mass"][0]).max() <= 1e-12 * d["mass"][0]
    grid = result.grid
    scale = np.abs(result.momentum[0]).sum() * grid.cell_volume
    for axis in "xy"[:grid.dim]:
        assert np.abs(d[f"momentum_{axis}"] - d[f"momentum_{axis}"][0]).max() <= 1e-10 * scale


def test_subcell_displacement_is_the_exact_projection_of_a_lone_over_full_cell():
    """One cell of density ρ̃ ∈ (1, 3) between empty ones: the W2 projection spreads it to [-ρ̃h/2, ρ̃h/2];
    the mass (ρ̃ - 1)/2 that enters each neighbour moves by h(ρ̃ - 1/ρ̃)/4 = f h (isotonic-1d is exact)."""
    grid = Grid([-1.0], [1.0], 0.1)
    for value in (1.1, 1.5, 2.0, 2.9):
        density = np.zeros(grid.size)
        density[10] = value
        plan = Isotonic1DProjection(grid=grid).project(density, CTX)
        right = (plan.source == 10) & (plan.target == 11)
        mass = plan.mass[right].sum()
        assert mass == pytest.approx((value - 1) / 2, rel=1e-12)
        exact = plan.mass[right] @ plan.displacement[right, 0] / mass
        assert exact == pytest.approx(subcell_fraction(mass, value) * grid.h, rel=1e-12)


@pytest.mark.parametrize("seed", range(3))
def test_subcell_adds_the_momentum_of_the_paper_step_4(seed):
    rng = np.random.default_rng(seed)
    density = interior_patches(seed)
    momentum = density[:, None] * rng.normal(size=(GRID.size, 2))
    plan = NeighbourQPProjection(grid=GRID).project(density, CTX)
    ours = SubcellReconstruction(grid=GRID).reconstruct(density, momentum, plan, CTX)
    paper = MomentumReconstruction(grid=GRID).reconstruct(density, momentum, plan, CTX)
    np.testing.assert_array_equal(ours.density, paper.density)
    np.testing.assert_allclose(ours.momentum.sum(axis=0), paper.momentum.sum(axis=0), atol=1e-12)
    assert np.abs(ours.momentum - paper.momentum).max() > 1e-3  # it does redistribute


def head_on_squares(reconstruction, transport="lagrangian", outflow="remove"):
    """Issue 14's case: saturated squares [0.1, 1.1] x [-0.5, 0.5] and its mirror at ∓1 on [-2, 2]²."""
    config = {"domain": {"lower": [-2.0, -2.0], "upper": [2.0, 2.0], "h": 0.1},
              "time": {"tau": 0.05, "t_end": 1.0, "output_every": 0.05},
              "initial": [{"shape": "box", "lower": [-1.1, -0.5], "upper": [-0.1, 0.5], "density": 1.0,
                           "velocity": [1.0, 0.0]},
                          {"shape": "box", "lower": [0.1, -0.5], "upper": [1.1, 0.5], "density": 1.0,
                           "velocity": [-1.0, 0.0]}],
              "scheme": {"transport": {"plugin": transport, "outflow": outflow},
                         "reconstruction": {"plugin": reconstruction},
                         "congestion_projection": {"plugin": "neighbour-qp-com"}}}
    return schemelab.run(config)


def test_subcell_throws_no_dust_in_the_head_on_squares():
    """The paper's Step 4 gives the mass pushed sideways up to 4.4 × the impact speed (3.7 % of the mass
    leaves through the walls by t = 1); subcell keeps every cell at or below it. What still reaches the
    walls (4.2e-8 of the mass) is the transport's numerical diffusion: the jet along the contact line
    moves at 0.65, but splitting a cell's mass advances a geometrically small front one cell per step."""
    result = head_on_squares("subcell")
    rho, E = result.density, result.momentum
    occupied = rho > 0
    speed = np.where(occupied, np.linalg.norm(E, axis=-1) / np.where(occupied, rho, 1.0), 0.0)
    assert speed.max() <= 1.0 + 1e-9
    d = result.diagnostics
    assert 1 - d["mass"][-1] / d["mass"][0] <= 1e-7
    assert max(np.abs(rho - rho[:, ::-1]).max(), np.abs(rho - rho[:, :, ::-1]).max()) <= 1e-12
    assert np.abs(E[..., 0] + E[:, ::-1, :, 0]).max() <= 1e-12
    assert max(np.abs(d["momentum_x"]).max(), np.abs(d["momentum_y"]).max()) <= 1e-12
    assert d["max_density"].max() <= 1 + 1e-9
    paper = head_on_squares("momentum")
    assert 1 - paper.diagnostics["mass"][-1] / paper.diagnostics["mass"][0] > 0.01


@pytest.mark.parametrize("reconstruction", ["averaged", "subcell"])
def test_without_the_transport_tails_no_mass_reaches_the_walls(reconstruction):
    """Issue 14's check: with the limited-downwind transport (no geometric tails), neighbour-qp-com and
    averaged (the recommended combination) or subcell, the squares complete to t = 1 with
    ``outflow: error`` (any loss above 1e-12 of the mass stops the run), mirror symmetric and with
    zero total momentum to 1e-12. (With averaged only just: its jet, the model's, flies at 1.63 U₀
    and has 1.5 to go.)"""
    result = head_on_squares(reconstruction, transport="limited-downwind", outflow="error")
    rho, d = result.density, result.diagnostics
    assert result.times[-1] == pytest.approx(1.0)
    assert d["mass"][-1] == pytest.approx(d["mass"][0], rel=1e-13)
    assert max(np.abs(rho - rho[:, ::-1]).max(), np.abs(rho - rho[:, :, ::-1]).max()) <= 1e-12
    assert max(np.abs(d["momentum_x"]).max(), np.abs(d["momentum_y"]).max()) <= 1e-12
    assert d["max_density"].max() <= 1 + 1e-9
