"""model: jko-transport, Remark 4: the modified cost is the upwind scheme, the straight cost locks."""

import numpy as np
import pytest

import schemelab


def jko(cost, tau, dim=1, neighbourhood=8, congestion=False, density=0.8, t_end=0.3):
    return {
        "model": "jko-transport",
        "domain": {"lower": [0.0] * dim, "upper": [2.0 if dim == 1 else 1.0] * dim, "h": 0.02 if dim == 1 else 0.05},
        "time": {"tau": tau, "t_end": t_end},
        "initial": [{"shape": "box", "lower": [0.1] * dim, "upper": [0.3] * dim, "density": density}],
        "jko": {"velocity": [1.0] + [0.5] * (dim - 1), "cost": cost, "neighbourhood": neighbourhood,
                "congestion": congestion},
    }


@pytest.mark.parametrize("cfl", [0.1, 0.3, 0.75])
def test_modified_cost_is_the_upwind_scheme_in_1d(cfl):
    """At cfl = 1 the unconstrained optimum lies exactly on the bound 'stay ≥ 0', a degenerate QP that
    interior-point back-ends leave at 1e-5 from it (measured); not tested."""
    h, U = 0.02, 1.0
    result = schemelab.run(jko("modified", tau=cfl * h / U))
    rho = result.density[0].copy()
    for _ in range(result.summary["steps"]):  # upwind, written independently
        rho = rho - cfl * (rho - np.concatenate([[0.0], rho[:-1]]))
    # agreement to the QP back-end's accuracy: measured 8e-12, 2e-11, 1.6e-11
    np.testing.assert_allclose(result.density[-1], rho, rtol=0, atol=1e-9)


@pytest.mark.parametrize("cfl", [0.05, 0.3, 0.45])
def test_straight_cost_locks_below_half_a_cell(cfl):
    result = schemelab.run(jko("straight", tau=cfl * 0.02))
    assert np.array_equal(result.density[-1], result.density[0])
    assert result.diagnostics["jko_moved_mass"].max() == 0.0


@pytest.mark.parametrize("cfl", [0.55, 0.9])
def test_straight_cost_jumps_whole_cells_above_half_a_cell(cfl):
    h, tau = 0.02, cfl * 0.02
    result = schemelab.run(jko("straight", tau=tau))
    x = result.grid.axes[0]
    centre = (result.density * x).sum(axis=1) / result.density.sum(axis=1)
    assert (centre[-1] - centre[0]) / result.times[-1] == pytest.approx(h / tau, rel=1e-9)  # not U = 1


@pytest.mark.parametrize("cost", ["straight", "modified"])
@pytest.mark.parametrize("neighbourhood", [4, 8])
def test_jko_2d_runs_and_keeps_mass(cost, neighbourhood):
    result = schemelab.run(jko(cost, tau=0.02, dim=2, neighbourhood=neighbourhood, t_end=0.1))
    d = result.diagnostics
    assert np.abs(d["mass"] - d["mass"][0]).max() <= 1e-13
    # the back-end's flux keeps every cell's outflow within its mass to the back-end's tolerance (1e-10),
    # before the model rescales it (the model raises on a density below -1e-9 and clips
    # round-off)
    assert d["jko_stay_violation"].max() <= 1e-8
    assert (d["jko_moved_mass"][1:].min() > 0) == (cost == "modified")  # the straight cost locks (Remark 4)


def test_jko_with_congestion_keeps_rho_below_one():
    result = schemelab.run(jko("modified", tau=0.006, congestion=True, density=1.0))
    assert result.diagnostics["max_density"].max() <= 1 + 1e-9
    assert result.diagnostics["jko_moved_mass"].max() > 0


def test_jko_options_are_checked():
    from schemelab.errors import ConfigError

    config = jko("curved", tau=0.01)
    config["jko"]["velocity"] = [1.0, 2.0]
    with pytest.raises(ConfigError) as info:
        schemelab.load_config(config)
    assert {p for p, _ in info.value.problems} >= {"jko.cost"}


@pytest.mark.parametrize("velocity", [[1.0, 0.0], [0.6, 0.8]])
def test_modified_cost_in_2d_moves_at_u_with_4_neighbours_and_faster_with_8(velocity):
    """Without congestion each source solves its own QP: the flux to neighbour k is τρ(U·k)₊/(h|k|²), so
    the centre of mass moves at Σ_k (U·k)₊ k/|k|²: exactly U over the 4 edge neighbours, but
    (2, 0) for U = (1, 0) over the 8 (each diagonal adds (½, ±½)): the paper's neighbourhood with
    the cost (13) is not a consistent transport scheme in 2D."""
    U = np.array(velocity)
    expected = {4: U, 8: sum(max(U @ k, 0.0) * k / (k @ k) for k in
                             np.array([[1, 0], [-1, 0], [0, 1], [0, -1], [1, 1], [1, -1], [-1, 1], [-1, -1]]))}
    for neighbourhood in (4, 8):
        config = jko("modified", tau=0.005, dim=2, neighbourhood=neighbourhood, t_end=0.1)
        config["jko"]["velocity"] = velocity
        config["domain"].update(lower=[-1.0, -1.0], upper=[1.0, 1.0])  # far walls: no flux is blocked
        config["initial"][0].update(lower=[-0.2, -0.2], upper=[0.0, 0.0])
        result = schemelab.run(config)
        centres = result.grid.flat_centres
        com = [d.reshape(-1) @ centres / d.sum() for d in (result.density[0], result.density[-1])]
        speed = (com[1] - com[0]) / result.times[-1]
        np.testing.assert_allclose(speed, expected[neighbourhood], atol=1e-6)
