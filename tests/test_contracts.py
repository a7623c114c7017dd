"""Contract tests: every registered variant of each step kind, and every installed back-end.

The lists are read from the registry and from the back-end layer at collection time, so a newly
installed variant or solver is exercised without editing this file. Each contract is a property
the paper states for its step (or the problem's exact solution, for the back-ends).
"""

import numpy as np
import pytest
from scipy.optimize import isotonic_regression

from schemelab import backends
from schemelab.grid import Grid
from schemelab.registry import get_registry
from schemelab.steps import StepContext

REGISTRY = get_registry()
CTX = StepContext(step=1, t=0.0, tau=0.02)
LONG_STEP = StepContext(step=1, t=0.0, tau=0.2)  # τ|Δv| beyond the cell size: Step 1 has work to do
GRIDS = {1: Grid([-1.0], [1.0], 0.05), 2: Grid([-1.0, -1.0], [1.0, 1.0], 0.1), 3: Grid([-1.0] * 3, [1.0] * 3, 0.25)}


def variants(kind):
    """(name, dim) for every registered variant of ``kind`` and every dimension it supports."""
    return [pytest.param(name, dim, id=f"{name}-{dim}d") for name in REGISTRY.names(kind)
            for dim in REGISTRY.get(kind, name).dimensions]


def build(kind, name, grid):
    cls = REGISTRY.get(kind, name)
    return cls(cls.Options(), grid)


def colliding_state(grid, seed=7):
    """Two patches of density 0.6-1 in the middle of the box, moving towards each other."""
    rng = np.random.default_rng(seed)
    x = grid.flat_centres
    inner = np.all(np.abs(x) < 0.5, axis=1)
    density = np.where(inner, rng.uniform(0.6, 1.0, grid.size), 0.0)
    velocity = np.zeros((grid.size, grid.dim))
    velocity[:, 0] = -np.sign(x[:, 0]) * rng.uniform(0.5, 2.0, grid.size)
    velocity[density == 0] = 0.0
    return density, velocity


@pytest.mark.parametrize("name,dim", variants("velocity_projection"))
def test_velocity_projection_contract(name, dim):
    """Step 1 is an L2_ρ projection on a set containing the rigid motions: it conserves momentum,
    does not raise the kinetic energy, and leaves an admissible (uniform) velocity unchanged."""
    grid = GRIDS[dim]
    step = build("velocity_projection", name, grid)
    density, velocity = colliding_state(grid)
    result = step.project(density, velocity, LONG_STEP)
    assert result.velocity.shape == velocity.shape and np.all(np.isfinite(result.velocity))
    momentum = density @ velocity
    np.testing.assert_allclose(density @ result.velocity, momentum, atol=1e-8 * np.abs(density @ np.abs(velocity)).max())
    energy = np.sum(density * np.sum(velocity**2, 1))
    assert np.sum(density * np.sum(result.velocity**2, 1)) <= energy * (1 + 1e-12)
    if step.enforces_constraint:
        assert np.sum(density * np.sum(result.velocity**2, 1)) < energy  # the colliding state is not admissible
    uniform = np.where(density[:, None] > 0, np.linspace(0.3, 0.6, dim)[None, :], 0.0)
    assert np.array_equal(step.project(density, uniform, LONG_STEP).velocity[density > 0], uniform[density > 0])


@pytest.mark.parametrize("name,dim", variants("transport"))
def test_transport_contract(name, dim):
    """Step 2 pushes mass forward: mass and momentum are conserved away from the walls."""
    grid = GRIDS[dim]
    density, velocity = colliding_state(grid)
    moved = build("transport", name, grid).transport(density, velocity, CTX)
    assert moved.density.sum() == pytest.approx(density.sum(), rel=1e-13)
    np.testing.assert_allclose(moved.momentum.sum(0), (density[:, None] * velocity).sum(0), atol=1e-11)
    assert moved.density.min() >= 0


def over_congested(grid, seed=3):
    rng = np.random.default_rng(seed)
    inner = np.all(np.abs(grid.flat_centres) < 0.3, axis=1)
    return np.where(inner, rng.uniform(0.5, 1.6, grid.size), 0.0)


