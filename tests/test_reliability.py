"""Issue 26's classes of defects, one test (or property) each: the lab writes only its own files and only
inside the output directory, resume continues only the same run from intact files, studies stop when
asked, and bad input is one line with exit 2 before the first step."""

import json
import os
import signal
import subprocess
import sys
import time

import netCDF4
import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

import schemelab
from schemelab.errors import ConfigError
from schemelab.output import DamagedOutput
from schemelab.rundir import LOCK, MANIFEST, RUN_FILES, temporary_name
from tests.conftest import blocks_1d

CONFIG = blocks_1d([(-0.6, -0.2, 1.0, 1.0), (0.1, 0.3, 1.0, -1.0)], h=0.02, tau=0.01, t_end=0.4, output_every=0.05)
SHORT = ["time.t_end=0.2"]


def write(path, data):
    path.write_text(yaml.safe_dump(data) if not isinstance(data, str) else data)
    return path


def one_error_line(outcome):
    lines = [line for line in outcome.stderr.splitlines() if not line.startswith("warning:")]
    assert "Traceback" not in outcome.stderr, outcome.stderr
    assert len(lines) == 1 and lines[0].startswith("error: "), outcome.stderr
    return lines[0]


def refused(outcome, *words):
    line = one_error_line(outcome)
    assert outcome.returncode == 2, outcome
    for word in words:
        assert word in line, line
    return line


@pytest.fixture
def config_file(tmp_path):
    return write(tmp_path / "input.yaml", CONFIG)


@pytest.fixture
def finished(tmp_path):
    """A run to t = 0.2 (checkpoint at its end), to be continued to t = 0.4."""
    out = tmp_path / "run"
    schemelab.run(CONFIG, out, overrides=SHORT)
    return out


# --- files: only the run's own, only inside DIR -----------------------------------------------------------


def test_files_the_lab_did_not_write_are_never_replaced_or_deleted(tmp_path, cli, config_file):
    out = tmp_path / "mine"
    out.mkdir()
    mine = {"config.yaml": "my input\n", "summary.json": "{}", "density.png": "my picture", "notes.txt": "notes"}
    for name, text in mine.items():
        (out / name).write_text(text)
    for extra in ([], ["--overwrite"]):
        line = refused(cli("run", config_file, "-o", out, *extra), "no schemelab run recorded")
        assert "already holds a run" not in line
    assert {name: (out / name).read_text() for name in mine} == mine
    # -o . --overwrite beside the user's own config.yaml
    (tmp_path / "here").mkdir()
    own = write(tmp_path / "here" / "config.yaml", CONFIG)
    before = own.read_text()
    cwd = os.getcwd()
    os.chdir(tmp_path / "here")
    try:
        refused(cli("run", "config.yaml", "-o", ".", "--overwrite"), "config.yaml")
    finally:
        os.chdir(cwd)
    assert own.read_text() == before


def test_overwrite_removes_exactly_the_files_the_run_recorded(tmp_path, cli, config_file):
    out = tmp_path / "run"
    assert cli("run", config_file, "-o", out, "--set", "time.t_end=0.1").returncode == 0
    assert cli("plot", out, "--no-gif").returncode == 0
    (out / "notes.txt").write_text("the user's")
    recorded = json.loads((out / MANIFEST).read_text())["files"]
    assert {"config.yaml", "fields.nc", "density.png", "pressure.png", "diagnostics.png"} <= set(recorded)
    assert cli("run", config_file, "-o", out, "--set", "time.t_end=0.1", "--overwrite", "--no-plot").returncode == 0
    assert (out / "notes.txt").read_text() == "the user's"
    assert not (out / "pressure.png").exists() and not (out / "density.png").exists()


def test_overwrite_removes_a_granular_run_s_grains_picture(tmp_path, cli):
    config = {"model": "granular", "domain": {"lower": [-1.0, -1.0], "upper": [1.0, 1.0], "h": 0.25},
              "time": {"tau": 0.01, "t_end": 0.02},
              "granular": {"groups": [{"shape": "box", "lower": [-0.5, -0.5], "upper": [0.5, 0.5], "count": 6}]}}
    path, out = write(tmp_path / "grains.yaml", config), tmp_path / "run"
    assert cli("run", path, "-o", out).returncode == 0 and (out / "grains.png").is_file()
    assert cli("run", path, "-o", out, "--overwrite", "--no-plot").returncode == 0
    assert not (out / "grains.png").exists()


WRITTEN = RUN_FILES + ("density.png",) + tuple(temporary_name(n) for n in ("config.yaml", "summary.json",
                                                                             "checkpoint.npz"))


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(names=st.lists(st.sampled_from(WRITTEN + (LOCK, MANIFEST)), min_size=1, max_size=3, unique=True),
       dangling=st.booleans())
