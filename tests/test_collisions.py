"""Block collisions against exact solutions (Proposition 3, momentum conservation) and the paper's Example 2.

Numbers measured when these tests were written (h = 0.01, c = 0.1, default variants) are quoted next
to each bound; the notes of the core issue discuss them.
"""

import numpy as np
import pytest

import schemelab
from tests.conftest import blocks_1d

H = 0.01


def exact_blocks(x, intervals):
    return sum(((x > lo - 1e-12) & (x < hi + 1e-12)).astype(float) for lo, hi in intervals)


def run_symmetric(h=H, restitution=0.0, **scheme):
    """Two identical saturated blocks, v = ±1, τ|v|/h = 1; they touch at t0 = 0.1 at x = 0."""
    config = blocks_1d([(-0.5, -0.1, 1.0, 1.0), (0.1, 0.5, 1.0, -1.0)], h=h, tau=h, t_end=0.4,
                       output_every=h, scheme=scheme)
    return schemelab.run({**config, "restitution": restitution})


def l1_to_merged(result):
    x = result.grid.axes[0]
    return np.abs(result.density - exact_blocks(x, [(-0.4, 0.4)])).sum(axis=1) * result.grid.h


def test_symmetric_collision_before_contact_is_an_exact_translation():
    result = run_symmetric()
    x = result.grid.axes[0]
    for t, rho, E in zip(result.times, result.density, result.momentum[..., 0]):
        if t > 0.1 + 1e-12:
            break
        expected = exact_blocks(x, [(-0.5 + t, -0.1 + t), (0.1 - t, 0.5 - t)])
        assert np.array_equal(rho, expected), t
        assert np.array_equal(E, exact_blocks(x, [(-0.5 + t, -0.1 + t)]) - exact_blocks(x, [(0.1 - t, 0.5 - t)]))


def test_symmetric_collision_after_contact_approaches_one_block_at_rest():
    result = run_symmetric()
    d = result.diagnostics
    assert np.abs(d["mass"] - d["mass"][0]).max() <= 1e-14
    assert np.abs(d["momentum_x"]).max() <= 1e-12  # zero by symmetry
    assert d["max_density"].max() <= 1 + 1e-9
    # One step after contact the density is exactly the merged block (measured L1 = 6e-13) ...
    assert l1_to_merged(result)[np.isclose(result.times, 0.11)][0] <= 1e-9
    # ... but the contact cells keep ±0.5 from Step 1's pooled zone, which the next projections turn
    # into a slow recession of the two halves at ±0.012 (effective restitution ~0.012): measured
    # L1 = 0.0018 at t = 0.15, 0.0092 at 0.3, 0.0142 (1.4 h) at 0.4; kinetic energy 1.5e-4 (3.7e-4
    # of the initial 0.4).
    assert l1_to_merged(result)[result.times >= 0.11].max() <= 2 * H
    assert d["kinetic_energy"][d["t"] >= 0.15].max() <= 1e-3 * d["kinetic_energy"][0]


def test_symmetric_collision_error_is_first_order_in_h():
    errors = [l1_to_merged(run_symmetric(h=h))[-1] for h in (0.01, 0.0025)]
    # Measured L1 at t = 0.4: 0.01421 and 0.003565, ratio 3.99 for h divided by 4.
    assert errors[1] <= 0.0025 * 2
    assert errors[0] / errors[1] >= 3.0


def test_straight_cost_resolves_the_integer_collision_exactly():
    # The LP of Remark 4 sends the overlap to the two ends in whole cells: measured L1 = 4e-12, the
    # LP's feasibility tolerance (1e-10, in units of the excess).
    result = run_symmetric(congestion_projection={"plugin": "neighbour-lp"})
    assert l1_to_merged(result)[result.times >= 0.12].max() <= 1e-10


def unequal_blocks(tau, **scheme):
    """A (length 0.4, v = 1) meets B (length 0.2, v = -1): the merged block moves at 0.2 / 0.6 = 1/3."""
    config = blocks_1d([(-0.6, -0.2, 1.0, 1.0), (0.1, 0.3, 1.0, -1.0)], tau=tau, t_end=0.6, output_every=tau,
                       scheme={"transport": {"outflow": "remove"}, **scheme})
    return schemelab.run(config)


