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
            result = run(config, directory, progress=False)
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
        from ..config import load_config

        problems = [(key, f"unknown key of a qp-benchmark job; accepted: {', '.join(cls.KEYS)}")
                    for key in config if key not in cls.KEYS]
        source, overrides = _source_keys(config, problems)
        for key in ("backend", "reference"):
            message = qp.check_backend(config.get(key, "clarabel"))
            if message:
                problems.append((key, message))
        max_problems = config.get("max_problems", 20)
        if not isinstance(max_problems, int) or max_problems < 1:
            problems.append(("max_problems", f"expected a positive integer, got {max_problems!r}"))
        if problems:
            raise ConfigError(problems)
        path = (base_dir / source).resolve()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            run_config = load_config(path, overrides).resolved
        return {"job": "qp-benchmark", "source": run_config, "source_path": str(path), "set": overrides,
                "backend": config["backend"] if "backend" in config else "piqp",
                "reference": config.get("reference", "clarabel"), "max_problems": max_problems}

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
        from ..config import load_config
        from ..registry import get_registry
        from ..scheme import parse_step_entry

        problems = [(key, f"unknown key of a projector-benchmark job; accepted: {', '.join(cls.KEYS)}")
                    for key in config if key not in cls.KEYS]
        source, overrides = _source_keys(config, problems)
        max_densities = config.get("max_densities", 10)
        if not isinstance(max_densities, int) or max_densities < 1:
            problems.append(("max_densities", f"expected a positive integer, got {max_densities!r}"))
        if problems:
            raise ConfigError(problems)
        path = (base_dir / source).resolve()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            run = load_config(path, overrides)
        _, _, entry, problems = parse_step_entry("congestion_projection", config.get("projector"), run.grid,
                                                 get_registry(), "projector")
        if problems:
            raise ConfigError(problems)
        return {"job": "projector-benchmark", "source": run.resolved, "source_path": str(path), "set": overrides,
                "projector": entry, "max_densities": max_densities}

    @staticmethod
    def execute(config: dict, directory: Path) -> None:
        from .. import projector_benchmark

        grid, tau, captured = projector_benchmark.capture(config["source"], max_densities=config["max_densities"])
        if not captured:
            raise SchemelabError("the source run has no over-congested density to project")
        rows = projector_benchmark.measure(grid, tau, captured, config["projector"])
        _write_csv(directory / "projections.csv", rows)


def _source_keys(config, problems):
    source = config.get("source")
    if not isinstance(source, str):
        problems.append(("source", f"expected the path of a run configuration, got {source!r}"))
    overrides = config.get("set", [])
    if not isinstance(overrides, list) or not all(isinstance(o, str) for o in overrides):
        problems.append(("set", f"expected a list of key.path=value strings, got {overrides!r}"))
    return source, overrides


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