def test_no_file_is_written_through_a_link(tmp_path_factory, names, dangling):
    """Links at any of the names a run writes (dangling or to a file outside): the run is refused naming
    a link, and nothing outside DIR is created or changed."""
    base = tmp_path_factory.mktemp("links")
    out, outside = base / "run", base / "outside"
    out.mkdir()
    outside.mkdir()
    for n, name in enumerate(names):
        target = outside / f"x{n}"
        if not dangling:
            target.write_text("outside")
        (out / name).symlink_to(os.path.relpath(target, out))
    with pytest.raises(ConfigError, match="is a symbolic link"):
        schemelab.run(CONFIG, out, overrides=SHORT)
    assert sorted(p.name for p in outside.iterdir()) == ([] if dangling else [f"x{n}" for n in range(len(names))])
    assert all(p.read_text() == "outside" for p in outside.iterdir())


def test_a_link_at_a_picture_is_refused_by_plot(finished, tmp_path, cli):
    (tmp_path / "elsewhere.png").write_text("keep")
    (finished / "pressure.png").symlink_to(tmp_path / "elsewhere.png")
    refused(cli("plot", finished), "pressure.png is a symbolic link")
    assert (tmp_path / "elsewhere.png").read_text() == "keep"


def test_empty_output_directory_is_refused(config_file, cli, tmp_path):
    refused(cli("run", config_file, "-o", ""), "-o: is empty")
    study = write(tmp_path / "s.yaml", {"base": str(config_file)})
    refused(cli("study", study, "-o", ""), "-o: is empty")
    with pytest.raises(ConfigError, match="is empty"):
        schemelab.run(CONFIG, "")


def study_file(tmp_path, config_file, **more):
    return write(tmp_path / "study.yaml", {"title": "t", "base": str(config_file),
                                            "sweep": {"product": {"time.tau": [0.01, 0.02]}}, **more})


@pytest.mark.parametrize("spec,words", [
    ({"plots": [{"x": "time.tau", "y": "wall_time", "file": "../../escape.png"}]}, "report.plots[0].file"),
    ({"plots": [{"x": "time.tau", "y": "wall_time", "file": "/tmp/escape.png"}]}, "report.plots[0].file"),
    ({"plots": [{"x": "time.tau", "y": "wall_tme"}]}, "unknown column 'wall_tme' (did you mean 'wall_time'?)"),
    ({"plots": [{"x": "time.tau", "y": "wall_time", "kind": "pie"}]}, "report.plots[0].kind: got 'pie'"),
    ({"tables": [{"columns": ["nosuch.metric"]}]}, "report.tables[0].columns: unknown column"),
    ({"tables": [{"colums": ["time.tau"]}]}, "report.tables[0].colums: unknown key (did you mean 'columns'?)"),
])
def test_report_specs_are_checked_before_anything_runs(tmp_path, cli, config_file, spec, words):
    refused(cli("study", study_file(tmp_path, config_file, report=spec), "-o", tmp_path / "out"), words)
    assert not (tmp_path / "out").exists() and not (tmp_path.parent / "escape.png").exists()


def test_runs_and_studies_are_not_mixed(tmp_path, cli, config_file, finished):
    study = study_file(tmp_path, config_file, metrics=["conservation"])
    refused(cli("study", study, "-o", finished), "holds a run")
    assert cli("study", study, "-o", tmp_path / "s", "-q").returncode == 0
    refused(cli("run", config_file, "-o", tmp_path / "s"), "holds a study")


def test_the_study_file_may_live_in_its_directory(tmp_path, cli, config_file):
    out = tmp_path / "s"
    out.mkdir()
    inside = study_file(out, config_file, metrics=["conservation"]).rename(out / "my-study.yaml")
    assert cli("study", inside, "-o", out, "-q").returncode == 0
    assert cli("study", out / "study.yaml", "-o", out, "-q").returncode == 0  # the lab's copy, run again
    own = out.parent / "other"
    own.mkdir()
    write(own / "study.yaml", yaml.safe_load(inside.read_text()))
    refused(cli("study", own / "study.yaml", "-o", own), "study.yaml, which no schemelab study wrote")


# --- resume continues only the same run, from intact files ------------------------------------------------


@pytest.mark.parametrize("name", ["checkpoint.npz", "fields.nc", "diagnostics.csv"])
def test_files_of_another_run_are_refused(tmp_path, finished, name):
    """Another run of the same configuration family (same grid, other velocities) to the same time."""
    other = tmp_path / "other"
    schemelab.run(CONFIG, other, overrides=[*SHORT, "initial.0.velocity=[0.5]"])
    (finished / name).write_bytes((other / name).read_bytes())
    words = {"checkpoint.npz": "written by another run", "fields.nc": "written by another run",
             "diagnostics.csv": "differ from those the run wrote"}[name]
    with pytest.raises(DamagedOutput, match=words):
        schemelab.run(CONFIG, finished, resume=True)


