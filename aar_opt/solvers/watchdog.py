"""A solve in a child process, killed once past its time limit (``aar-opt solve``).

Every solver hands its library the time limit, but some libraries read their clock only
between phases: HiGHS not everywhere in its presolve and its root (ERGO-Code/HiGHS#1501,
#2226; on a wave 300 x 6 instance its presolve took 9 s and its root 7.5 s more, past a 3 s
limit), CBC between its pre-processing passes. A command-line solve must still return near
its limit. :func:`watched_solve` runs the solver's ``solve`` in a forked child, in a process
group of its own (a library's own processes, CBC's under PuLP, go with it), and waits for the
result until :func:`kill_at_s` seconds after the start: the limit, :data:`KILL_SHARE` of it
more, and :data:`KILL_AFTER_S`. Past that it kills the group and returns a
``time_limit_no_solution`` result that names the overrun, with the trace records the child
streamed before (:func:`aar_opt.solvers.trace.stream_records`): the bound and the incumbent's
value it had then. The incumbent's schedule stays in the killed process: a schedule is only
ever returned from a finished solve, through the validator.

A solver that raises in the child raises the same exception in the parent (or a
:class:`RuntimeError` naming it when it cannot be sent); a child that dies without a word
(killed by the system, a crash in a library) gives an ``error`` result that says so. Without
a time limit, or where the platform cannot fork, the solve runs in the calling process.
"""

from __future__ import annotations

import contextlib
import math
import multiprocessing
import os
import signal
import time
import traceback
from multiprocessing.connection import Connection
from typing import Any

from aar_opt.options import SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.base import Solver, SolveResult, Status, no_schedule
from aar_opt.solvers.trace import TracePoint, stream_records

KILL_SHARE = 0.05  # of the limit: the library's own last steps (writing back its incumbent)
KILL_AFTER_S = 1.0  # and this much more; the result is made and printed in well under 1 s


def kill_at_s(limit_s: float) -> float:
    """Seconds after the solve's start at which the watchdog kills it: the limit (s), plus
    :data:`KILL_SHARE` of it, plus :data:`KILL_AFTER_S`."""
    return limit_s * (1.0 + KILL_SHARE) + KILL_AFTER_S


def watched_solve(solver: Solver, name: str, problem: Problem,
                  options: SolveOptions) -> SolveResult:
    """``solver.solve(problem, options)``, in a child killed past :func:`kill_at_s` of the
    time limit (see the module docstring); ``name`` is the solver's registry name, for the
    result of a killed or dead child."""
    limit_s = options.time_limit_s
    if not math.isfinite(limit_s) or "fork" not in multiprocessing.get_all_start_methods():
        return solver.solve(problem, options)
    context = multiprocessing.get_context("fork")
    reader, writer = context.Pipe(duplex=False)
    started = time.perf_counter()
    child = context.Process(target=_child, args=(solver, problem, options, writer), daemon=True)
    child.start()
    writer.close()
    points: list[TracePoint] = []
    deadline = started + kill_at_s(limit_s)
    try:
        while True:
            left = deadline - time.perf_counter()
            if left <= 0 or not reader.poll(left):
                return _killed(solver, name, options, points, time.perf_counter() - started)
            try:
                kind, payload = reader.recv()
            except EOFError:  # the child died without a result
                child.join()
                return no_schedule(
                    name, solver.version(), Status.ERROR, options,
                    f"the solver's process died (exit code {child.exitcode}) without a result",
                    solve_s=time.perf_counter() - started, trace=tuple(points))
            if kind == "point":
                points.append(payload)
            elif kind == "result":
                return payload
            else:
                raise payload
    finally:
        _stop(child)
        reader.close()


def _child(solver: Solver, problem: Problem, options: SolveOptions, writer: Connection) -> None:
    """The child: a process group of its own, its trace records and then its result (or the
    exception it raised) sent to the parent."""
    os.setpgid(0, 0)
    stream_records(lambda point: writer.send(("point", point)))
    message: tuple[str, Any]
    try:
        message = ("result", solver.solve(problem, options))
    except Exception as error:  # sent to the parent, which raises it as run.solve expects
        message = ("raised", error)
        try:
            writer.send(message)
        except Exception:  # the exception does not pickle: its name and text do
            writer.send(("raised", RuntimeError(
                f"{type(error).__name__}: {error}\n{traceback.format_exc(limit=3)}")))
        return
    writer.send(message)


def _stop(child: multiprocessing.process.BaseProcess) -> None:
    """Kill the child's process group if it still runs, and reap the child."""
    if child.pid is not None and child.exitcode is None:
        with contextlib.suppress(ProcessLookupError):  # it ended meanwhile
            os.killpg(child.pid, signal.SIGKILL)
    child.join()


def _killed(solver: Solver, name: str, options: SolveOptions, points: list[TracePoint],
            spent_s: float) -> SolveResult:
    """The result of a solve killed at ``spent_s``: no schedule, its last traced bound."""
    last = points[-1] if points else TracePoint(spent_s)
    incumbent = ("" if math.isnan(last.incumbent) else
                 f"; its incumbent then, of value {last.incumbent:g}, stays unrecovered")
    message = (f"{name} was killed at {spent_s:.1f} s: its library did not stop on the "
               f"{options.time_limit_s:g} s limit{incumbent}")
    return no_schedule(name, solver.version(), Status.TIME_LIMIT_NO_SOLUTION, options,
                       message, bound=last.bound, solve_s=spent_s, trace=tuple(points))
