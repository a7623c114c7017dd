"""The shape of the lab: a core that names no variant, templates that verify what variants return, a
model's own outputs, observers instead of monkey-patching, the plugin guide's plugin from one file."""

import re
import textwrap
from pathlib import Path

import numpy as np
import pytest

import schemelab
from schemelab.errors import SolverError
from schemelab.model import Model
from schemelab.registry import JOB_KIND, MODEL_KIND, get_registry
from schemelab.steps import Observer, StepContext
from tests.conftest import blocks_1d

ROOT = Path(__file__).resolve().parent.parent
CORE = sorted((ROOT / "schemelab").rglob("*.py"))


#: Words that are both a plugin's name or a model's option and the core's own vocabulary: the run command
#: and API function (job "run"), the state's field and an absent value (Step 4 "momentum", variants
#: "none"), the common initial patches' keys (a disc's "radius", a patch's "velocity"), the back-end kind
#: and a baseline's tolerance.
CORE_WORDS = {"run", "momentum", "none", "velocity", "radius", "backend", "tolerance"}


def model_option_keys(registry) -> set[str]:
    """Every model's section names and the fields of the options dataclasses (``*Options``) its module declares."""
    import dataclasses
    import sys

    keys = set()
    for name in registry.names(MODEL_KIND):
        cls = registry.get(MODEL_KIND, name)
        keys.update(cls.sections)
        for value in vars(sys.modules[cls.__module__]).values():
            if (isinstance(value, type) and dataclasses.is_dataclass(value) and value.__module__ == cls.__module__
                    and value.__name__.endswith("Options")):
                keys.update(field.name for field in dataclasses.fields(value))
    return keys


def test_the_core_names_no_plugin():
    """No registered name of any kind (models, step variants, metrics, jobs, back-ends, presets) and no
    model's section or option key appears as a string in the core's code (docstrings and comments
    aside): what is particular to a plugin is asked of the plugin (a model's pictures and exact
    blocks, a job's subcommand, the default model, job, preset and metrics)."""
    registry = get_registry()
    names = {name for kind in registry.entries for name in registry.names(kind)} | model_option_keys(registry)
    assert {"granular", "grid", "bench", "piqp", "recommended", "macro-micro", "radius"} <= names
    for path in CORE:
        code = re.sub(r'"""[\s\S]*?"""', "", path.read_text())
        code = "\n".join(line.split("#")[0] for line in code.splitlines())
        for name in names - CORE_WORDS:
            assert f'"{name}"' not in code and f"'{name}'" not in code, f"{path.relative_to(ROOT)} names {name}"


def test_jobs_are_plugins():
    assert get_registry().names(JOB_KIND) == ["bench", "gallery", "projector-benchmark", "qp-benchmark", "run"]
    for name in get_registry().names(JOB_KIND):
        assert get_registry().provider(JOB_KIND, name).startswith("schemelab (module 'schemelab_plugins.jobs.")


# --- the plugin guide's congestion projector, from one file --------------------------------------------


def readme_plugin_source() -> str:
    text = (ROOT / "docs" / "plugins.md").read_text()
    return re.search(r"```python\n(# my_package/push_right.py\n[\s\S]*?)```", text).group(1)


@pytest.fixture
def push_right(tmp_path, monkeypatch):
    """The plugin guide's plugin (docs/plugins.md) as a package with its own entry point (as a user
    installs one)."""
    (tmp_path / "push_right_plugin.py").write_text(readme_plugin_source())
    info = tmp_path / "push_right_plugin-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: push-right-plugin\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text("[schemelab]\npush-right = push_right_plugin\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    get_registry(refresh=True)
    yield get_registry().get("congestion_projection", "push-right")
    monkeypatch.undo()
    get_registry(refresh=True)


def test_the_readme_projector_runs_and_is_verified(push_right):
    config = blocks_1d([(-0.5, -0.3, 1.0, 1.0), (-0.3, -0.1, 1.0, 0.0)], t_end=0.05, tau=0.01,
                       scheme={"congestion_projection": {"plugin": "push-right"},
                               "velocity_projection": "none"})
    result = schemelab.run(config)
    d = result.diagnostics
    assert d["max_density"].max() <= 1 + 1e-12 and d["congestion_projection_moved"][1:].max() > 0
    assert np.abs(d["mass"] - d["mass"][0]).max() <= 1e-13


