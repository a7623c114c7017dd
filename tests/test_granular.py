"""The granular model against exact laws: binary impacts (Newton's law), walls, a struck chain, a jammed
lattice, random dense packings (hypothesis) against a qpsolvers back-end, and the coarse-grained fields."""

import math

import numpy as np
import pytest
import scipy.sparse as sp
from hypothesis import example, given, settings
from hypothesis import strategies as st

from schemelab import backends as qp_backends
from schemelab import run
from schemelab.config import load_config
from schemelab.errors import ConfigError, SolverError, StepError
from schemelab.grid import Grid
from schemelab_plugins.models.granular._coarse_grain import coarse_grain
from schemelab_plugins.models.granular._contact_solver import Tolerance, kkt_residual, kkt_residuals, project
from schemelab_plugins.models.granular._contacts import find_contacts
from schemelab_plugins.models.granular.model import MISS

R = 0.1


def config(points, velocities, restitution=0.0, tau=2e-4, t_end=0.6, dim=2, tolerance=1e-9, backend="pgs",
           half=2.0, **more):
    more.setdefault("max_sweeps", 5000)  # a solver alone (no fallback) is given the sweeps its hardest step needs
    return {"model": "granular",
            "domain": {"lower": [-half] * dim, "upper": [half] * dim, "h": 0.5},
            "time": {"tau": tau, "t_end": t_end, "output_every": t_end / 6}, "restitution": restitution,
            "granular": {"radius": R, "tolerance": tolerance, "backend": backend,
                         "groups": [{"shape": "points", "positions": points, "velocities": velocities}], **more}}


def accepted(tolerance, tau):
    """How far a step's normal relative velocity may be from its constraint: (m/2 + MISS r)/τ for a
    contact asked to keep its gap (target 0: touching), complementarity within m/(2τ), m = tolerance r."""
    return (tolerance / 2 + MISS) * R / tau


def impact(q, u):
    """Unit normal at the first contact of two free discs, and the time of it."""
    dq, du = q[1] - q[0], u[1] - u[0]
    a, b, c = du @ du, 2 * dq @ du, dq @ dq - (2 * R) ** 2
    t = (-b - math.sqrt(b * b - 4 * a * c)) / (2 * a)
    n = dq + t * du
    return n / np.linalg.norm(n), t


# the lab's three solvers: projected Gauss-Seidel and the accelerated gradient everywhere, the interior
# point on a subset (it costs more per step on two discs, and the physics checked is the same)
SOLVERS = pytest.mark.parametrize("solver", ["pgs", "apgd", "ipm"])


@pytest.mark.parametrize("e, kind, solver",
                         [(e, kind, "pgs") for e in (0.0, 0.5, 1.0) for kind in ("head-on", "oblique")]
                         + [(0.0, "head-on", "ipm"), (0.5, "oblique", "ipm"), (0.0, "head-on", "apgd"),
                            (0.5, "oblique", "apgd")])
def test_two_discs_follow_newtons_law(e, kind, solver):
    q = np.array([[-0.2, 0.0], [0.2, 0.0]]) if kind == "head-on" else np.array([[-0.2, -0.06], [0.2, 0.06]])
    u = np.array([[1.0, 0.0], [-1.0, 0.0]]) if kind == "head-on" else np.array([[1.0, 0.3], [-1.0, 0.1]])
    result = run(config(q.tolist(), u.tolist(), restitution=e, t_end=0.2, backend=solver))  # impact near t = 0.1
    assert result.summary["status"] == "completed"
    n, _ = impact(q, u)
    before, after = u[1] - u[0], result.velocities[-1][1] - result.velocities[-1][0]
    tangent = np.array([-n[1], n[0]])
    # Newton's law: the normal relative velocity is -e times the one before, the tangential one unchanged
    assert after @ n == pytest.approx(-e * (before @ n), rel=1e-3, abs=1e-3 * abs(before @ n))
    assert after @ tangent == pytest.approx(before @ tangent, abs=1e-3 * np.linalg.norm(before))
    assert np.abs(result.velocities[-1].sum(axis=0) - u.sum(axis=0)).max() < 1e-12  # momentum, round-off
    for positions in result.positions:
        assert np.linalg.norm(positions[1] - positions[0]) - 2 * R >= -1e-9 * R


