"""Checkpoints and resume: a run killed with SIGKILL at a random moment and resumed gives the same results."""

import csv
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import xarray as xr
import yaml

import schemelab
from schemelab.errors import ConfigError
from tests.conftest import blocks_1d

CONFIG_1D = blocks_1d([(-0.6, -0.2, 1.0, 1.0), (0.1, 0.3, 1.0, -1.0)], h=0.005, tau=0.0025, t_end=0.5,
                      output_every=0.05, scheme={"transport": {"outflow": "remove"}})
CONFIG_2D = {
    "domain": {"lower": [-1.0, -1.0], "upper": [1.0, 1.0], "h": 0.05},
    "time": {"tau": 0.0125, "t_end": 0.5, "output_every": 0.05},
    "scheme": {"transport": {"outflow": "remove"}},
    "initial": [{"shape": "box", "lower": [-0.55, -0.25], "upper": [-0.05, 0.2], "density": 0.9,
                 "velocity": [1.0, 0.2]},
                {"shape": "disc", "center": [0.3, 0.0], "radius": 0.25, "density": 1.0, "velocity": [-1.0, 0.0]}],
}
CONFIG_ELASTIC = {**CONFIG_1D, "scheme": {"transport": {"outflow": "remove"}, "reconstruction": {"plugin": "momentum"}},
                  "restitution": 1.0}
CONFIG_GRAINS = {
    "model": "granular",
    "domain": {"lower": [-3.0, -2.0], "upper": [3.0, 2.0], "h": 0.2},
    "time": {"tau": 0.01, "t_end": 3.0, "output_every": 0.1},
    "restitution": 0.5,
    "granular": {"radius": 0.1, "groups": [
        {"shape": "box", "lower": [0.2, -1.0], "upper": [2.2, 1.0], "count": 60, "velocity": [-1.0, 0.0], "seed": 3},
        {"shape": "disc", "center": [-1.5, 0.0], "radius": 1.0, "count": 60, "velocity": [2.0, 0.0], "seed": 4}]},
}


def cli(*args, **kwargs):
    return [sys.executable, "-m", "schemelab.cli", *args]


def read_rows(directory):
    with open(directory / "diagnostics.csv", newline="") as f:
        return [{k: v for k, v in row.items() if not k.startswith("time_")} for row in csv.DictReader(f)]


@pytest.mark.parametrize("config", [CONFIG_1D, CONFIG_2D, CONFIG_ELASTIC, CONFIG_GRAINS],
                         ids=["1d", "2d", "1d-restitution", "granular"])
