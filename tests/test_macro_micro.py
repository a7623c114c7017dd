"""The macroscopic scheme against the granular model: the distances, the sticky-block law for rods,
and the coarse macro–micro studies of Examples 1 and 2 (the full ones are slow)."""

import math
from pathlib import Path

import numpy as np
import pytest
from schemelab_plugins.metrics.macro_micro import CURVES, CURVES_PLOT, SNAPSHOTS
from schemelab_plugins.metrics.sticky_blocks import StickyBlocks

from schemelab import run
from schemelab.distances import block_means, w2_between
from schemelab.grid import Grid
from schemelab.initial import box_fraction
from schemelab.metrics import CaseOutputs
from schemelab.study import run_study
from schemelab.study.results import read_results

STUDIES = Path(__file__).resolve().parent.parent / "studies"


def test_w2_of_a_translation_and_its_bound_on_blocks():
    """A box moved by (0.3, 0.2) (whole cells): W2 is the length of the move, exactly on cells and
    within the stated bound on blocks of cells."""
    grid = Grid([0.0, 0.0], [2.0, 2.0], 0.05)
    a = box_fraction(grid, [0.2, 0.2], [0.8, 0.6])
    b = box_fraction(grid, [0.5, 0.4], [1.1, 0.8])
    shift = math.hypot(0.3, 0.2)
    w2, bound = w2_between(grid, a, grid, b, max_cells=2000)
    assert bound == 0 and w2 == pytest.approx(shift, rel=1e-9)
    w2, bound = w2_between(grid, a, grid, b, max_cells=30)
    assert bound > 0 and abs(w2 - shift) <= bound
    means = block_means(grid, a, 3)
    assert means.sum() * (3 * grid.h) ** 2 == pytest.approx(a.sum() * grid.cell_volume, rel=1e-13)


def test_rods_filling_blocks_follow_the_sticky_block_solution(tmp_path):
    """Three blocks of 50 touching rods each, e = 0 (the granular case of collisions-1d-projectors):
    momentum exact; each collision is resolved at the end of its step, so a cluster is at most
    τ·|Δv| away from the exact one for each velocity change: L1 ≤ 2 τ Σ|Δv| · ρ."""
    tau = 0.0025
    blocks = [(-0.7, -0.5, 2.0), (-0.3, -0.1, 1.0), (0.1, 0.3, -1.0)]
    config = {"model": "granular", "domain": {"lower": [-1.0], "upper": [1.0], "h": 0.01},
              "time": {"tau": tau, "t_end": 0.6, "output_every": 0.05},
              "granular": {"radius": 0.002, "groups": [{"shape": "box", "lower": [lo], "upper": [hi], "count": 50,
                                                        "velocity": [v]} for lo, hi, v in blocks]}}
    run(config, tmp_path / "rods", progress=False)
    values = StickyBlocks(StickyBlocks.Options(times=[0.3, 0.6])).compute(CaseOutputs(tmp_path / "rods"), None)
    assert values["collisions"] == 2
    assert values["momentum_error"] < 1e-12
    # velocity changes of the exact solution: blocks 2 and 3 stop (1 + 1), then all move at 2/3 (4/3 + 2/3 + 2/3)
    changes = 1 + 1 + 4 / 3 + 2 / 3 + 2 / 3
    assert values["l1_density@0.6"] <= 2 * tau * changes


@pytest.fixture(scope="module")
def example2_coarse(tmp_path_factory):
    """The coarse Example 2 macro-micro study, run once with one job for the tests of this module."""
    output = tmp_path_factory.mktemp("macro-micro") / "paper-example2-micro-coarse"
    return run_study(STUDIES / "paper-example2-micro-coarse.yaml", output, jobs=1, progress=False,
                     log=lambda *a: None), output


@pytest.mark.parametrize("name", ["paper-example2-micro-coarse",
                                  pytest.param("paper-example1-micro-coarse", marks=pytest.mark.slow)])
