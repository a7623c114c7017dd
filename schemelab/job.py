"""The study job interface: what a study case does (a run, a benchmark), ``base.job`` in a study file.

Jobs register through the hook ``schemelab_register_jobs``; the built-ins live in plugins/jobs/. This
module is a leaf: it imports nothing of the lab, so the registry can check a job class without
importing the study runner.
"""

from __future__ import annotations

import abc
from pathlib import Path
from typing import ClassVar


class Job(abc.ABC):
    """A kind of study case. ``name`` is what ``base.job`` says; ``writes_config``: whether
    :meth:`execute` writes the case's config.yaml itself (a run does, with its versions)."""

    name: ClassVar[str]
    summary: ClassVar[str] = ""
    writes_config: ClassVar[bool] = False
    #: the job of a study that names none (one registered job at most says so)
    default: ClassVar[bool] = False

    #: the subcommand of ``schemelab`` that runs this job outside a study (``schemelab bench``), or None
    command: ClassVar[str | None] = None
    command_help: ClassVar[str] = ""

    @classmethod
    def add_arguments(cls, parser) -> None:
        """Add the subcommand's own arguments to its argparse ``parser`` (``-o/--output`` is the CLI's)."""

    @classmethod
    def config_from_arguments(cls, args) -> dict:
        """The job's configuration (what a study's ``base`` would give) from the parsed arguments."""
        return {}

    @classmethod
    @abc.abstractmethod
    def resolve(cls, config: dict, base_dir: Path) -> dict:
        """The case's configuration with every default filled in; raises ConfigError on a bad one."""

    @classmethod
    @abc.abstractmethod
    def execute(cls, config: dict, directory: Path) -> None:
        """Do the case's work, writing its outputs into ``directory``; raise on failure."""

    @classmethod
    def continues(cls, directory: Path) -> bool:
        """Whether :meth:`execute` continues the unfinished attempt left in ``directory`` (its outcome,
        case.json, says how it ended) instead of starting over; the study then keeps the directory, which
        it otherwise empties. None does by default."""
        return False
