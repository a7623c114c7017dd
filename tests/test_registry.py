"""Plugins: found through the 'schemelab' entry points, a third-party one included; duplicates refused."""

import csv
import os
import subprocess
import sys
import textwrap

import pytest
import yaml

from schemelab.errors import DuplicatePluginError
from schemelab.registry import build_registry, get_registry
from tests.conftest import blocks_1d

THIRD_PARTY = '''
"""A damping velocity projection from a package that is not schemelab."""
from dataclasses import dataclass
import schemelab
from schemelab.options import option
from schemelab.steps import VelocityProjection, VelocityResult


class Damping(VelocityProjection):
    name = "{name}"
    summary = "multiplies the velocity by a factor"
    enforces_constraint = False  # not a projection on M^c: the template does not check momentum

    @dataclass
    class Options:
        factor: float = option(0.5, "the factor")

    def solve(self, density, velocity, ctx):
        return VelocityResult(self.options.factor * velocity)


@schemelab.hookimpl
def schemelab_register_steps(register):
    register(Damping)
'''


def install_fake_package(root, package, name):
    """A package on sys.path with its own dist-info declaring a 'schemelab' entry point."""
    (root / f"{package}.py").write_text(THIRD_PARTY.format(name=name))
    info = root / f"{package}-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {package}\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text(f"[schemelab]\n{package} = {package}\n")


@pytest.fixture
def third_party(tmp_path, monkeypatch):
    install_fake_package(tmp_path, "damping_plugin", "damping")
    monkeypatch.syspath_prepend(str(tmp_path))
    get_registry(refresh=True)
    yield tmp_path
    monkeypatch.undo()
    get_registry(refresh=True)


def test_builtins_come_from_the_module_list():
    """The built-ins are one entry point whose package lists one module per plugin (pytest's
    default_plugins); every kind of the table is filled, the back-ends in their order of preference."""
    registry = build_registry()
    expected = {
        "velocity_projection": ["isotonic", "none", "pairwise-qp"],
        "transport": ["lagrangian", "limited-downwind"],
        "congestion_projection": ["entropic-ot", "exact-ot", "isotonic-1d", "neighbour-lp", "neighbour-qp", "neighbour-qp-com",
                                  "none"],
        "reconstruction": ["averaged", "momentum", "subcell"],
        "model": ["granular", "grid", "jko-transport", "lagrangian-1d"],
        "preset": ["paper", "recommended"],
    }
    for kind, names in expected.items():
        assert registry.names(kind) == names
        for name in names:
            assert registry.provider(kind, name).startswith("schemelab (module 'schemelab_plugins.")
    assert registry.ordered("backend") == ["piqp", "proxqp", "clarabel", "osqp", "highs", "scs", "cvxpy", "scipy-highs"]
    assert (registry.default("model"), registry.default("job"), registry.default("preset")) == ("grid", "run", "paper")


