"""Property-based tests (hypothesis): random valid runs keep their invariants; random invalid
configurations raise ConfigError naming the key, never an exception from inside numpy or scipy.

Examples per test in the default run (and in CI): VALID_EXAMPLES = 30 random runs and
INVALID_EXAMPLES = 200 random invalid configurations; SCHEMELAB_FUZZ_FACTOR=N multiplies both.
"""

import copy
import os

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import schemelab
from schemelab import load_config
from schemelab.errors import ConfigError

FACTOR = int(os.environ.get("SCHEMELAB_FUZZ_FACTOR", "1"))
VALID_EXAMPLES = 30 * FACTOR
INVALID_EXAMPLES = 200 * FACTOR


@st.composite
def valid_configs(draw):
    dim = draw(st.sampled_from([1, 2]))
    h = draw(st.sampled_from([0.05, 0.1]))
    cells = draw(st.integers(16, 40 if dim == 1 else 20))
    lower = [draw(st.floats(-2.0, -1.0)) for _ in range(dim)]
    upper = [lo + cells * h for lo in lower]
    vmax = 3.0
    tau = h * draw(st.floats(0.1, 1.0)) / vmax  # at most one cell per step
    margin = 6 * h
    # two patches, one in each half along x, often moving towards each other so that they collide
    middle = lower[0] + cells * h / 2
    gap = draw(st.floats(0.0, 3 * h))
    patches = []
    for side in (-1, 1):
        width = [draw(st.floats(h / 3, 6 * h))] + [draw(st.floats(h / 3, 4 * h)) for _ in range(dim - 1)]
        if side < 0:
            lo_x, hi_x = max(lower[0] + margin, middle - gap / 2 - width[0]), middle - gap / 2
        else:
            lo_x, hi_x = middle + gap / 2, min(upper[0] - margin, middle + gap / 2 + width[0])
        lo = [lo_x] + [draw(st.floats(a + 3 * h, b - 3 * h - w)) for a, b, w in zip(lower[1:], upper[1:], width[1:])]
        hi = [hi_x] + [x + w for x, w in zip(lo[1:], width[1:])]
        towards = draw(st.integers(0, 3)) > 0
        vx = -side * draw(st.floats(vmax / 3, vmax)) if towards else draw(st.floats(-vmax, vmax))
        patches.append({"shape": "box", "lower": lo, "upper": hi, "density": draw(st.floats(0.2, 1.0)),
                        "velocity": [vx] + [draw(st.floats(-vmax, vmax)) for _ in range(dim - 1)]})
    velocity = draw(st.sampled_from(["pairwise-qp", "none"] + (["isotonic"] if dim == 1 else [])))
    scheme = {
        "velocity_projection": {"plugin": velocity},
        "transport": {"plugin": "lagrangian", "outflow": "remove"},
        "congestion_projection": {"plugin": draw(st.sampled_from(
            ["neighbour-qp", "neighbour-lp", "exact-ot"] + (["isotonic-1d"] if dim == 1 else [])))},
        "reconstruction": {"plugin": draw(st.sampled_from(["momentum", "averaged"]))},
    }
    return {"domain": {"lower": lower, "upper": upper, "h": h},
            "time": {"tau": tau, "t_end": tau * draw(st.integers(2, 8))},
            "initial": patches, "scheme": scheme}


