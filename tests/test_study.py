"""Study runner: sweeps, skipping finished cases, failures, Dask, and the pictures of schemelab plot."""

import csv
import shutil
import subprocess
import sys

import numpy as np
import pytest
import yaml
from PIL import Image

from schemelab.errors import ConfigError
from schemelab.study import load_study, run_study
from tests.conftest import blocks_1d

BASE = blocks_1d([(-0.5, -0.1, 1.0, 1.0), (0.1, 0.3, 1.0, -1.0)], h=0.02, tau=0.01, t_end=0.2, output_every=0.05)
SWEEP = {"product": {"scheme.congestion_projection.plugin": ["neighbour-qp", "isotonic-1d"],
                     "domain.h": [0.02, 0.01]}}
METRICS = ["conservation", {"metric": "sticky-blocks", "as": "exact", "times": [0.2]}, "max-density",
           {"metric": "reference-distance", "reference": {"domain.h": 0.01,
                                                          "scheme.congestion_projection.plugin": "isotonic-1d"}}]


def write_study(tmp_path, **changes):
    (tmp_path / "base.yaml").write_text(yaml.safe_dump(BASE))
    study = {"base": "base.yaml", "sweep": SWEEP, "metrics": METRICS,
             "report": {"plots": [{"x": "domain.h", "y": "exact.l1_density@0.2",
                                   "group": "scheme.congestion_projection.plugin", "logx": True}]}, **changes}
    path = tmp_path / "study.yaml"
    path.write_text("# a 2 x 2 sweep for the tests\n" + yaml.safe_dump(study))
    return path


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


NUMBERS = ("conservation.mass_drift", "exact.l1_density@0.2", "exact.l1_momentum@0.2", "max-density.max",
           "reference-distance.l1@0.2", "reference-distance.w2@0.2")


def test_sweep_runs_in_parallel_then_skips_finished_cases(tmp_path, cli):
    path, out = write_study(tmp_path), tmp_path / "out"
    done = cli("study", str(path), "-o", str(out), "--jobs", "2", "-q")
    assert done.returncode == 0, done.stderr
    rows = read_csv(out / "results.csv")
    assert len(rows) == 4 and {r["status"] for r in rows} == {"completed"}
    for row in rows:
        assert all(row[column] != "" for column in NUMBERS), row
        assert float(row["max-density.max"]) <= 1 + 1e-9
    finest = [r for r in rows if r["domain.h"] == "0.01" and r["scheme.congestion_projection.plugin"] == "isotonic-1d"]
    assert float(finest[0]["reference-distance.l1@0.2"]) == 0.0
    assert (out / "report.md").read_text().count("| neighbour-qp |") == 2
    (out / "plots" / "plot-1.png").unlink()
    replot = cli("plot", str(out))
    assert replot.returncode == 0, replot.stderr
    _check_image(out / "plots" / "plot-1.png")  # schemelab plot redraws a study's plots from results.csv

    again = cli("study", str(path), "-o", str(out), "-q")
    assert again.returncode == 0 and "4 already finished (skipped), 0 to run" in again.stdout
    assert read_csv(out / "results.csv") == rows

    shutil.rmtree(out / "cases" / rows[1]["case"])
    third = cli("study", str(path), "-o", str(out), "-q")
    assert third.returncode == 0 and "3 already finished (skipped), 1 to run" in third.stdout
    after = read_csv(out / "results.csv")
    for a, b in zip(rows, after):
        assert a["case"] == b["case"] and all(a[c] == b[c] for c in NUMBERS)


def test_a_failing_case_is_recorded_and_the_others_complete(tmp_path, cli):
    sweep = {"product": {"scheme.congestion_projection.plugin": ["neighbour-qp", "no-such-projector"],
                         "domain.h": [0.02]}}
    path, out = write_study(tmp_path, sweep=sweep, metrics=["conservation"], report={}), tmp_path / "out"
    done = cli("study", str(path), "-o", str(out), "-q")
    assert done.returncode == 3
    rows = {r["scheme.congestion_projection.plugin"]: r for r in read_csv(out / "results.csv")}
    assert rows["neighbour-qp"]["status"] == "completed"
    assert rows["no-such-projector"]["status"] == "failed"
    assert "unknown congestion_projection plugin 'no-such-projector'" in rows["no-such-projector"]["error"]
    assert "registered: " in rows["no-such-projector"]["error"]
    assert "Failed cases" in (out / "report.md").read_text()