def test_coarse_macro_micro_study(name, tmp_path, request):
    """Both models run, the comparison is written, and its curves obey the exact laws: at t = 0 the
    left cloud moves at (10, 0) in both; the grains' kinetic energy starts at ½ M |u|² (M: the grains'
    mass, area / max_fraction) and never increases (e = 0); total momentum is conserved by both.
    Example 1's (19 s, disc groups) runs with -m slow; Example 2's exercises the same path by default."""
    if name == "paper-example2-micro-coarse":
        result, output = request.getfixturevalue("example2_coarse")
    else:
        output = tmp_path / name
        result = run_study(STUDIES / f"{name}.yaml", output, jobs=1, progress=False, log=lambda *a: None)
    assert result.ok
    rows = {row["name"]: row for row in read_results(output)}
    macro, micro = rows["macro"], rows["micro"]
    assert math.isfinite(macro["macro-micro.l1_max"]) and macro["macro-micro.w2_max"] > 0
    curves_file = output / "cases" / macro["case"] / CURVES
    curves = np.genfromtxt(curves_file, delimiter=",", names=True)
    assert curves["com_ux_left_macro"][0] == pytest.approx(10.0, rel=1e-12)
    assert curves["com_ux_left_micro"][0] == pytest.approx(10.0, rel=1e-12)
    grains = CaseOutputs(output / "cases" / micro["case"])
    section = grains.config["granular"]
    total_mass = sum(g["count"] for g in section["groups"]) * math.pi * section["radius"] ** 2 / section["max_fraction"]
    speeds = np.linalg.norm(grains.outputs["velocities"][0], axis=1)
    assert curves["kinetic_energy_micro"][0] == pytest.approx(0.5 * total_mass / speeds.size * np.sum(speeds**2),
                                                             rel=1e-12)
    energy = grains.diagnostics["granular_kinetic_energy"]
    assert np.all(np.diff(energy) <= 1e-12 * energy[0])
    assert micro["conservation.momentum_drift"] < 1e-9 * total_mass * 10
    for picture in (CURVES_PLOT, SNAPSHOTS):
        assert (output / "cases" / macro["case"] / picture).is_file()
    report = (output / "report.md").read_text()
    assert f"cases/{macro['case']}/{SNAPSHOTS}" in report and "density and grains of micro" in report
    # the noise floor (issue 27): three seeds of the grains, every macroscopic case scored against each
    seeds = [rows[name] for name in ("micro", "micro-seed2", "micro-seed3")]
    assert len({s["case"] for s in seeds}) == 3
    for case in (macro, rows["recommended"]):
        assert case["macro-micro.seeds"] == 3.0
        assert case["macro-micro.w2_floor_max"] > 0 and case["macro-micro.l1_floor_max"] > 0
        # convexity: the distance to the seeds' mean density is at most the largest to one seed (L1
        # exactly; W2 through W2², jointly convex, the seeds having equal masses)
        assert case["macro-micro.l1_mean_max"] <= case["macro-micro.l1_seeds_max"] * (1 + 1e-12)
        assert case["macro-micro.w2_mean_max"] <= case["macro-micro.w2_seeds_max"] * (1 + 1e-9)
        assert case["macro-micro.w2_seeds_min"] <= case["macro-micro.w2_max"] <= case["macro-micro.w2_seeds_max"]
    # the floor is the grains' own: the same for every macroscopic case
    assert macro["macro-micro.w2_floor_max"] == rows["recommended"]["macro-micro.w2_floor_max"]


def test_the_same_study_twice_gives_identical_scores(tmp_path, example2_coarse):
    """The scores and their floor are deterministic: a second run of the study (in another directory,
    with two jobs, so one BLAS thread per worker where the first had the machine's, and the
    macro-micro metrics computed in two worker processes where the first computed them in its own)
    gives every macro-micro column bit for bit."""
    first, first_output = example2_coarse
    second = run_study(STUDIES / "paper-example2-micro-coarse.yaml", tmp_path / "b", jobs=2, progress=False,
                       log=lambda *a: None)
    assert first.ok and second.ok
    a, b = ({row["name"]: row for row in read_results(output)} for output in (first_output, tmp_path / "b"))
    columns = [k for k in a["macro"] if k.startswith("macro-micro.")]
    assert len(columns) >= 20
    for name in ("macro", "recommended"):
        assert [a[name][k] for k in columns] == [b[name][k] for k in columns]
