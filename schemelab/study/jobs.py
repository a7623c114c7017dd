"""What a study case does: a job, found in the registry like any plugin (hook ``schemelab_register_jobs``).

A :class:`Job` resolves a case's configuration in the study process (validation, defaults; the
case id comes from the result) and executes it in a worker, writing into the case's directory.
:func:`execute_case` returns ``{"status", "error", "wall_time"}``: a failure of any kind is
returned, not raised, since one failed case must not stop the others. The built-in jobs are
``run`` (the default), ``qp-benchmark`` and ``projector-benchmark`` (plugins/jobs/).
"""

from __future__ import annotations

import abc
import json
import os
import time
import traceback
import warnings
from importlib import metadata
from pathlib import Path
from typing import ClassVar

import yaml

from ..errors import ConfigError, SchemelabError
from ..output import write_atomic
from ..provenance import code_identity

CASE_FILE = "case.json"  # the outcome of a case; its presence with status completed means done
DEFAULT_JOB = "run"


class Job(abc.ABC):
    """A kind of study case. ``name`` is what ``base.job`` says; ``writes_config``: whether
    :meth:`execute` writes the case's config.yaml itself (a run does, with its versions)."""

    name: ClassVar[str]
    summary: ClassVar[str] = ""
    writes_config: ClassVar[bool] = False

    @classmethod
    @abc.abstractmethod
    def resolve(cls, config: dict, base_dir: Path) -> dict:
        """The case's configuration with every default filled in; raises ConfigError on a bad one."""

    @classmethod
    @abc.abstractmethod
    def execute(cls, config: dict, directory: Path) -> None:
        """Do the case's work, writing its outputs into ``directory``; raise on failure."""


def resolve_source(job: type[Job], keys: tuple[str, ...], config: dict, base_dir: Path, count_key: str,
                   default: int, more=None):
    """Check a benchmark job's keys; load its source run: ``(RunConfig, path, overrides, count)``."""
    from ..config import load_config

    problems = [(key, f"unknown key of a {job.name} job; accepted: {', '.join(keys)}")
                for key in config if key not in keys]
    source = config.get("source")
    if not isinstance(source, str):
        problems.append(("source", f"expected the path of a run configuration, got {source!r}"))
    overrides = config.get("set", [])
    if not isinstance(overrides, list) or not all(isinstance(o, str) for o in overrides):
        problems.append(("set", f"expected a list of key.path=value strings, got {overrides!r}"))
    count = config.get(count_key, default)
    if not isinstance(count, int) or isinstance(count, bool) or count < 1:
        problems.append((count_key, f"expected a positive integer, got {count!r}"))
    if more:
        more(problems)
    if problems:
        raise ConfigError(problems)
    path = (base_dir / source).resolve()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return load_config(path, overrides), str(path), overrides, count


def write_csv(path: Path, rows: list[dict]) -> None:
    import csv
    import io

    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=list(rows[0]))
    writer.writeheader()
    writer.writerows(rows)
    write_atomic(path, text.getvalue())


def job_class(name: str) -> type[Job]:
    from ..registry import JOB_KIND, get_registry

    return get_registry().get(JOB_KIND, name, "base.job")


def execute_case(job: str, config: dict, directory: str) -> dict:
    """Run one case into ``directory`` (a worker's entry point: picklable arguments, never raises)."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    status, error, interrupted = "completed", None, None
    try:
        cls = job_class(job)
        if not cls.writes_config:
            versions = {"schemelab": metadata.version("schemelab")}
            write_atomic(directory / "config.yaml", yaml.safe_dump({**config, "versions": versions}, sort_keys=False))
        cls.execute(config, directory)
    except SchemelabError as exc:
        status, error = "failed", str(exc)
    except Exception as exc:  # noqa: BLE001 - a crash in one case is that case's failure, reported in full
        status, error = "failed", f"{type(exc).__name__}: {exc}\n{traceback.format_exc(limit=5)}"
    except KeyboardInterrupt as exc:  # Ctrl-C or SIGTERM: the case's record says so, and the study stops
        status, error, interrupted = "interrupted", f"interrupted ({exc or type(exc).__name__})", exc
    outcome = {"status": status, "error": error, "wall_time": time.perf_counter() - start, **code_identity()}
    write_atomic(directory / CASE_FILE, json.dumps(outcome, indent=2))
    if interrupted is not None:
        raise interrupted
    return outcome


def identity_of(outcome: dict) -> tuple[str, str]:
    """``(schemelab version, commit)`` that computed a case ("unknown" for a record written before cases
    recorded it; the commit "" for an installed wheel)."""
    return str(outcome.get("schemelab", "unknown")), str(outcome.get("commit") or "")


def describe_identity(identity: tuple[str, str]) -> str:
    version, commit = identity
    return f"schemelab {version}" + (f" at {commit[:12]}{commit[40:]}" if commit else "")


def worker_case(job: str, config: dict, directory: str) -> dict:
    """:func:`execute_case` in a worker process of a study: an interrupted case ends the worker process
    (exit status 143, as for SIGTERM) once its record is written, so that the pool cannot hand it a
    queued case afterwards (the pool's worker loop takes an exception for the task's result and goes on)."""
    try:
        return execute_case(job, config, directory)
    except BaseException:  # execute_case raises only KeyboardInterrupt (Ctrl-C, SIGTERM)
        os._exit(143)