def test_dask_local_cluster_gives_the_same_results(tmp_path):
    distributed = pytest.importorskip("distributed")
    path = write_study(tmp_path)
    local = run_study(path, tmp_path / "local", jobs=1, progress=False, log=lambda *a: None)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as c:
        remote = run_study(path, tmp_path / "dask", dask_scheduler=c.scheduler_address, progress=False,
                           log=lambda *a: None)
    assert local.ok and remote.ok
    by_case = {r["case"]: r for r in remote.rows}
    assert sorted(by_case) == sorted(r["case"] for r in local.rows)
    for row in local.rows:
        for column in NUMBERS:
            assert row[column] == by_case[row["case"]][column], column


def test_exclude_takes_a_list_of_alternatives(tmp_path):
    """``exclude: [{key: [a, b]}]`` leaves out the cases at a or b, as a report's ``where`` reads a list."""
    cases = load_study(write_study(tmp_path, exclude=[{"domain.h": [0.01, 0.5]}])).cases
    assert cases and all(c.parameters["domain.h"] != 0.01 for c in cases)
    assert len(cases) == len(load_study(write_study(tmp_path)).cases) / 2


def test_study_file_errors_name_the_key(tmp_path):
    with pytest.raises(ConfigError, match=r"sweep\.product\.domain\.h: expected a non-empty list"):
        load_study(write_study(tmp_path, sweep={"product": {"domain.h": 0.1}}))
    with pytest.raises(ConfigError, match=r"metrics\[0\]\.metric: unknown metric plugin 'nope'; registered: "):
        load_study(write_study(tmp_path, metrics=["nope"]))
    with pytest.raises(ConfigError, match=r"metrics\[0\]\.bogus: unknown option"):
        load_study(write_study(tmp_path, metrics=[{"metric": "sticky-blocks", "bogus": 1}]))
    with pytest.raises(ConfigError, match=r"sweep\.zip: lists of different lengths"):
        load_study(write_study(tmp_path, sweep={"zip": {"domain.h": [0.1, 0.2], "time.tau": [0.1]}}))
    with pytest.raises(ConfigError, match=r"colour: unknown key; accepted"):
        load_study(write_study(tmp_path, colour="red"))


def test_a_study_file_s_lists_are_read_by_the_schema_every_problem_at_once(tmp_path):
    """cases, sweep, exclude and metrics are declared in the study file's schema (StudyFile): each bad
    entry is named by its key path, and the schema's problems come with the readers' own (a zip of
    unequal lists, an unknown metric) in one error."""
    with pytest.raises(ConfigError) as error:
        load_study(write_study(tmp_path, cases={"grid": [{"name": "a"}, 3]}, exclude=[{"domain.h": 0.1}, "x"],
                               sweep={"zip": {"domain.h": [0.1, 0.2], "time.tau": [0.1]}}, metrics=["nope", 4]))
    assert error.value.problems == [
        ("cases.grid[1]", "expected a mapping of dotted keys (and name, only), got 3"),
        ("exclude[1]", "expected a non-empty mapping, got 'x'"),
        ("metrics[1]", "expected a string or a non-empty mapping, got 4"),
        ("sweep.zip", "lists of different lengths [1, 2]; zip needs equal ones"),
    ]
    with pytest.raises(ConfigError) as error:
        load_study(write_study(tmp_path, cases=5, metrics=["nope"]))
    assert error.value.problems[0] == ("cases", "expected a list of cases, or a mapping of group names to lists of "
                                                "cases, got 5")
    assert error.value.problems[1][0] == "metrics[0].metric"


def _check_image(path):
    with Image.open(path) as image:
        image.verify()
    with Image.open(path) as image:
        pixels = np.asarray(image.convert("L"), dtype=float)
        assert pixels.std() > 5, f"{path} looks blank"
        if path.suffix == ".gif":
            assert image.n_frames > 1


