"""Running a study case's job (the interface is :class:`schemelab.job.Job`, re-exported here).

A :class:`Job` resolves a case's configuration in the study process (validation, defaults; the
case id comes from the result) and executes it in a worker, writing into the case's directory.
:func:`execute_case` returns ``{"status", "error", "wall_time"}``: a failure of any kind is
returned, not raised, since one failed case must not stop the others. The built-in jobs are
in plugins/jobs/.
"""

from __future__ import annotations

import json
import os
import time
import traceback
from importlib import metadata
from pathlib import Path

import yaml

from ..errors import SchemelabError
from ..job import Job
from ..output import write_atomic
from ..provenance import code_identity

__all__ = ["CASE_FILE", "Job", "describe_identity", "execute_case", "identity_of", "job_class", "worker_case"]

CASE_FILE = "case.json"  # the outcome of a case ("started" until it has one); status completed means done


def job_class(name: str) -> type[Job]:
    from ..registry import JOB_KIND, get_registry

    return get_registry().get(JOB_KIND, name, "base.job")


def execute_case(job: str, config: dict, directory: str) -> dict:
    """Run one case into ``directory`` (a worker's entry point: picklable arguments, never raises)."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    # a worker killed outright (SIGKILL, the OOM killer) leaves this record: which code started the case
    _record(directory, {"status": "started", "error": None, "wall_time": 0.0, **code_identity()})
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
    _record(directory, outcome)
    if interrupted is not None:
        raise interrupted
    return outcome


def _record(directory: Path, outcome: dict) -> None:
    """Write the case's record. The record is the study's, not the run's: a run's manifest does not list
    it, so the one already there (this attempt's start, or the last attempt's) is removed first."""
    (directory / CASE_FILE).unlink(missing_ok=True)
    write_atomic(directory / CASE_FILE, json.dumps(outcome, indent=2))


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
