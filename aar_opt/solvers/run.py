"""Run a solver and check what it returns: every schedule goes through the validator.

A schedule the validator rejects, or an objective that differs from the validator's by more
than :data:`OBJECTIVE_RTOL`, turns the result into an ``error`` with the reason. A solver that
raises becomes an ``error`` result too: a run is recorded, never lost.
"""

from __future__ import annotations

import dataclasses
import logging
import math
import resource
import sys
import time
import traceback
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from aar_opt.diagnose import diagnose
from aar_opt.options import SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.base import SolveResult, Status, no_schedule
from aar_opt.solvers.registry import get_solver
from aar_opt.solvers.trace import end_trace
from aar_opt.solvers.watchdog import watched_solve
from aar_opt.validate import Validation, validate

logger = logging.getLogger(__name__)

OBJECTIVE_RTOL = 1e-6
OBJECTIVE_ATOL = 1e-6


@dataclass(frozen=True, slots=True)
class CheckedRun:
    """A solver's result after validation (``validation`` is ``None`` without a schedule).

    ``applies`` is False when the solver refused the problem or options (the result is then
    an ``error`` whose message gives the reason).
    """

    result: SolveResult
    validation: Validation | None
    applies: bool = True


def objectives_agree(reported: float, recomputed: float) -> bool:
    """True when a solver's objective matches the validator's within the named tolerances."""
    return math.isclose(reported, recomputed, rel_tol=OBJECTIVE_RTOL, abs_tol=OBJECTIVE_ATOL)


def check_result(problem: Problem, result: SolveResult) -> CheckedRun:
    """Validate the schedule of ``result`` and compare objectives; an ``error`` on mismatch."""
    options = result.options
    if not result.status.has_schedule:
        if result.status is Status.INFEASIBLE and not result.message:
            reasons = diagnose(problem, options.order)
            result = result.replace(message="; ".join(reasons) or "no feasible schedule")
        return CheckedRun(result, None)
    schedule = result.schedule(problem)
    if schedule is None:
        return CheckedRun(result.replace(
            status=Status.ERROR, message=f"status {result.status} without a schedule"), None)
    validation = validate(problem.instance, schedule, options.order, options.capacity)
    if not validation.valid:
        first = "; ".join(v.message for v in validation.violations[:3])
        return CheckedRun(result.replace(
            status=Status.ERROR,
            message=f"validator rejects the schedule ({len(validation.violations)} "
            f"violations): {first}"), validation)
    assert validation.objectives is not None
    recomputed = validation.objectives.value(options.objective)
    if not objectives_agree(result.objective, recomputed):
        return CheckedRun(result.replace(
            status=Status.ERROR,
            message=f"solver objective {result.objective!r} differs from the validator's "
            f"{recomputed!r}"), validation)
    return CheckedRun(result, validation)


def peak_rss_mb() -> float:
    """The peak resident memory of this process so far, or of its largest finished child
    process where that is more (CBC through PuLP runs as one), in MiB. It counts the
    interpreter and the libraries loaded before a solve: in a process that runs one solve
    (``aar-opt solve``, a benchmark run) it is that solve's peak; in a longer one (a
    notebook), the largest of its solves so far. On Linux the process's own peak is its
    ``VmHWM``, not ``getrusage``'s ``ru_maxrss``, which keeps the peak of the process it was
    started from (a fork's copy of the harness) across ``exec``."""
    children = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    status = Path("/proc/self/status")
    if status.exists():
        own_kb = next(int(line.split()[1]) for line in status.read_text().splitlines()
                      if line.startswith("VmHWM:"))
        return max(own_kb, children) / 1024
    unit = 1 if sys.platform == "darwin" else 1024  # ru_maxrss: bytes on macOS, else kB
    own = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return max(own, children) * unit / 2**20


def with_end_trace(result: SolveResult) -> SolveResult:
    """``result``, given the one-record trace of its end state when it has no trace (a method
    without intermediate results, or a run that ended before its solver started one)."""
    if result.trace:
        return result
    return result.replace(trace=end_trace(result.solve_s, result.objective, result.bound))


def solve(problem: Problem, solver_name: str, options: SolveOptions,
          watched: bool = False) -> CheckedRun:
    """Solve ``problem`` with the named solver and check the result.

    An unavailable solver or one that refuses the options returns an ``error`` result with
    the reason (install hint, unsupported option). A receiver without any allowed slot makes
    the result ``infeasible`` with the diagnosis, whichever solver was named. Every result
    has a trace (:func:`with_end_trace`) and records the process's peak memory after the
    solve and its validation (``extra.peak_rss_mb``, :func:`peak_rss_mb`). ``watched``: the
    solve runs in a child process killed once past its time limit
    (:mod:`aar_opt.solvers.watchdog`), for a caller that must return near the limit whatever
    the library does.
    """
    checked = _solve(problem, solver_name, options, watched)
    result = with_end_trace(checked.result)
    result = result.replace(extra={**result.extra, "peak_rss_mb": peak_rss_mb()})
    return dataclasses.replace(checked, result=result)


def _solve(problem: Problem, solver_name: str, options: SolveOptions,
           watched: bool) -> CheckedRun:
    solver = get_solver(solver_name)
    if not solver.is_available():
        return CheckedRun(no_schedule(solver_name, "", Status.ERROR, options,
                                      f"not installed: {solver.install_hint}"), None)
    version = solver.version()
    refusal = solver.features.refusal(options) or solver.supports(problem, options)
    if refusal:
        return CheckedRun(no_schedule(solver_name, version, Status.ERROR, options,
                                      f"{solver_name} does not apply: {refusal}"), None,
                          applies=False)
    if np.any(np.diff(problem.pairs.start) == 0):
        # C1 cannot hold for a receiver without an allowed pair: a proof, for every solver,
        # before any model is built (and some libraries call a column-less model "empty")
        return check_result(problem, no_schedule(solver_name, version, Status.INFEASIBLE,
                                                 options))
    started = time.perf_counter()
    try:
        result = (watched_solve(solver, solver_name, problem, options) if watched
                  else solver.solve(problem, options))
    except Exception as error:  # a crashing solver is a recorded failed run
        logger.debug("solver %s raised", solver_name, exc_info=True)
        trace = traceback.format_exc(limit=3)
        return CheckedRun(no_schedule(
            solver_name, version, Status.ERROR, options,
            f"{type(error).__name__}: {error}", solve_s=time.perf_counter() - started,
            extra={"traceback": trace}), None)
    return check_result(problem, result)
