"""Run a planned sweep: local parallel runs or a Dask cluster, rows stored as runs end.

Locally, ``jobs`` threads each wait on one isolated run process at a time, forked from a
server that imported the package and the solvers once
(:func:`aar_opt.bench.launcher.run_forked`). With a Dask scheduler address every run is one
Dask task that starts an isolated process in a fresh interpreter on its worker
(:func:`aar_opt.bench.runner.run_isolated`), so the hard kill works there too (Dask's own
cancel does not stop a running task). Either way the rows come back to this process, which
alone writes its rows to the store.

Runs are handed out a few at a time (a window of :data:`DASK_WINDOW_PER_THREAD` per cluster
thread, or ``jobs`` locally), each claimed in the store just before it starts
(:meth:`aar_opt.bench.store.Store.claim`), so several ``bench`` processes on one store split
the work. On a cluster the instance travels with each task (nothing lives on one worker
only), so a task whose worker dies is rerun elsewhere by Dask (the scheduler's
``distributed.scheduler.allowed-failures``, 3 by default). A task that still cannot finish
(``KilledWorker``, cancelled) is *lost*: not a result, not stored, done again by the next run
of the same command (SPEC §10). A scheduler that goes away raises :class:`SchedulerLost`.
"""

from __future__ import annotations

import contextlib
import logging
import os
import time
from collections import deque
from collections.abc import Callable, Collection, Generator, Iterator, Mapping, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ThreadPoolExecutor
from concurrent.futures import wait as wait_local
from dataclasses import asdict, dataclass
from datetime import UTC, datetime
from typing import Any, Protocol

from aar_opt.bench.launcher import run_forked, start_launcher
from aar_opt.bench.plan import Plan
from aar_opt.bench.provenance import machine_info, machine_state, solver_versions, source_commit
from aar_opt.bench.record import RunRecord, RunSpec
from aar_opt.bench.runner import kill_running, package_versions, run_isolated
from aar_opt.bench.store import HEARTBEAT_S, Store

logger = logging.getLogger(__name__)

DASK_WINDOW_PER_THREAD = 2  # runs in flight per cluster thread: one running, one queued behind
DASK_POLL_S = 0.05  # how often finished Dask tasks are looked for (s); small next to a run
DASK_CLOSE_S = 5.0  # at most this long to close the client, even with the scheduler gone (s)


class SchedulerLost(RuntimeError):
    """The Dask scheduler went away during a sweep; the runs not stored are to be redone."""


@dataclass(frozen=True, slots=True)
class Summary:
    """Counts of one ``bench`` invocation.

    ``planned`` runs in the sweep, ``skipped`` already in the store (or run meanwhile by
    another ``bench`` process on the same store), ``done`` run and stored now, ``failed`` of
    those done, the ones that crashed, were killed or were rejected (status ``error`` or
    ``time_limit``); ``lost`` runs that could not finish for a reason outside the solver
    (a lost worker, a cancelled task): not stored, done by the next invocation;
    ``inapplicable`` solver/option combinations left out because the solver's features
    refuse them; ``not_installed`` runs left out because their solver is not installed;
    ``unneeded`` noise-seed runs not made because the run they repeat did not solve (a
    sweep's ``noise_seeds``).
    """

    planned: int
    done: int
    skipped: int
    failed: int
    lost: int
    inapplicable: int
    not_installed: int = 0
    unneeded: int = 0

    def to_dict(self) -> dict[str, int]:
        """JSON-ready dict."""
        return asdict(self)


class _Backend(Protocol):
    def window(self) -> int: ...

    def submit(self, spec: RunSpec, instance: dict[str, Any]) -> Any: ...

    def wait(self, futures: Collection[Any], timeout_s: float) -> list[Any]: ...

    def outcome(self, future: Any, spec: RunSpec) -> RunRecord | None: ...

    def close(self) -> None: ...


class _Local:
    """Threads on this machine, each waiting on one run process forked from the fork server
    that :func:`~aar_opt.bench.launcher.start_launcher` starts with ``solvers`` imported."""

    def __init__(self, jobs: int, solvers: Collection[str]) -> None:
        start_launcher(solvers)
        self.jobs = jobs
        self.pool = ThreadPoolExecutor(max_workers=jobs, thread_name_prefix="aar-run")

    def window(self) -> int:
        return self.jobs

    def submit(self, spec: RunSpec, instance: dict[str, Any]) -> Future[RunRecord]:
        return self.pool.submit(run_forked, spec, instance)

    def wait(self, futures: Collection[Any], timeout_s: float) -> list[Any]:
        return list(wait_local(futures, timeout=timeout_s, return_when=FIRST_COMPLETED).done)

    def outcome(self, future: Any, spec: RunSpec) -> RunRecord | None:
        record: RunRecord = future.result()
        return record

    def close(self) -> None:
        self.pool.shutdown(wait=False, cancel_futures=True)
        kill_running()
        self.pool.shutdown(wait=True)


