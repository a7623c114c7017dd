"""Configuration: defaults, overrides, exact patch averages and one clear error per problem."""

import numpy as np
import pytest

from schemelab import load_config
from schemelab.errors import ConfigError
from schemelab.grid import Grid
from schemelab.initial import box_fraction, disc_fraction
from tests.conftest import blocks_1d

BASE = blocks_1d([(-0.6, -0.3, 1.0, 2.0), (0.1, 0.4, 1.0, -1.0)], tau=0.005, t_end=0.5, output_every=0.05)


def test_defaults_fill_every_scheme_entry():
    cfg = load_config({k: v for k, v in BASE.items() if k != "scheme"})
    scheme = cfg.resolved["scheme"]
    assert scheme["velocity_projection"] == {"plugin": "pairwise-qp", "c": 0.1, "pairs": "auto",
                                             "backend": ["piqp", "clarabel", "osqp"], "polish": True}
    assert scheme["transport"]["plugin"] == "lagrangian"
    assert scheme["congestion_projection"]["plugin"] == "neighbour-qp"
    assert scheme["reconstruction"] == {"plugin": "momentum"}
    assert cfg.resolved["restitution"] == 0.0 and cfg.restitution == 0.0
    assert cfg.n_steps == 100 and cfg.output_stride == 10


def test_set_overrides_any_key():
    cfg = load_config(BASE, ["scheme.congestion_projection.plugin=neighbour-lp", "time.tau=0.002",
                             "initial.0.velocity=[3.0]"])
    assert cfg.resolved["scheme"]["congestion_projection"]["plugin"] == "neighbour-lp"
    assert cfg.tau == 0.002 and cfg.n_steps == 250
    assert cfg.resolved["initial"][0]["velocity"] == [3.0]


def test_box_edges_inside_cells_give_partial_densities():
    grid = Grid([0.0], [1.0], 0.1)
    fraction = box_fraction(grid, [0.25], [0.62])
    expected = np.zeros(10)
    expected[2], expected[3:6], expected[6] = 0.5, 1.0, 0.2
    np.testing.assert_allclose(fraction, expected, atol=1e-12)


@pytest.mark.parametrize("centre,radius", [((0.013, -0.021), 0.37), ((0.3, 0.2), 0.05), ((0.0, 0.0), 0.5)])
def test_disc_average_is_exact(centre, radius):
    grid = Grid([-1.0, -1.0], [1.0, 1.0], 0.1)
    fraction = disc_fraction(grid, centre, radius)
    assert fraction.sum() * grid.h**2 == pytest.approx(np.pi * radius**2, rel=1e-12)
    # each cell against an independent midpoint-rule count on a 400 x 400 sub-grid
    sub = (np.arange(400) + 0.5) / 400
    for cell in np.flatnonzero((fraction > 0) & (fraction < 1))[:12]:
        x0, y0 = grid.flat_centres[cell] - grid.h / 2
        X, Y = np.meshgrid(x0 + sub * grid.h, y0 + sub * grid.h, indexing="ij")
        inside = ((X - centre[0]) ** 2 + (Y - centre[1]) ** 2 < radius**2).mean()
        assert fraction[cell] == pytest.approx(inside, abs=5e-3)


def test_domain_not_a_whole_number_of_cells_is_enlarged_symmetrically():
    cfg = load_config({**BASE, "domain": {"lower": [-40.0], "upper": [40.0], "h": 0.3}})
    assert cfg.grid.shape == (267,)
    np.testing.assert_allclose(cfg.grid.lower + cfg.grid.upper, 0.0, atol=1e-12)


