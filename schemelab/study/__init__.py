"""Studies: YAML sweeps and ablations over run configurations, with metrics and a report."""

from .execute import StudyResult, run_study
from .spec import Study, load_study

__all__ = ["Study", "StudyResult", "load_study", "run_study"]
