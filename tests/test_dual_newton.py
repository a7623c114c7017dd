"""neighbour-qp's default solver, projected semismooth Newton on the dual of (13), against independent
QP back-ends (the QP is strictly convex: one solution), with a binding stay bound, warm starts,
a restricted region that is too small, and the fallback to the QP back-ends."""

import numpy as np
import pytest

import schemelab_plugins.congestion.neighbour_qp as neighbour_qp
from schemelab.errors import SolverError
from schemelab.grid import Grid
from schemelab.steps import StepContext
from schemelab_plugins.congestion._dual_newton import RestrictedInfeasible, solve_dual_newton
from schemelab_plugins.congestion.neighbour_problem import assemble
from schemelab_plugins.congestion.neighbour_qp import NeighbourQPProjection
from tests.test_steps import over_congested, plan_cost_qp

CTX = StepContext(step=1, t=0.0, tau=0.05)
# OSQP polishes its solution on the active set, so it is exact to round-off like Newton's; the
# interior-point back-ends stop at a gap of ~1e-10, which leaves the fluxes within ~1e-5 (its square
# root) along the flat directions of the cost but the cost itself within ~1e-10 relative.
DENSITY_TOL = 1e-10
COST_TOL = 1e-9


def projector(backend, **options):
    return NeighbourQPProjection(NeighbourQPProjection.Options(backend=backend, **options), GRID)


GRID = Grid([-1.0, -1.0], [1.0, 1.0], 0.1)


def random_patches(seed):
    rng = np.random.default_rng(seed)
    density = over_congested(rng, GRID)
    spots = rng.random(GRID.size) < 0.03
    density[spots] += rng.uniform(0.0, 1.5, spots.sum())
    return density


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("neighbourhood", [8, 4])
def test_newton_equals_the_qp_back_ends(seed, neighbourhood):
    density = random_patches(seed)
    newton = projector("newton", neighbourhood=neighbourhood).project(density, CTX)
    assert newton.info["backend"] == "newton"
    assert newton.second_marginal(GRID.size).max() <= 1 + 1e-12
    polished = projector("osqp", neighbourhood=neighbourhood).project(density, CTX)
    np.testing.assert_allclose(newton.second_marginal(GRID.size), polished.second_marginal(GRID.size),
                               atol=DENSITY_TOL)
    cost = plan_cost_qp(newton, density, GRID)
    for backend in ("clarabel", "piqp"):
        theirs = plan_cost_qp(projector(backend, neighbourhood=neighbourhood).project(density, CTX), density, GRID)
        assert cost <= theirs * (1 + 1e-12) and cost >= theirs * (1 - COST_TOL)


def test_newton_keeps_a_strictly_active_stay_bound():
    """1D cells 0.02, 0.3, 1.6, 0.3, 1.0, 2.9, 0.3, 0.02 (found by a random search): the cell of mass 0.3
    right of the 2.9 must pass all of its own mass on, and its stay multiplier q is positive."""
    grid = Grid([0.0], [2.0], 0.1)
    density = np.zeros(grid.size)
    density[7:15] = [0.02, 0.3, 1.6, 0.3, 1.0, 2.9, 0.3, 0.02]
    problem = assemble(grid, density, np.arange(5, 17))
    result = solve_dual_newton(problem)
    assert result.stay_multipliers[np.searchsorted(problem.sources, 13)] > 1.0
    newton = NeighbourQPProjection(grid=grid).project(density, CTX)
    polished = NeighbourQPProjection(NeighbourQPProjection.Options(backend="osqp"), grid).project(density, CTX)
    np.testing.assert_allclose(newton.second_marginal(grid.size), polished.second_marginal(grid.size),
                               atol=DENSITY_TOL)
    assert newton.first_marginal(grid.size)[13] == density[13]
    assert not np.any((newton.source == 13) & (newton.target == 13))  # nothing stays: an exact zero


def test_a_warm_start_changes_the_iterations_not_the_solution():
    density = random_patches(7)
    problem = assemble(GRID, density, np.flatnonzero(density > 0))
    cold = solve_dual_newton(problem)
    for guess in (cold.capacity_multipliers, np.random.default_rng(0).uniform(0, 0.5, problem.cells.size)):
        warm = solve_dual_newton(problem, guess)
        np.testing.assert_allclose(warm.fluxes, cold.fluxes, atol=1e-10)
    assert solve_dual_newton(problem, cold.capacity_multipliers).iterations == 0


def test_the_dual_proves_a_too_small_region_infeasible():
    grid = Grid([0.0], [1.0], 0.1)
    density = np.zeros(grid.size)
    density[[0, 1]] = [1.5, 1.5]  # against the wall: 3 units of mass, capacity 3 cells' worth only with cell 2
    with pytest.raises(RestrictedInfeasible, match="infeasible"):
        solve_dual_newton(assemble(grid, density, np.array([0])))


