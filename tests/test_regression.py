"""Regression baselines (tests/regression/<study>.yaml): each study is run and its key columns compared
with the stored values and tolerances (schemelab.study.baseline). A change that moves a number on
purpose rewrites the baseline: ``python -m schemelab.study.baseline DIR --write`` after running the
study into DIR, which prints what moved."""

import pytest

from schemelab.study import run_study
from schemelab.study.baseline import BASELINES, compare
from schemelab.yamlio import read_yaml_file

FAST = {"paper-fig2-collision-1d", "paper-examples", "restitution-2d", "convergence-1d", "collision-3d"}  # seconds each: the default run
STUDIES = sorted(path.stem for path in BASELINES.glob("*.yaml"))


@pytest.mark.parametrize("study", [pytest.param(s, marks=() if s in FAST else pytest.mark.slow) for s in STUDIES])
def test_study_matches_its_baseline(tmp_path, study):
    from schemelab.study.baseline import ROOT

    result = run_study(ROOT / "studies" / f"{study}.yaml", tmp_path / study, jobs=2, progress=False, log=lambda *a: None)
    baseline = read_yaml_file(BASELINES / f"{study}.yaml", "baseline")
    assert compare(result.rows, baseline) == []


def test_a_moved_number_is_reported_with_its_tolerance():
    baseline = {"columns": ["x", "n"], "tolerance": {"default": {"abs": 1e-9, "rel": 1e-6}, "n": {"abs": 0, "rel": 0}},
                "cases": {"a": {"x": 1.0, "n": 3.0}, "b": {"x": 0.0}}}
    rows = [{"case": "a-0123456789", "name": "a", "status": "completed", "x": 1.0 + 5e-7, "n": 3.0},
            {"case": "b-0123456789", "name": "", "status": "completed", "x": 2e-9}]
    assert compare(rows, baseline) == ["b x: 2e-09, the baseline 0.0 (allowed ± 1e-09 + 1e-06·|baseline|)"]
    rows[0]["n"] = 4.0
    assert compare(rows, baseline)[0].startswith("a n: 4.0, the baseline 3.0")
    assert compare(rows[1:], baseline)[0] == "a: missing (the baseline has it completed)"


def test_a_case_pattern_gives_its_cases_their_own_tolerances():
    baseline = {"columns": ["x", "n"], "tolerance": {"default": {"abs": 0, "rel": 1e-6}, "n": {"abs": 0, "rel": 0}},
                "case_tolerance": {"loose-*": {"default": {"abs": 0, "rel": 1e-2}, "n": {"abs": 0, "rel": 0}},
                                   "wide-*": {"default": {"abs": 0, "rel": 1e-2}}},
                "cases": {"loose-1": {"x": 1.0, "n": 3.0}, "wide-1": {"n": 3.0}, "tight": {"x": 1.0}}}
    rows = [{"case": "loose-1-0123456789", "name": "loose-1", "status": "completed", "x": 1.005, "n": 3.0},
            {"case": "wide-1-0123456789", "name": "wide-1", "status": "completed", "n": 3.01},
            {"case": "tight-0123456789", "name": "tight", "status": "completed", "x": 1.005}]
    assert compare(rows, baseline) == ["tight x: 1.005, the baseline 1.0 (allowed ± 0 + 1e-06·|baseline|)"]
    rows[0]["n"] = 3.0 + 1e-3  # the pattern's own column entry
    assert compare(rows, baseline)[0].startswith("loose-1 n: 3.001, the baseline 3.0")