@settings(max_examples=VALID_EXAMPLES, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(config=valid_configs())
def test_valid_runs_keep_their_invariants(config):
    result = schemelab.run(config)
    d = result.diagnostics
    removed = np.cumsum(d["transport_mass_removed"])
    assert np.all(np.isfinite(result.density)) and np.all(np.isfinite(result.momentum))
    assert result.density.min() >= 0
    assert np.abs(d["mass"] + removed - d["mass"][0]).max() <= 1e-12 * d["mass"][0]
    assert d["max_density"].max() <= 1 + 1e-9
    projected = [d[key] > 0 for key in ("congestion_projection_region_cells", "congestion_projection_pools") if key in d]
    if not np.any(projected) and removed[-1] == 0:
        # no projection happened: Steps 1-2 conserve momentum (Step 1 to its QP accuracy)
        scale = d["mass"][0] * 3.0
        for axis in "xy"[: result.grid.dim]:
            assert np.abs(d[f"momentum_{axis}"] - d[f"momentum_{axis}"][0]).max() <= 1e-7 * scale


BASE = {
    "domain": {"lower": [-1.0, -1.0], "upper": [1.0, 1.0], "h": 0.1},
    "time": {"tau": 0.01, "t_end": 0.05},
    "initial": [{"shape": "box", "lower": [-0.5, -0.5], "upper": [0.0, 0.5], "density": 0.5, "velocity": [1.0, 0.0]},
                {"shape": "disc", "center": [0.5, 0.0], "radius": 0.3, "density": 0.5}],
    "scheme": {"velocity_projection": {"plugin": "pairwise-qp", "c": 0.1}, "reconstruction": {"plugin": "momentum"}},
}
BAD_VALUES = {
    ("domain", "h"): [0, -1, "x", None, [0.1], True],
    ("domain", "lower"): ["a", [], [1.0, 2.0, 3.0, 4.0], None, ["x", 1.0], [2.0, 2.0]],
    ("domain", "upper"): [[1.0], None, {"x": 1}],
    ("time", "tau"): [0, -0.1, "fast", None, [1], float("inf"), float("nan")],
    ("time", "t_end"): [0, -1, "end", None],
    ("time", "output_every"): [0, -0.5, "often"],
    ("initial",): [[], "box", None, [{}], [{"shape": "star"}], [3], {"shape": "box"}],
    ("initial", 0, "density"): [0, 1.5, -1, "dense", None],
    ("initial", 0, "velocity"): ["fast", [1.0], [1.0, 2.0, 3.0], None],
    ("initial", 0, "lower"): [[-5.0, 0.0], [0.5, 0.6], "low"],
    ("initial", 1, "radius"): [0, -1, "r", 5.0],
    ("initial", 1, "shape"): ["ball", None, 1],
    ("scheme", "transport"): ["nope", 3, {"plugin": "nope"}, {"plugin": "lagrangian", "bogus": 1},
                              {"outflow": "reflect"}],
    ("scheme", "velocity_projection", "c"): [0, 1, 2, "x", True, None],
    ("scheme", "velocity_projection", "pairs"): ["some", 8, None],
    ("scheme", "velocity_projection", "backend"): ["nosuch", [], ["piqp", "nosuch"], 3],
    ("scheme", "congestion_projection"): [{"plugin": "exact"}, {"region": "half"}, {"flux_tol": -1}, []],
    ("scheme", "reconstruction", "restitution"): [-0.1, 1.1, "elastic"],
    ("restitution",): [-0.1, 1.1, "elastic", True, [0.5]],
    ("scheme", "velocity_projection", "plugin"): ["isotonic", "projection", 0, [1], {"a": 1}],  # isotonic: 1D
    ("scheme",): [[], "grid", 1],
    ("model",): ["granular", 3, None, ["grid"]],
    ("solver",): ["piqp"],
}


def mutate(config, path, value):
    node = config
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value


@settings(max_examples=INVALID_EXAMPLES, deadline=None)
@given(data=st.data())
def test_invalid_configurations_raise_config_error(data):
    config = copy.deepcopy(BASE)
    paths = data.draw(st.lists(st.sampled_from(sorted(BAD_VALUES, key=str)), min_size=1, max_size=3, unique=True))
    applied = []
    for path in paths:
        try:
            mutate(config, path, data.draw(st.sampled_from(BAD_VALUES[path])))
        except (IndexError, KeyError, TypeError):
            continue  # an earlier mutation replaced the container of this key
        applied.append(path)
    try:
        load_config(config)
    except ConfigError as exc:
        message = str(exc)
        assert "\n" not in message
        named = {p.replace("[", ".").replace("]", "").split(".")[0] for p, _ in exc.problems}
        assert {str(p[0]) for p in applied} & (named | {"model"}), (applied, exc.problems)
    else:
        raise AssertionError(f"{applied} accepted: {config}")
