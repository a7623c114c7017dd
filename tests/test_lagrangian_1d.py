"""lagrangian-1d: sticky blocks exactly (Proposition 3), momentum and centre of mass at every step."""

import numpy as np
import pytest
import xarray as xr

import schemelab
from schemelab.errors import ConfigError
from schemelab.exact import sticky_blocks, sticky_blocks_fields

TWO = [(-0.5, -0.1, 1.0), (0.1, 0.3, -1.0)]  # unequal lengths; V = 1/3 after t = 0.1
THREE = [(-0.7, -0.35, 1.3), (-0.2, 0.05, 0.2), (0.2, 0.3, -1.6)]  # unequal lengths and speeds, two collisions


def config(blocks, elements=2000, h=0.01, tau=0.01, t_end=0.6):
    return {"model": "lagrangian-1d", "lagrangian": {"elements": elements},
            "domain": {"lower": [-1.0], "upper": [1.0], "h": h},
            "time": {"tau": tau, "t_end": t_end, "output_every": tau},
            "initial": [{"shape": "box", "lower": [a], "upper": [b], "density": 1.0, "velocity": [v]}
                        for a, b, v in blocks]}


@pytest.mark.parametrize("blocks", [TWO, THREE], ids=["two", "three"])
@pytest.mark.parametrize("elements", [2000, 100_000])
def test_sticky_blocks_exact_outside_the_collision_windows(blocks, elements):
    tau = 0.01
    result = schemelab.run(config(blocks, elements, tau=tau))
    collisions = sticky_blocks(blocks, 1.0)[1]
    assert len(collisions) == len(blocks) - 1
    mass = sum(b - a for a, b, _ in blocks)
    momentum = sum((b - a) * v for a, b, v in blocks)
    centre = sum((b * b - a * a) / 2 for a, b, _ in blocks) / mass
    for k, t in enumerate(result.times):
        if any(abs(t - tc) <= 3 * tau for tc in collisions):
            continue  # Proposition 3: at most 3 steps per collision
        density, mom = sticky_blocks_fields(result.grid, blocks, t)
        # round-off: PAVA's running pool means lose ~1e-16 per element and step; it adds up over N
        assert np.abs(result.density[k] - density).sum() * 0.01 < 1e-14 * elements
        assert np.abs(result.momentum[k, :, 0] - mom[:, 0]).sum() * 0.01 < 1e-14 * elements
    d = result.diagnostics
    np.testing.assert_allclose(d["momentum_x"], momentum, rtol=0, atol=1e-14 * elements)
    np.testing.assert_allclose(d["lagrangian_com"][1:], centre + momentum / mass * d["t"][1:], rtol=0,
                               atol=1e-14 * elements)
    assert d["max_density"].max() <= 1 + 1e-12


def test_compressible_patches_keep_momentum_and_stay_below_one():
    """Blocks at density 0.5 and 0.8 collide: compression up to 1, then a cluster; momentum exact."""
    cfg = config(TWO)
    cfg["initial"][0]["density"] = 0.5
    cfg["initial"][1]["density"] = 0.8
    result = schemelab.run(cfg)
    d = result.diagnostics
    np.testing.assert_allclose(d["momentum_x"], d["momentum_x"][0], rtol=0, atol=1e-14 * 2000)
    assert d["max_density"].max() <= 1 + 1e-12
    assert d["max_density"].max() > 0.99  # it does compress to saturation
    assert d["kinetic_energy"][-1] < d["kinetic_energy"][0]


def test_resume_continues_the_elements_bit_for_bit(tmp_path):
    cfg = config(THREE, t_end=0.4)
    schemelab.run(cfg, tmp_path / "whole")
    half = dict(cfg, time={**cfg["time"], "t_end": 0.2})
    schemelab.run(half, tmp_path / "split")
    schemelab.run(cfg, tmp_path / "split", resume=True)
    with xr.open_dataset(tmp_path / "whole" / "fields.nc") as a, xr.open_dataset(tmp_path / "split" / "fields.nc") as b:
        np.testing.assert_array_equal(a["density"].values, b["density"].values)
        np.testing.assert_array_equal(a["momentum"].values, b["momentum"].values)