def test_momentum_change_is_the_projection_centre_of_mass_shift():
    """Steps 1, 2 conserve momentum; Steps 3-4 change it by mass × (centre-of-mass shift of ζ) / τ."""
    for tau in (0.01, 0.005):
        result = unequal_blocks(tau)
        d = result.diagnostics
        jumps = np.abs(np.diff(d["momentum_x"]))
        predicted = d["mass"][1:] * d["projection_com_shift"][1:] / tau
        removed = d["transport_mass_removed"][1:] > 0
        np.testing.assert_allclose(jumps[~removed], predicted[~removed], atol=1e-9)


@pytest.mark.parametrize("tau", [
    pytest.param(0.01, marks=pytest.mark.xfail(strict=True, reason=(
        "known defect of the neighbour projection (issue 14): at τ|v|/h = 1 the plan moves both blocks back a "
        "whole cell, the centre of mass shifts by h/3 and all the momentum is lost (measured P_end/P_0 = 4e-4)"))),
    0.005,
])
def test_unequal_blocks_keep_their_momentum(tau):
    """The exact sticky collision conserves momentum: P_end/P_0 = 1 and the merged block moves at 1/3.

    τ|v|/h = 1/2: every displacement fits in one cell; the merged block moves at 0.3396 (measured
    P_end/P_0 = 1.019): the momentum error is mass × the plan's centre-of-mass shift / τ on the few
    collision steps (see the test above). The 3 % bound is the paper's projection's known error at this
    resolution with margin; a projection that keeps the centre of mass (issue 14) must meet 1e-10."""
    result = unequal_blocks(tau)
    d = result.diagnostics
    assert d["momentum_x"][-1] / d["momentum_x"][0] == pytest.approx(1.0, abs=0.03)
    x = result.grid.axes[0]
    centre = (result.density * x).sum(axis=1) / result.density.sum(axis=1)
    late = result.times >= 0.3
    speed = np.polyfit(result.times[late], centre[late], 1)[0]
    assert speed == pytest.approx(1 / 3, abs=0.03 / 3)