@pytest.mark.parametrize("e, solver", [(0.0, "pgs"), (0.5, "pgs"), (1.0, "pgs"), (0.5, "ipm"), (0.5, "apgd")])
def test_a_disc_against_a_wall(e, solver):
    result = run(config([[-1.0, 0.3]], [[-2.0, 0.5]], restitution=e, tau=1e-3, backend=solver))
    v = result.velocities[-1][0]
    # normal: -e times (the wall is at x = -2); Gauss-Seidel solves a lone contact exactly, the interior
    # point to the accepted residual (its constraints are relaxed by half of it)
    assert v[0] == pytest.approx(2.0 * e, abs=1e-9 if solver == "pgs" else accepted(1e-9, 1e-3))
    assert v[1] == pytest.approx(0.5, abs=1e-12)  # tangential unchanged
    assert (result.positions[:, 0, 0] + 2.0 - R).min() >= -1e-9 * R


@SOLVERS
def test_a_struck_line_of_touching_discs_moves_as_one(solver):
    """e = 0: a disc hitting a line of five touching discs at rest; all six leave at 1/6."""
    line = [[0.2 * k, 0.0] for k in range(5)]
    tau, tolerance = 1e-3, 1e-12
    result = run(config([[-0.5, 0.0], *line], [[1.0, 0.0]] + [[0.0, 0.0]] * 5, t_end=0.4, tau=tau,
                        tolerance=tolerance, backend=solver))  # impact at t = 0.3
    v = result.velocities[-1]
    # a step is accepted when each of the 5 contacts' normal relative velocity is within ACCEPTED of its
    # constraint: the velocities are exact to 5 times that
    assert np.abs(v[:, 0] - 1 / 6).max() < 5 * accepted(tolerance, tau)
    assert np.abs(v[:, 1]).max() < 1e-12
    assert result.diagnostics["granular_min_gap"].min() >= -1e-9 * R


@SOLVERS
def test_a_jammed_square_lattice_stays_at_rest(solver):
    """Discs touching each other and the walls of [-1, 1]² (a 10 x 10 square lattice) with one of them
    pushed: nothing can move."""
    axis = -1 + R + 2 * R * np.arange(10)
    points = [[x, y] for x in axis for y in axis]
    velocities = [[0.0, 0.0]] * len(points)
    velocities[45] = [1.0, -0.5]
    tau, tolerance = 1e-3, 1e-9
    result = run(config(points, velocities, half=1.0, tau=tau, t_end=0.01, tolerance=tolerance, backend=solver))
    assert result.summary["status"] == "completed"
    # at rest to the accepted residual of the contacts around the pushed disc
    assert np.abs(result.velocities[-1]).max() < 4 * accepted(tolerance, tau)
    assert np.abs(result.positions[-1] - np.array(points)).max() < 4 * accepted(tolerance, tau) * 0.01
    assert result.diagnostics["granular_min_gap"].min() >= -1e-9 * R


@SOLVERS
def test_rods_collide_as_blocks_in_1d(solver):
    """Two trains of touching rods, e = 0: they stick and move at the momentum-conserving velocity."""
    left = [[-0.5 + 2 * R * k] for k in range(3)]
    right = [[0.3 + 2 * R * k] for k in range(2)]
    # the trains meet at t = 0.1 (gap 0.2 at closing speed 2)
    result = run(config(left + right, [[1.0]] * 3 + [[-1.0]] * 2, dim=1, tau=1e-3, t_end=0.2, backend=solver))
    assert np.abs(result.velocities[-1][:, 0] - (3 - 2) / 5).max() < 4 * accepted(1e-9, 1e-3)
    assert result.momentum[-1].sum() * 0.5 == pytest.approx(result.momentum[0].sum() * 0.5, abs=1e-12)


