"""schemelab: a laboratory for the Maury-Preux time-splitting scheme for congested pressureless flows.

Public API: :func:`run`, :func:`load_config`, :class:`Result`, :data:`hookimpl`, :data:`__version__`.
"""

from importlib import metadata as _metadata

from .config import load_config
from .hookspecs import hookimpl
from .runner import Result, run

__version__ = _metadata.version("schemelab")
__all__ = ["Result", "__version__", "hookimpl", "load_config", "run"]