def test_a_failed_newton_falls_back_to_the_qp_and_says_so(monkeypatch):
    def fails(problem, p_start=None):
        raise SolverError("no convergence in 60 iterations (projected gradient 1e-3 > 1e-12)")

    monkeypatch.setattr(neighbour_qp, "solve_dual_newton", fails)
    plan = projector(["newton", "clarabel"]).project(random_patches(1), CTX)
    assert plan.info["backend"] == "clarabel"
    with pytest.raises(SolverError, match="newton: no convergence"):
        projector("newton").project(random_patches(1), CTX)


def test_the_runner_warm_starts_from_the_previous_pressure(monkeypatch):
    """Every congested step after the first gets the previous step's pressure and needs fewer iterations."""
    import schemelab

    starts = []
    real = neighbour_qp.solve_dual_newton

    def spy(problem, p_start=None):
        starts.append(p_start is not None and bool(np.any(p_start > 0)))
        return real(problem, p_start)

    monkeypatch.setattr(neighbour_qp, "solve_dual_newton", spy)
    config = {"domain": {"lower": [-2.0, -2.0], "upper": [2.0, 2.0], "h": 0.1},
              "time": {"tau": 0.025, "t_end": 0.3},
              "initial": [{"shape": "box", "lower": [0.05, -0.5], "upper": [1.05, 0.5], "density": 0.8,
                           "velocity": [-1.0, 0.0]},
                          {"shape": "box", "lower": [-1.05, -0.5], "upper": [-0.05, 0.5], "density": 0.8,
                           "velocity": [1.0, 0.0]}]}
    result = schemelab.run(config)
    congested = np.asarray(result.diagnostics["congestion_projection_status"]).astype(str) != "skipped"
    assert congested.sum() >= 5 and not starts[0] and all(starts[1:])


def test_newton_alone_makes_the_averaged_collision_exact():
    """The quick start's collision (Proposition 3) with reconstruction: averaged and Newton alone: the
    collision's first step leaves a pressure (p up to 79) far from the next step's optimum (0.044);
    from that warm start Newton fails, from a cold one it takes 2 iterations, so the projector
    retries cold. The merged block is then exact to round-off (interior-point back-ends left 6e-8)."""
    import schemelab

    result = schemelab.run("studies/quickstart-collision-1d.yaml",
                           overrides=["scheme.reconstruction.plugin=averaged",
                                      "scheme.congestion_projection.backend=newton", "time.output_every=0.01"])
    assert set(np.asarray(result.diagnostics["congestion_projection_backend"]).astype(str)) <= {"newton", "0"}
    x = result.grid.axes[0]
    after = result.times >= 0.15
    merged = (np.abs(x) < 0.4).astype(float)  # the blocks meet at t = 0.1 and stop: [-0.4, 0.4] at rest
    assert np.abs(result.density[after] - merged).sum(axis=1).max() * result.grid.h <= 1e-12


def test_the_dual_map_is_the_transpose_of_the_constraint_matrix():
    """The neighbour problem's constraints are assembled once (``incidence``): the primal's G is −Aᵀ of
    the dual's map with its rows reordered. Checked against the assembly G had before, written out here
    (stay rows ζ summed per source, capacity rows in − out per cell, ± the centre-of-mass rows), entry
    for entry and in the same sparse layout, on 2D problems with and without groups and capacity."""
    import dataclasses

    import scipy.sparse as sp

    from schemelab.grid import Grid
    from schemelab_plugins.congestion.neighbour_problem import assemble

    def reference_G(p):
        sources, cells, m = p.sources, p.cells, p.edge_source.size
        edge = np.arange(m)
        rows, values = [np.searchsorted(sources, p.edge_source)], [np.ones(m)]
        if p.capacity:
            rows += [sources.size + np.searchsorted(cells, p.edge_target), sources.size + np.searchsorted(cells, p.edge_source)]
            values += [np.ones(m), -np.ones(m)]
        columns, n_rows = [edge] * len(rows), sources.size + cells.size
        if p.n_groups:
            d, grouped = p.edge_offset.shape[1], np.flatnonzero(p.edge_group >= 0)
            for sign in (1.0, -1.0):
                for a in range(d):
                    rows.append(n_rows + d * p.edge_group[grouped] + a)
                    values.append(sign * p.edge_offset[grouped, a])
                    columns.append(grouped)
                n_rows += d * p.n_groups
        return sp.csr_matrix((np.concatenate(values), (np.concatenate(rows), np.concatenate(columns))), shape=(n_rows, m))

    rng = np.random.default_rng(5)
    grid = Grid([0.0, 0.0], [3.0, 2.4], 0.1)
    for trial in range(6):
        density = np.where(rng.random(grid.size) < 0.4, rng.uniform(0.5, 1.4, grid.size), 0.0)
        region = np.flatnonzero(density > 0)
        problem = assemble(grid, density, region, capacity=trial < 4)  # without capacity: no cells (JKO)
        if trial % 2:
            group = rng.integers(-1, 3, problem.edge_source.size)
            problem = dataclasses.replace(problem, edge_group=group)
        G, expected = problem.G, reference_G(problem)
        assert G.shape == expected.shape
        np.testing.assert_array_equal(G.indptr, expected.indptr)
        np.testing.assert_array_equal(G.indices, expected.indices)
        np.testing.assert_array_equal(G.data, expected.data)
        columns, coefficients = problem.incidence
        A = sp.csr_matrix((coefficients.ravel(), columns.ravel(), np.arange(0, columns.size + 1, columns.shape[1])))
        if problem.capacity:  # −Aᵀ's rows: p (cells), q (sources), λ; G's: q, p, +λ, −λ
            nc, ns = problem.cells.size, problem.sources.size
            order = np.concatenate([nc + np.arange(ns), np.arange(nc), nc + ns + np.arange(A.shape[1] - nc - ns)])
            np.testing.assert_array_equal((-A.T.toarray())[order], G.toarray()[: order.size])


