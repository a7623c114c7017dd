"""The model interface: what the runner drives, one step at a time.

The grid scheme (four steps composed from plugins) is one model; others (e.g. a
Lagrangian 1D model or the granular model) register through the same hook and run
through the same CLI, runner and outputs.
"""

from __future__ import annotations

from typing import ClassVar

import numpy as np

from .grid import Grid, State
from .steps import StepContext


class Model:
    """A time-stepping model on a grid.

    ``sections`` are the top-level configuration keys the model reads besides
    ``model``, ``domain``, ``time`` and ``initial``; :meth:`parse` validates them.
    """

    name: ClassVar[str]
    summary: ClassVar[str] = ""
    sections: ClassVar[tuple[str, ...]] = ()
    #: the model of a configuration that names none (one registered model at most says so)
    default: ClassVar[bool] = False
    #: False for a model that makes its own initial state (:meth:`initial_fields`), without ``initial``
    uses_initial: ClassVar[bool] = True
    #: whether the model has a restitution law for the top-level key ``restitution`` (e > 0 is refused
    #: for a model that has none); the run's e is :attr:`restitution`, set before :meth:`start`/:meth:`restore`
    supports_restitution: ClassVar[bool] = False
    restitution: float = 0.0
    #: dotted keys of the model's sections that must not change when a run is resumed
    resume_keys: ClassVar[tuple[str, ...]] = ()
    #: file name of the model's own picture of a run (:meth:`draw`; grains.png of a particle model),
    #: or "" when the common pictures (density, pressure, diagnostics) say everything
    picture: ClassVar[str] = ""
    picture_caption: ClassVar[str] = ""  # what the picture shows, for a study's report

    @classmethod
    def draw(cls, grid: Grid, times, density, outputs: dict, config: dict, path, wanted=None, title: str = "",
             **style):
        """Draw the model's own picture of a run into ``path`` and return it.

        Parameters
        ----------
        grid, times, density
            The run's grid, output times and densities ``(n_out, *grid.shape)``.
        outputs
            The model's own outputs (:meth:`output_variables`) at every output, ``name -> (n_out, ...)``.
        config
            The run's resolved configuration (config.yaml).
        path, wanted, title
            Where to draw, the output times wanted (None: the model chooses), the run's name for the
            picture's title.
        style
            Options of ``schemelab plot`` for the picture (``colour``: what the particles are coloured by).
        """
        raise NotImplementedError(f"model {cls.name} has no picture of its own")

    @classmethod
    def saturated_blocks(cls, config: dict) -> list[tuple[float, float, float]] | None:
        """``[(lower, upper, velocity), ...]`` of a 1D run made of saturated blocks, else None: the exact
        reference of the sticky-blocks and block-velocities metrics (Proposition 3). The default reads
        the common ``initial`` patches: boxes of density 1."""
        patches = config.get("initial") or []
        if not patches or any(p["shape"] != "box" or p["density"] != 1.0 or len(p["lower"]) != 1 for p in patches):
            return None
        return [(p["lower"][0], p["upper"][0], p["velocity"][0]) for p in patches]

    @classmethod
    def example(cls) -> dict | None:
        """A small configuration of this model that runs in about a second: what the contract test
        runs, resumes and draws for every registered model (None: the model gives none)."""
        return None

    @classmethod
    def default_variants(cls, registry) -> dict[str, str]:
        """Step kind -> the variant a configuration gets when it names none (models built from steps)."""
        return {}

    @staticmethod
    def section(raw: dict, key: str, expected: str) -> tuple[object, list[tuple[str, str]]]:
        """The mapping under ``key`` (empty when absent) or a problem saying what was expected."""
        section = raw.get(key)
        section = {} if section is None else section
        if not isinstance(section, dict):
            return None, [(key, f"expected a mapping of {expected}, got {section!r}")]
        return section, []

    @classmethod
    def options_section(cls, raw: dict, key: str, options_cls) -> tuple[object, list[tuple[str, str]]]:
        """The section ``key`` read into the declared options dataclass (see :mod:`schemelab.options`)."""
        from .options import parse_options

        section, problems = cls.section(raw, key, "options")
        if problems:
            return None, problems
        return parse_options(options_cls, section, key)

    @classmethod
    def parse(cls, raw: dict, grid: Grid, registry) -> tuple[object, dict, list[tuple[str, str]]]:
        """Validate the model's sections: returns ``(settings, resolved sections, problems)``."""
        return None, {}, []

    def __init__(self, grid: Grid, tau: float, settings, registry):
        self.grid = grid
        self.tau = tau
        self.settings = settings

    def start(self, resolved: dict) -> None:
        """Set up any state of the model's own from the resolved configuration (a fresh run)."""

    def initial_fields(self) -> tuple[np.ndarray, np.ndarray] | None:
        """The initial density (size,) and momentum (size, d) of a model that does not use ``initial``
        (called after :meth:`start`)."""
        return None

    def initial_diagnostics(self) -> dict:
        """The model's own diagnostics columns at step 0 (those that describe the state, not a step)."""
        return {}

    def internal_state(self) -> dict:
        """Arrays of the model's own state (beyond the grid fields) that a checkpoint must keep."""
        return {}

    def restore(self, arrays: dict) -> None:
        """Take back :meth:`internal_state` from a checkpoint (a resumed run)."""

    def timing_columns(self) -> list[str]:
        """Per-step wall-time columns (``time_<part>``) this model reports, placed after the state's
        columns in diagnostics.csv; a model reports only the parts it has."""
        return []

    def diagnostic_columns(self) -> list[str]:
        """Extra per-step diagnostics columns this model reports (beyond the runner's)."""
        return []

    def step(self, state: State, ctx: StepContext) -> tuple[State, dict]:
        """Advance ``state`` by one time step; returns the new state and its diagnostics."""
        raise NotImplementedError

    def output_variables(self) -> dict[str, tuple[tuple[str, int], ...]]:
        """Arrays of the model's own written at every output besides the grid fields (a particle model's
        positions and velocities): name -> its dimensions after ``t``, as ``(dimension name, size)``
        pairs. They go to fields.nc and come back in :attr:`schemelab.runner.Result.outputs`."""
        return {}

    def outputs(self, state: State) -> dict[str, np.ndarray]:
        """The arrays declared by :meth:`output_variables`, for the state about to be written."""
        return {}

    def versions(self) -> dict[str, str]:
        """Versions of the libraries this configured model uses (written to config.yaml)."""
        return {}