def test_the_template_refuses_a_plan_that_loses_mass(push_right):
    class Leaky(push_right):
        name = "leaky"

        def solve(self, density, ctx, where):
            plan = super().solve(density, ctx, where)
            plan.mass = plan.mass * 0.99
            return plan

    grid = schemelab.grid.Grid([0.0], [1.0], 0.1)
    density = np.full(grid.size, 0.5)
    density[3] = 1.4
    with pytest.raises(SolverError, match=r"congestion projection \(leaky\) at step 7 \(t = 0.35\): the plan's "
                                          r"first marginal is off"):
        Leaky(grid=grid).project(density, StepContext(7, 0.35, 0.05))
    assert Leaky(grid=grid).project(np.full(grid.size, 0.5), StepContext(7, 0.35, 0.05)).info["status"] == "skipped"


# --- a model's own outputs ---------------------------------------------------------------------------------


class Drifters(Model):
    """Points drifting at a constant velocity over a density that does not change (a test model)."""

    name = "drifters"
    summary = "test: points at constant velocity"

    def start(self, resolved):
        self.x = np.linspace(self.grid.lower, self.grid.upper, 5)[1:-1]

    def internal_state(self):
        return {"x": self.x}

    def restore(self, arrays):
        self.x = arrays["x"]

    def diagnostic_columns(self):
        return ["points_mean_x"]

    def output_variables(self):
        return {"positions": (("particle", 3), ("component", self.grid.dim))}

    def outputs(self, state):
        return {"positions": self.x.copy()}

    def step(self, state, ctx):
        self.x = self.x + ctx.tau * 0.5
        return schemelab.grid.State(ctx.t + ctx.tau, state.density, state.momentum), {"points_mean_x": self.x.mean()}


@pytest.fixture
def drifters():
    registry = get_registry()
    registry.add(MODEL_KIND, Drifters, "tests")
    yield
    del registry.entries[MODEL_KIND]["drifters"]


def test_a_model_declares_its_columns_and_outputs(drifters, tmp_path):
    import xarray as xr

    config = {**blocks_1d([(-0.5, -0.1, 0.5, 0.0)], t_end=0.2, tau=0.01, output_every=0.05), "model": "drifters"}
    config.pop("scheme")
    result = schemelab.run(config, tmp_path / "run")
    assert result.positions.shape == (5, 3, 1)
    np.testing.assert_allclose(result.positions[-1] - result.positions[0], 0.1, atol=1e-12)
    assert not any(key.startswith("time_") for key in result.diagnostics)  # no grid-scheme timing columns
    assert "points_mean_x" in result.diagnostics
    with xr.open_dataset(tmp_path / "run" / "fields.nc") as fields:
        assert fields["positions"].dims == ("t", "particle", "component")
        np.testing.assert_array_equal(fields["positions"].values, result.positions)
    resumed = schemelab.run(config, tmp_path / "run", overrides=["time.t_end=0.3"], resume=True)
    straight = schemelab.run({**config, "time": {**config["time"], "t_end": 0.3}})
    np.testing.assert_array_equal(resumed.positions, straight.positions)
    with pytest.raises(AttributeError, match="the model's outputs are positions"):
        resumed.velocities


# --- observers -------------------------------------------------------------------------------------------


def test_an_observer_sees_every_congested_density_and_every_qp():
    class Counter(Observer):
        def __init__(self):
            self.densities, self.qps = [], []

        def congestion_input(self, density, ctx):
            self.densities.append(ctx.step)

        def qp(self, what, problem, ctx):
            self.qps.append((ctx.step, what, problem["P"] is None))

    counter = Counter()
    config = blocks_1d([(-0.6, -0.2, 1.0, 1.0), (0.1, 0.3, 1.0, -1.0)], h=0.01, tau=0.005, t_end=0.3)
    result = schemelab.run(config, observer=counter)
    status = result.diagnostics["congestion_projection_status"]
    solved = [int(s) for s, st in zip(result.diagnostics["step"], status) if str(st) not in ("skipped", "0")]
    assert counter.densities == solved and solved
    assert {step for step, what, _ in counter.qps if what == "congestion projection QP"} == set(solved)
    assert any(what == "velocity projection QP" for _, what, _ in counter.qps)