def test_two_squares_head_on_2d():
    config = {
        "domain": {"lower": [-2.0, -2.0], "upper": [2.0, 2.0], "h": 0.05},
        "time": {"tau": 0.025, "t_end": 0.6, "output_every": 0.1},
        "scheme": {"transport": {"outflow": "remove"}},
        "initial": [{"shape": "box", "lower": [-0.55, -0.25], "upper": [-0.05, 0.25], "density": 1.0,
                     "velocity": [1.0, 0.0]},
                    {"shape": "box", "lower": [0.05, -0.25], "upper": [0.55, 0.25], "density": 1.0,
                     "velocity": [-1.0, 0.0]}],
    }
    result = schemelab.run(config)
    d = result.diagnostics
    rho = result.density[-1]
    u = result.momentum[-1]
    assert np.abs(rho - rho[::-1, :]).max() <= 1e-10 and np.abs(rho - rho[:, ::-1]).max() <= 1e-10
    assert np.abs(u[..., 0] + u[::-1, :, 0]).max() <= 1e-10  # x-momentum antisymmetric in x
    assert np.abs(d["momentum_x"]).max() <= 1e-12 and np.abs(d["momentum_y"]).max() <= 1e-12
    removed = np.cumsum(d["transport_mass_removed"])
    assert np.abs(d["mass"] + removed - d["mass"][0]).max() <= 1e-13 * d["mass"][0]
    # Dust: mass pushed into nearly empty cells gets the kick h/τ = 2 (twice the flow speed) and some
    # reaches the walls at ±2 by t = 0.5; measured removed fraction 3.2e-3.
    assert removed[-1] <= 5e-3 * d["mass"][0]
    assert d["max_density"].max() <= 1 + 1e-9
    # merged: one connected saturated cluster across x = 0
    centre_row = rho[:, rho.shape[1] // 2]
    assert centre_row[rho.shape[0] // 2 - 1 : rho.shape[0] // 2 + 1].min() >= 1 - 1e-9
    # The head-on x-motion is mostly stopped: x-momentum of the left half 0.031 at t = 0.6, 12% of its
    # initial 0.25 (the 2D collision is not a 1D one: mass squirts out sideways, as the Poisson
    # problem of Figure 1 predicts, and the remaining x-momentum is in that spreading fringe).
    half = rho.shape[0] // 2
    assert 0 <= u[:half, :, 0].sum() * 0.05**2 <= 0.2 * 0.25


def test_two_squares_lose_the_momentum_of_the_2d_impact_law():
    """At impact the model's law u⁺ = u⁻ − ∇p, −Δp = 2δ_Γ on the two squares at contact (p = 0 on their
    boundary), takes from each square only ∫_Γ p / (|A| w/2) = (8/π³) Σ_{n odd} tanh(nπ)/n³ = 0.2704
    of its momentum (the sine series of the Figure 1 Poisson test, L = 2H); the rest goes into the
    sideways flow over the following steps. The scheme, one step after the contact (t = 0.105, h = 0.02):
    the left square's centre of mass moves at 0.720 (0.690 at h = 0.04), the law 0.7296. Tolerance
    0.03: Step 1 has already slowed the last cells before the contact (0.922 at t = 0.1)."""
    n = np.arange(1, 20001, 2)
    law = 1 - 8 / np.pi**3 * np.sum(np.tanh(n * np.pi) / n**3)
    config = {"domain": {"lower": [-1.6, -1.2], "upper": [1.6, 1.2], "h": 0.02},
              "time": {"tau": 0.005, "t_end": 0.105, "output_every": 0.105},
              "scheme": {"transport": {"outflow": "remove"}},
              "initial": [{"shape": "box", "lower": [-0.6, -0.25], "upper": [-0.1, 0.25], "density": 1.0,
                           "velocity": [1.0, 0.0]},
                          {"shape": "box", "lower": [0.1, -0.25], "upper": [0.6, 0.25], "density": 1.0,
                           "velocity": [-1.0, 0.0]}]}
    result = schemelab.run(config)
    left = result.grid.flat_centres[:, 0].reshape(result.grid.shape) < 0
    rho, ux = result.density[-1], result.momentum[-1][..., 0]
    assert law == pytest.approx(0.7296, abs=1e-4)
    assert (ux * left).sum() / (rho * left).sum() == pytest.approx(law, abs=0.03)


def test_paper_example2_coarse_completes():
    result = schemelab.run("studies/paper-example2-coarse.yaml", overrides=["time.t_end=0.9"])
    d = result.diagnostics
    assert result.summary["status"] == "completed"
    assert d["max_density"].max() <= 1 + 1e-9
    assert (d["congestion_projection_region_cells"] > 0).any()
    assert np.abs(d["momentum_x"]).max() <= 1e-9 * d["mass"][0] * 10  # ±10 velocities cancel
    assert d["mass_drift"].max() <= 1e-8  # only dust below 1e-12 of the mass may be removed


def test_two_cubes_collide_in_3d():
    """Four steps: the cubes overlap from the third (t = 0.1875) on. Later Step 1's pairs (auto) grow
    from 12 000 to 80 000 as the merged cubes spread: to t = 0.5 the run took 15 s, piqp 5.9 s on
    each of the last two QPs (Clarabel 8.8 s in all; a performance issue of its own)."""
    config = {
        "domain": {"lower": [-1.0, -1.0, -1.0], "upper": [1.0, 1.0, 1.0], "h": 0.125},
        "time": {"tau": 0.0625, "t_end": 0.25, "output_every": 0.125},
        "scheme": {"transport": {"outflow": "remove"}},
        "initial": [{"shape": "box", "lower": [-0.625, -0.25, -0.25], "upper": [-0.125, 0.25, 0.25],
                     "density": 1.0, "velocity": [1.0, 0.0, 0.0]},
                    {"shape": "box", "lower": [0.125, -0.25, -0.25], "upper": [0.625, 0.25, 0.25],
                     "density": 1.0, "velocity": [-1.0, 0.0, 0.0]}],
    }
    result = schemelab.run(config)
    d = result.diagnostics
    assert (d["congestion_projection_region_cells"] > 0).any()  # the cubes did collide
    assert d["max_density"].max() <= 1 + 1e-9
    removed = np.cumsum(d["transport_mass_removed"])
    assert np.abs(d["mass"] + removed - d["mass"][0]).max() <= 1e-13
    for axis in "xyz":
        assert np.abs(d[f"momentum_{axis}"]).max() <= 1e-12
    rho = result.density[-1]
    assert np.abs(rho - rho[::-1]).max() <= 1e-10 and np.abs(rho - rho[:, ::-1]).max() <= 1e-10


@pytest.mark.parametrize("restitution", [0.5, 1.0])
def test_restitution_keeps_symmetry_and_the_constraint(restitution):
    result = run_symmetric(restitution=restitution, reconstruction={"plugin": "momentum"},
                           transport={"outflow": "remove"})
    d = result.diagnostics
    assert np.abs(d["momentum_x"]).max() <= 1e-12
    assert d["max_density"].max() <= 1 + 1e-9
    # e ≤ 1 never creates energy (the release is capped at the energy before the collision)
    assert d["kinetic_energy"].max() <= d["kinetic_energy"][0] * (1 + 1e-12)
    rho = result.density[-1]
    # symmetric to the back-ends' accuracy (measured 3e-8 where the fallback chain was used)
    assert np.abs(rho - rho[::-1]).max() <= 1e-6


@pytest.mark.parametrize("tau", [0.0025, 0.005])
def test_collision_pressure_is_the_hat_of_figure_1(tau):
    """π (r = Id + ∇π) summed over the collision steps: at the contact it is τ times the momentum
    ρLv = 0.4 each block brings (the velocity jump is -∇π/τ), and it vanishes at the block ends.
    Measured ratio to τ·0.4: 0.964 (τ = 0.0025), 0.965 (τ = 0.005)."""
    config = blocks_1d([(-0.5, -0.1, 1.0, 1.0), (0.1, 0.5, 1.0, -1.0)], tau=tau, t_end=0.3, output_every=tau)
    result = schemelab.run(config)
    x = result.grid.axes[0]
    impulse = result.pressure.sum(axis=0)
    contact = np.abs(x) < H
    assert impulse[contact].max() == pytest.approx(tau * 0.4, rel=0.1)
    assert impulse[np.abs(x) > 0.4 + H].max() == 0.0
    left = (x > -0.35) & (x < -0.05)  # linear rise of the hat on the left block
    slope = np.polyfit(x[left], impulse[left], 1)[0]
    assert slope == pytest.approx(tau, rel=0.15)


def test_blocks_of_different_lengths_and_speeds_merge_at_the_momentum_velocity():
    """A (0.4, v = 2) meets B (0.2, v = -1): (m1 v1 + m2 v2)/(m1 + m2) = 1. τ = 0.005 (shifts of 1 and
    1/2 cell). Measured: P_end/P_0 = 0.984 and the merged block's centre moves at 0.984."""
    config = blocks_1d([(-0.6, -0.2, 1.0, 2.0), (0.1, 0.3, 1.0, -1.0)], tau=0.005, t_end=0.6, output_every=0.005,
                       scheme={"transport": {"outflow": "remove"}})
    result = schemelab.run(config)
    d = result.diagnostics
    assert d["momentum_x"][0] == pytest.approx(0.6, rel=1e-12)
    assert d["momentum_x"][-1] / d["momentum_x"][0] == pytest.approx(1.0, abs=0.03)
    x = result.grid.axes[0]
    centre = (result.density * x).sum(axis=1) / result.density.sum(axis=1)
    late = result.times >= 0.3
    assert np.polyfit(result.times[late], centre[late], 1)[0] == pytest.approx(1.0, abs=0.03)
    assert d["transport_mass_removed"].sum() <= 1e-12
