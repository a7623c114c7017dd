"""schemelab: a laboratory for the Maury-Preux time-splitting scheme for congested pressureless flows.

Public API: :func:`run`, :func:`load_config`, :class:`Result` (``Result.dataset``: the outputs as an
xarray Dataset), :func:`load_study` (a study's results as a pandas DataFrame), :data:`hookimpl`,
:data:`__version__`.
"""

from importlib import metadata as _metadata

from .config import load_config
from .hookspecs import hookimpl
from .runner import Result, run

__version__ = _metadata.version("schemelab")
__all__ = ["Result", "__version__", "hookimpl", "load_config", "load_study", "run"]


def load_study(directory):
    """A study's results (``DIR/results.csv``, numbers parsed back exactly) as a pandas DataFrame, one
    row per case, indexed by the case's id; the columns are those of results.csv."""
    from .study.report import frame
    from .study.results import read_results

    return frame(read_results(directory)).set_index("case", drop=False)