class _Dask:
    """One Dask task per run on the cluster at ``address``; the instance goes with the task."""

    def __init__(self, address: str) -> None:
        from distributed import Client

        self.address = address
        self.client = Client(address)

    def _check(self) -> None:
        if self.client.status != "running":
            raise SchedulerLost(f"dask scheduler {self.address} went away")

    def window(self) -> int:
        self._check()
        try:
            threads = sum(self.client.nthreads().values())
        except OSError as error:  # the connection closed under the call
            raise SchedulerLost(f"dask scheduler {self.address} went away") from error
        return DASK_WINDOW_PER_THREAD * max(1, threads)

    def submit(self, spec: RunSpec, instance: dict[str, Any]) -> Any:
        self._check()
        return self.client.submit(run_isolated, spec, instance, pure=False)

    def wait(self, futures: Collection[Any], timeout_s: float) -> list[Any]:
        deadline = time.monotonic() + timeout_s
        while True:
            done = [future for future in futures if future.done()]
            if done or time.monotonic() >= deadline:
                return done
            time.sleep(DASK_POLL_S)

    def outcome(self, future: Any, spec: RunSpec) -> RunRecord | None:
        try:
            record: RunRecord = future.result()
        except Exception as error:
            if (self.client.status != "running"
                    or getattr(error, "reason", "") == "scheduler-connection-lost"):
                raise SchedulerLost(f"dask scheduler {self.address} went away") from error
            logger.warning("run %s lost on the cluster (to be redone): %s: %s", spec.run_id,
                           type(error).__name__, error)
            return None
        return record

    def close(self) -> None:
        self.client.close(timeout=DASK_CLOSE_S)


def _backend(jobs: int | None, scheduler: str | None, runs: Sequence[RunSpec]) -> _Backend:
    if scheduler:
        return _Dask(scheduler)
    workers = jobs or os.cpu_count() or 1
    if workers < 1:
        raise ValueError(f"jobs {jobs!r} must be >= 1")
    return _Local(workers, {spec.solver for spec in runs})


def _drive(runs: Sequence[RunSpec], instances: Mapping[str, dict[str, Any]],
           backend: _Backend, admit: Callable[[RunSpec], bool],
           beat: Callable[[], None]) -> Generator[tuple[RunSpec, RunRecord | None], None, None]:
    """Hand out the admitted runs a window at a time; yield each one's record (``None``:
    lost) as it ends. ``beat`` is called at least every :data:`HEARTBEAT_S` seconds."""
    queue = deque(runs)
    flying: dict[Any, RunSpec] = {}
    last_beat = time.monotonic()
    try:
        while queue or flying:
            if queue and len(flying) < (limit := backend.window()):
                while queue and len(flying) < limit:
                    spec = queue.popleft()
                    if admit(spec):
                        flying[backend.submit(spec, instances[spec.instance_sha])] = spec
            if flying:
                for future in backend.wait(list(flying), HEARTBEAT_S):
                    spec = flying.pop(future)
                    yield spec, backend.outcome(future, spec)
            if time.monotonic() - last_beat >= HEARTBEAT_S:
                beat()
                last_beat = time.monotonic()
    finally:
        backend.close()


def execute(runs: Sequence[RunSpec], instances: Mapping[str, dict[str, Any]], *,
            jobs: int | None = None, scheduler: str | None = None) -> Iterator[RunRecord]:
    """Run ``runs`` isolated and yield each record as its run ends (in completion order).

    ``instances`` maps instance hashes to instance dicts; ``jobs`` (default: the CPU count)
    bounds local parallelism; ``scheduler`` a Dask scheduler address sends the runs there.
    Runs lost on a cluster yield nothing (they are logged).
    """
    if not runs:
        return iter(())
    outcomes = _drive(runs, instances, _backend(jobs, scheduler, runs), lambda spec: True,
                      lambda: None)
    return (record for _, record in outcomes if record is not None)