def test_restitution_one_keeps_the_kinetic_energy_of_a_binary_impact():
    result = run(config([[-0.2, 0.0], [0.2, 0.02]], [[1.0, 0.0], [-0.5, 0.0]], restitution=1.0, t_end=0.25))
    energy = result.diagnostics["granular_kinetic_energy"]
    assert energy[-1] == pytest.approx(energy[0], rel=1e-3)


def test_samples_groups_without_overlap_and_names_a_group_that_does_not_fit():
    base = {"model": "granular", "domain": {"lower": [-4.0, -4.0], "upper": [4.0, 4.0], "h": 0.4},
            "time": {"tau": 0.01, "t_end": 0.02}}
    groups = [{"shape": "box", "lower": [0.2, -1.0], "upper": [2.2, 1.0], "count": 60, "velocity": [-1.0, 0.0],
               "seed": 3},
              {"shape": "disc", "center": [-1.5, 0.0], "radius": 1.0, "count": 60, "seed": 4}]
    result = run({**base, "granular": {"groups": groups}})
    q = result.positions[0]
    assert q.shape == (120, 2)
    distance = np.linalg.norm(q[:, None] - q[None], axis=-1) + np.eye(120) * 10
    assert distance.min() >= 2 * R
    assert np.array_equal(run({**base, "granular": {"groups": groups}}).positions[0], q)  # reproducible
    resolved = load_config({**base, "granular": {"groups": groups}}).resolved
    assert load_config(resolved).resolved == resolved  # a study runs the resolved configuration again
    # the mass of the coarse-grained density is the grains' area
    assert result.diagnostics["mass"][0] == pytest.approx(120 * math.pi * R**2, rel=1e-12)
    too_many = [{**groups[0], "count": 200}]
    with pytest.raises(ConfigError, match=r"granular.groups\[0\]: 200 discs .* do not fit: at most \d+ do"):
        run({**base, "granular": {"groups": too_many}})
    with pytest.raises(ConfigError, match="makes its own initial state"):
        run({**base, "granular": {"groups": groups},
             "initial": [{"shape": "box", "lower": [0.0, 0.0], "upper": [1.0, 1.0], "density": 0.5}]})


def test_coarse_grained_fields_conserve_mass_and_momentum():
    grid = Grid(np.array([-1.0, -1.0]), np.array([1.0, 1.0]), 0.08)
    rng = np.random.default_rng(0)
    q = rng.uniform(-1 + R, 1 - R, size=(50, 2))
    u = rng.normal(size=(50, 2))
    density, momentum = coarse_grain(grid, q, u, R, 0.5)
    assert density.sum() * grid.cell_volume == pytest.approx(50 * math.pi * R**2 / 0.5, rel=1e-13)
    assert np.allclose(momentum.sum(axis=0) * grid.cell_volume, (math.pi * R**2 / 0.5) * u.sum(axis=0),
                       rtol=1e-12, atol=1e-14)


