"""Run a planned sweep: local parallel runs or a Dask cluster, rows stored as runs end.

Locally, ``jobs`` threads each wait on one isolated run process at a time
(:func:`aar_opt.bench.runner.run_isolated`). With a Dask scheduler address every run is one
Dask task that starts the same isolated process on its worker, so the hard kill works there
too (Dask's own cancel does not stop a running task). Either way the rows come back to this
process, which alone writes the store.
"""

from __future__ import annotations

import logging
import os
from collections.abc import Callable, Iterator, Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import asdict, dataclass
from datetime import UTC, datetime
from typing import Any

from aar_opt.bench.record import RunRecord, RunSpec, make_record
from aar_opt.bench.runner import kill_running, machine_info, package_versions, run_isolated
from aar_opt.bench.store import Store
from aar_opt.bench.sweep import Plan

logger = logging.getLogger(__name__)


@dataclass(frozen=True, slots=True)
class Summary:
    """Counts of one ``bench`` invocation.

    ``planned`` runs in the sweep, ``skipped`` already in the store, ``done`` run now,
    ``failed`` of those done, the ones that crashed, were killed or were rejected
    (status ``error`` or ``time_limit``); ``inapplicable`` solver/option combinations left
    out because the solver's features refuse them.
    """

    planned: int
    done: int
    skipped: int
    failed: int
    inapplicable: int

    def to_dict(self) -> dict[str, int]:
        """JSON-ready dict."""
        return asdict(self)


def _local(runs: Sequence[RunSpec], instances: Mapping[str, dict[str, Any]],
           jobs: int) -> Iterator[RunRecord]:
    pool = ThreadPoolExecutor(max_workers=jobs, thread_name_prefix="aar-run")
    try:
        futures = [pool.submit(run_isolated, spec, instances[spec.instance_sha])
                   for spec in runs]
        for future in as_completed(futures):
            yield future.result()
    finally:
        pool.shutdown(wait=False, cancel_futures=True)
        kill_running()
        pool.shutdown(wait=True)


def _dask_failure(spec: RunSpec, error: BaseException) -> RunRecord:
    return make_record(
        spec, status="error", wall_s=0.0,
        started_at=datetime.now(UTC).isoformat(timespec="seconds"), host="", machine="{}",
        packages="{}", message=f"dask task failed: {type(error).__name__}: {error}")


def _dask(runs: Sequence[RunSpec], instances: Mapping[str, dict[str, Any]],
          address: str) -> Iterator[RunRecord]:
    from distributed import Client
    from distributed import as_completed as dask_completed

    with Client(address) as client:
        needed = {spec.instance_sha for spec in runs}
        # each instance sent once; in a list, since a scattered dict is split by its keys
        shared = {sha: client.scatter([instances[sha]], hash=False)[0] for sha in needed}
        specs = {}
        futures = []
        for spec in runs:
            future = client.submit(run_isolated, spec, shared[spec.instance_sha], pure=False)
            specs[future.key] = spec
            futures.append(future)
        try:
            for future in dask_completed(futures):
                try:
                    yield future.result()
                except Exception as error:  # a lost worker is a recorded failed run
                    logger.warning("dask task for run %s failed: %s",
                                   specs[future.key].run_id, error)
                    yield _dask_failure(specs[future.key], error)
        finally:
            client.cancel([f for f in futures if not f.done()])


def execute(runs: Sequence[RunSpec], instances: Mapping[str, dict[str, Any]], *,
            jobs: int | None = None, scheduler: str | None = None) -> Iterator[RunRecord]:
    """Run ``runs`` isolated and yield each record as its run ends (in completion order).

    ``instances`` maps instance hashes to instance dicts; ``jobs`` (default: the CPU count)
    bounds local parallelism; ``scheduler`` a Dask scheduler address sends the runs there.
    """
    if not runs:
        return iter(())
    if scheduler:
        return _dask(runs, instances, scheduler)
    workers = jobs or os.cpu_count() or 1
    if workers < 1:
        raise ValueError(f"jobs {jobs!r} must be >= 1")
    return _local(runs, instances, workers)


def run_sweep(
    plan: Plan, store: Store, *, jobs: int | None = None, scheduler: str | None = None,
    command: str = "", sweep: str = "", on_start: Callable[[int, int], None] | None = None,
    on_result: Callable[[RunRecord], None] | None = None,
) -> Summary:
    """Run every run of ``plan`` not yet in ``store``; each row is committed as its run ends.

    ``on_start(pending, skipped)`` is called once before the first run, ``on_result(record)``
    after each row is written. ``command`` and ``sweep`` are recorded in the store's
    ``sweeps`` table.
    """
    finished = store.done_ids()
    pending = [spec for spec in plan.runs if spec.run_id not in finished]
    skipped = len(plan.runs) - len(pending)
    sweep_id = store.begin_sweep(datetime.now(UTC).isoformat(timespec="seconds"), command,
                                 sweep, machine_info())
    logger.info("%d runs planned, %d already stored, %d to run (packages %s)",
                len(plan.runs), skipped, len(pending), package_versions())
    if on_start is not None:
        on_start(len(pending), skipped)
    done = failed = 0
    data = {sha: item.data for sha, item in plan.instances.items()}
    for record in execute(pending, data, jobs=jobs, scheduler=scheduler):
        if store.insert(record):
            done += 1
            failed += record.failed
        if on_result is not None:
            on_result(record)
    summary = Summary(planned=len(plan.runs), done=done, skipped=skipped, failed=failed,
                      inapplicable=plan.inapplicable)
    store.end_sweep(sweep_id, datetime.now(UTC).isoformat(timespec="seconds"),
                    summary.to_dict())
    return summary