def run_sweep(
    plan: Plan, store: Store, *, jobs: int | None = None, scheduler: str | None = None,
    command: str = "", sweep: str = "", sweep_sha256: str | None = None,
    on_start: Callable[[int, int], None] | None = None,
    on_result: Callable[[RunRecord | None], None] | None = None,
) -> Summary:
    """Run every run of ``plan`` not yet in ``store``; each row is committed as its run ends.

    ``on_start(pending, skipped)`` is called once before the first run; ``on_result(record)``
    once for each of the ``pending`` runs, after its row is written, or with ``None`` when it
    was lost, was taken by another process or is a noise-seed run found not needed. The
    noise-seed runs (:attr:`RunSpec.repeat_of`) come after all the others; those of a run
    stored already that did not solve are neither pending nor skipped. The machine's state is
    measured only when some run is pending. ``command`` and ``sweep`` are
    recorded in the store's ``sweeps`` table, with the counts, also when
    :class:`SchedulerLost` ends the sweep, and with the provenance of
    :mod:`aar_opt.bench.provenance` (``sweep_sha256`` is the sweep file's hash).
    """
    finished, measured = store.done_ids(), store.measured_ids()
    left = [spec for spec in plan.runs if spec.run_id not in finished]
    unneeded = {spec.run_id for spec in left  # noise-seed runs of a stored run not measured
                if spec.repeat_of in finished and spec.repeat_of not in measured}
    pending = [spec for spec in left if spec.run_id not in unneeded]
    provenance = {
        "commit": source_commit(), "sweep_sha256": sweep_sha256,
        "jobs": "dask" if scheduler else jobs or os.cpu_count() or 1,
        "solvers": solver_versions(sorted({spec.solver for spec in plan.runs}))}
    if pending:  # the machine's state matters only to runs made now
        provenance["start"] = machine_state()
    sweep_id = store.begin_sweep(datetime.now(UTC).isoformat(timespec="milliseconds"), command,
                                 sweep, machine_info(), provenance)
    logger.info("%d runs planned, %d already stored, %d to run (packages %s)",
                len(plan.runs), len(finished), len(pending), package_versions())
    if on_start is not None:
        on_start(len(pending), len(plan.runs) - len(pending) - len(unneeded))
    counts = {"done": 0, "failed": 0, "lost": 0, "elsewhere": 0, "unneeded": len(unneeded)}
    owner = store.register_owner()

    def admit(spec: RunSpec) -> bool:
        if store.claim(spec.run_id, owner):
            return True
        counts["elsewhere"] += 1
        if on_result is not None:
            on_result(None)
        return False

    def summary() -> Summary:
        return Summary(planned=len(plan.runs), done=counts["done"],
                       skipped=len(plan.runs) - len(pending) - len(unneeded)
                       + counts["elsewhere"],
                       failed=counts["failed"], lost=counts["lost"],
                       inapplicable=plan.inapplicable, not_installed=plan.not_installed,
                       unneeded=counts["unneeded"])

    data = {sha: item.data for sha, item in plan.instances.items()}
    lost: set[str] = set()

    def make(specs: Sequence[RunSpec]) -> None:
        if not specs:
            return
        outcomes = _drive(specs, data, _backend(jobs, scheduler, specs), admit,
                          lambda: store.heartbeat(owner))
        with contextlib.closing(outcomes):
            for spec, record in outcomes:
                if record is None:
                    counts["lost"] += 1
                    lost.add(spec.run_id)
                    store.release(spec.run_id, owner)
                elif store.insert(record := record.stored_now()):
                    counts["done"] += 1
                    counts["failed"] += record.failed
                else:  # stored meanwhile by a process that took over a stale claim
                    counts["elsewhere"] += 1
                if on_result is not None:
                    on_result(record)

    try:
        make([spec for spec in pending if spec.repeat_of is None])
        make(_noise_runs_to_make([spec for spec in pending if spec.repeat_of is not None],
                                 store, lost, counts, on_result))
    finally:
        store.drop_owner(owner)
        store.end_sweep(sweep_id, datetime.now(UTC).isoformat(timespec="milliseconds"),
                        summary().to_dict(), machine_state() if pending else None)
    return summary()


def _noise_runs_to_make(specs: Sequence[RunSpec], store: Store, lost: Collection[str],
                        counts: dict[str, int],
                        on_result: Callable[[RunRecord | None], None] | None) -> list[RunSpec]:
    """The noise-seed runs whose repeated run was measured (:attr:`RunRecord.measured`); the
    others are counted (``unneeded`` when that run measured nothing, ``lost`` with it when it
    was lost here, ``elsewhere`` when another process has it) and reported to ``on_result``
    as ``None``."""
    if not specs:
        return []
    stored, measured = store.done_ids(), store.measured_ids()
    kept = []
    for spec in specs:
        if spec.repeat_of in measured:
            kept.append(spec)
            continue
        counts["unneeded" if spec.repeat_of in stored
               else "lost" if spec.repeat_of in lost else "elsewhere"] += 1
        if on_result is not None:
            on_result(None)
    return kept
