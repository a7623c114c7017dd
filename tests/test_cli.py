"""The command line and the outputs a run leaves: what a user loads, plots and compares."""

import csv
import json

import numpy as np
import pytest
import xarray as xr
import yaml

import schemelab

STUDY = "studies/quickstart-collision-1d.yaml"


def test_run_writes_every_output(tmp_path, cli):
    out = tmp_path / "run"
    done = cli("run", STUDY, "-o", str(out), "--set", "time.t_end=0.15")
    assert done.returncode == 0, done.stderr
    config = yaml.safe_load((out / "config.yaml").read_text())
    assert config["time"]["t_end"] == pytest.approx(0.15)
    assert config["scheme"]["congestion_projection"]["plugin"] == "neighbour-qp"
    assert {"schemelab", "numpy", "piqp", "qpsolvers"} <= set(config["versions"])
    with open(out / "diagnostics.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 16  # step 0 and 15 steps
    for column in ("step", "t", "mass", "momentum_x", "kinetic_energy", "max_density", "active_cells",
                   "time_velocity_projection", "time_transport", "time_congestion_projection",
                   "time_reconstruction", "projection_com_shift"):
        assert column in rows[0]
    fields = xr.open_dataset(out / "fields.nc")
    assert fields["density"].dims == ("t", "x") and fields["momentum"].dims == ("t", "x", "component")
    assert fields.sizes["x"] == 200 and fields.sizes["t"] == 4  # t = 0, 0.05, 0.1, 0.15
    np.testing.assert_allclose(fields["t"], [0, 0.05, 0.1, 0.15], atol=1e-12)
    assert float(fields["density"].sum("x")[-1]) * 0.01 == pytest.approx(0.8, rel=1e-13)
    fields.close()
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "completed" and summary["steps"] == 15
    assert summary["largest_max_density"] <= 1 + 1e-9
    picture = (out / "density.png").read_bytes()
    assert picture[:8] == b"\x89PNG\r\n\x1a\n" and len(picture) > 10_000


def test_fields_nc_layout_in_2d(tmp_path):
    config = {"domain": {"lower": [0.0, 0.0], "upper": [2.0, 1.0], "h": 0.25},
              "time": {"tau": 0.1, "t_end": 0.2},
              "initial": [{"shape": "disc", "center": [1.0, 0.5], "radius": 0.3, "density": 0.8,
                           "velocity": [0.5, 0.0]}]}
    result = schemelab.run(config, tmp_path)
    assert result.density.shape == (3, 8, 4) and result.momentum.shape == (3, 8, 4, 2)
    assert result.grid.centres.shape == (8, 4, 2)
    fields = xr.open_dataset(tmp_path / "fields.nc")
    assert fields["density"].dims == ("t", "y", "x")
    np.testing.assert_array_equal(fields["density"].values, np.transpose(result.density, (0, 2, 1)))
    np.testing.assert_array_equal(fields["momentum"].sel(component="x").values,
                                  np.transpose(result.momentum[..., 0], (0, 2, 1)))
    fields.close()


@pytest.mark.parametrize(
    "args,words",
    [
        (["--set", "scheme.congestion_projection.plugin=nope"],
         "registered: entropic-ot, exact-ot, isotonic-1d, neighbour-lp, neighbour-qp, neighbour-qp-com, none"),
        (["--set", "time.tau=0"], "time.tau"),
        (["--set", "initial.0.density=2"], "initial[0].density"),
        (["--set", "scheme.velocity_projection.c=1"], "scheme.velocity_projection.c"),
        (["--set", "domain"], "key.path=value"),
    ],
)
def test_bad_input_is_one_line_without_traceback(tmp_path, cli, args, words):
    done = cli("run", STUDY, "-o", str(tmp_path / "x"), *args)
    assert done.returncode == 2
    lines = [line for line in done.stderr.splitlines() if not line.startswith("warning:")]
    assert len(lines) == 1 and lines[0].startswith("error: ") and words in lines[0]
    assert "Traceback" not in done.stderr


def test_missing_file_is_reported(tmp_path, cli):
    done = cli("run", str(tmp_path / "none.yaml"), "-o", str(tmp_path / "x"))
    assert done.returncode == 2 and "does not exist" in done.stderr


def test_scheme_failure_is_one_line_with_step_and_time(tmp_path, cli):
    done = cli("run", STUDY, "-o", str(tmp_path / "x"), "--set", "initial.0.velocity=[-10.0]",
                         "--set", "time.t_end=0.1")
    assert done.returncode == 1
    assert "leaves the domain" in done.stderr and "step" in done.stderr and "Traceback" not in done.stderr
    summary = json.loads((tmp_path / "x" / "summary.json").read_text())
    assert summary["status"] == "failed" and "leaves the domain" in summary["error"]
