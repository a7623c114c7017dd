"""Running a study: skip finished cases, run the others in local processes or on a Dask cluster.

Every case writes its own directory; results.csv is rewritten (atomically) after each case
finishes, so an interrupted study loses no finished case, and the next run of the same command
runs only the cases without a completed outcome (missing, failed or interrupted ones).
"""

from __future__ import annotations

import json
import logging
import multiprocessing
import os
import shutil
import sys
from collections import Counter
from contextlib import contextmanager
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass
from pathlib import Path

from tqdm import tqdm

from ..errors import ConfigError
from ..output import write_atomic
from ..rundir import claim, output_directory
from ..runner import sigterm_as_interrupt
from ..provenance import code_identity
from .jobs import CASE_FILE, describe_identity, execute_case, identity_of, job_class, worker_case
from .report import write_report
from .results import case_dir, metrics_in_worker, needs_computing, outcome_of, result_rows, write_results
from .spec import Case, Study, load_study

STUDY_COPY = "study.yaml"
WORKER_GRACE = 30.0  # seconds a terminated worker has to record its case before it is killed
THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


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


def _end_with_parent(parent: int) -> None:
    """Worker initializer: the worker ends when the study process does, however it ends.

    On Linux the kernel sends SIGTERM to the worker when its parent dies (PR_SET_PDEATHSIG), even
    by SIGKILL; elsewhere a daemon thread polls the parent's pid. SIGTERM stops the case's run as
    ``interrupted``, with its outputs flushed.
    """
    import ctypes
    import signal
    import threading
    import time

    from .. import runner

    def terminate(signum, frame):  # in a case's set-up: the case records it; between cases: the worker ends
        if runner.signalled is None:  # once only: a repeated signal must not cut the case's record short
            runner.signalled = signum
            raise runner.Terminated(f"terminated by signal {signum}")

    signal.signal(signal.SIGTERM, terminate)
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        armed = libc.prctl(1, signal.SIGTERM) == 0  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        armed = False
    if os.getppid() != parent:  # the parent died before the call above took effect
        os.kill(os.getpid(), signal.SIGTERM)

    def watch():
        while os.getppid() == parent:
            time.sleep(1.0)
        os.kill(os.getpid(), signal.SIGTERM)

    if not armed:  # the kernel does not signal the worker: watch the parent
        threading.Thread(target=watch, daemon=True).start()