def random_packing(seed: int, count: int):
    """Discs dropped at random into [-1, 1]² (kept when they overlap nothing), velocities that converge."""
    rng = np.random.default_rng(seed)
    q = np.empty((0, 2))
    while len(q) < count:
        p = rng.uniform(-1 + R, 1 - R, size=2)
        if len(q) == 0 or np.linalg.norm(q - p, axis=1).min() >= 2 * R * (1 + 1e-9):
            q = np.vstack([q, p])
    u = -q * rng.uniform(2, 20) + rng.normal(scale=0.5, size=q.shape)
    return q, u


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 10_000), count=st.integers(10, 40))
@example(seed=3553, count=38)  # 210 contacts, the largest velocity gap seen (0.41 m/τ)
def test_projection_of_random_dense_packings_agrees_with_a_qp_backend(seed, count):
    """One step of a converging packing: no overlap after the move, the KKT conditions within the
    tolerance, pgs, apgd, ipm and clarabel agree on the velocities, and the kinetic energy does not increase."""
    q, u = random_packing(seed, count)
    tau, m = 0.01, 1e-6 * R
    lower, upper = np.array([-1.0, -1.0]), np.array([1.0, 1.0])
    contacts = find_contacts(q, R, lower, upper, 2 * tau * np.linalg.norm(u, axis=1).max() + m)
    c = contacts.rhs(u, tau, 0.0, m)
    tolerance = Tolerance((0.5 * contacts.targets(m) + MISS * R) / tau, 0.5 * m / tau)
    # the independent solver: clarabel on the primal QP, taken as it comes (its interior-point
    # answer is not held to our tolerance: its complementarity gap is its own)
    theirs = qp_backends.solve_qp(sp.identity(2 * count, format="csc"), -u.ravel(), -contacts.matrix(count),
                                  -c, backends="clarabel")
    v2, lam2 = theirs.x.reshape(count, 2), np.maximum(theirs.z, 0.0)
    w2 = contacts.apply(v2) - c
    for solver in ("pgs", "apgd", "ipm"):
        ours = project(contacts, c, u, np.zeros(contacts.size), [solver], tolerance, 10**6, max_gradient_steps=10**6)
        assert ours.backend == solver
        assert kkt_residual(contacts, c, u, ours.lam, ours.v, tolerance) <= 1
        moved = q + tau * ours.v
        distance = np.linalg.norm(moved[:, None] - moved[None], axis=-1) + np.eye(count) * 10
        assert distance.min() - 2 * R >= -1e-9 * R
        assert np.minimum(moved - lower, upper - moved).min() - R >= -1e-9 * R
        # v1 - v2 = Gᵀ(λ1 - λ2), so |v1 - v2|² = (λ1 - λ2)·(w1 - w2) ≤ λ1·w1 + λ2·w2 + λ1·(w2)₋ + λ2·(w1)₋
        w1 = contacts.apply(ours.v) - c
        bound = ours.lam @ w1 + lam2 @ w2 + ours.lam @ np.maximum(-w2, 0) + lam2 @ np.maximum(-w1, 0)
        assert np.sum((ours.v - v2) ** 2) <= bound + 1e-12 * np.sum(u**2)
        # and they agree to the accuracy the tolerance promises: every velocity to m/τ
        assert np.linalg.norm(ours.v - v2, axis=1).max() <= m / tau
        assert np.sum(ours.v**2) <= np.sum(u**2) * (1 + 1e-12)


def test_an_answer_outside_the_tolerance_is_refused_and_the_chain_goes_on(monkeypatch):
    """A solver that says it converged but returns NaN velocities (as apgd's first version did from a
    zero step length) is refused by project() on the KKT residual, and the next solver is tried."""
    from schemelab_plugins.models.granular import _contact_solver

    q, u = random_packing(3553, 38)
    tau, m = 0.01, 1e-6 * R
    contacts = find_contacts(q, R, np.array([-1.0, -1.0]), np.array([1.0, 1.0]),
                             2 * tau * np.linalg.norm(u, axis=1).max() + m)
    c = contacts.rhs(u, tau, 0.0, m)
    tolerance = Tolerance((0.5 * contacts.targets(m) + MISS * R) / tau, 0.5 * m / tau)
    monkeypatch.setattr(_contact_solver, "solve_apgd",
                        lambda *args: (np.full_like(u, np.nan), np.zeros(contacts.size), 1, "converged"))
    assert project(contacts, c, u, np.zeros(contacts.size), ["apgd", "ipm"], tolerance, 10).backend == "ipm"
    with pytest.raises(SolverError, match="apgd: converged but scaled residual inf > 1"):
        project(contacts, c, u, np.zeros(contacts.size), ["apgd"], tolerance, 10)