@pytest.mark.parametrize("name,dim", variants("congestion_projection"))
def test_congestion_projection_contract(name, dim):
    """Step 3's plan has ρ̃ as first marginal, an admissible second marginal (ρ ≤ 1), non-negative
    masses, mass that stays in its cell moves less than a cell, and the identity on admissible ρ̃. The
    capacity holds to 1e-9, or to the variant's own ``tolerance`` option where it declares one."""
    grid = GRIDS[dim]
    step = build("congestion_projection", name, grid)
    density = over_congested(grid)
    plan = step.project(density, CTX)
    assert plan.mass.min() >= 0
    np.testing.assert_allclose(plan.first_marginal(grid.size), density, atol=1e-10)
    projected = plan.second_marginal(grid.size)
    assert projected.sum() == pytest.approx(density.sum(), rel=1e-12)
    if step.enforces_constraint:
        assert projected.max() <= 1 + max(1e-9, getattr(step.options, "tolerance", 0.0))
        assert np.abs(plan.displacement[plan.source == plan.target]).max(initial=0.0) <= grid.h
    admissible = np.minimum(density, 0.9)
    identity = step.project(admissible, CTX)
    np.testing.assert_allclose(identity.second_marginal(grid.size), admissible, atol=1e-12)
    assert np.abs(identity.displacement).max(initial=0.0) <= 1e-12


@pytest.mark.parametrize("name,dim", variants("reconstruction"))
def test_reconstruction_contract(name, dim):
    """Step 4 conserves mass; its momentum change is mass × the plan's mean displacement / τ (Section 3.1)
    (restitution is the grid scheme's, applied across steps from the whole impulse), and the identity
    plan returns the transported momentum unchanged."""
    grid = GRIDS[dim]
    congestion = REGISTRY.get("congestion_projection", "neighbour-qp")
    density = over_congested(grid)
    momentum = np.zeros((grid.size, dim))
    momentum[:, 0] = density * np.where(grid.flat_centres[:, 0] < 0, 1.0, -1.0)
    plan = congestion(congestion.Options(), grid).project(density, CTX)
    cls = REGISTRY.get("reconstruction", name)
    step = cls(cls.Options(), grid)
    rebuilt = step.reconstruct(density, momentum, plan, CTX)
    np.testing.assert_allclose(rebuilt.density, plan.second_marginal(grid.size), atol=1e-14)
    expected = momentum.sum(0) + plan.mass @ plan.displacement / CTX.tau
    np.testing.assert_allclose(rebuilt.momentum.sum(0), expected, atol=1e-9 * np.abs(momentum).sum())
    same = step.reconstruct(density, momentum, type(plan).identity(density, dim), CTX)
    np.testing.assert_allclose(same.momentum, momentum, atol=1e-14)


# --- back-ends: every installed solver on problems with an exact solution ----------------------------------

QP_BACKENDS = backends.available_backends("qp")
LP_BACKENDS = backends.available_backends("lp")


def isotonic_qp(n=40, seed=5):
    """min Σ w_i (x_i - a_i)² s.t. x_i ≤ x_{i+1}: weighted isotonic regression (exact by PAVA)."""
    import scipy.sparse as sp

    rng = np.random.default_rng(seed)
    a, w = rng.normal(size=n), rng.uniform(0.2, 1.0, n)
    G = sp.diags([np.ones(n - 1), -np.ones(n - 1)], [0, 1], shape=(n - 1, n))
    return 2 * w, -2 * w * a, G, np.zeros(n - 1), isotonic_regression(a, weights=w).x


