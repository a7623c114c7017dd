"""Running a study: skip finished cases, run the others in local processes or on a Dask cluster.

Every case writes its own directory; results.csv is rewritten (atomically) after each case
finishes, so an interrupted study loses no finished case, and the next run of the same command
runs only the cases without a completed outcome (missing, failed or interrupted ones).
"""

from __future__ import annotations

import json
import multiprocessing
import shutil
import sys
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass
from pathlib import Path

from tqdm import tqdm

from ..output import write_atomic
from .jobs import CASE_FILE, execute_case
from .report import write_report
from .results import case_dir, outcome_of, result_rows, write_results
from .spec import Case, Study, load_study

STUDY_COPY = "study.yaml"


@dataclass
class StudyResult:
    output: Path
    rows: list[dict]
    ran: int
    skipped: int
    failed: int

    @property
    def ok(self) -> bool:
        return self.failed == 0


def _local(cases, output, jobs):
    """Yield ``(case, outcome)`` as cases finish, in ``jobs`` processes (in this one for jobs = 1)."""
    if jobs == 1:
        for case in cases:
            yield case, execute_case(case.job, case.config, str(case_dir(output, case)))
        return
    pool = ProcessPoolExecutor(max_workers=jobs, mp_context=multiprocessing.get_context("spawn"))
    try:
        pending = {pool.submit(execute_case, c.job, c.config, str(case_dir(output, c))): c for c in cases}
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for future in done:
                yield pending.pop(future), future.result()
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def _dask(cases, output, address):
    try:
        from distributed import Client, as_completed
    except ImportError:
        from ..errors import ConfigError

        raise ConfigError(("--dask-scheduler", "needs the distributed package: pip install 'schemelab[dask]'")) from None
    client = Client(address)
    futures = {}
    try:
        for case in cases:
            future = client.submit(execute_case, case.job, case.config, str(case_dir(output, case).resolve()),
                                   key=f"schemelab-case-{case.case_id}", pure=False)
            futures[future] = case
        for future in as_completed(futures):
            yield futures[future], future.result()
    finally:
        client.cancel(list(futures))
        client.close()


def run_study(study_path, output, jobs: int = 1, dask_scheduler: str | None = None,
              progress: bool | None = None, log=print) -> StudyResult:
    """Run every case of the study that has no completed outcome in ``output``; write the report."""
    study: Study = load_study(study_path)
    output = Path(output)
    (output / "cases").mkdir(parents=True, exist_ok=True)
    shutil.copyfile(study.path, output / STUDY_COPY)
    todo: list[Case] = []
    skipped = 0
    for case in study.cases:
        if (outcome_of(output, case) or {}).get("status") == "completed":
            skipped += 1
            continue
        directory = case_dir(output, case)
        if directory.exists():  # a failed or interrupted attempt: start that case afresh
            shutil.rmtree(directory)
        if case.error is not None:  # invalid configuration: failed without running
            directory.mkdir(parents=True)
            write_atomic(directory / CASE_FILE, json.dumps({"status": "failed", "error": case.error, "wall_time": 0.0}))
            continue
        todo.append(case)
    log(f"study {study.title}: {len(study.cases)} cases, {skipped} already finished (skipped), "
        f"{len(todo)} to run" + (f" on {dask_scheduler}" if dask_scheduler else f" with {jobs} job(s)"))
    runner = _dask(todo, output, dask_scheduler) if dask_scheduler else _local(todo, output, jobs)
    bar = tqdm(total=len(todo), disable=(None if progress is None else not progress), unit="case", desc="study")
    try:
        with bar:
            for case, outcome in runner:
                bar.update()
                if outcome["status"] != "completed":
                    tqdm.write(f"case {case.case_id} failed: {outcome['error'].splitlines()[0]}", file=sys.stderr)
                write_results(study, output, result_rows(study, output, with_reference=False))
    finally:
        rows = result_rows(study, output)
        write_results(study, output, rows)
        write_report(study.title, study.description, study.report, rows, output, study.parameter_keys,
                     study.path.name)
    failed = sum(1 for r in rows if r["status"] != "completed")
    return StudyResult(output, rows, len(todo), skipped, failed)