def test_third_party_plugin_runs_from_yaml(third_party):
    config = blocks_1d([(-0.5, -0.1, 0.5, 1.0)], t_end=0.02,
                       scheme={"velocity_projection": {"plugin": "damping", "factor": 0.25},
                               "congestion_projection": "none"})
    path = third_party / "damped.yaml"
    path.write_text(yaml.safe_dump(config))
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(third_party), os.environ.get("PYTHONPATH", "")])}
    done = subprocess.run([sys.executable, "-m", "schemelab.cli", "run", str(path), "-o", str(third_party / "out"),
                           "--no-plot"], capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stderr
    with open(third_party / "out" / "diagnostics.csv") as f:
        rows = list(csv.DictReader(f))
    # velocity 1 damped to 0.25 then 0.0625: momentum 0.5 * 0.4 * 0.0625
    assert float(rows[-1]["momentum_x"]) == pytest.approx(0.5 * 0.4 * 0.0625, rel=1e-12)
    resolved = yaml.safe_load((third_party / "out" / "config.yaml").read_text())
    assert resolved["scheme"]["velocity_projection"] == {"plugin": "damping", "factor": 0.25}
    assert "damping_plugin" in get_registry().provider("velocity_projection", "damping")


def test_duplicate_name_names_both_providers(third_party):
    install_fake_package(third_party, "other_plugin", "damping")
    with pytest.raises(DuplicatePluginError) as info:
        build_registry()
    message = str(info.value)
    assert "damping_plugin" in message and "other_plugin" in message


def test_plugins_command_lists_every_variant(cli):
    done = cli("plugins")
    assert done.returncode == 0
    out = done.stdout
    for name in ("pairwise-qp", "isotonic", "lagrangian", "neighbour-qp", "neighbour-lp", "exact-ot", "momentum",
                 "averaged", "grid"):
        assert f"  {name}" in out
    assert "c = 0.1 (float)" in out and "pairs = 'auto'" in out
    assert "back-ends installed:" in out and "piqp" in out
    assert "job:" in out and "  qp-benchmark:" in out and "scipy-highs [LP]" in out
    assert textwrap.dedent(out).count("none") >= 2


# --- a third party's back-end and preset, as installed entry points ---------------------------------------

THIRD_PARTY_BACKEND_AND_PRESET = '''
"""A QP back-end and a scheme preset from a package that is not schemelab."""
import warnings

import numpy as np
import qpsolvers

import schemelab
from schemelab.backend import Backend, RawResult
from schemelab.preset import Preset


def solve(problem, tolerances):
    qp = qpsolvers.Problem(problem.P, problem.q, problem.G, problem.h, lb=problem.lb)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        solution = qpsolvers.solve_problem(qp, solver="clarabel", **tolerances)
    ok = bool(solution.found) and np.all(np.isfinite(solution.x))
    z_lb = None if solution.z_box is None or problem.lb is None else -np.asarray(solution.z_box)
    return RawResult(ok, solution.x, solution.z, z_lb, "solved by the throwaway" if ok else "failed")


THROWAWAY = Backend(name="throwaway", distribution="throwaway-plugin", modules=("qpsolvers", "clarabel"),
                    solves=("qp",), tolerances={"tol_gap_abs": 1e-10, "tol_gap_rel": 1e-10, "tol_feas": 1e-10},
                    summary="clarabel through a third party's adapter", solve=solve)


class OneDimensional(Preset):
    name = "exact-1d"
    summary = "the exact 1D projections"
    steps = {"velocity_projection": "isotonic", "congestion_projection": "isotonic-1d"}


@schemelab.hookimpl
def schemelab_register_backends(register):
    register(THROWAWAY)


@schemelab.hookimpl
def schemelab_register_presets(register):
    register(OneDimensional)
'''


@pytest.fixture
def throwaway(tmp_path):
    """The package above, installed as a user installs one (its own dist-info and entry point); the
    runs below are subprocesses, as a user's would be."""
    (tmp_path / "throwaway_plugin.py").write_text(THIRD_PARTY_BACKEND_AND_PRESET)
    info = tmp_path / "throwaway_plugin-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: throwaway-plugin\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text("[schemelab]\nthrowaway = throwaway_plugin\n")
    return tmp_path


def run_cli(root, *args):
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(root), os.environ.get("PYTHONPATH", "")])}
    return subprocess.run([sys.executable, "-m", "schemelab.cli", *args], capture_output=True, text=True, env=env)


