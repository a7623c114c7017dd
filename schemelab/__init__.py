"""schemelab: a laboratory for the Maury-Preux time-splitting scheme for congested pressureless flows.

Public API: :func:`run`, :func:`load_config`, :class:`Result`, :data:`hookimpl`.
"""

from .config import load_config
from .hookspecs import hookimpl
from .runner import Result, run

__all__ = ["Result", "hookimpl", "load_config", "run"]
