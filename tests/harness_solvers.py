"""Solvers for the harness tests only, given to sweeps as ``tests.harness_solvers:Class``.

They run in the isolated run process, which imports them by module path (runs start fresh
interpreters, so nothing patched in the test process would reach them): that process needs
:func:`tests.helpers.plugin_path` as ``PYTHONPATH``.
"""

from __future__ import annotations

import os
import signal
import time

from aar_opt.diagnose import earliest_slots_in_sequence
from aar_opt.options import Order, SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.base import Features, SolveResult, Status, schedule_from_slots
from aar_opt.validate import validate


class Earliest:
    """Each receiver in sequence order takes its earliest free allowed slot (capacity ignored)."""

    name = "earliest"
    features = Features(exact=False)
    install_hint = ""
    packages = ()
    pause_s = 0.0
    objective_offset = 0.0

    def is_available(self) -> bool:
        return True

    def version(self) -> str:
        return "test-1"

    def supports(self, problem: Problem, options: SolveOptions) -> str | None:
        return None

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        started = time.perf_counter()
        time.sleep(self.pause_s)
        slot = earliest_slots_in_sequence(problem)
        schedule = schedule_from_slots(problem, slot)
        check = validate(problem.instance, schedule, options.order, options.capacity)
        assert check.objectives is not None
        return SolveResult(
            solver=self.name, solver_version=self.version(), status=Status.FEASIBLE,
            options=options,
            objective=check.objectives.value(options.objective) + self.objective_offset,
            build_s=0.0, solve_s=time.perf_counter() - started, nodes=0, slot=slot,
        )


class Napping(Earliest):
    """:class:`Earliest` after a 0.4 s pause, so a sweep of it can be killed mid-way."""

    name = "napping"
    pause_s = 0.4


class Miscounting(Earliest):
    """:class:`Earliest` reporting an objective 1 unit off the validator's."""

    name = "miscounting"
    objective_offset = 1.0


class Sleeper(Earliest):
    """Ignores its time limit and sleeps for an hour."""

    name = "sleeper"

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        time.sleep(3600.0)
        raise AssertionError("woke up")


class Crasher(Earliest):
    """Dies as on a segmentation fault: SIGKILL to its own process."""

    name = "crasher"

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        os.kill(os.getpid(), signal.SIGKILL)
        raise AssertionError("survived")


class FreeOnly(Earliest):
    """Takes only the free order (to check that refused combinations are not planned)."""

    name = "free-only"
    features = Features(exact=False, orders=frozenset({Order.FREE}))