def test_bad_lagrangian_configurations_name_the_key():
    cfg = config(TWO)
    cfg["initial"][1]["lower"] = [-0.2]
    with pytest.raises(ConfigError, match=r"initial\[1\].*overlaps initial\[0\]"):
        schemelab.run(cfg)
    cfg = config(TWO)
    cfg["lagrangian"]["c"] = 1.5
    with pytest.raises(ConfigError, match="lagrangian.c"):
        schemelab.run(cfg)
    cfg = config(TWO)
    cfg["domain"] = {"lower": [-1.0, -1.0], "upper": [1.0, 1.0], "h": 0.1}
    cfg["initial"] = [{"shape": "box", "lower": [0, 0], "upper": [0.5, 0.5], "density": 1.0}]
    with pytest.raises(ConfigError, match="1D domain"):
        schemelab.run(cfg)


# --- restitution: Newton's law on the colliding cluster -----------------------------------------------------

ISSUE_BLOCKS = [(-0.6, -0.1, 1.0), (0.1, 0.3, -1.0)]  # the issue's unequal blocks: V = 3/7


def final_elements(blocks, restitution, tmp_path, t_end=0.3):
    cfg = config(blocks, elements=10_000, tau=0.0025, t_end=t_end)
    cfg["domain"] = {"lower": [-2.0], "upper": [2.0], "h": 0.01}
    cfg["time"]["output_every"] = 0.05
    cfg["restitution"] = restitution
    result = schemelab.run(cfg, tmp_path / f"e{restitution}")
    with np.load(tmp_path / f"e{restitution}" / "checkpoint.npz") as data:
        return result, data["model_mass"], data["model_v"]


@pytest.mark.parametrize("restitution", [0.0, 0.25, 0.5, 0.75, 1.0])
def test_restitution_gives_the_rigid_law(restitution, tmp_path):
    """v_A' = V - e(v_A - V), v_B' = V - e(v_B - V) for every element of each block, to the model's round-off
    (PAVA's running means: measured 1.6e-10 at 10^4 elements); the collision takes one step for e > 0, and
    for e = 1 the kinetic energy is kept."""
    result, mass, v = final_elements(ISSUE_BLOCKS, restitution, tmp_path)
    length_a, length_b = 0.5, 0.2
    V = (length_a * 1.0 - length_b * 1.0) / (length_a + length_b)
    n_a = round(10_000 * length_a / (length_a + length_b))
    np.testing.assert_allclose(v[:n_a], V - restitution * (1.0 - V), rtol=0, atol=1e-9)
    np.testing.assert_allclose(v[n_a:], V - restitution * (-1.0 - V), rtol=0, atol=1e-9)
    d = result.diagnostics
    # momentum: exact but for the round-off of PAVA's running means (~1e-14 per element, as in the tests above;
    # measured 1.1e-10 at 10^4 elements over 120 steps, with or without restitution)
    assert np.abs(d["momentum_x"] - d["momentum_x"][0]).max() <= 2e-14 * 10_000
    if restitution == 1.0:
        assert 0.5 * np.sum(mass * v**2) == pytest.approx(0.5 * (length_a + length_b), rel=1e-9)
    assert np.count_nonzero(d["lagrangian_collided"]) == (1 if restitution > 0 else 0)


def test_restitution_zero_is_todays_inelastic_model_bit_for_bit(tmp_path):
    with_key, _, v_key = final_elements(ISSUE_BLOCKS, 0.0, tmp_path)
    plain = schemelab.run(config(ISSUE_BLOCKS, elements=10_000, tau=0.0025, t_end=0.3)
                          | {"domain": {"lower": [-2.0], "upper": [2.0], "h": 0.01}}, overrides=["time.output_every=0.05"])
    assert np.array_equal(with_key.density, plain.density) and np.array_equal(with_key.momentum, plain.momentum)


def test_restitution_against_a_wall(tmp_path):
    cfg = config([(0.5, 0.9, 1.0)], elements=2000, tau=0.005, t_end=0.3)
    cfg["restitution"] = 0.5
    result = schemelab.run(cfg, tmp_path / "wall")
    with np.load(tmp_path / "wall" / "checkpoint.npz") as data:
        np.testing.assert_allclose(data["model_v"], -0.5, rtol=0, atol=1e-9)
    assert np.count_nonzero(result.diagnostics["lagrangian_collided"]) == 1