@contextmanager
def _threads_per_worker(jobs: int):
    """The BLAS and OpenMP threads of each worker started inside: the cores shared among the ``jobs``
    (one each on a machine with as many cores as jobs), unless the user set them. OpenBLAS threads
    spin while they wait: Example 2 at h = 0.3 took 13-15 s of CPU for 7.6-8.7 s of wall time with
    two of them, 7.1-8.6 s of CPU with one, so two workers on two cores each ran four threads."""
    added = [name for name in THREAD_VARIABLES if name not in os.environ]
    os.environ.update(dict.fromkeys(added, str(max(1, (os.cpu_count() or 1) // jobs))))
    try:
        yield
    finally:
        for name in added:
            os.environ.pop(name, None)


def _local(cases, output, jobs):
    """Yield ``(case, outcome)`` as cases finish, in ``jobs`` processes (in this one for jobs = 1)."""
    if jobs == 1:
        for case in cases:
            yield case, execute_case(case.job, case.config, str(case_dir(output, case)))
        return
    with _threads_per_worker(jobs):  # the workers are spawned fresh and read these when they load numpy
        yield from _pooled(cases, output, jobs)


def _worker_pool(workers: int) -> ProcessPoolExecutor:
    """Fresh (spawned) worker processes that end with the study process."""
    return ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"),
                               initializer=_end_with_parent, initargs=(os.getpid(),))


def _pooled(cases, output, jobs):
    pool = _worker_pool(jobs)
    finished, pending = False, {}
    try:
        pending = {pool.submit(worker_case, c.job, c.config, str(case_dir(output, c))): c for c in cases}
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for future in done:
                yield pending.pop(future), future.result()
        finished = True
    finally:
        if not finished:  # interrupted (Ctrl-C, SIGTERM) or failed: nothing new starts, the running cases stop
            for future in pending:
                future.cancel()
            processes = list((pool._processes or {}).values())
            for process in processes:  # each records its case as interrupted and exits (worker_case)
                process.terminate()
            for process in processes:
                process.join(WORKER_GRACE)
                if process.is_alive():
                    process.kill()
        pool.shutdown(wait=True, cancel_futures=True)


def _metrics_in_parallel(study: Study, output: Path, jobs: int) -> None:
    """The metrics that compare cases with references, computed in ``jobs`` processes into each case's
    cache before the study process writes results.csv (in one process they took 4 of
    fidelity-2d-example1's 11 minutes: W2 distances and a picture of the grains per case). A metric
    that fails here is computed again, and its error recorded, by the study process."""
    cases = [case for case in study.cases if needs_computing(study, output, case)]
    if len(cases) < 2:
        return
    with _threads_per_worker(jobs), _worker_pool(min(jobs, len(cases))) as pool:
        futures = [pool.submit(metrics_in_worker, str(study.path), str(output), case.case_id) for case in cases]
        for future in futures:
            try:
                future.result()
            except Exception:  # noqa: BLE001 - the study process computes it again and records why
                pass


def _dask(cases, output, address):
    try:
        from distributed import Client, as_completed
    except ImportError:
        raise ConfigError(("--dask-scheduler", "needs the distributed package: pip install 'schemelab[dask]'")) from None
    try:  # waits distributed.comm.timeouts.connect (Dask's configuration, 30 s by default)
        client = Client(address)
    except (OSError, TimeoutError, ValueError, TypeError) as exc:
        detail = " ".join(str(exc).split()) or type(exc).__name__
        raise ConfigError(("--dask-scheduler", f"cannot reach the scheduler at {address!r}: {detail[:200]}; "
                                               "check the address (tcp://host:port) and that it runs")) from None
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
              progress: bool | None = None, log=print, rerun_stale: bool = False) -> StudyResult:
    """Run every case of the study that has no completed outcome in ``output``; write the report.

    A completed case computed by another schemelab version or commit (its case.json says which) is
    kept and counted in the log, or computed again with ``rerun_stale``.
    """
    output = output_directory(output)
    study: Study = load_study(study_path)
    with claim(output, "study"), sigterm_as_interrupt() as termination:
        return _run_claimed(study, output, jobs, dask_scheduler, progress, log, termination, rerun_stale)


def _stale_note(stale: Counter, finished: int, current: tuple, rerun: bool) -> str:
    sources = ", ".join(f"{count} by {describe_identity(identity)}" for identity, count in stale.items())
    return (f"{sum(stale.values())} of the {finished} finished cases were computed by other code ({sources}; this "
            f"is {describe_identity(current)}): " + ("computing them again (--rerun-stale)" if rerun else
                                                     "kept; --rerun-stale computes them again"))


def _run_claimed(study: Study, output: Path, jobs, dask_scheduler, progress, log, termination,
                 rerun_stale: bool = False) -> StudyResult:
    (output / "cases").mkdir(parents=True, exist_ok=True)
    copy = output / STUDY_COPY
    if not (copy.exists() and os.path.samefile(study.path, copy)):  # the study file may be the copy itself
        write_atomic(copy, study.path.read_text(encoding="utf-8"))
    todo: list[Case] = []
    skipped = 0
    current = identity_of(code_identity())
    finished, stale = 0, Counter()  # completed cases; those of them that other code computed, by identity
    for case in study.cases:
        outcome = outcome_of(output, case) or {}
        if outcome.get("status") == "completed":
            finished += 1
            identity = identity_of(outcome)
            if identity != current:
                stale[identity] += 1
            if identity == current or not rerun_stale:
                skipped += 1
                continue
        directory = case_dir(output, case)
        if directory.exists() and not job_class(case.job).continues(directory):  # start that case afresh
            shutil.rmtree(directory)
        if case.error is not None:  # invalid configuration: failed without running
            directory.mkdir(parents=True)
            write_atomic(directory / CASE_FILE, json.dumps({"status": "failed", "error": case.error, "wall_time": 0.0}))
            continue
        todo.append(case)
    log(f"study {study.title}: {len(study.cases)} cases, {skipped} already finished (skipped), "
        f"{len(todo)} to run" + (f" on {dask_scheduler}" if dask_scheduler else f" with {jobs} job(s)"))
    if stale:
        log(_stale_note(stale, finished, current, rerun_stale))
    runner = _dask(todo, output, dask_scheduler) if dask_scheduler else _local(todo, output, jobs)
    bar = tqdm(total=len(todo), disable=(None if progress is None else not progress), unit="case", desc="study")
    interrupted = False
    try:
        with bar:
            for case, outcome in runner:
                bar.update()
                logging.getLogger(__name__).info("case %s: %s in %.3g s", case.case_id, outcome["status"],
                                                 outcome["wall_time"])
                if outcome["status"] != "completed":
                    tqdm.write(f"case {case.case_id} failed: {outcome['error'].splitlines()[0]}", file=sys.stderr)
                write_results(study, output, result_rows(study, output, with_reference=False))
                termination.check()
    except KeyboardInterrupt:
        interrupted = True
        raise
    finally:
        if interrupted:
            runner.close()  # the workers end before anything is written
        # after a signal only the metrics already cached are written: none is computed anew
        if not interrupted and jobs > 1 and not dask_scheduler:
            _metrics_in_parallel(study, output, jobs)
        rows = result_rows(study, output, compute=not interrupted)
        write_results(study, output, rows)
        write_report(study.title, study.description, study.report, rows, output, study.parameter_keys,
                     study.path.name)
        if interrupted:
            stopped = [case.case_id for case in todo if (outcome_of(output, case) or {}).get("status") == "interrupted"]
            waiting = [case for case in todo if outcome_of(output, case) is None]
            print(f"study interrupted: {len(stopped)} case(s) stopped ({', '.join(stopped) or 'none'}), "
                  f"{len(waiting)} not started; the same command continues it", file=sys.stderr)
    failed = sum(1 for r in rows if r["status"] != "completed")
    return StudyResult(output, rows, len(todo), skipped, failed)
