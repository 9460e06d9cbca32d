"""``SolveOptions.threads`` reaches HiGHS, CP-SAT and CBC through every front end: the count
is read back from the library object as it starts its solve, or from the command line the
library was given, never from the front end's own code.

Each front end solves a small instance for real with a spy at the library's edge: HiGHS's
``run`` (the core class, which highspy's wrapper, PuLP and cvxpy all reach), CP-SAT's
``CpSolver.solve``, the CBC command PuLP starts, and the log of OR-Tools' CBC.
"""

from __future__ import annotations

import subprocess
from collections.abc import Callable
from typing import Any

import pytest

from aar_opt.options import SolveOptions
from aar_opt.solvers.base import SolveResult, Status
from aar_opt.solvers.highs import new_highs
from aar_opt.solvers.registry import get_solver
from tests.helpers import problem_of, solver_param

SMALL = "generate:wave:6:2:1"
THREADS = 2  # not the default (1): a count left unset, or fixed at 1, is seen
TIME_LIMIT_S = 60.0  # far above what these take: each one proves its optimum


def _solve(name: str, trace: bool = True) -> SolveResult:
    """Solve the small instance with ``name`` on :data:`THREADS` threads, to optimality."""
    options = SolveOptions(threads=THREADS, time_limit_s=TIME_LIMIT_S, trace=trace)
    result = get_solver(name).solve(problem_of(SMALL), options)
    assert result.status is Status.OPTIMAL, (result.status, result.message)
    return result


def _spy(monkeypatch: pytest.MonkeyPatch, owner: Any, method: str,
         read: Callable[..., object]) -> list[object]:
    """Wrap ``owner.method`` so that each call first records ``read(self, *args)``."""
    seen: list[object] = []
    original = getattr(owner, method)

    def spied(self: Any, *args: Any, **kwargs: Any) -> Any:
        seen.append(read(self, *args))
        return original(self, *args, **kwargs)

    monkeypatch.setattr(owner, method, spied)
    return seen


def _highs_threads(h: Any) -> object:
    found = h.getOptionValue("threads")
    return found[1] if isinstance(found, tuple) else found  # (status, value) in highspy 1.x


@pytest.mark.parametrize("name", [solver_param(n) for n in ("highs", "pulp-highs",
                                                            "cvxpy-highs")])
def test_threads_reach_highs(name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    import highspy

    core = getattr(highspy, "_Highs", highspy.Highs)
    seen = _spy(monkeypatch, core, "run", _highs_threads)
    try:
        _solve(name)
    finally:  # HiGHS's process-wide scheduler back to one thread, as the other tests run it
        new_highs(1)
    assert seen and set(seen) == {THREADS}, seen


@pytest.mark.parametrize("name", [solver_param("cpsat")])
def test_threads_reach_cpsat(name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    from ortools.sat.python import cp_model

    seen = _spy(monkeypatch, cp_model.CpSolver, "solve",
                lambda solver, *_: solver.parameters.num_workers)
    _solve(name)
    assert seen == [THREADS]


@pytest.mark.parametrize("name", [solver_param("pulp-cbc")])
def test_threads_reach_pulps_cbc(name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    commands: list[list[str]] = []
    original = subprocess.Popen

    def spied(args: Any, *rest: Any, **kwargs: Any) -> Any:
        commands.append([str(word) for word in args])
        return original(args, *rest, **kwargs)

    monkeypatch.setattr(subprocess, "Popen", spied)
    _solve(name)
    (cbc,) = [words for words in commands if "-solve" in words]  # not the version's "-quit"
    assert "-threads" in cbc, cbc
    assert cbc[cbc.index("-threads") + 1] == str(THREADS), cbc


@pytest.mark.parametrize("name", [solver_param("ortools-cbc")])
def test_threads_reach_ortools_cbc(name: str, monkeypatch: pytest.MonkeyPatch,
                                   capfd: pytest.CaptureFixture[str]) -> None:
    from ortools.linear_solver import pywraplp

    # CBC logs the command line it was given, with the output on; without the trace the
    # front end neither turns it on nor captures it
    _spy(monkeypatch, pywraplp.Solver, "Solve", lambda solver, *_: solver.EnableOutput())
    result = _solve(name, trace=False)
    log = capfd.readouterr().out
    (line,) = [line for line in log.splitlines() if line.startswith("command line - ")]
    words = line.split()
    assert words[words.index("-threads") + 1] == str(THREADS), line
    # and this CBC, built without threads, refuses the command (PuLP's CBC takes it): it
    # runs on one thread whatever the count, which a build that takes it will show here;
    # the run says so
    assert "No match for threads" in log
    assert result.extra["threads_set"] is False
