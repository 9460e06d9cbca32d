"""The watchdog of ``aar-opt solve``: a solve whose library overruns its limit is killed past
it, with its process group, and answers with its last traced bound; a result, an exception
or a dead child come back as they are. The solvers here are stand-ins that misbehave on
purpose; the limits are asserted as limits kept (``tests.limits``), never as speeds."""

from __future__ import annotations

import math
import os
import subprocess
import time
from pathlib import Path

import psutil
import pytest

from aar_opt.instance_format import load_instance
from aar_opt.options import SolveOptions
from aar_opt.slots import Problem, build_problem
from aar_opt.solvers.base import SolveResult, Status, no_schedule
from aar_opt.solvers.trace import TraceRecorder
from aar_opt.solvers.watchdog import kill_at_s, watched_solve
from tests.helpers import REPO
from tests.limits import latest_end_s

LIMIT_S = 0.5
SLEEP_S = 60.0  # far past any kill: a stand-in that ignores its limit


@pytest.fixture(scope="module")
def problem() -> Problem:
    return build_problem(load_instance(REPO / "instances/paper/paper-n11-k1-s0.json"))


class StandIn:
    """A solver whose ``solve`` runs ``behaviour(options)``."""

    def __init__(self, behaviour: object) -> None:
        self.behaviour = behaviour

    def version(self) -> str:
        return "0"

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        return self.behaviour(options)  # type: ignore[operator, no-any-return]


def _traces_then_hangs(options: SolveOptions) -> SolveResult:
    recorder = TraceRecorder(maximise=False)
    recorder.incumbent(120.0, bound=90.0)
    recorder.bound(95.0, force=True)
    time.sleep(SLEEP_S)
    raise AssertionError("not killed")


def _answers(options: SolveOptions) -> SolveResult:
    return no_schedule("stand-in", "0", Status.INFEASIBLE, options, f"pid {os.getpid()}")


def _raises(options: SolveOptions) -> SolveResult:
    raise ValueError("boom in the library")


class Unpicklable(Exception):
    def __reduce__(self) -> object:
        raise TypeError("no pickling")


def _raises_unpicklable(options: SolveOptions) -> SolveResult:
    raise Unpicklable("deep trouble")


def _dies(options: SolveOptions) -> SolveResult:
    os._exit(3)


def _watched(behaviour: object, problem: Problem,
             limit_s: float = LIMIT_S) -> tuple[SolveResult, float]:
    started = time.perf_counter()
    result = watched_solve(StandIn(behaviour), "stand-in", problem,  # type: ignore[arg-type]
                           SolveOptions(time_limit_s=limit_s))
    return result, time.perf_counter() - started


def test_an_overrun_is_killed_with_its_last_bound(problem: Problem) -> None:
    result, spent_s = _watched(_traces_then_hangs, problem)
    assert result.status is Status.TIME_LIMIT_NO_SOLUTION
    assert result.bound == 95.0 and math.isinf(result.objective)
    assert [(p.incumbent, p.bound) for p in result.trace] == [(120.0, 90.0), (120.0, 95.0)]
    assert "stand-in was killed at" in result.message
    assert "of value 120" in result.message and "0.5 s limit" in result.message
    assert kill_at_s(LIMIT_S) <= result.solve_s <= spent_s <= latest_end_s(kill_at_s(LIMIT_S))


def test_the_kill_takes_the_library_s_own_processes(problem: Problem, tmp_path: Path) -> None:
    pid_file = tmp_path / "pid"

    def spawns(options: SolveOptions) -> SolveResult:
        grandchild = subprocess.Popen(["sleep", str(SLEEP_S)])
        pid_file.write_text(str(grandchild.pid))
        time.sleep(SLEEP_S)
        raise AssertionError("not killed")

    result, _ = _watched(spawns, problem)
    assert result.status is Status.TIME_LIMIT_NO_SOLUTION
    pid = int(pid_file.read_text())
    deadline = time.monotonic() + 5.0
    while psutil.pid_exists(pid) and psutil.Process(pid).status() != psutil.STATUS_ZOMBIE:
        assert time.monotonic() < deadline, "the library's process outlived the kill"
        time.sleep(0.05)


def test_a_result_in_time_comes_back_from_the_child(problem: Problem) -> None:
    result, _ = _watched(_answers, problem)
    assert result.status is Status.INFEASIBLE and result.message != f"pid {os.getpid()}"
    # without a limit there is nothing to watch: the solve runs in this process
    result, _ = _watched(_answers, problem, limit_s=math.inf)
    assert result.message == f"pid {os.getpid()}"


def test_exceptions_and_deaths_are_reported(problem: Problem) -> None:
    with pytest.raises(ValueError, match="boom in the library"):
        _watched(_raises, problem)
    with pytest.raises(RuntimeError, match="Unpicklable: deep trouble"):
        _watched(_raises_unpicklable, problem)
    result, _ = _watched(_dies, problem)
    assert result.status is Status.ERROR
    assert result.message == "the solver's process died (exit code 3) without a result"


def test_the_command_line_solves_under_the_watchdog(monkeypatch: pytest.MonkeyPatch,
                                                    capsys: pytest.CaptureFixture[str]) -> None:
    from aar_opt.cli import main
    from aar_opt.solvers import run

    watched: list[str] = []

    def spy(solver: object, name: str, problem: Problem, options: SolveOptions) -> SolveResult:
        watched.append(name)
        return watched_solve(solver, name, problem, options)  # type: ignore[arg-type]

    monkeypatch.setattr(run, "watched_solve", spy)
    instance = str(REPO / "instances/paper/paper-n11-k1-s0.json")
    assert main(["solve", instance, "--solver", "highs", "--time-limit", "20"]) == 0
    assert watched == ["highs"]
    assert "optimal" in capsys.readouterr().out