def test_an_edited_time_or_row_before_the_checkpoint_is_refused(finished):
    with netCDF4.Dataset(finished / "fields.nc", "a") as ds:
        ds["t"][3] = 123.0
    with pytest.raises(DamagedOutput, match="record 3 .* does not match its checksum"):
        schemelab.run(CONFIG, finished, resume=True)


def test_an_edited_diagnostics_value_before_the_checkpoint_is_refused(finished):
    path = finished / "diagnostics.csv"
    lines = path.read_text().splitlines(keepends=True)
    fields = lines[5].split(",")
    fields[2] = repr(float(fields[2]) * (1 + 1e-9))  # the mass of step 4
    lines[5] = ",".join(fields)
    path.write_text("".join(lines))
    with pytest.raises(DamagedOutput, match="rows 0..20 differ"):
        schemelab.run(CONFIG, finished, resume=True)


@pytest.mark.parametrize("content", [b"", b"0,0.0,1.0\n1,0.01,1.0\n", bytes(range(256)) * 8])
def test_a_diagnostics_file_that_is_not_one_is_one_line_on_resume_and_plot(finished, cli, config_file, content):
    (finished / "diagnostics.csv").write_bytes(content)
    refused(cli("run", config_file, "-o", finished, "--resume"), "diagnostics.csv")
    refused(cli("plot", finished, "--no-gif"), "diagnostics.csv")


@pytest.mark.parametrize("missing", ["checkpoint.npz", "config.yaml"])
def test_a_run_that_cannot_be_resumed_says_what_works(finished, cli, config_file, missing):
    (finished / missing).unlink()
    refused(cli("run", config_file, "-o", finished, "--resume"), missing, "--overwrite")
    assert cli("run", config_file, "-o", finished, "--overwrite", "--no-plot").returncode == 0


def test_resume_of_nothing_creates_nothing(tmp_path, cli, config_file):
    refused(cli("run", config_file, "-o", tmp_path / "a" / "b", "--resume"), "run without --resume")
    assert not (tmp_path / "a").exists()
    (tmp_path / "empty").mkdir()
    refused(cli("run", config_file, "-o", tmp_path / "empty", "--resume"), "run without --resume")


def test_plot_checks_the_records(finished, cli):
    path = finished / "fields.nc"
    path.write_bytes(path.read_bytes()[: path.stat().st_size - 700])
    refused(cli("plot", finished, "--no-gif"), "fields.nc", "checksum")


def test_wall_time_after_a_resume_is_the_whole_run_s(finished):
    first = json.loads((finished / "summary.json").read_text())
    resumed = schemelab.run(CONFIG, finished, resume=True).summary
    assert resumed["resumed_from_step"] == 20 and first["resumed_from_step"] is None
    assert resumed["wall_time"] == pytest.approx(resumed["wall_time_this_part"] + first["wall_time"], rel=0.2)
    assert resumed["wall_time"] > resumed["wall_time_this_part"]


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture],
          phases=[Phase.explicit, Phase.reuse, Phase.generate])  # a failure is reported as drawn, unshrunk
@given(name=st.sampled_from(["checkpoint.npz", "fields.nc", "diagnostics.csv", "config.yaml"]),
       where=st.floats(0.0, 0.999), how=st.sampled_from(["flip", "truncate", "zero"]))
def test_random_damage_is_refused_or_harmless(tmp_path_factory, name, where, how):
    """Damage anywhere in any file: resume refuses with a one-line error, or (damage that the run does not
    read, such as rows after the checkpoint) gives exactly the undamaged result. (A sweep of 156 damages,
    13 places × 3 kinds × 4 files, found no other outcome.)"""
    base = tmp_path_factory.mktemp("damage")
    out = base / "run"
    schemelab.run(CONFIG, out, overrides=SHORT)
    path = out / name
    data = bytearray(path.read_bytes())
    k = int(where * len(data))
    if how == "flip":
        data[k] ^= 0x5A
    elif how == "zero":
        data[k: k + 64] = bytes(len(data[k: k + 64]))
    else:
        data = data[:k]
    path.write_bytes(bytes(data))
    try:
        resumed = schemelab.run(CONFIG, out, resume=True)
    except (ConfigError, DamagedOutput) as exc:  # one line
        assert "\n" not in str(exc)
        return
    straight = schemelab.run(CONFIG)
    assert np.array_equal(resumed.density, straight.density) and np.array_equal(resumed.momentum, straight.momentum)


# --- studies stop when asked, and take their workers with them ----------------------------------------------


