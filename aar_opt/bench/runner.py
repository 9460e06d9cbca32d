"""The isolated run in a fresh interpreter, in its own session, killed hard past its limit.

Each run starts ``python -m aar_opt.bench.child`` with :class:`subprocess.Popen` and
``start_new_session=True``: a new interpreter (nothing inherited from a forked parent, where
HiGHS can hang) that leads its own process group. Past ``kill_after_s`` the whole group gets
SIGKILL, which also stops solver subprocesses such as CBC. The interpreter imports this
source tree's package, whatever the working directory
(:func:`~aar_opt.bench.provenance.same_source_env`). A fresh interpreter rather than a
:mod:`multiprocessing` child also works inside Dask workers, which are daemonic processes
that :mod:`multiprocessing` refuses to give children.

A run always yields a :class:`RunRecord` (:func:`outcome`, shared with the fork-server
launcher of :mod:`aar_opt.bench.launcher`, which local sweeps use): a kill is
``time_limit``, a non-zero exit or a signal is ``error`` with the last line the process
printed.
"""

from __future__ import annotations

import contextlib
import json
import logging
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from datetime import UTC, datetime
from functools import cache
from importlib import metadata
from pathlib import Path
from typing import Any

from aar_opt.bench.provenance import machine_info, same_source_env
from aar_opt.bench.record import TIME_LIMIT, RunRecord, RunSpec, make_record

logger = logging.getLogger(__name__)

_running: set[int] = set()
_running_lock = threading.Lock()
# set by kill_running, cleared when the launcher starts a sweep's runs: a forked run whose
# thread was starting it as the sweep was interrupted is killed as soon as it is tracked
# (aar_opt.bench.launcher.run_forked)
_stopping = threading.Event()

PACKAGES = ("aar-opt", "numpy", "scipy", "highspy", "pulp", "cvxpy", "ortools", "pyscipopt",
            "gurobipy", "xpress", "cplex")


@cache
def package_versions() -> str:
    """JSON object of the installed versions of the solver stack (``null`` when absent)."""
    versions: dict[str, str | None] = {}
    for name in PACKAGES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = None
    return json.dumps(versions, sort_keys=True)


def _kill_group(pid: int) -> None:
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.killpg(pid, signal.SIGKILL)


def kill_running() -> None:
    """SIGKILL the process group of every run this process has under way (on interrupt), and
    of each forked run tracked from now until :func:`accept_runs`."""
    _stopping.set()  # before the pids are read: a run tracked after that sees it set
    with _running_lock:
        pids = list(_running)
    for pid in pids:
        _kill_group(pid)


def _last_line(log: Path) -> str:
    lines = [line for line in log.read_text(errors="replace").splitlines() if line.strip()]
    return lines[-1].strip()[:300] if lines else ""


def _exit_reason(code: int) -> str:
    if code < 0:
        try:
            return f"killed by signal {signal.Signals(-code).name}"
        except ValueError:
            return f"killed by signal {-code}"
    return f"exited with status {code}"


def provenance() -> dict[str, Any]:
    """The provenance fields of a run's row, as of its start (``make_record`` keywords)."""
    return {"started_at": datetime.now(UTC).isoformat(timespec="seconds"),
            "host": socket.gethostname(), "machine": machine_info(),
            "packages": package_versions()}


def track(pid: int) -> None:
    """Count ``pid``'s process group among the runs under way (see :func:`kill_running`)."""
    with _running_lock:
        _running.add(pid)


def stopping() -> bool:
    """True when :func:`kill_running` has been called since the last :func:`accept_runs`:
    a forked run tracked now is to be killed at once."""
    return _stopping.is_set()


def accept_runs() -> None:
    """Let forked runs live again after :func:`kill_running` (a new sweep's runs)."""
    _stopping.clear()


def untrack(pid: int) -> None:
    """Kill what is left of ``pid``'s process group and stop counting it."""
    _kill_group(pid)
    with _running_lock:
        _running.discard(pid)


def outcome(spec: RunSpec, found: dict[str, Any], *, killed: bool, code: int,
            result: dict[str, Any] | None, log_path: Path, wall_s: float,
            launched_at: float) -> RunRecord:
    """The row of a run that ended: killed, dead without a result, or with ``result``.

    Parameters
    ----------
    spec : RunSpec
        The run.
    found : dict
        Its :func:`provenance`.
    killed : bool
        Its process group was killed past ``spec.kill_after_s``.
    code : int
        The exit status (negative: the signal that ended it).
    result : dict or None
        What the run reported (:func:`aar_opt.bench.child.run_payload`), if anything.
    log_path : Path
        Where its standard output and error went (the last line explains a crash).
    wall_s, launched_at : float
        Seconds from launch to end; the launch instant (s since the epoch).
    """
    if killed:
        logger.info("run %s killed after %.1f s", spec.run_id, wall_s)
        return make_record(spec, status=TIME_LIMIT, wall_s=wall_s, **found,
                           message=f"killed after {wall_s:.1f} s (limit "
                           f"{spec.options.time_limit_s:g} s, hard kill at "
                           f"{spec.kill_after_s:g} s)")
    if code != 0 or result is None:
        last = _last_line(log_path)
        reason = _exit_reason(code) + (f": {last}" if last else "")
        logger.info("run %s failed: %s", spec.run_id, reason)
        return make_record(spec, status="error", wall_s=wall_s, **found,
                           message=f"run process {reason}")
    return make_record(spec, status=result["status"], wall_s=wall_s, **found,
                       message=result.get("message", ""), result=result,
                       launched_at=launched_at)


def run_isolated(spec: RunSpec, instance: dict[str, Any]) -> RunRecord:
    """Run ``spec`` on ``instance`` (an instance dict) in a fresh interpreter; never raises for
    the run.

    The process group is killed with SIGKILL ``spec.kill_after_s`` seconds after the start.
    """
    payload = json.dumps({"instance": instance, "solver": spec.solver,
                          "options": spec.options.to_dict(), "repeats": spec.repeats})
    found = provenance()
    with tempfile.TemporaryDirectory(prefix="aar-run-") as tmp:
        result_path, log_path = Path(tmp) / "result.json", Path(tmp) / "log.txt"
        killed = False
        launched_at, start = time.time(), time.perf_counter()
        with open(log_path, "wb") as log:
            process = subprocess.Popen(
                [sys.executable, "-m", "aar_opt.bench.child", str(result_path)],
                stdin=subprocess.PIPE, stdout=log, stderr=subprocess.STDOUT,
                start_new_session=True, env=same_source_env(os.environ),
            )
            assert process.stdin is not None
            track(process.pid)
            try:
                with contextlib.suppress(BrokenPipeError):
                    process.stdin.write(payload.encode() + b"\n")
                    process.stdin.flush()
                try:
                    code = process.wait(timeout=spec.kill_after_s)
                except subprocess.TimeoutExpired:
                    killed = True
                    _kill_group(process.pid)
                    code = process.wait()
            finally:
                untrack(process.pid)
                process.stdin.close()
                if process.poll() is None:
                    process.kill()
                    process.wait()
        wall_s = time.perf_counter() - start
        result = json.loads(result_path.read_text()) if result_path.exists() else None
        return outcome(spec, found, killed=killed, code=code, result=result, log_path=log_path,
                       wall_s=wall_s, launched_at=launched_at)