@pytest.mark.parametrize("dim", [1, 2])
def test_plot_writes_valid_non_blank_pictures_and_an_animation(tmp_path, dim, cli):
    import schemelab

    if dim == 1:
        config = BASE
    else:
        config = {"domain": {"lower": [-1.0, -1.0], "upper": [1.0, 1.0], "h": 0.1},
                  "time": {"tau": 0.05, "t_end": 0.3, "output_every": 0.05},
                  "initial": [{"shape": "box", "lower": [-0.6, -0.3], "upper": [-0.1, 0.3], "density": 1.0,
                               "velocity": [1.0, 0.0]},
                              {"shape": "disc", "center": [0.4, 0.0], "radius": 0.3, "density": 0.8,
                               "velocity": [-1.0, 0.0]}]}
    schemelab.run(config, tmp_path / "run")
    done = cli("plot", tmp_path / "run", "--times", "0,0.1,0.3", "--mp4", "--pressure-window", "0.1,0.3")
    assert done.returncode == 0, done.stderr
    for name in ("density.png", "pressure.png", "diagnostics.png", "density.gif"):
        _check_image(tmp_path / "run" / name)
    video = (tmp_path / "run" / "density.mp4").read_bytes()
    assert video[4:8] == b"ftyp" and len(video) > 2000
    if dim == 1:  # the options' handling does not depend on the dimension
        (tmp_path / "run" / "density.gif").unlink()
        assert cli("plot", tmp_path / "run", "--no-gif").returncode == 0
        assert not (tmp_path / "run" / "density.gif").exists()
        bad = cli("plot", tmp_path / "run", "--times", "0,x")
        assert bad.returncode == 2 and "not a comma-separated list of numbers" in bad.stderr


def test_snapshot_times_are_the_nearest_outputs():
    from schemelab.plot import choose_outputs

    times = np.arange(0, 12.01, 0.06)
    chosen = choose_outputs(times, [0, 1, 2, 5, 10, 12])
    np.testing.assert_allclose(times[chosen], [0, 1.02, 1.98, 4.98, 10.02, 12.0], atol=1e-9)
    with pytest.warns(UserWarning, match="no output near t = 30"):
        choose_outputs(times, [30])


def test_an_overshoot_shows_in_red(tmp_path):
    from schemelab.grid import Grid
    from schemelab.plot import plot_snapshots

    grid = Grid([0.0, 0.0], [1.0, 1.0], 0.05)
    density = np.full((1, *grid.shape), 0.5)
    momentum = np.zeros((1, *grid.shape, 2))

    def red_pixels(path):
        with Image.open(path) as image:
            rgb = np.asarray(image.convert("RGB"), dtype=int)
        return int(np.sum((rgb[..., 0] > 200) & (rgb[..., 1] < 60) & (rgb[..., 2] < 60)))

    plot_snapshots(grid, [0.0], density, momentum, tmp_path / "ok.png")
    density[0, 5:10, 5:10] = 1 + 1e-6
    plot_snapshots(grid, [0.0], density, momentum, tmp_path / "over.png")
    assert red_pixels(tmp_path / "over.png") > red_pixels(tmp_path / "ok.png") + 500