def _long_study(tmp_path, cases):
    long = write(tmp_path / "long.yaml", {**CONFIG, "time": {"tau": 0.0005, "t_end": 40.0, "output_every": 1.0},
                                          "scheme": {"transport": {"outflow": "remove"}}})
    return write(tmp_path / "study.yaml", {"title": "t", "base": str(long),
                                           "cases": [{"time.tau": 0.0005 / (k + 1)} for k in range(cases)]})


def _wait_for_cases(out, count, process, deadline):
    while time.time() < deadline and process.poll() is None:
        if len(list((out / "cases").glob("*/diagnostics.csv"))) >= count:
            return
        time.sleep(0.1)
    raise AssertionError("the cases did not start")


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT])
def test_a_signalled_study_stops_at_once_and_starts_nothing_new(tmp_path, sig):
    import psutil

    study, out = _long_study(tmp_path, 3), tmp_path / "s"
    process = subprocess.Popen([sys.executable, "-m", "schemelab", "study", str(study), "-o", str(out), "--jobs", "2",
                                "-q"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    _wait_for_cases(out, 2, process, time.time() + 90)
    children = psutil.Process(process.pid).children(recursive=True)
    process.send_signal(sig)
    _, stderr = process.communicate(timeout=90)
    assert process.returncode in (130, 143), stderr
    assert "study interrupted: 2 case(s) stopped" in stderr and "1 not started" in stderr, stderr
    assert not psutil.wait_procs(children, timeout=15)[1]
    rows = list(__import__("csv").DictReader(open(out / "results.csv")))
    assert sorted(r["status"] for r in rows) == ["interrupted", "interrupted"]
    assert len(list((out / "cases").iterdir())) == 2  # the queued case never started
    assert not list(out.rglob(LOCK))


def test_a_killed_study_leaves_every_case_s_record_and_no_orphan(tmp_path):
    import psutil

    study, out = _long_study(tmp_path, 3), tmp_path / "s"
    process = subprocess.Popen([sys.executable, "-m", "schemelab", "study", str(study), "-o", str(out), "--jobs", "2",
                                "-q"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _wait_for_cases(out, 2, process, time.time() + 90)
    children = psutil.Process(process.pid).children(recursive=True)
    process.kill()
    process.wait()
    assert not psutil.wait_procs(children, timeout=20)[1]  # workers and the resource tracker
    time.sleep(1.0)
    cases = list((out / "cases").iterdir())
    assert len(cases) == 2  # no worker took the queued case
    for case in cases:
        assert json.loads((case / "case.json").read_text())["status"] == "interrupted"
        assert json.loads((case / "summary.json").read_text())["status"] == "interrupted"
        assert not (case / LOCK).exists()


def test_metric_options_are_validated_like_any_option(tmp_path, cli, config_file):
    study = study_file(tmp_path, config_file, metrics=[{"metric": "sticky-blocks", "times": [float("nan")]}])
    refused(cli("study", study, "-o", tmp_path / "out"), "metrics[0].times", "finite")


def test_only_naming_an_unknown_group_or_entry_is_an_error(tmp_path, cli, config_file):
    cases = {"grid": [{"name": "fine", "domain.h": 0.01, "only": {"nosuchgroup": "y"}}, {"name": "coarse"}],
             "step": [{"name": "short", "only": {"grid": "fnie"}}]}
    line = refused(cli("study", write(tmp_path / "s.yaml", {"base": str(config_file), "cases": cases}),
                       "-o", tmp_path / "out"), "cases.grid[0].only.nosuchgroup: unknown group")
    assert "cases.step[0].only.grid: 'fnie' is not an entry of group grid (did you mean 'fine'?)" in line


# --- bad input: one line, exit 2, before the first step ---------------------------------------------------


@pytest.mark.parametrize("override,words", [
    ("time.tau.x=1", "time.tau.x: time.tau is 0.01, not a mapping"),
    ("domain.h.y.z=1", "domain.h.y: domain.h is 0.02, not a mapping"),
    ("model=grid", None),
    ("initial.0.velocity=[1e300]", "initial[0].velocity: |v| = 1e+300"),
    ("initial.0.velocity=[1" + "0" * 400 + "]", "integer of 401 digits is out of range"),
    ("domain.h=1" + "0" * 400, "out of range"),
    ("time.tau=" + "[" * 5000 + "]" * 5000, "--set time.tau"),
    ("scheme.congestion_projection.flux_tol=.nan", "finite numbers only"),
])
def test_overrides_that_are_not_values_of_the_configuration(tmp_path, cli, config_file, override, words):
    outcome = cli("run", config_file, "-o", tmp_path / "o", "--set", override, "--no-plot", "--set", "time.t_end=0.02")
    if words is None:
        assert outcome.returncode == 0
        outcome = cli("run", config_file, "-o", tmp_path / "p", "--set", "model=grid", "--set", "model.x=1")
        words = "model.x: model is 'grid', not a mapping"
    refused(outcome, words)


def test_huge_integers_and_deep_nesting_anywhere(tmp_path, cli, config_file, finished):
    big = write(tmp_path / "big.yaml", config_file.read_text().replace("h: 0.02", "h: 1" + "0" * 400))
    refused(cli("run", big, "-o", tmp_path / "o"), "integer of 401 digits")
    with pytest.raises(ConfigError, match="domain.h: an integer of 401 digits"):
        schemelab.load_config({**CONFIG, "domain": {**CONFIG["domain"], "h": 10**400}})
    deep = write(tmp_path / "deep.yaml", "domain: " + "[" * 5000 + "]" * 5000 + "\n")
    refused(cli("run", deep, "-o", tmp_path / "o"), "deep.yaml")
    (finished / "config.yaml").write_text("time: " + "{a: " * 3000 + "1" + "}" * 3000 + "\n")
    refused(cli("run", config_file, "-o", finished, "--resume"), "config.yaml")
    study = write(tmp_path / "s.yaml", "base: " + "[" * 200 + "]" * 200 + "\n")
    refused(cli("study", study, "-o", tmp_path / "so"), "nested deeper than 100")


def test_a_repeated_yaml_key_is_an_error(tmp_path, cli):
    text = yaml.safe_dump(CONFIG) + "domain: {lower: [-2], upper: [2], h: 0.1}\n"
    refused(cli("run", write(tmp_path / "twice.yaml", text), "-o", tmp_path / "o"), "duplicate key 'domain'",
            "line")


def test_a_large_configuration_without_aliases_is_read(tmp_path):
    """4 MB is the limit; a 1.6 MB list of grains is read (the alias limit counts only aliases' values)."""
    x = np.linspace(-3.9, 3.9, 200)
    points = [[round(float(a), 4), round(float(b), 4)] for a in x for b in x]
    config = {"model": "granular", "domain": {"lower": [-4.0, -4.0], "upper": [4.0, 4.0], "h": 0.5},
              "time": {"tau": 0.01, "t_end": 0.01},
              "granular": {"radius": 0.001, "groups": [{"shape": "points", "positions": points}]}}
    path = write(tmp_path / "big.yaml", yaml.safe_dump(config, default_flow_style=None))
    assert path.stat().st_size > 400_000
    assert schemelab.load_config(path).model_settings.grains.positions.shape == (40000, 2)


@pytest.mark.parametrize("every", [0, -7, 2.5, True])
def test_checkpoint_every_must_be_a_positive_whole_number(tmp_path, every, cli, config_file):
    with pytest.raises(ConfigError, match="--checkpoint-every: got"):
        schemelab.run(CONFIG, tmp_path / "o", checkpoint_every=every)
    if isinstance(every, int) and not isinstance(every, bool):
        refused(cli("run", config_file, "-o", tmp_path / "p", "--checkpoint-every", every), "--checkpoint-every")
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("velocity,words", [("[.nan]", "finite numbers only"), ("[1e300]", "|v| = 1e+300")])
def test_jko_velocity_is_checked(tmp_path, velocity, words):
    config = {"model": "jko-transport", "domain": {"lower": [0.0], "upper": [1.0], "h": 0.1},
              "time": {"tau": 0.01, "t_end": 0.1},
              "initial": [{"shape": "box", "lower": [0.2], "upper": [0.4], "density": 1.0}]}
    with pytest.raises(ConfigError, match=f"jko.velocity: .*{words.replace('|', '[|]').replace('+', '[+]')}"):
        schemelab.load_config(config, [f"jko.velocity={velocity}"])


GRAINS = {"model": "granular", "domain": {"lower": [-1.0, -1.0], "upper": [1.0, 1.0], "h": 0.25},
          "time": {"tau": 0.01, "t_end": 0.02}}


def test_overlapping_grains_of_one_points_group_are_refused():
    points = [[0.0, 0.0], [0.5, 0.5], [0.11, 0.0]]
    with pytest.raises(ConfigError, match=r"groups\[0\]: grains 0 and 2 overlap .* 0\.11 apart, less than 2r = 0\.2"):
        schemelab.load_config({**GRAINS, "granular": {"radius": 0.1, "groups": [{"shape": "points",
                                                                                  "positions": points}]}})
    points[2] = [0.2, 0.0]  # touching is allowed
    schemelab.load_config({**GRAINS, "granular": {"radius": 0.1, "groups": [{"shape": "points", "positions": points}]}})


def test_too_many_grains_are_refused_before_allocating():
    """10⁵ discs in a box that holds a few thousand: refused at once (it allocated for 80 s and died with
    std::bad_alloc); more grains than the limit: refused before placing any."""
    crowd = {"shape": "box", "lower": [-1.0, -1.0], "upper": [1.0, 1.0], "count": 100_000}
    with pytest.raises(ConfigError, match=r"100000 discs of radius 0\.1 .* do not fit: at most \d+ do"):
        schemelab.load_config({**GRAINS, "granular": {"groups": [crowd]}})
    with pytest.raises(ConfigError, match="more than the limit"):
        schemelab.load_config({**GRAINS, "granular": {"radius": 1e-5, "groups": [{**crowd, "count": 2_000_000}]}})


def test_bench_into_a_file_or_an_impossible_path_is_one_line(tmp_path, cli):
    (tmp_path / "afile").write_text("")
    for target, words in ((tmp_path / "afile", "is a file"), (tmp_path / "afile" / "sub", "cannot create")):
        line = refused(cli("bench", "-o", target), words)
        assert "summary.json" not in line


def test_a_signal_surfacing_as_another_exception_is_an_interruption(tmp_path, monkeypatch):
    """SIGINT inside a numba kernel comes out as ``SystemError: ... returned a result with an exception
    set``: the run's record says interrupted, not failed."""
    from schemelab import runner
    from schemelab_plugins.models.grid import FourStepGridModel

    real = FourStepGridModel.step

    def step(self, state, ctx):
        if ctx.step == 3:
            runner._active.signal = signal.SIGINT
            raise SystemError("<built-in function kernel> returned a result with an exception set")
        return real(self, state, ctx)

    monkeypatch.setattr(FourStepGridModel, "step", step)
    with pytest.raises(KeyboardInterrupt):
        schemelab.run(CONFIG, tmp_path / "o")
    assert json.loads((tmp_path / "o" / "summary.json").read_text())["status"] == "interrupted"


def test_plot_times_must_be_finite(finished, cli):
    outcome = cli("plot", finished, "--times", "nan")
    assert outcome.returncode == 2 and "finite" in outcome.stderr


def test_overrides_given_as_one_string_are_one_override():
    assert schemelab.load_config(CONFIG, "time.tau=0.02").tau == 0.02
    with pytest.raises(ConfigError, match="--set: got 3; expected a key.path=value string"):
        schemelab.load_config(CONFIG, [3])


def test_a_granular_velocity_crossing_the_domain_in_one_step_is_refused():
    group = {"shape": "box", "lower": [-0.5, -0.5], "upper": [0.5, 0.5], "count": 6, "velocity": [1e300, 0.0]}
    with pytest.raises(ConfigError, match=r"granular.groups\[0\].velocity: \|v\| = 1e\+300"):
        schemelab.load_config({**GRAINS, "granular": {"groups": [group]}})


def test_study_jobs_are_bounded(tmp_path, cli, config_file):
    study = study_file(tmp_path, config_file)
    refused(cli("study", study, "-o", tmp_path / "o", "--jobs", "1" + "0" * 400), "--jobs: got a number of 401 digits")
    refused(cli("study", study, "-o", tmp_path / "o", "--jobs", "0"), "--jobs: got 0")


def test_plot_of_a_study_checks_its_report_like_the_study(tmp_path, cli, config_file):
    study, out = study_file(tmp_path, config_file, metrics=["conservation"]), tmp_path / "s"
    assert cli("study", study, "-o", out, "-q").returncode == 0
    copy = yaml.safe_load((out / "study.yaml").read_text())
    copy["report"] = {"plots": [{"x": "time.tau", "y": "wall_time", "file": "../../escape.png"}]}
    write(out / "study.yaml", copy)
    refused(cli("plot", out), "report.plots[0].file")
    assert not (tmp_path.parent / "escape.png").exists()


def test_an_edited_manifest_cannot_point_overwrite_outside(finished, tmp_path, cli, config_file):
    (tmp_path / "precious.txt").write_text("keep")
    record = json.loads((finished / MANIFEST).read_text())
    record["files"].append("../precious.txt")
    (finished / MANIFEST).write_text(json.dumps(record))
    refused(cli("run", config_file, "-o", finished, "--overwrite"), MANIFEST, "damaged")
    assert (tmp_path / "precious.txt").read_text() == "keep"


@pytest.mark.slow
@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture],
          phases=[Phase.explicit, Phase.reuse, Phase.generate])
@given(sig=st.sampled_from([signal.SIGTERM, signal.SIGINT, signal.SIGKILL]), jobs=st.sampled_from([1, 2]),
       delay=st.floats(0.0, 4.0))
def test_random_signals_during_a_study(tmp_path_factory, sig, jobs, delay):
    """A signal at a random moment of a study: the study ends, no process of it outlives it, every case
    record says completed or interrupted (SIGKILL of a study in one process: the running case has none),
    and the same command then finishes the study with the results of an uninterrupted one."""
    import csv

    import psutil

    base = tmp_path_factory.mktemp("signals")
    config = write(base / "run.yaml", {**CONFIG, "time": {"tau": 0.002, "t_end": 1.0, "output_every": 0.25},
                                       "scheme": {"transport": {"outflow": "remove"}}})
    study = write(base / "study.yaml", {"title": "t", "base": str(config), "metrics": ["conservation"],
                                        "cases": [{"time.tau": tau} for tau in (0.002, 0.0025, 0.004)]})
    out = base / "s"
    command = [sys.executable, "-m", "schemelab", "study", str(study), "-o", str(out), "--jobs", str(jobs), "-q"]
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    time.sleep(delay)
    family = [process.pid]
    try:
        family += [child.pid for child in psutil.Process(process.pid).children(recursive=True)]
    except psutil.NoSuchProcess:
        pass
    process.send_signal(sig)
    process.communicate(timeout=120)
    alive = [pid for pid in family if psutil.pid_exists(pid) and psutil.Process(pid).status() != psutil.STATUS_ZOMBIE]
    assert not psutil.wait_procs([psutil.Process(pid) for pid in alive], timeout=30)[1]
    for case in (out / "cases").glob("*") if (out / "cases").is_dir() else []:
        record = case / "case.json"
        if record.is_file():
            assert json.loads(record.read_text())["status"] in ("completed", "interrupted")
        else:
            assert sig == signal.SIGKILL and jobs == 1
    done = subprocess.run(command, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    straight = base / "straight"
    assert subprocess.run([*command[:6], str(straight), "-q"], capture_output=True, timeout=300).returncode == 0

    def scores(directory):
        rows = csv.DictReader(open(directory / "results.csv"))
        return {row["case"]: {k: v for k, v in row.items() if k.startswith("conservation.")} for row in rows}

    assert scores(out) == scores(straight)


# --- stale results are visible (issue 27's item 8) --------------------------------------------------------


def test_cases_computed_by_other_code_are_counted_and_rerun_on_request(tmp_path, cli, config_file):
    from schemelab.provenance import code_identity

    study, out = study_file(tmp_path, config_file, metrics=["conservation"]), tmp_path / "s"
    assert cli("study", study, "-o", out, "-q").returncode == 0
    identity = code_identity()
    records = sorted((out / "cases").glob("*/case.json"))
    assert all({k: json.loads(r.read_text())[k] for k in identity} == identity for r in records)
    old = json.loads(records[0].read_text())
    write(records[0], json.dumps({**old, "schemelab": "0.0.1", "commit": "f" * 40}))
    again = cli("study", study, "-o", out, "-q")
    assert again.returncode == 0 and "2 already finished (skipped), 0 to run" in again.stdout
    assert "1 of the 2 finished cases were computed by other code (1 by schemelab 0.0.1 at ffffffffffff" in again.stdout
    rows = {r["case"]: r for r in __import__("csv").DictReader(open(out / "results.csv"))}
    assert rows[records[0].parent.name]["schemelab_version"] == "0.0.1"
    assert "Computed by schemelab 0.0.1 at ffffffffffff (1 case); schemelab" in (out / "report.md").read_text()
    rerun = cli("study", study, "-o", out, "-q", "--rerun-stale")
    assert rerun.returncode == 0 and "1 already finished (skipped), 1 to run" in rerun.stdout
    assert "computing them again (--rerun-stale)" in rerun.stdout
    assert {k: json.loads(records[0].read_text())[k] for k in identity} == identity


def test_a_metric_is_computed_again_when_its_reference_is_run_again(tmp_path, cli, config_file):
    """A value cached against an earlier run of the reference must not be reported beside the new run
    (a likely cause of issue 27's W2 of 0.981 and 0.994 "on the same two runs")."""
    import csv
    import shutil

    metrics = [{"metric": "reference-distance", "reference": {"time.tau": 0.01}, "time": 0.2}]
    study, out = study_file(tmp_path, config_file, metrics=metrics), tmp_path / "s"
    assert cli("study", study, "-o", out, "-q").returncode == 0
    rows = {r["time.tau"]: r for r in csv.DictReader(open(out / "results.csv"))}
    reference = out / "cases" / rows["0.01"]["case"]
    # the reference is run again by other code: here, another initial velocity under the same case id
    config = yaml.safe_load((reference / "config.yaml").read_text())
    config["initial"][0]["velocity"] = [0.5]
    shutil.rmtree(reference)
    schemelab.run({k: v for k, v in config.items() if k not in ("versions", "provenance")}, reference)
    write(reference / "case.json", json.dumps({"status": "completed", "error": None, "wall_time": 0.1}))
    assert cli("study", study, "-o", out, "-q").returncode == 0
    again = {r["time.tau"]: r for r in csv.DictReader(open(out / "results.csv"))}
    assert again["0.02"]["reference-distance.l1@0.2"] != rows["0.02"]["reference-distance.l1@0.2"]


def test_w2_of_the_paper_s_size_is_the_same_number_twice():
    """Two densities on Example 2's grid (h = 0.3, 267² cells, ~8500 occupied, summed into at most 3000
    blocks for POT's emd): the same W2 (and bound) on two evaluations, from fresh copies of the arrays."""
    from schemelab.distances import w2_between
    from schemelab.grid import Grid

    grid = Grid([-40.05, -40.05], [40.05, 40.05], 0.3)
    x = grid.flat_centres
    rng = np.random.default_rng(7)

    def clouds(left, right):
        rho = np.exp(-((x[:, 0] - left) ** 2 + x[:, 1] ** 2) / 30) + np.exp(-((x[:, 0] - right) ** 2 + x[:, 1] ** 2) / 50)
        return np.minimum(rho, 1.0) * (rho > 0.05) * rng.uniform(0.8, 1.0, size=rho.size)

    a, b = clouds(-10.0, 12.0), clouds(-9.0, 11.0)
    first = w2_between(grid, a, grid, b)
    second = w2_between(grid, a.copy(), grid, b.copy())
    assert first == second and first[1] > 0  # blocks were needed: the bound is part of the answer


def test_the_sticky_block_solution_refuses_a_time_that_is_not_finite():
    from schemelab.exact import sticky_blocks

    blocks = [(-0.6, -0.2, 1.0), (0.1, 0.3, -1.0)]
    with pytest.raises(ValueError, match="finite time"):
        sticky_blocks(blocks, float("nan"))
    clusters, collisions = sticky_blocks(blocks, 10.0)  # one collision, then no contact ever: it ends
    assert len(clusters) == 1 and collisions == [pytest.approx(0.15)]


def test_a_patch_s_cells_are_those_of_the_whole_grid_computation():
    """box_cells / disc_cells (a patch's own cells) give bitwise the fractions of the whole-grid
    computation on those cells and cover every cell it covers (random boxes in 1D-3D, discs in 2D)."""
    from schemelab.grid import Grid
    from schemelab.initial import _snap, box_cells, disc_cells

    rng = np.random.default_rng(11)
    for dim, h in ((1, 0.05), (2, 0.05), (3, 0.1)):
        grid = Grid([-1.0] * dim, [1.0] * dim, h)
        for _ in range(40):
            lower = rng.uniform(-1.0, 0.9, dim)
            upper = lower + rng.uniform(0.01, 0.8, dim)
            cells, fraction = box_cells(grid, lower, upper)
            whole = np.ones(grid.shape)
            for k, axis in enumerate(grid.axes):  # the product of 1D overlaps on every cell
                overlap = _snap(np.clip(np.minimum(axis + h / 2, upper[k]) - np.maximum(axis - h / 2, lower[k]),
                                        0.0, None) / h)
                whole = whole * overlap.reshape([-1 if j == k else 1 for j in range(dim)])
            whole = whole.reshape(-1)
            assert np.array_equal(whole[cells], fraction) and not whole[np.setdiff1d(np.arange(grid.size), cells)].any()
    grid = Grid([-1.0, -1.0], [1.0, 1.0], 0.05)
    for _ in range(40):
        centre, radius = rng.uniform(-0.5, 0.5, 2), rng.uniform(0.01, 0.5)
        cells, fraction = disc_cells(grid, centre, radius)
        assert fraction.sum() * grid.h**2 == pytest.approx(np.pi * radius**2, rel=1e-12)  # the exact area
        inner = np.flatnonzero(np.linalg.norm(grid.flat_centres - centre, axis=1) < radius - grid.h)
        assert np.isin(inner, cells).all()


def test_a_temporary_left_by_a_killed_resume_is_replaced_not_refused(finished):
    for name in ("diagnostics.csv.tmp", "fields.nc.tmp", "summary.json.tmp", "checkpoint.tmp.npz"):
        (finished / name).write_text("left by a killed process")
    resumed = schemelab.run(CONFIG, finished, resume=True)
    assert resumed.summary["status"] == "completed"
    assert not any((finished / name).exists() for name in ("diagnostics.csv.tmp", "fields.nc.tmp",
                                                           "summary.json.tmp", "checkpoint.tmp.npz"))
    assert not [n for n in json.loads((finished / MANIFEST).read_text())["files"] if ".tmp" in n]