def test_backend_solutions_carry_residuals():
    import scipy.sparse as sp

    from schemelab import backends

    solution = backends.solve_qp(sp.identity(2), np.array([-1.0, -1.0]), sp.csr_matrix([[1.0, 1.0]]),
                                 np.array([1.0]), backends="clarabel")
    np.testing.assert_allclose(solution.x, [0.5, 0.5], atol=1e-8)
    assert solution.primal_residual <= 1e-9 and solution.dual_residual <= 1e-8 and solution.duality_gap <= 1e-8
    assert textwrap.dedent(backends.registered()["scipy-highs"].summary).startswith("scipy's linprog")


# --- the import graph: interfaces are leaves, no circle, `schemelab run` stays light ----------------------

INTERFACES = ("steps", "model", "metric", "job", "backend", "preset")
LEAVES = {"errors", "options", "grid", "vectors", "hookspecs", *INTERFACES}


def import_graph(package_root: Path, package: str) -> dict[str, set[str]]:
    """module -> the project modules it imports, at module level or inside functions (a lazy import
    that closes a circle is still a circle). Importing a package's own ancestors is not an edge."""
    import ast

    modules = {}
    for path in package_root.rglob("*.py"):
        parts = [package, *path.relative_to(package_root).with_suffix("").parts]
        is_package = parts[-1] == "__init__"
        if is_package:
            parts = parts[:-1]
        modules[".".join(parts)] = (path, parts if is_package else parts[:-1])
    graph = {}
    for name, (path, here) in modules.items():
        targets = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom):
                base = here[: len(here) - node.level + 1] if node.level else []
                module = ".".join(base + ([node.module] if node.module else []))
                targets.add(module)
                targets.update(f"{module}.{alias.name}" for alias in node.names)
            elif isinstance(node, ast.Import):
                targets.update(alias.name for alias in node.names)
        graph[name] = {t for t in targets if t in modules and t != name and not name.startswith(t + ".")}
    return graph


def circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on_stack, found = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in graph:
        if v not in index:
            visit(v)
    return found


def test_no_import_circle():
    graph = {**import_graph(ROOT / "schemelab", "schemelab"), **import_graph(ROOT / "plugins", "schemelab_plugins")}
    assert circles(graph) == []


def test_the_interfaces_are_leaves():
    """The interfaces (step variants, Model, Metric, Job, Backend, Preset) import nothing of the lab but
    errors, options, the grid and each other, so the registry and the config import them without
    importing the runner or the study code."""
    graph = import_graph(ROOT / "schemelab", "schemelab")
    for name in INTERFACES:
        above = {m.removeprefix("schemelab.") for m in graph[f"schemelab.{name}"]} - LEAVES
        assert not above, f"schemelab.{name} imports {above}"
    assert "schemelab.study" not in "".join(graph["schemelab.registry"] | graph["schemelab.config"])


def test_a_config_error_imports_no_study_code_and_no_heavy_dependency(tmp_path):
    """`python -X importtime -m schemelab run` on a bad configuration: neither the study runner nor a
    plugin's heavy dependency (the solvers, POT, numba, matplotlib, xarray, netCDF) is imported."""
    import subprocess
    import sys

    bad = tmp_path / "bad.yaml"
    bad.write_text("domain: {lower: [0], upper: [1], h: 0.1}\ntime: {tau: -1, t_end: 1}\n"
                   "initial: [{shape: box, lower: [0], upper: [0.5], density: 0.5}]\n")
    done = subprocess.run([sys.executable, "-X", "importtime", "-m", "schemelab", "run", str(bad), "-o",
                           str(tmp_path / "out")], capture_output=True, text=True)
    assert done.returncode == 2 and "time.tau: got -1; must be positive" in done.stderr
    imported = {line.split("|")[-1].strip() for line in done.stderr.splitlines() if line.startswith("import time:")}
    heavy = {"schemelab.study", "cvxpy", "ot", "numba", "qpsolvers", "piqp", "proxsuite", "clarabel", "osqp",
             "highspy", "scs", "matplotlib", "xarray", "netCDF4", "pandas", "distributed", "qdldl"}
    assert imported & heavy == set()
    assert "schemelab.registry" in imported  # the check above did run on a real import trace