@pytest.mark.parametrize("backend", QP_BACKENDS)
def test_every_backend_solves_a_qp_with_a_known_solution(backend):
    """Each back-end's stated accuracy (duality gap 1e-10) leaves x within √(2·gap/min d) ≈ 1e-5 of the
    optimum; the polish then reaches round-off from any of them (its KKT certificate is checked)."""
    import scipy.sparse as sp

    d, q, G, h, exact = isotonic_qp()
    solution = backends.solve_qp(sp.diags(d), q, G, h, backends=backend)
    assert solution.backend == backend
    np.testing.assert_allclose(solution.x, exact, atol=1e-5)
    assert solution.primal_residual <= 1e-7
    if solution.z is not None:  # every back-end reports multipliers: the KKT residuals are measured
        assert solution.dual_residual <= 1e-5 and solution.duality_gap <= 1e-5
    shifted = -q / d  # in δ = x - a: min ½ δᵀDδ s.t. G δ ≤ -G a
    delta, certified = backends.polish_diagonal_qp(d, G, h - G @ shifted, solution.x - shifted, solution.z, scale=1.0)
    if solution.z is not None:
        assert certified
        np.testing.assert_allclose(delta + shifted, exact, atol=1e-12)


@pytest.mark.parametrize("backend", LP_BACKENDS)
def test_every_backend_solves_an_lp_with_a_known_solution(backend):
    """min cᵀx, 0 ≤ x ≤ 1, Σx ≥ k with distinct costs: x = 1 on the k cheapest entries."""
    import scipy.sparse as sp

    rng = np.random.default_rng(11)
    n, k = 30, 7
    c = rng.permutation(n) + 1.0
    G = sp.vstack([sp.identity(n), -np.ones((1, n))])
    h = np.concatenate([np.ones(n), [-k]])
    solution = backends.solve_lp(c, G, h, lb=np.zeros(n), backends=backend)
    exact = (c <= k).astype(float)
    np.testing.assert_allclose(solution.x, exact, atol=1e-6)
    assert c @ solution.x == pytest.approx(k * (k + 1) / 2, rel=1e-8)
    assert solution.primal_residual <= 1e-7


def test_backends_declare_what_they_solve():
    """proxqp (proxsuite 0.8) reported PRIMAL_INFEASIBLE on the feasible LP above (its proximal method needs
    P ≠ 0): it is declared a QP back-end, and an LP variant refuses it with a one-line reason."""
    assert "does not solve LPs" in backends.check_backend("proxqp", kind="lp")
    assert "did you mean 'piqp'" in backends.check_backend("pqip")
    assert backends.check_backend(["piqp", "clarabel"]) is None
    assert "scipy-highs" in LP_BACKENDS and "scipy-highs" not in QP_BACKENDS


# --- every registered model: run, resume, draw ----------------------------------------------------------


@pytest.mark.parametrize("name", REGISTRY.names("model"))
def test_model_contract_run_resume_plot(name, tmp_path):
    """Every registered model gives a small example (:meth:`Model.example`) that runs with mass kept to
    round-off, resumes bit for bit from a checkpoint half-way (the model's internal state included),
    and is drawn by ``schemelab plot`` with the model's own picture where it has one."""
    import schemelab
    from schemelab.plot import plot_run

    model = REGISTRY.get("model", name)
    config = model.example()
    assert config is not None and config["model"] == name, f"model {name} gives no example"
    straight = schemelab.run(config, tmp_path / "straight", progress=False)
    mass = straight.diagnostics["mass"]
    assert np.abs(mass - mass[0]).max() <= 1e-12 * mass[0]
    half = config["time"]["t_end"] / 2
    schemelab.run(config, tmp_path / "resumed", overrides=[f"time.t_end={half}"], progress=False)
    resumed = schemelab.run(config, tmp_path / "resumed", resume=True, progress=False)
    np.testing.assert_array_equal(resumed.density, straight.density)
    np.testing.assert_array_equal(resumed.momentum, straight.momentum)
    for output in straight.outputs:
        np.testing.assert_array_equal(resumed.outputs[output], straight.outputs[output])
    drawn = {path.name for path in plot_run(tmp_path / "resumed", gif=False)}
    assert {"density.png", "pressure.png", "diagnostics.png"} <= drawn
    if model.picture:
        assert model.picture in drawn and (tmp_path / "resumed" / model.picture).stat().st_size > 0
