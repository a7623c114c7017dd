"""Every shipped study runs to the end with no failed case (slow: minutes; python -m pytest -m slow)."""

from pathlib import Path

import pytest
import yaml

from schemelab.study import run_study

STUDIES = Path(__file__).resolve().parent.parent / "studies"
SHIPPED = sorted(p for p in STUDIES.glob("*.yaml") if "base" in (yaml.safe_load(p.read_text()) or {}))


def test_every_study_file_loads():
    """Fast: every shipped study validates (cases, metrics, report) without running anything."""
    from schemelab.study import load_study

    assert len(SHIPPED) >= 7
    for path in SHIPPED:
        study = load_study(path)
        assert study.cases and study.description, path.name


@pytest.mark.slow
@pytest.mark.parametrize("path", SHIPPED, ids=[p.stem for p in SHIPPED])
def test_shipped_study_completes(path, tmp_path):
    result = run_study(path, tmp_path / path.stem, jobs=2, progress=False, log=lambda *a: None)
    failed = [(r["case"], r["error"]) for r in result.rows if r["status"] != "completed"]
    assert not failed
    assert (tmp_path / path.stem / "report.md").is_file()
