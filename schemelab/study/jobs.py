"""What a study case does: a run (the default), a QP benchmark or a congestion-projector benchmark.

Each job resolves a case's configuration in the study process (validation, defaults, the id
comes from the result) and executes it in a worker, writing into the case's directory and
returning ``{"status", "error", "wall_time"}``. A failure of any kind is returned, not raised:
one failed case must not stop the others.
"""

from __future__ import annotations

import json
import time
import traceback
import warnings
from importlib import metadata
from pathlib import Path

import yaml

from ..errors import ConfigError, SchemelabError
from ..output import write_atomic

CASE_FILE = "case.json"  # the outcome of a case; its presence with status completed means done


class RunJob:
    """A schemelab run of the case's configuration."""

    @staticmethod
    def resolve(config: dict, base_dir: Path) -> dict:
        from ..config import load_config

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return load_config(config).resolved

    @staticmethod
    def execute(config: dict, directory: Path) -> None:
        from ..runner import run

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            result = run(config, directory, progress=False, overwrite=True)
        if result.summary["status"] != "completed":
            raise SchemelabError(result.summary["error"])


class QPBenchmarkJob:
    """Capture the QPs of a run (``source`` with ``set`` overrides), solve them with ``backend``.

    Keys: ``source`` (a run configuration, path relative to the study file), ``set`` (overrides),
    ``backend``, ``reference`` (the high-accuracy back-end the objective gaps are measured
    against, default clarabel), ``max_problems`` (default 20, evenly spread over the run).
    """

    KEYS = ("source", "set", "backend", "reference", "max_problems")

    @classmethod
    def resolve(cls, config: dict, base_dir: Path) -> dict:
        from .. import qp

        def more(problems):
            for key in ("backend", "reference"):
                message = qp.check_backend(config.get(key, "clarabel"))
                if message:
                    problems.append((key, message))

        run, path, overrides, count = _resolve_source(cls, config, base_dir, "max_problems", 20, more)
        return {"job": "qp-benchmark", "source": run.resolved, "source_path": path, "set": overrides,
                "backend": config.get("backend", "piqp"), "reference": config.get("reference", "clarabel"),
                "max_problems": count}

    @staticmethod
    def execute(config: dict, directory: Path) -> None:
        from .. import qp_benchmark

        problems = qp_benchmark.capture(config["source"], max_problems=config["max_problems"])
        reference = [row["objective"] for row in qp_benchmark.solve_all(problems, config["reference"])]
        _write_csv(directory / "problems.csv", qp_benchmark.solve_all(problems, config["backend"], reference))


class ProjectorBenchmarkJob:
    """Capture the over-congested ρ̃ of a run (``source`` with ``set``), project each with ``projector``.

    Keys: ``source``, ``set``, ``projector`` (a congestion_projection entry: plugin and options),
    ``max_densities`` (default 10, evenly spread over the run's congested steps).
    """

    KEYS = ("source", "set", "projector", "max_densities")

    @classmethod
    def resolve(cls, config: dict, base_dir: Path) -> dict:
        from ..registry import get_registry
        from ..scheme import parse_step_entry

        run, path, overrides, count = _resolve_source(cls, config, base_dir, "max_densities", 10)
        _, _, entry, problems = parse_step_entry("congestion_projection", config.get("projector"), run.grid,
                                                 get_registry(), "projector")
        if problems:
            raise ConfigError(problems)
        return {"job": "projector-benchmark", "source": run.resolved, "source_path": path, "set": overrides,
                "projector": entry, "max_densities": count}

    @staticmethod
    def execute(config: dict, directory: Path) -> None:
        from .. import projector_benchmark

        grid, tau, captured = projector_benchmark.capture(config["source"], max_densities=config["max_densities"])
        if not captured:
            raise SchemelabError("the source run has no over-congested density to project")
        rows = projector_benchmark.measure(grid, tau, captured, config["projector"])
        _write_csv(directory / "projections.csv", rows)


def _resolve_source(job, config: dict, base_dir: Path, count_key: str, default: int, more=None):
    """Check a benchmark job's keys; load its source run: ``(RunConfig, path, overrides, count)``."""
    from ..config import load_config

    name = next(key for key, value in JOBS.items() if value is job)
    problems = [(key, f"unknown key of a {name} job; accepted: {', '.join(job.KEYS)}")
                for key in config if key not in job.KEYS]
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


def _write_csv(path: Path, rows: list[dict]) -> None:
    import csv

    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)


JOBS = {"run": RunJob, "qp-benchmark": QPBenchmarkJob, "projector-benchmark": ProjectorBenchmarkJob}


def execute_case(job: str, config: dict, directory: str) -> dict:
    """Run one case into ``directory`` (a worker's entry point: picklable arguments, never raises)."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    status, error = "completed", None
    try:
        if job != "run":  # a run writes its own config.yaml with the versions
            versions = {"schemelab": metadata.version("schemelab")}
            (directory / "config.yaml").write_text(yaml.safe_dump({**config, "versions": versions}, sort_keys=False))
        JOBS[job].execute(config, directory)
    except SchemelabError as exc:
        status, error = "failed", str(exc)
    except Exception as exc:  # noqa: BLE001 - a crash in one case is that case's failure, reported in full
        status, error = "failed", f"{type(exc).__name__}: {exc}\n{traceback.format_exc(limit=5)}"
    outcome = {"status": status, "error": error, "wall_time": time.perf_counter() - start}
    write_atomic(directory / CASE_FILE, json.dumps(outcome, indent=2))
    return outcome