def test_grains_plot_colours_the_discs_by_group(tmp_path):
    """schemelab plot --grains-colour group: the discs of group 0 and group 1 in tab10's first two colours."""
    from PIL import Image

    from schemelab.plot import plot_run

    groups = [{"shape": "box", "lower": [0.2, -0.8], "upper": [1.6, 0.8], "count": 30, "velocity": [-1.0, 0.0],
               "seed": 3},
              {"shape": "disc", "center": [-1.0, 0.0], "radius": 0.7, "count": 30, "seed": 4}]
    run({"model": "granular", "domain": {"lower": [-2.0, -1.0], "upper": [2.0, 1.0], "h": 0.2},
         "time": {"tau": 0.01, "t_end": 0.1, "output_every": 0.1}, "granular": {"groups": groups}},
        tmp_path / "run", progress=False)
    plot_run(tmp_path / "run", gif=False, colour="group")
    with Image.open(tmp_path / "run" / "grains.png") as image:
        rgb = np.asarray(image.convert("RGB"), dtype=int).reshape(-1, 3)
    for colour in ((31, 119, 180), (255, 127, 14)):  # tab10: blue, orange
        assert np.sum(np.all(np.abs(rgb - colour) <= 2, axis=1)) > 500


def jammed_packing(n=300):
    """A jittered lattice at area fraction 0.8 compressed from all sides (u = -2q): Gauss-Seidel's hard
    case, the impulses must cross the whole packing within each step."""
    from schemelab_plugins.models.granular.grain_groups import place_group

    half = 0.5 * math.sqrt(n * math.pi * R**2 / 0.8)
    q, _ = place_group({"shape": "box", "lower": [-half, -half], "upper": [half, half], "count": n,
                        "velocity": [0.0, 0.0], "seed": 0}, R, np.empty((0, 2)), "jam")
    return q, -2.0 * q, half + 2 * R


@pytest.mark.parametrize("retry_every", [4, 1000])
def test_a_jam_that_gauss_seidel_cannot_cross_falls_back_to_the_accelerated_gradient(retry_every):
    """pgs alone stops at its sweep limit; the default chain hands those steps to apgd, starts the next
    ones from it and tries pgs first again every retry_every steps."""
    q, u, wall = jammed_packing()
    grains = [{"shape": "points", "positions": q.tolist(), "velocities": u.tolist()}]
    settings = {"radius": R, "retry_every": retry_every, "groups": grains}
    base = {"model": "granular", "domain": {"lower": [-wall, -wall], "upper": [wall, wall], "h": wall / 4},
            "time": {"tau": 0.003, "t_end": 0.036, "output_every": 0.036}}
    with pytest.raises(StepError, match="pgs: not converged"):
        run({**base, "granular": {**settings, "backend": "pgs"}})
    result = run({**base, "granular": settings})
    assert result.summary["status"] == "completed"
    solver = np.asarray(result.diagnostics["granular_solver"][1:], dtype=int)
    assert set(solver) <= {0, 1} and 1 in solver
    first = int(np.argmax(solver == 1))
    if retry_every >= solver.size:  # never retried: every later step starts from apgd
        assert (solver[first:] == 1).all()
    else:
        assert (solver[first:] == 0).any()
    assert result.diagnostics["granular_min_gap"].min() >= -1e-9 * R


def test_apgd_past_its_iteration_limit_gives_way_to_the_interior_point():
    """With max_gradient_steps = 20 the jam's steps go on to ipm (index 2 of the default chain), and every
    step still passes the model's verification."""
    q, u, wall = jammed_packing()
    grains = [{"shape": "points", "positions": q.tolist(), "velocities": u.tolist()}]
    result = run({"model": "granular", "domain": {"lower": [-wall, -wall], "upper": [wall, wall], "h": wall / 4},
                  "time": {"tau": 0.003, "t_end": 0.018, "output_every": 0.018},
                  "granular": {"radius": R, "max_gradient_steps": 20, "groups": grains}})
    solver = np.asarray(result.diagnostics["granular_solver"][1:], dtype=int)
    assert 2 in solver
    assert result.diagnostics["granular_min_gap"].min() >= -1e-9 * R


