"""Local runs forked from a server that has already imported the package and the solvers.

:func:`start_launcher` starts a :mod:`multiprocessing` fork server once per process, with
the harness's child code, the sweep's solver modules and their libraries imported
(``set_forkserver_preload``). :func:`run_forked` then forks each run from that server: the
run skips the interpreter start-up and the imports, yet keeps everything the fresh
interpreter gave it. It leads its own session and process group (killed with SIGKILL past
``kill_after_s``, solver subprocesses included), starts from the server's clean state (the
server never solves anything), and a crash, a signal or a kill is that run's failed row.

The server imports this package from the harness's own source tree
(:func:`~aar_opt.bench.provenance.same_source_env`): Python starts it with ``-c``, which
puts the working directory first on its path (and Python 3.11 drops the path that
:mod:`multiprocessing` hands it), so a sweep run from another checkout would otherwise solve
with that checkout's code while recording this one's commit.

The server must run no thread when it forks (a forked thread's locks stay held in the
child): it is started with one BLAS thread (:data:`SINGLE_THREAD_ENV`, else OpenBLAS starts
its pool on importing numpy), and libraries that start threads when imported
(:data:`THREADED_ON_IMPORT`) are left for each run to import itself. HiGHS is imported but
never run there (a process forked after a HiGHS solve can hang). Inside Dask workers, which
run threads and may not have children, runs keep the fresh interpreter of
:mod:`aar_opt.bench.runner`.
"""

from __future__ import annotations

import contextlib
import json
import multiprocessing
import os
import signal
import tempfile
import threading
import time
from collections.abc import Iterable, Iterator
from multiprocessing import forkserver
from multiprocessing.connection import Connection, wait
from pathlib import Path
from typing import Any

from aar_opt.bench.child import run_payload
from aar_opt.bench.provenance import same_source_env
from aar_opt.bench.record import RunRecord, RunSpec
from aar_opt.bench.runner import accept_runs, outcome, provenance, stopping, track, untrack

# environment of the fork server: BLAS libraries that start a thread pool on import, kept at
# one thread so that the server runs no thread when it forks
SINGLE_THREAD_ENV = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
# distributions whose import starts a thread (OR-Tools' CP-SAT module, measured on 9.15)
THREADED_ON_IMPORT = frozenset({"ortools"})
# how often a run's thread looks whether its sweep was interrupted (s): Ctrl-C waits at most
# this long for a run that the interrupt's kill missed
STOP_POLL_S = 0.1
# what every run imports, whatever its solver
CORE_MODULES = ("aar_opt.bench.launcher", "aar_opt.bench.child", "aar_opt.solvers.run")

_context = multiprocessing.get_context("forkserver")
_start_lock = threading.Lock()
# Process.start() polls every other child of this process, and two threads reading one child's
# exit status at once leave one of them with 255: starts and polls take turns
_poll_lock = threading.Lock()
_started = False


def preload_modules(solvers: Iterable[str]) -> list[str]:
    """The modules the fork server imports for a sweep of ``solvers`` (registered names).

    The harness code, each solver's module and the libraries it needs, except those in
    :data:`THREADED_ON_IMPORT` and those not installed; plug-ins (``module:Class``) are
    imported by their runs.
    """
    from importlib.util import find_spec

    from aar_opt.solvers.registry import SOLVERS, get_solver

    modules = list(CORE_MODULES)
    for name in dict.fromkeys(solvers):
        if name not in SOLVERS:
            continue
        modules.append(SOLVERS[name].split(":")[0])
        modules += [package for package in get_solver(name).packages
                    if package not in THREADED_ON_IMPORT and find_spec(package) is not None]
    return list(dict.fromkeys(modules))


@contextlib.contextmanager
def _server_environment() -> Iterator[None]:
    """``os.environ`` for starting the fork server, restored afterwards: one BLAS thread
    (:data:`SINGLE_THREAD_ENV`, where not set already) and this source tree's package
    (:func:`~aar_opt.bench.provenance.same_source_env`)."""
    saved = dict(os.environ)
    os.environ.update(same_source_env({**SINGLE_THREAD_ENV, **os.environ}))
    try:
        yield
    finally:
        os.environ.clear()
        os.environ.update(saved)


