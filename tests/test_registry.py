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


def test_builtins_come_from_the_entry_point_group():
    registry = build_registry()
    expected = {
        "velocity_projection": ["isotonic", "none", "pairwise-qp"],
        "transport": ["lagrangian", "limited-downwind"],
        "congestion_projection": ["entropic-ot", "exact-ot", "isotonic-1d", "neighbour-lp", "neighbour-qp", "neighbour-qp-com",
                                  "none"],
        "reconstruction": ["averaged", "momentum", "subcell"],
        "model": ["granular", "grid", "jko-transport", "lagrangian-1d"],
    }
    for kind, names in expected.items():
        assert registry.names(kind) == names
        for name in names:
            assert registry.provider(kind, name).startswith("schemelab (entry point")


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
