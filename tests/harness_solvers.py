"""Solvers for the harness tests only, given to sweeps as ``tests.harness_solvers:Class``.

They run in the isolated run process, which imports them by module path (runs are forked from
a server, or start fresh interpreters on a cluster: nothing patched in the test process
reaches them): that process needs :func:`tests.helpers.plugin_path` on its path.
"""

from __future__ import annotations

import dataclasses
import os
import signal
import subprocess
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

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


GATE_ENV = "AAR_TEST_GATE"
"""The folder through which the gated solvers below and a test meet (set in the test's
environment, which the sweep process, its run server and every run inherit)."""
WAIT_S = 60.0  # a gated run that waits this long goes on: the test then fails on its counts


def _wait_for(ready: Callable[[Path], bool]) -> None:
    """Poll the gate folder until ``ready`` says so, at most :data:`WAIT_S`."""
    folder = Path(os.environ[GATE_ENV])
    deadline = time.monotonic() + WAIT_S
    while not ready(folder) and time.monotonic() < deadline:
        time.sleep(0.02)


class Gated(Earliest):
    """:class:`Earliest` whose first :attr:`free_runs` runs go through at once; every later
    run waits until the test puts a file ``open`` in the gate folder. So a sweep of it stops
    after exactly that many runs, however fast the machine, until the test opens the gate."""

    name = "gated"
    free_runs = 3

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        folder = Path(os.environ[GATE_ENV])
        (folder / f"run-{os.getpid()}").touch()
        if len(list(folder.glob("run-*"))) > self.free_runs:
            _wait_for(lambda gate: (gate / "open").exists())
        return super().solve(problem, options)


class Meeting(Earliest):
    """:class:`Earliest` whose runs wait until runs of two run servers have started (each
    sweep process forks its runs from a server of its own): two sweeps at once on one store
    then both take runs, however far apart they start."""

    name = "meeting"

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        folder = Path(os.environ[GATE_ENV])
        (folder / f"server-{os.getppid()}").touch()
        _wait_for(lambda gate: len(list(gate.glob("server-*"))) >= 2)
        return super().solve(problem, options)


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


class Grouped(Earliest):
    """:class:`Earliest` reporting, in ``extra``, its process, group and session ids and the
    thread count of the process it was forked from."""

    name = "grouped"

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        parent = os.getppid()
        threads = len(os.listdir(f"/proc/{parent}/task"))
        return dataclasses.replace(super().solve(problem, options), extra={
            "pid": os.getpid(), "pgid": os.getpgid(0), "sid": os.getsid(0),
            "parent": parent, "parent_threads": threads})


class Spawner(Earliest):
    """Starts a ``sleep`` subprocess, writes its pid to ``TMPDIR/<instance name>.pids`` (the
    run's only channel to the test besides its row), then sleeps past any limit."""

    name = "spawner"

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        child = subprocess.Popen(["sleep", "3600"])
        pids = Path(tempfile.gettempdir()) / f"{problem.instance.name}.pids"
        with open(pids, "a") as handle:
            handle.write(f"{child.pid}\n")
        time.sleep(3600.0)
        raise AssertionError("woke up")


class Raiser(Earliest):
    """Raises a Python exception inside ``solve`` (a solver's bug, not a dead process)."""

    name = "raiser"
    error = "no schedule today"

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        raise RuntimeError(self.error)


class Doubler(Earliest):
    """:class:`Earliest`, but the second receiver in sequence is given the first one's slot:
    two receivers in one slot, which the validator rejects."""

    name = "doubler"

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        result = super().solve(problem, options)
        assert result.slot is not None
        first, second = problem.sequence[:2]
        slot = result.slot.copy()
        slot[second] = slot[first]
        return dataclasses.replace(result, slot=slot)


class Recorded(Gated):
    """:class:`Gated` whose runs may start together (a sweep of several jobs): each takes a
    numbered ticket in the gate folder, atomically, and the first :attr:`free_runs` tickets
    go through. Each run also leaves ``run-<pid>``, ``server-<pid>`` (the fork server it came
    from, so that a test can check that the server is gone too) and ``solved-<pid>`` once its
    solve has returned."""

    name = "recorded"

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        folder = Path(os.environ[GATE_ENV])
        (folder / f"server-{os.getppid()}").touch()
        (folder / f"run-{os.getpid()}").touch()
        if _ticket(folder) > self.free_runs:
            _wait_for(lambda gate: (gate / "open").exists())
        result = Earliest.solve(self, problem, options)
        (folder / f"solved-{os.getpid()}").touch()
        return result


def _ticket(folder: Path) -> int:
    """The least n for which this call creates ``ticket-<n>`` in ``folder`` (O_EXCL: two runs
    at once never get the same n, where counting files after adding one's own can give
    both the same count)."""
    number = 1
    while True:
        try:
            os.close(os.open(folder / f"ticket-{number}", os.O_CREAT | os.O_EXCL | os.O_WRONLY))
        except FileExistsError:
            number += 1
        else:
            return number


class Held(Earliest):
    """:class:`Earliest` that leaves ``TMPDIR/<instance name>.started``, waits (at most
    :data:`WAIT_S`) until the test creates ``TMPDIR/<instance name>.open``, and leaves
    ``TMPDIR/<instance name>.solved`` once its solve has returned: a gate for a run forked
    from a server started before the test set any environment (the instance's name is the
    channel, as for :class:`Spawner`)."""

    name = "held"

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        folder, name = Path(tempfile.gettempdir()), problem.instance.name
        (folder / f"{name}.started").touch()
        deadline = time.monotonic() + WAIT_S
        while not (folder / f"{name}.open").exists() and time.monotonic() < deadline:
            time.sleep(0.02)
        result = super().solve(problem, options)
        (folder / f"{name}.solved").touch()
        return result


HUNGRY_MIB = 300  # what Hungry's child process holds at once


class Hungry(Earliest):
    """:class:`Earliest` after a child process that holds :data:`HUNGRY_MIB` MiB at once (as
    CBC does under PuLP): the run's peak memory is the child's."""

    name = "hungry"

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        subprocess.run(["python3", "-c", f"block = b'x' * ({HUNGRY_MIB} * 2**20)"], check=True)
        return super().solve(problem, options)