def test_ctrl_c_keeps_the_finished_cases(tmp_path, cli):
    import signal
    import time

    sweep = {"product": {"time.tau": [0.002, 0.0025, 0.004, 0.005, 0.008], "domain.h": [0.01]}}
    path, out = write_study(tmp_path, sweep=sweep, metrics=["conservation"], report={}), tmp_path / "out"
    # a shell that starts this suite in the background without job control leaves SIGINT ignored, and
    # the child would inherit that: give it the default disposition, as a terminal's Ctrl-C finds it
    process = subprocess.Popen([sys.executable, "-m", "schemelab.cli", "study", str(path), "-o", str(out), "-q"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.time() + 120
    while time.time() < deadline and process.poll() is None:
        if (out / "results.csv").is_file() and len(read_csv(out / "results.csv")) >= 1:
            break
        time.sleep(0.05)
    assert process.poll() is None, "the study ended before it could be interrupted; make its cases longer"
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=60)
    assert process.returncode == 130, stderr
    rows = read_csv(out / "results.csv")
    finished = [r for r in rows if r["status"] == "completed"]
    stopped = [r for r in rows if r["status"] != "completed"]
    # the case that was running has its row, as interrupted; the queued ones were not started
    assert 1 <= len(finished) < 5 and [r["status"] for r in stopped] == ["interrupted"], rows
    assert "study interrupted: 1 case(s) stopped" in stderr and f"{4 - len(finished)} not started" in stderr
    again = cli("study", str(path), "-o", str(out), "-q")
    assert again.returncode == 0
    assert f"{len(finished)} already finished (skipped), {5 - len(finished)} to run" in again.stdout
    assert {r["case"] for r in finished} <= {r["case"] for r in read_csv(out / "results.csv")}


def test_a_reference_matching_several_cases_is_the_one_on_the_same_grid(tmp_path, cli):
    """``reference: {projector: isotonic-1d}`` matches both grids: each case is compared to the
    isotonic-1d case of its own ``domain.h`` (the parameter those two differ in), so the reference
    cases are at distance 0 from themselves; a table's ``where`` keeps the matching rows only."""
    metrics = [{"metric": "reference-distance", "reference": {"scheme.congestion_projection.plugin": "isotonic-1d"}}]
    report = {"tables": [{"title": "fine", "where": {"domain.h": [0.01]},
                          "columns": ["scheme.congestion_projection.plugin", "domain.h", "reference-distance.l1@0.2"]}]}
    path, out = write_study(tmp_path, metrics=metrics, report=report), tmp_path / "out"
    assert cli("study", str(path), "-o", str(out), "-q").returncode == 0
    rows = read_csv(out / "results.csv")
    for row in rows:
        distance = float(row["reference-distance.l1@0.2"])
        assert (distance == 0.0) == (row["scheme.congestion_projection.plugin"] == "isotonic-1d"), row
    table = (out / "report.md").read_text().split("## fine")[1]
    assert "| 0.01 |" in table and "| 0.02 |" not in table


def test_one_value_matching_rule_for_references_where_and_ratios():
    """A metric's reference, a report's ``where`` and a ratio's ``to`` match values by one rule: numbers
    (and results.csv's text that reads as one) to 1e-12 relative, so ``where: {domain.h: 0.3}`` keeps a
    case whose h is 0.1 * 3 and a reference given as 0.3 finds it."""
    from schemelab.study.report import frame, ratio_column
    from schemelab.study.spec import row_matches, same_value

    h = 0.1 * 3  # 0.30000000000000004: str() differs from "0.3"
    assert str(h) != "0.3" and same_value(h, 0.3) and same_value(str(h), 0.3) and same_value("0.3", h)
    assert not same_value(0.3, 0.3 * (1 + 1e-9)) and not same_value("unequal", "identical")
    assert same_value(True, True) and not same_value(True, 1.0)
    rows = [{"domain.h": h, "variant": "a", "l1": 2.0}, {"domain.h": 0.6, "variant": "a", "l1": 4.0}]
    assert [row_matches(r, {"domain.h": 0.3}) for r in rows] == [True, False]
    assert [row_matches(r, {"domain.h": [0.6, 1.2]}) for r in rows] == [False, True]
    df = frame(rows)
    name = ratio_column(df, {"column": "l1", "to": {"domain.h": 0.3}})
    assert df[name].tolist() == [1.0, 2.0]


def test_a_study_is_a_dataframe_and_a_run_a_dataset(tmp_path):
    """schemelab.load_study gives results.csv as a DataFrame (the numbers exactly, the cases by id);
    Result.dataset and CaseOutputs.dataset hold the run's outputs with named dimensions, and the
    arrays of the Result are the dataset's own (no copy)."""
    import schemelab
    from schemelab.metrics import CaseOutputs
    from schemelab.study import run_study
    from schemelab.study.results import read_results

    study = {"title": "t", "base": blocks_1d([(-0.5, -0.1, 1.0, 1.0), (0.1, 0.5, 1.0, -1.0)], t_end=0.1),
             "sweep": {"product": {"domain.h": [0.05, 0.025]}}}
    path = tmp_path / "study.yaml"
    path.write_text(yaml.safe_dump(study))
    run_study(path, tmp_path / "out", jobs=1, progress=False, log=lambda *a: None)
    df = schemelab.load_study(tmp_path / "out")
    rows = read_results(tmp_path / "out")
    assert list(df.index) == [r["case"] for r in rows] and df["domain.h"].tolist() == [0.05, 0.025]
    assert df["conservation.mass_drift"].tolist() == [r["conservation.mass_drift"] for r in rows]
    case = CaseOutputs(tmp_path / "out" / "cases" / rows[0]["case"])
    ds = case.dataset
    assert ds["density"].dims == ("t", "x") and ds["momentum"].dims == ("t", "x", "component")
    np.testing.assert_array_equal(ds["x"].values, case.grid.axes[0])
    assert np.shares_memory(case.fields[1], ds["density"].values)
    result = schemelab.run(study["base"])
    assert result.dataset["density"].values is result.density or np.shares_memory(result.dataset["density"].values,
                                                                                     result.density)
    assert float(result.dataset["density"].sum(["x"]).isel(t=-1)) * result.grid.h == pytest.approx(0.8, rel=1e-12)


def test_next_names_the_case_at_the_following_value_and_orders_come_from_successive_distances(tmp_path):
    """``reference: {next: domain.h}``: each case is compared with the one at the next h of the sweep
    (the same other parameters: here time.tau, zipped with h, follows along), the finest with none
    (its metric error says so); on a common coarse grid the distance of h = 0.02 to 0.01 equals the
    distance computed directly from the two runs' densities."""
    from schemelab.distances import common_grid, l1_between, remap
    from schemelab.metrics import CaseOutputs
    from schemelab.study.spec import load_study as read

    metrics = [{"metric": "reference-distance", "as": "refinement", "reference": {"next": "domain.h"},
                "coarse_h": 0.04, "time": [0.1, 0.2]}]
    path = write_study(tmp_path, sweep={"zip": {"domain.h": [0.02, 0.01, 0.005], "time.tau": [0.01, 0.005, 0.0025]}},
                       metrics=metrics, report={"orders": [{"x": "domain.h", "y": "refinement.l1@0.2"}]})
    result = run_study(path, tmp_path / "out", jobs=2, progress=False, log=lambda *a: None)
    rows = {float(r["domain.h"]): r for r in result.rows}
    assert "is the last of its values" in rows[0.005]["metric_errors"]
    for h in (0.02, 0.01):
        assert float(rows[h]["refinement.l1_max"]) >= float(rows[h]["refinement.l1@0.2"]) > 0
    study = read(path)
    coarse_case, fine_case = (next(c for c in study.cases if c.parameters["domain.h"] == h) for h in (0.02, 0.01))
    a, b = (CaseOutputs(tmp_path / "out" / "cases" / c.case_id, c.parameters) for c in (coarse_case, fine_case))
    common = common_grid(a.grid, b.grid, 0.04)
    direct = l1_between(common, remap(a.grid, a.at(0.2)[0], common), common, remap(b.grid, b.at(0.2)[0], common))
    assert float(rows[0.02]["refinement.l1@0.2"]) == pytest.approx(direct, rel=1e-12)
    assert "Observed orders" in (tmp_path / "out" / "report.md").read_text()


def test_workers_share_the_cores_among_their_blas_threads(monkeypatch):
    """A study's worker processes get cores // jobs BLAS and OpenMP threads each (OpenBLAS threads spin
    while they wait, so two workers on two cores would each run two), and a setting of the user's stays."""
    import os

    from schemelab.study import execute

    monkeypatch.setattr(os, "cpu_count", lambda: 8)
    monkeypatch.delenv("OPENBLAS_NUM_THREADS", raising=False)
    monkeypatch.setenv("OMP_NUM_THREADS", "3")
    with execute._threads_per_worker(4):
        assert os.environ["OPENBLAS_NUM_THREADS"] == "2" and os.environ["OMP_NUM_THREADS"] == "3"
    assert "OPENBLAS_NUM_THREADS" not in os.environ and os.environ["OMP_NUM_THREADS"] == "3"
    with execute._threads_per_worker(16):
        assert os.environ["OPENBLAS_NUM_THREADS"] == "1"