def test_the_reused_factor_solves_as_fresh_factorisations_do_with_fewer_of_them():
    """ReusedFactor (the default) against every Newton system factorised: the same Newton iterations
    and fluxes (measured within 4e-17; the QP is strictly convex and both end at a projected gradient
    below 1e-12), and at least one system of these eight solves taken by CG on an earlier factor."""
    from schemelab_plugins.congestion._dual_newton import ReusedFactor, ldl_solve

    systems, factorisations = 0, 0
    for seed in range(8):
        density = random_patches(seed)
        problem = assemble(GRID, density, np.flatnonzero(density > 0))
        reused = ReusedFactor()
        result = solve_dual_newton(problem, linear_solver=reused)
        fresh = solve_dual_newton(problem, linear_solver=ldl_solve)
        assert result.iterations == fresh.iterations
        np.testing.assert_allclose(result.fluxes, fresh.fluxes, rtol=0, atol=1e-12)
        systems += result.iterations
        factorisations += reused.factorisations
    assert factorisations < systems


def test_preconditioned_cg_solves_a_nearby_system_or_says_it_did_not():
    """CG on a weighted graph Laplacian + I whose weights changed on 5 of its edges, preconditioned
    by the LDLᵀ factor of the unchanged one, against scipy's sparse LU: within 1e-12 relative in at
    most 6 iterations (a rank-5 change: at most 6 distinct eigenvalues of the preconditioned
    matrix); with one iteration against a factor of the identity, not converged."""
    import scipy.sparse as sp
    import scipy.sparse.linalg as spla

    from schemelab_plugins.congestion import _dual_kernels as kernels
    from schemelab_plugins.congestion import _ldl as ldl

    rng = np.random.default_rng(3)
    n = 400
    side = 20
    i, j = np.divmod(np.arange(n), side)
    right = np.flatnonzero(j < side - 1)
    down = np.flatnonzero(i < side - 1)
    u = np.concatenate([right, down])
    v = np.concatenate([right + 1, down + side])
    weights = rng.uniform(0.5, 2.0, u.size)

    def upper(w):
        laplacian = sp.coo_matrix((np.concatenate([-w, -w]), (np.concatenate([u, v]), np.concatenate([v, u]))),
                                  shape=(n, n)).tocsr()
        matrix = laplacian + sp.diags(1.0 - np.asarray(laplacian.sum(axis=1)).ravel())
        return matrix, sp.triu(matrix).tocsc()

    _, before = upper(weights)
    changed = weights.copy()
    changed[rng.choice(u.size, 5, replace=False)] *= 3.0
    full, after = upper(changed)
    factor = ldl.Factor(before.indptr, before.indices, before.data)
    rhs = rng.standard_normal(n)
    x, converged = kernels.preconditioned_cg(after.indptr.astype(np.int64), after.indices.astype(np.int64),
                                             after.data, rhs, factor.Lp, factor.Li, factor.Lx, factor.D, 1e-14, 6)
    assert converged
    expected = spla.spsolve(full.tocsc(), rhs)
    assert np.abs(x - expected).max() <= 1e-12 * np.abs(expected).max()
    identity = sp.identity(n, format="csc")
    far = ldl.Factor(identity.indptr, identity.indices, identity.data)
    _, converged = kernels.preconditioned_cg(after.indptr.astype(np.int64), after.indices.astype(np.int64),
                                             after.data, rhs, far.Lp, far.Li, far.Lx, far.D, 1e-14, 1)
    assert not converged
