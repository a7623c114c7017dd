"""What a run records when it ends badly, how output directories are guarded, how resume checks what
it continues from, and one-line errors for hostile or mistaken input."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

import schemelab
from schemelab.errors import ConfigError
from schemelab.output import DamagedOutput
from schemelab.rundir import LOCK
from tests.conftest import blocks_1d

CONFIG = blocks_1d([(-0.6, -0.2, 1.0, 1.0), (0.1, 0.3, 1.0, -1.0)], h=0.01, tau=0.005, t_end=0.4,
                   output_every=0.05)


def write_config(tmp_path, config=CONFIG, name="config.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(config))
    return path


def summary_of(directory):
    return json.loads((directory / "summary.json").read_text())


def one_error_line(outcome):
    lines = [line for line in outcome.stderr.splitlines() if not line.startswith("warning:")]
    assert "Traceback" not in outcome.stderr
    assert len(lines) == 1 and lines[0].startswith("error: "), outcome.stderr
    return lines[0]


# --- run records ----------------------------------------------------------------------------------------


@pytest.mark.parametrize("exception,step", [(RuntimeError("a plugin's bug"), 5), (MemoryError(), 1)])
def test_any_exception_is_recorded_as_failed(tmp_path, monkeypatch, exception, step):
    from schemelab_plugins.models.grid import FourStepGridModel

    real = FourStepGridModel.step

    def failing(self, state, ctx):
        if ctx.step == step:
            raise exception
        return real(self, state, ctx)

    monkeypatch.setattr(FourStepGridModel, "step", failing)
    with pytest.raises(type(exception)):
        schemelab.run(CONFIG, tmp_path)
    summary = summary_of(tmp_path)
    assert summary["status"] == "failed" and summary["steps"] == step - 1
    assert type(exception).__name__ in summary["error"] and f"step {step}" in summary["error"]


def test_sigterm_is_an_interruption_with_outputs_flushed(tmp_path):
    config = write_config(tmp_path, {**CONFIG, "time": {"tau": 0.001, "t_end": 5.0, "output_every": 0.01}})
    out = tmp_path / "run"
    process = subprocess.Popen([sys.executable, "-m", "schemelab", "run", str(config), "-o", str(out), "-q",
                                "--no-plot", "--set", "scheme.transport.outflow=remove"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 60
    while time.time() < deadline and not (out / "diagnostics.csv").is_file():
        time.sleep(0.05)
    while time.time() < deadline and (out / "diagnostics.csv").read_text().count("\n") < 30:
        time.sleep(0.05)
    recorded = (out / "diagnostics.csv").read_text().count("\n") - 2  # the last step written (a header, step 0)
    process.send_signal(signal.SIGTERM)
    _, stderr = process.communicate(timeout=60)
    assert process.returncode == 143 and "terminated" in stderr and "Traceback" not in stderr
    summary = summary_of(out)
    assert recorded >= 28 and summary["status"] == "interrupted" and summary["steps"] >= recorded
    assert not (out / LOCK).exists()
    steps = summary["steps"] + 20  # the interrupted run may be anywhere past the steps recorded
    resumed = schemelab.run(config, out, resume=True,
                            overrides=[f"time.t_end={steps * 0.001!r}", "scheme.transport.outflow=remove"])
    assert resumed.summary["status"] == "completed" and resumed.summary["steps"] == steps


def test_repr_of_a_result_is_short():
    result = schemelab.run(blocks_1d([(-0.5, -0.1, 1.0, 1.0)], t_end=0.02))
    assert len(repr(result)) < 300 and "density=(3, 200)" in repr(result)


# --- output directories ---------------------------------------------------------------------------------


def test_a_directory_holding_a_run_is_refused_unless_overwrite_or_resume(tmp_path, cli):
    config, out = write_config(tmp_path), tmp_path / "run"
    assert cli("run", config, "-o", out, "--set", "time.t_end=0.05").returncode == 0
    assert cli("plot", out).returncode == 0 and (out / "density.gif").is_file()  # pictures the lab records
    again = cli("run", config, "-o", out, "--set", "time.t_end=0.05")
    assert again.returncode == 2 and "--overwrite" in one_error_line(again) and "--resume" in again.stderr
    replaced = cli("run", config, "-o", out, "--set", "time.t_end=0.1", "--overwrite", "--no-plot")
    assert replaced.returncode == 0
    assert not (out / "density.png").exists() and not (out / "density.gif").exists()
    assert summary_of(out)["steps"] == 20
    both = cli("run", config, "-o", out, "--overwrite", "--resume")
    assert both.returncode == 2 and "exclude each other" in one_error_line(both)


def test_output_path_that_is_a_file_or_cannot_be_made(tmp_path, cli):
    config = write_config(tmp_path)
    (tmp_path / "a_file").write_text("")
    for target, words in ((tmp_path / "a_file", "is a file"), (tmp_path / "a_file" / "sub", "cannot create")):
        outcome = cli("run", config, "-o", target)
        assert outcome.returncode == 2 and words in one_error_line(outcome)


def test_a_live_lock_stops_a_second_run_and_a_stale_one_is_taken_over(tmp_path, cli):
    import socket

    config, out = write_config(tmp_path), tmp_path / "run"
    out.mkdir()
    sleeper = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    try:
        (out / LOCK).write_text(f"{sleeper.pid} {socket.gethostname()}\n")
        busy = cli("run", config, "-o", out)
        assert busy.returncode == 2 and f"pid {sleeper.pid}" in one_error_line(busy)
        study = tmp_path / "study.yaml"
        study.write_text(yaml.safe_dump({"title": "t", "base": str(config), "cases": [{"time.tau": 0.005}]}))
        assert cli("study", study, "-o", out).returncode == 2
    finally:
        sleeper.kill()
        sleeper.wait()
    assert cli("run", config, "-o", out, "--set", "time.t_end=0.05", "--no-plot").returncode == 0  # stale now
    assert not (out / LOCK).exists()


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="zombies are read from /proc")
def test_a_lock_held_by_a_zombie_is_stale():
    """A killed process that no one has reaped yet (an orphan, in a container whose init does not reap)
    still answers kill(pid, 0); it holds no file, so its lock is stale: a SIGKILLed study case resumes."""
    from schemelab.rundir import _alive

    child = subprocess.Popen([sys.executable, "-c", "pass"])
    try:
        stat = Path(f"/proc/{child.pid}/stat")
        deadline = time.time() + 30
        while stat.read_text().rsplit(")", 1)[1].split()[0] != "Z" and time.time() < deadline:
            time.sleep(0.01)  # exited but not waited for: a zombie
        assert not _alive(child.pid)
        assert _alive(os.getpid())
    finally:
        child.wait()


# --- resume verifies what it continues from ---------------------------------------------------------------


@pytest.fixture
def interrupted_run(tmp_path):
    """A run to t = 0.2 (outputs every 0.05, checkpoint at the end), to be continued to t = 0.4."""
    out = tmp_path / "run"
    schemelab.run(CONFIG, out, overrides=["time.t_end=0.2"])
    return out


def test_resume_of_intact_outputs_equals_a_straight_run(interrupted_run):
    resumed = schemelab.run(CONFIG, interrupted_run, resume=True)
    straight = schemelab.run(CONFIG)
    assert np.array_equal(resumed.momentum, straight.momentum) and resumed.summary["steps"] == 80


@pytest.mark.parametrize("damage", ["truncate", "flip"])
def test_damaged_checkpoint_is_refused(interrupted_run, damage, cli, tmp_path):
    path = interrupted_run / "checkpoint.npz"
    data = bytearray(path.read_bytes())
    if damage == "truncate":
        data = data[: len(data) // 2]
    else:
        data[len(data) // 3] ^= 0xFF
    path.write_bytes(bytes(data))
    with pytest.raises(DamagedOutput, match="checkpoint.npz is damaged"):
        schemelab.run(CONFIG, interrupted_run, resume=True)
    outcome = cli("run", write_config(tmp_path), "-o", interrupted_run, "--resume")
    assert outcome.returncode == 2 and "--overwrite" in one_error_line(outcome)


@pytest.mark.parametrize("cut", [1500, 2500, 5000])
def test_truncated_fields_nc_is_refused(interrupted_run, cut):
    """netCDF reads the missing bytes of a truncated file as zeros, without an error (before the
    checksums, a file cut by 1500 bytes resumed with a wrong record); every record is checked against
    its CRC-32."""
    path = interrupted_run / "fields.nc"
    os.truncate(path, path.stat().st_size - cut)
    with pytest.raises(DamagedOutput, match="fields.nc record .* does not match its checksum"):
        schemelab.run(CONFIG, interrupted_run, resume=True)


@pytest.mark.parametrize("damage", ["torn row", "missing row"])
def test_damaged_diagnostics_is_refused(interrupted_run, damage):
    path = interrupted_run / "diagnostics.csv"
    lines = path.read_text().splitlines(keepends=True)
    if damage == "torn row":
        lines[10] = lines[10][: len(lines[10]) // 2] + "\n"
    else:
        del lines[10]
    path.write_text("".join(lines))
    with pytest.raises(DamagedOutput, match="diagnostics.csv"):
        schemelab.run(CONFIG, interrupted_run, resume=True)


def test_torn_last_row_after_the_checkpoint_is_dropped(interrupted_run):
    path = interrupted_run / "diagnostics.csv"
    path.write_text(path.read_text() + "41,0.205,0.6")  # a row cut short by a kill
    resumed = schemelab.run(CONFIG, interrupted_run, resume=True)
    assert list(resumed.diagnostics["step"]) == list(range(81))


def test_resume_to_an_earlier_time_is_refused(interrupted_run):
    with pytest.raises(ConfigError, match="time.t_end: got 0.1, before the run's time t = 0.2"):
        schemelab.run(CONFIG, interrupted_run, overrides=["time.t_end=0.1"], resume=True)


# --- bad input: one line, exit 2, no traceback -----------------------------------------------------------


@pytest.mark.parametrize("override,words", [
    ("domain.h=1e400", "domain.h: got inf; expected a finite number"),
    ("time.tau=5e-324", "more than the limit"),
    ("time.tau=1e-12", "t_end / tau = 4e+11 steps, more than the limit"),
    ("domain.h=1e-9", "cells, more than the limit"),
    ("time.output_every=1e300", "time.output_every"),
    ("time.tau=[0.1", "--set time.tau: is not valid YAML"),
    ("initial.0.density=1e-300", "initial[0].density: got 1e-300; must be at least"),
    ("scheme.congestion_projection.plugin=neighbor-qp", "did you mean 'neighbour-qp'?"),
    ("scheme.velocity_projection.pair=all", "did you mean 'pairs'?"),
    ("tme.tau=1", "did you mean 'time'?"),
])
def test_bad_input_is_one_line(tmp_path, cli, override, words):
    outcome = cli("run", write_config(tmp_path), "-o", tmp_path / "out", "--set", override)
    assert outcome.returncode == 2 and words in one_error_line(outcome)


def test_grid_too_large_in_2d_fails_before_allocating(tmp_path, cli):
    config = {"domain": {"lower": [-2.0, -2.0], "upper": [2.0, 2.0], "h": 1e-6}, "time": {"tau": 0.1, "t_end": 1.0},
              "initial": [{"shape": "disc", "center": [0.0, 0.0], "radius": 0.5, "density": 1.0}]}
    outcome = cli("run", write_config(tmp_path, config), "-o", tmp_path / "out")
    assert outcome.returncode == 2 and "1.6e+13 cells, more than the limit 1e+07" in one_error_line(outcome)
    assert not (tmp_path / "out").exists()


def test_yaml_1_2_floats_are_numbers(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump(CONFIG).replace("tau: 0.005", "tau: 5e-3"))
    assert "tau: 5e-3" in path.read_text()
    assert schemelab.load_config(path).tau == 0.005


def test_yaml_alias_bomb_is_refused_quickly(tmp_path, cli):
    bomb, previous = 'a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]\n', "a"
    for name in "bcdefghi":
        bomb += f"{name}: &{name} [" + ",".join([f"*{previous}"] * 9) + "]\n"
        previous = name
    path = tmp_path / "bomb.yaml"
    path.write_text(bomb + "domain: *i\n")
    start = time.perf_counter()
    outcome = cli("run", path, "-o", tmp_path / "out")
    assert outcome.returncode == 2 and "expands to more than" in one_error_line(outcome)
    assert time.perf_counter() - start < 5
    assert len(outcome.stderr) < 400


def test_non_utf8_file_is_one_line(tmp_path, cli):
    path = tmp_path / "latin1.yaml"
    path.write_bytes(yaml.safe_dump(CONFIG).encode() + "# caf\xe9\n".encode("latin-1"))
    outcome = cli("run", path, "-o", tmp_path / "out")
    assert outcome.returncode == 2 and "is not UTF-8 text" in one_error_line(outcome)


def test_patch_of_zero_mass_on_the_grid(tmp_path, cli):
    config = {"domain": {"lower": [-1.0, -1.0], "upper": [1.0, 1.0], "h": 0.1}, "time": {"tau": 0.1, "t_end": 1.0},
              "initial": [{"shape": "disc", "center": [0.0, 0.0], "radius": 1e-200, "density": 1.0}]}
    outcome = cli("run", write_config(tmp_path, config), "-o", tmp_path / "out")
    assert outcome.returncode == 2 and "initial[0]: patch has zero mass" in one_error_line(outcome)


def test_every_problem_at_once_with_an_invalid_domain():
    bad = {**CONFIG, "domain": {"lower": [1.0], "upper": [-1.0], "h": 0.01},
           "initial": [{"shape": "box", "lower": [0.0], "upper": [0.5], "density": 2.0}],
           "scheme": {"velocity_projection": {"plugin": "nope"}}}
    with pytest.raises(ConfigError) as info:
        schemelab.load_config(bad)
    paths = [path for path, _ in info.value.problems]
    assert {"domain.upper", "initial[0].density", "scheme.velocity_projection.plugin"} <= set(paths)


def test_unreachable_dask_scheduler_is_one_line(tmp_path, cli):
    import dask
    import distributed  # noqa: F401 - its configuration defaults must exist before dask.config.set

    study = tmp_path / "study.yaml"
    study.write_text(yaml.safe_dump({"title": "t", "base": str(write_config(tmp_path)), "cases": [{"time.tau": 0.005}]}))
    with dask.config.set({"distributed.comm.timeouts.connect": "1s"}):
        outcome = cli("study", study, "-o", tmp_path / "s", "--dask-scheduler", "tcp://127.0.0.1:9")
    assert outcome.returncode == 2 and "cannot reach the scheduler" in one_error_line(outcome)


# --- versions, provenance, start-up -----------------------------------------------------------------------


def test_version_everywhere(cli):
    assert schemelab.__version__ == cli("--version").stdout.split()[-1]
    done = subprocess.run([sys.executable, "-m", "schemelab", "--version"], capture_output=True, text=True)
    assert done.returncode == 0 and done.stdout.strip() == f"schemelab {schemelab.__version__}"


def test_config_yaml_and_fields_nc_record_where_the_run_came_from(tmp_path, cli):
    import xarray as xr

    config = write_config(tmp_path)
    assert cli("run", config, "-o", tmp_path / "out", "--set", "time.t_end=0.05", "--no-plot").returncode == 0
    recorded = yaml.safe_load((tmp_path / "out" / "config.yaml").read_text())
    assert {"python", "numpy", "scipy", "POT", "cvxpy", "matplotlib", "piqp", "qpsolvers"} <= set(recorded["versions"])
    assert recorded["provenance"]["overrides"] == ["time.t_end=0.05"]
    assert recorded["provenance"]["command"].startswith("schemelab run ")
    commit = recorded["provenance"]["git_commit"]
    assert commit is None or len(commit.split("+")[0]) == 40
    with xr.open_dataset(tmp_path / "out" / "fields.nc") as fields:
        assert fields.attrs["Conventions"] == "CF-1.8"
        assert fields.attrs["schemelab_version"] == schemelab.__version__
        assert yaml.safe_load(fields.attrs["schemelab_config"])["time"] == recorded["time"]
        for name in ("t", "x", "density", "momentum", "pressure"):
            assert fields[name].attrs["units"] and fields[name].attrs["long_name"]


def test_config_errors_and_the_plugin_list_do_not_import_the_solvers(tmp_path):
    heavy = ("ot", "cvxpy", "qpsolvers", "piqp", "osqp", "clarabel", "proxsuite", "scs", "highspy", "matplotlib")
    config = write_config(tmp_path)
    script = (f"import sys; from schemelab.cli import main; main(['plugins']); "
              f"main(['run', {str(config)!r}, '-o', {str(tmp_path / 'o')!r}, '--set', 'time.tau=0']); "
              f"print(sorted({{m.split('.')[0] for m in sys.modules}} & set({heavy!r})), file=sys.stderr)")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert done.stderr.strip().splitlines()[-1] == "[]"


def test_a_killed_study_takes_its_workers_with_it(tmp_path):
    import psutil

    long = write_config(tmp_path, {**CONFIG, "time": {"tau": 0.0005, "t_end": 20.0, "output_every": 1.0},
                                   "scheme": {"transport": {"outflow": "remove"}}})
    study = tmp_path / "study.yaml"
    study.write_text(yaml.safe_dump({"title": "t", "base": str(long), "cases": [{"time.tau": 0.0005},
                                                                             {"time.tau": 0.00025}]}))
    process = subprocess.Popen([sys.executable, "-m", "schemelab", "study", str(study), "-o", str(tmp_path / "s"),
                                "--jobs", "2", "-q"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 60
    workers = []
    while time.time() < deadline and len(workers) < 2:
        workers = [p for p in psutil.Process(process.pid).children(recursive=True) if "spawn" in " ".join(p.cmdline())]
        time.sleep(0.2)
    cases = list((tmp_path / "s" / "cases").glob("*/diagnostics.csv"))
    while time.time() < deadline and len(cases) < 2:
        time.sleep(0.2)
        cases = list((tmp_path / "s" / "cases").glob("*/diagnostics.csv"))
    assert len(workers) == 2 and len(cases) == 2
    process.kill()  # SIGKILL: no chance to clean up in the study process itself
    process.wait()
    gone, alive = psutil.wait_procs(workers, timeout=15)
    assert not alive
    for summary in (tmp_path / "s" / "cases").glob("*/summary.json"):
        assert json.loads(summary.read_text())["status"] == "interrupted", summary.read_text()[:300]


def test_a_run_calls_blas_on_one_thread():
    """A run's steps call BLAS on one thread, whatever the machine's cores (so its round-off is the same
    everywhere: two threads moved paper-example2-micro's grains by 9e-8 at t = 0.5, then 0.07 % in
    kinetic energy); the thread count is restored after the run."""
    from threadpoolctl import threadpool_info

    from schemelab.steps import Observer as StepObserver

    def blas_threads():
        return {lib["filepath"]: lib["num_threads"] for lib in threadpool_info() if lib["user_api"] == "blas"}

    seen = []

    class Observer(StepObserver):
        def congestion_input(self, density, ctx):
            seen.append(blas_threads())

    before = blas_threads()
    schemelab.run(CONFIG, None, observer=Observer())
    assert seen and all(threads == 1 for step in seen for threads in step.values())
    assert len(seen[0]) >= 2  # numpy's OpenBLAS and scipy's
    after = blas_threads()
    assert {k: after[k] for k in before} == before