def test_sigkill_then_resume_is_bit_for_bit(tmp_path, config):
    path = tmp_path / "config.yaml"
    path.write_text(yaml.safe_dump(config))
    reference, killed = tmp_path / "reference", tmp_path / "killed"
    schemelab.run(path, reference)
    n_rows = len(read_rows(reference))

    rng = np.random.default_rng(len(config.get("initial", [])))  # the kill lands anywhere; seeded, to replay a failure
    kill_after = int(rng.integers(5, n_rows - 5))
    process = subprocess.Popen(cli("run", str(path), "-o", str(killed), "-q", "--no-plot", "--checkpoint-every", "7"),
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while time.time() < deadline and process.poll() is None:
        csv_path = killed / "diagnostics.csv"
        if csv_path.exists() and csv_path.read_text().count("\n") > kill_after:
            time.sleep(rng.uniform(0, 0.05))
            break
        time.sleep(0.005)
    assert process.poll() is None, "the run ended before it could be killed; make it longer"
    os.kill(process.pid, signal.SIGKILL)
    process.wait()
    with xr.open_dataset(killed / "fields.nc") as partial:  # readable after the kill, whole records only
        assert partial.sizes["t"] >= 1 and np.isfinite(partial["t"].values).all()
        assert np.isfinite(partial["density"].values).all()
    with open(killed / "diagnostics.csv", newline="") as f:  # whole rows only
        assert all(None not in row.values() for row in csv.DictReader(f))

    done = subprocess.run(cli("run", str(path), "-o", str(killed), "-q", "--no-plot", "--resume"),
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    with xr.open_dataset(reference / "fields.nc") as a, xr.open_dataset(killed / "fields.nc") as b:
        assert np.array_equal(a["t"].values, b["t"].values)
        assert np.array_equal(a["density"].values, b["density"].values)
        assert np.array_equal(a["momentum"].values, b["momentum"].values)
        assert np.array_equal(a["pressure"].values, b["pressure"].values)
    rows = read_rows(killed)
    assert [int(r["step"]) for r in rows] == list(range(n_rows))  # no duplicates, no gaps
    assert rows == read_rows(reference)


def test_resume_continues_further_and_refuses_another_grid(tmp_path):
    short = schemelab.run(CONFIG_1D, tmp_path, overrides=["time.t_end=0.1"])
    longer = schemelab.run(CONFIG_1D, tmp_path, overrides=["time.t_end=0.2"], resume=True)
    straight = schemelab.run(CONFIG_1D, None, overrides=["time.t_end=0.2"])
    assert short.summary["steps"] == 40 and longer.summary["steps"] == 80
    assert np.array_equal(longer.density, straight.density)
    np.testing.assert_array_equal(longer.diagnostics["momentum_x"], straight.diagnostics["momentum_x"])
    with pytest.raises(ConfigError, match="domain: differs from the run"):
        schemelab.run(CONFIG_1D, tmp_path, overrides=["domain.h=0.01"], resume=True)
    with pytest.raises(ConfigError, match="no run to resume"):
        schemelab.run(CONFIG_1D, tmp_path / "empty", resume=True)


def test_an_interrupted_study_case_continues_from_its_checkpoint(tmp_path):
    """A study case interrupted by this code continues from its checkpoint (its summary says from which
    step) and ends bit for bit as an uninterrupted run; interrupted under another commit, it starts over."""
    import json

    from schemelab.output import write_atomic
    from schemelab.provenance import code_identity
    from schemelab.study import run_study
    from schemelab.study.spec import load_study

    study = tmp_path / "study.yaml"
    study.write_text(yaml.safe_dump({"title": "resume", "base": CONFIG_1D, "cases": [{"name": "blocks"}],
                                     "metrics": ["conservation"]}))
    (case,) = load_study(study).cases
    directory = tmp_path / "out" / "cases" / case.case_id
    straight = schemelab.run(case.config, None)
    for commit, resumed in ((code_identity()["commit"], 100), ("another commit", None)):
        schemelab.run(case.config, directory, overrides=["time.t_end=0.25"], overwrite=True)  # checkpoint at step 100
        write_atomic(directory / "case.json", json.dumps({"status": "interrupted", "error": "interrupted (a test)",
                                                          "wall_time": 1.0, **code_identity(), "commit": commit}))
        assert run_study(study, tmp_path / "out", jobs=1, progress=False, log=lambda *a: None).ran == 1
        summary = json.loads((directory / "summary.json").read_text())
        assert summary["status"] == "completed" and summary["resumed_from_step"] == resumed
        with xr.open_dataset(directory / "fields.nc") as fields:
            assert np.array_equal(fields["density"].values, straight.density)


def test_a_study_case_whose_worker_was_killed_continues_from_its_checkpoint(tmp_path):
    """A worker killed outright (SIGKILL, as the OOM killer does) records nothing at its end; the case's
    record written when it started (status ``started``, this code's version and commit) lets the next
    run of the study continue the case from its checkpoint instead of starting it over."""
    import json

    import psutil

    from schemelab.study import run_study

    config = {**CONFIG_1D, "time": {"tau": 0.00025, "t_end": 0.35, "output_every": 0.05}}  # 1400 steps
    study = tmp_path / "study.yaml"
    study.write_text(yaml.safe_dump({"title": "killed", "base": config, "cases": [{"name": "blocks"}],
                                     "metrics": ["conservation"]}))
    out = tmp_path / "out"
    process = subprocess.Popen([sys.executable, "-m", "schemelab", "study", str(study), "-o", str(out), "--jobs", "2",
                                "-q"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 90

    def steps_done():
        rows = list((out / "cases").glob("*/diagnostics.csv"))
        return len(rows[0].read_text().splitlines()) - 1 if rows else 0

    while steps_done() < 700 and time.time() < deadline and process.poll() is None:  # checkpoints at 200, 400, 600
        time.sleep(0.05)
    (directory,) = (out / "cases").iterdir()
    worker = psutil.Process(int((directory / ".schemelab.lock").read_text().split()[0]))  # the case's run
    assert worker.ppid() == process.pid
    worker.kill()  # the study sees its pool broken and stops; the killed worker wrote no outcome
    assert process.wait(timeout=60) != 0
    record = json.loads((directory / "case.json").read_text())
    assert record["status"] == "started"
    assert run_study(study, out, jobs=1, progress=False, log=lambda *a: None).ran == 1
    summary = json.loads((directory / "summary.json").read_text())
    assert summary["status"] == "completed" and summary["resumed_from_step"] >= 600
    assert json.loads((directory / "case.json").read_text())["status"] == "completed"