def test_a_third_party_backend_runs_in_a_fallback_chain(throwaway):
    config = blocks_1d([(-0.5, -0.1, 1.0, 1.0), (0.1, 0.5, 1.0, -1.0)], t_end=0.3,
                       scheme={"velocity_projection": {"plugin": "pairwise-qp", "backend": ["throwaway", "clarabel"]}})
    (throwaway / "run.yaml").write_text(yaml.safe_dump(config))
    done = run_cli(throwaway, "run", str(throwaway / "run.yaml"), "-o", str(throwaway / "out"), "--no-plot")
    assert done.returncode == 0, done.stderr
    with open(throwaway / "out" / "diagnostics.csv") as f:
        rows = list(csv.DictReader(f))
    assert "throwaway" in {row["velocity_projection_backend"] for row in rows}
    mass = [float(row["mass"]) for row in rows]
    assert max(abs(m - mass[0]) for m in mass) <= 1e-13
    listing = run_cli(throwaway, "plugins")
    assert "throwaway [QP]: clarabel through a third party's adapter" in listing.stdout
    assert "exact-1d: the exact 1D projections  <- throwaway-plugin (entry point 'throwaway')" in listing.stdout


def test_a_third_party_preset_with_a_step_beside_it(throwaway):
    config = blocks_1d([(-0.5, -0.1, 1.0, 1.0), (0.1, 0.5, 1.0, -1.0)], t_end=0.3,
                       scheme={"preset": "exact-1d", "reconstruction": "averaged"})
    (throwaway / "run.yaml").write_text(yaml.safe_dump(config))
    done = run_cli(throwaway, "run", str(throwaway / "run.yaml"), "-o", str(throwaway / "out"), "--no-plot")
    assert done.returncode == 0, done.stderr
    resolved = yaml.safe_load((throwaway / "out" / "config.yaml").read_text())["scheme"]
    assert resolved["velocity_projection"]["plugin"] == "isotonic"
    assert resolved["congestion_projection"]["plugin"] == "isotonic-1d"
    assert resolved["reconstruction"]["plugin"] == "averaged"
    assert resolved["transport"]["plugin"] == "lagrangian"  # what the preset leaves, from the default preset
    assert "preset" not in resolved  # config.yaml records the resolved steps


def test_presets_resolve_to_their_steps():
    from schemelab import load_config

    base = blocks_1d([(-0.5, -0.1, 1.0, 1.0)], t_end=0.1)
    base.pop("scheme")
    paper = load_config(base).resolved["scheme"]
    assert paper == load_config({**base, "scheme": {"preset": "paper"}}).resolved["scheme"]
    assert {kind: entry["plugin"] for kind, entry in paper.items()} == {
        "velocity_projection": "pairwise-qp", "transport": "lagrangian", "congestion_projection": "neighbour-qp",
        "reconstruction": "momentum"}
    recommended = load_config({**base, "scheme": {"preset": "recommended"}}).resolved["scheme"]
    assert {kind: entry["plugin"] for kind, entry in recommended.items()} == {
        "velocity_projection": "pairwise-qp", "transport": "limited-downwind", "congestion_projection": "neighbour-qp-com",
        "reconstruction": "averaged"}
    assert recommended["transport"]["outflow"] == "remove"
    # an entry with options and no plugin keeps the preset's plugin and options, its own replacing theirs
    tuned = load_config({**base, "scheme": {"preset": "recommended", "transport": {"outflow": "error"},
                                            "congestion_projection": {"backend": "clarabel"}}}).resolved["scheme"]
    assert tuned["transport"] == {**recommended["transport"], "outflow": "error"}
    assert tuned["congestion_projection"]["plugin"] == "neighbour-qp-com"
    assert tuned["congestion_projection"]["backend"] == ["clarabel"]  # a chain, normalised at parse time


def test_an_unknown_preset_is_one_line_with_a_suggestion():
    from schemelab import load_config
    from schemelab.errors import ConfigError

    config = blocks_1d([(-0.5, -0.1, 1.0, 1.0)], t_end=0.1, scheme={"preset": "recomended"})
    with pytest.raises(ConfigError, match=r"scheme\.preset: unknown preset plugin 'recomended' \(did you mean "
                                          r"'recommended'\?\); registered: paper, recommended"):
        load_config(config)