def start_launcher(solvers: Iterable[str]) -> None:
    """Start the fork server with the modules of ``solvers`` imported (once per process: a
    server already running is kept, and a run imports what it lacks itself), and take runs
    again after an interrupted sweep (:func:`aar_opt.bench.runner.accept_runs`)."""
    global _started
    accept_runs()
    with _start_lock:
        _context.set_forkserver_preload(preload_modules(solvers))
        with _server_environment():
            forkserver.ensure_running()
        _started = True


def _die_with_parent(lifeline: Connection) -> None:
    """Wait for the harness's end of ``lifeline`` to close, then kill this run's group."""
    with contextlib.suppress(EOFError, OSError):
        lifeline.recv()
    os.killpg(os.getpgid(0), signal.SIGKILL)


def forked_run(payload: dict[str, Any], results: Connection, lifeline: Connection,
               log_path: str) -> None:
    """The body of a forked run: its own session, output to ``log_path``, the result as JSON
    to ``results`` (as the fresh interpreter writes it, so both give the same rows)."""
    os.setsid()
    log = os.open(log_path, os.O_WRONLY | os.O_CREAT | os.O_APPEND)
    os.dup2(log, 1)
    os.dup2(log, 2)
    threading.Thread(target=_die_with_parent, args=(lifeline,), daemon=True).start()
    results.send_bytes(json.dumps(run_payload(payload), default=str).encode())


def _wait_or_stop(objects: list[Any], deadline: float, lifeline: Connection) -> list[Any]:
    """Wait until one of ``objects`` is ready or ``deadline`` (monotonic s) passes; the ones
    ready. Once the sweep is interrupted (:func:`aar_opt.bench.runner.stopping`), close the
    run's ``lifeline``: the run then kills its own group, also when it was launched after the
    interrupt killed the runs under way, or before it led a group for killpg to find."""
    while True:
        if stopping() and not lifeline.closed:
            lifeline.close()
        left = deadline - time.monotonic()
        ready = wait(objects, timeout=max(0.0, min(left, STOP_POLL_S)))
        if ready or left <= STOP_POLL_S:
            return ready


def run_forked(spec: RunSpec, instance: dict[str, Any]) -> RunRecord:
    """Run ``spec`` on ``instance`` in a process forked from the server; never raises for the
    run. Past ``spec.kill_after_s`` its process group is killed with SIGKILL."""
    if not _started:
        start_launcher([spec.solver])
    payload = {"instance": instance, "solver": spec.solver, "options": spec.options.to_dict(),
               "repeats": spec.repeats}
    found = provenance()
    with tempfile.TemporaryDirectory(prefix="aar-run-") as tmp:
        log_path = Path(tmp) / "log.txt"
        receive, send = _context.Pipe(duplex=False)
        hold, lifeline = _context.Pipe(duplex=False)  # the run holds the reading end
        launched_at, start = time.time(), time.perf_counter()
        deadline = time.monotonic() + spec.kill_after_s
        process = _context.Process(target=forked_run, args=(payload, send, hold, str(log_path)),
                                   name=f"aar-run-{spec.run_id}")
        with _poll_lock:
            process.start()
        send.close()
        hold.close()
        pid = process.pid
        assert pid is not None  # set by start()
        track(pid)
        result = None
        try:
            if _wait_or_stop([receive, process.sentinel], deadline, lifeline) and receive.poll():
                with contextlib.suppress(EOFError, OSError):
                    result = json.loads(receive.recv_bytes())
            _wait_or_stop([process.sentinel], deadline, lifeline)
            with _poll_lock:
                killed = process.is_alive()
        finally:
            untrack(pid)
            wait([process.sentinel])
            with _poll_lock:
                process.join()
            receive.close()
            lifeline.close()
        code = process.exitcode
        return outcome(spec, found, killed=killed, code=-signal.SIGKILL if code is None else code,
                       result=result, log_path=log_path, wall_s=time.perf_counter() - start,
                       launched_at=launched_at)