@pytest.mark.parametrize(
    "overrides,path,words",
    [
        (["initial.0.density=1.5"], "initial[0].density", "at most 1"),
        (["initial.1.upper=[0.7]", "initial.1.lower=[0.3]", "initial.0.upper=[0.5]"], "initial", "> 1"),
        (["initial.0.lower=[-1.5]"], "initial[0]", "outside the domain"),
        (["time.tau=-0.1"], "time.tau", "positive"),
        (["time.tau=fast"], "time.tau", "finite number"),
        (["domain.resolution=3"], "domain.resolution", "accepted: lower, upper, h"),
        (["scheme.velocity_projection.c=1.5"], "scheme.velocity_projection.c", "(0, 1)"),
        (["scheme.velocity_projection.backend=nosuchsolver"], "scheme.velocity_projection.backend", "installed"),
        (["scheme.congestion_projection.plugin=exact"], "scheme.congestion_projection.plugin",
         "registered: entropic-ot, exact-ot, isotonic-1d, neighbour-lp, neighbour-qp, neighbour-qp-com, none"),
        (["scheme.congestion_projection.epsilon=0.1"], "scheme.congestion_projection.epsilon", "accepted: backend"),
        (["scheme.velocity_projection.pairs=some"], "scheme.velocity_projection.pairs", "'auto' | 'neighbours'"),
        (["initial.0.velocity=[1.0, 2.0]"], "initial[0].velocity", "1D"),
        (["initial.0.shape=disc"], "initial[0].shape", "2D"),
        (["model=particles"], "model", "registered: granular, grid, jko-transport"),
        (["solver=piqp"], "solver", "unknown section"),
    ],
)
def test_bad_configuration_names_the_key(overrides, path, words):
    with pytest.raises(ConfigError) as info:
        load_config(BASE, overrides)
    paths = [p for p, _ in info.value.problems]
    assert path in paths, info.value
    assert words in str(info.value)
    assert "\n" not in str(info.value)


def test_every_problem_is_reported_at_once():
    with pytest.raises(ConfigError) as info:
        load_config(BASE, ["time.tau=0", "scheme.transport.plugin=euler", "initial.1.density=-1"])
    assert {p for p, _ in info.value.problems} == {"time.tau", "scheme.transport.plugin", "initial[1].density"}