def jammed_lattice(side: int):
    """A triangular lattice of discs of radius R touching each other and the walls (gaps 1e-6 R),
    compressed from all sides (u = -2 q): every contact is active at once and the packing is
    hyperstatic, the hard case of Gauss–Seidel (a rigid impulse must cross the whole cluster)."""
    spacing = 2 * R * (1 + 1e-6)
    rows = [(x + (j % 2) * spacing / 2, j * spacing * math.sqrt(3) / 2) for j in range(side)
            for x in spacing * np.arange(side)]
    q = np.array(rows) - np.mean(rows, axis=0)
    half = np.abs(q).max(axis=0) + R * (1 + 1e-6)
    return q, -2.0 * q, -half, half


def test_the_kkt_certificate_has_four_residuals_and_the_solvers_pass_it_on_a_jammed_lattice():
    """Issue 28's certificate of a contact step, measured on what a method returns: primal (gaps),
    dual (λ ≥ 0), complementarity and stationarity (|v - u - Gᵀλ| ≤ m/τ per grain). apgd, ipm and a qpsolvers
    back-end pass it on a jammed lattice compressed from all sides; the primal and complementarity
    parts are the kernel's that the solvers stop on; breaking stationarity or the sign of one impulse
    by more than the tolerance fails it."""
    from schemelab_plugins.models.granular._pgs_kernels import scaled_residual

    q, u, lower, upper = jammed_lattice(12)
    tau, m = 0.01, 1e-6 * R
    contacts = find_contacts(q, R, lower, upper, 2 * tau * np.linalg.norm(u, axis=1).max() + m)
    c = contacts.rhs(u, tau, 0.0, m)
    tolerance = Tolerance((0.5 * contacts.targets(m) + MISS * R) / tau, 0.5 * m / tau)
    assert contacts.size > 2 * len(q)  # hyperstatic: more contacts than degrees of freedom
    active = contacts.apply(u) - c < 0
    assert active.mean() > 0.9  # u violates nearly every contact
    for chain in (["apgd"], ["ipm"], ["clarabel"]):
        solution = project(contacts, c, u, np.zeros(contacts.size), chain, tolerance, 10, max_gradient_steps=10**5)
        residuals = kkt_residuals(contacts, c, u, solution.lam, solution.v, tolerance)
        assert set(residuals) == {"primal", "dual", "complementarity", "stationarity"}
        assert max(residuals.values()) <= 1, (chain, residuals)
        kernel = scaled_residual(contacts.a, contacts.b, np.ascontiguousarray(contacts.normal), c, solution.lam,
                                 np.ascontiguousarray(solution.v), tolerance.allowed, tolerance.slack)
        assert kernel == pytest.approx(max(residuals["primal"], residuals["complementarity"]), rel=1e-9, abs=1e-12)
        pushed = solution.v.copy()
        pushed[0] += [3 * m / tau, 0.0]
        assert kkt_residuals(contacts, c, u, solution.lam, pushed, tolerance)["stationarity"] > 1
        flipped = solution.lam.copy()
        flipped[np.argmax(flipped)] = -2 * tolerance.slack
        assert kkt_residuals(contacts, c, u, flipped, solution.v, tolerance)["dual"] > 1
    # the jam: Gauss–Seidel does not get there in a few sweeps, and says so rather than passing
    stuck = project(contacts, c, u, np.zeros(contacts.size), ["pgs", "ipm"], tolerance, 20)
    assert stuck.backend == "ipm"
    assert kkt_residual(contacts, c, u, stuck.lam, stuck.v, tolerance) <= 1