def test_yaml_is_loaded_safely(tmp_path):
    path = tmp_path / "evil.yaml"
    path.write_text("domain: !!python/object/apply:os.system ['echo pwned']\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_config(path)


@pytest.mark.parametrize("model,path", [("grid", ("scheme", "reconstruction")), ("lagrangian-1d", ("lagrangian",)),
                                        ("granular", ("granular",))])
def test_the_old_restitution_keys_name_the_new_one(model, path):
    """Restitution is one top-level key for every model; where it lived before, a one-line refusal says so."""
    config = {k: v for k, v in BASE.items() if k != "scheme"}
    config["model"] = model
    node = config
    for key in path:
        node = node.setdefault(key, {} if key != "reconstruction" else {"plugin": "momentum"})
    node["restitution"] = 0.5
    with pytest.raises(ConfigError) as info:
        load_config(config)
    assert [p for p in info.value.problems if "restitution" in p[0]] == [
        (f"{'.'.join(path)}.restitution", "moved to the top-level key restitution (one coefficient e in [0, 1] for "
                                          "every model): write restitution: e at the top of the file")]


def test_restitution_is_refused_for_a_model_without_a_law():
    config = {"model": "jko-transport", "restitution": 0.5}
    with pytest.raises(ConfigError, match=r"restitution: got 0.5; model jko-transport has no restitution law"):
        load_config(config)


@pytest.mark.parametrize("geometry", [
    {"shape": "box", "lower": [0.5, 0.0], "upper": [0.2, 0.4]},
    {"shape": "box", "lower": [0.1], "upper": [0.2, 0.4]},
    {"shape": "disc", "center": [0.0, "x"], "radius": 0.2},
    {"shape": "disc", "center": [0.0, 0.0], "radius": -1},
])
def test_a_shape_is_defined_once_for_patches_and_grain_groups(geometry):
    """An initial patch and a granular group read their shape with schemelab.shapes: the same bad
    geometry gives the same problems, under each one's key path."""
    domain = {"lower": [-1.0, -1.0], "upper": [1.0, 1.0], "h": 0.1}
    time = {"tau": 0.01, "t_end": 0.1}
    patch = {"domain": domain, "time": time, "initial": [{**geometry, "density": 0.5}]}
    group = {"model": "granular", "domain": domain, "time": time,
             "granular": {"radius": 0.01, "groups": [{**geometry, "count": 3}]}}
    found = []
    for config, path in ((patch, "initial[0]"), (group, "granular.groups[0]")):
        with pytest.raises(ConfigError) as info:
            load_config(config)
        found.append(sorted((p.removeprefix(path), message) for p, message in info.value.problems
                            if p.startswith(path) and not p.endswith(("density", "count")) and p != path))
    assert found[0] == found[1] and found[0]


def test_the_schema_mechanism_reads_nested_mappings_and_lists_of_them():
    """schemelab.options: a field typed with a dataclass (or X | None, or a list of them) is a nested
    mapping read with the same rules under its key path; a required field says what is missing; every
    problem comes at once, with did-you-mean, and a section's noun ("key") in place of "option"."""
    from dataclasses import dataclass

    from schemelab.options import given, option, parse_options, positive, required

    @dataclass
    class Inner:
        name: str = required("a name", missing="missing; every inner needs a name")
        size: float = option(1.0, "a size", positive)

    @dataclass
    class Outer:
        one: Inner | None = option(None, "an optional inner")
        many: list[Inner] = option([], "inners")
        flag: bool = option(False, "a flag")

    parsed, problems = parse_options(Outer, {"one": {"name": "a"}, "many": [{"name": "b", "size": 2}]}, "top")
    assert problems == [] and given(parsed) == {"one": {"name": "a", "size": 1.0}, "many": [{"name": "b", "size": 2.0}],
                                                "flag": False}
    parsed, problems = parse_options(Outer, {"one": {"nme": "a"}, "many": [{"name": "b", "size": -1}, 3], "flg": 1},
                                     "top", noun="key")
    assert parsed is None
    assert problems == [
        ("top.flg", "unknown key (did you mean 'flag'?); accepted: one, many, flag"),
        ("top.one.nme", "unknown key (did you mean 'name'?); accepted: name, size"),
        ("top.one.name", "missing; every inner needs a name"),
        ("top.many[0].size", "got -1; must be positive"),
        ("top.many[1]", "expected a mapping (name, size), got 3"),
    ]
    assert parse_options(Outer, {"one": None}, "top")[0].one is None
    assert parse_options(Outer, {"many": "x"}, "top")[1] == [("top.many", "expected a list of mappings (name, size), got 'x'")]


def test_the_schema_mechanism_reads_mappings_of_names_and_unions_by_the_value_s_kind():
    """``dict[str, X]``: each entry read under its own key path; a union of a list type and a mapping
    type is read as the one the value is, so a problem deep inside still names its entry; an
    ``Annotated[tp, "words"]`` gives the words a message uses for tp."""
    from dataclasses import dataclass
    from typing import Annotated, Any

    from schemelab.options import option, parse_fields, parse_options

    Entry = Annotated[dict[str, Any], "a mapping of dotted keys"]

    @dataclass
    class Spec:
        values: dict[str, list[float]] | None = option(None, "name -> numbers")
        cases: list[Entry] | dict[str, list[Entry]] | None = option(None, "a list, or groups of lists")
        title: str | None = option(None, "a title")

    parsed, problems = parse_options(Spec, {"values": {"a.b": [1, 2.5]}, "cases": {"g": [{"x": 1}]}}, "s")
    assert problems == [] and parsed.values == {"a.b": [1.0, 2.5]} and parsed.cases == {"g": [{"x": 1}]}
    assert parse_options(Spec, {"cases": [{"x": 1}]}, "s")[0].cases == [{"x": 1}]
    _, problems = parse_options(Spec, {"values": {"a.b": 0.1, "c": [1]}, "cases": {"g": [{"x": 1}, 3]}}, "s")
    assert problems == [("s.values.a.b", "expected a non-empty list of finite numbers, got 0.1"),
                        ("s.cases.g[1]", "expected a mapping of dotted keys, got 3")]
    _, problems = parse_options(Spec, {"values": {}, "cases": [[1]]}, "s")
    assert problems == [("s.values", "expected a non-empty mapping of names to a non-empty list of finite numbers, got {}"),
                        ("s.cases[0]", "expected a mapping of dotted keys, got [1]")]
    fields, problems = parse_fields(Spec, {"values": {"a": [float("nan")]}, "title": "t"}, "s")
    assert fields == {"title": "t"}  # the good fields, for a reader that checks more before it reports
    assert problems == [("s.values.a", "expected a non-empty list of finite numbers (finite numbers only), got [nan]")]
