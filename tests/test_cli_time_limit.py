"""``aar-opt solve --time-limit T`` keeps the limit with every general exact solver: the model
build and the library's search together, on an instance none of them closes in T.

The limit is asserted as a limit kept (``tests.limits``), never as a speed. The CBC front ends
overran a 3 s limit by up to 5 s on this instance (CBC checks its clock only between its own
pre-processing passes), and HiGHS's presolve and root can run on for seconds past its limit
(ERGO-Code/HiGHS#1501); under the command's watchdog
(:mod:`aar_opt.solvers.watchdog`) every solver ends by the watchdog's kill at the latest.
``bnb`` proves this instance in a fraction of a second (its limits are tested in
``tests/test_bnb*.py``); ``dp``, ``lap`` and the heuristics take milliseconds; the commercial
solvers refuse a model of this size (their limits: ``tests/test_callback_milp.py``).
"""

from __future__ import annotations

import json
import time

import pytest

from aar_opt.cli import main
from aar_opt.options import SolveOptions
from aar_opt.solvers.base import LEAST_LIBRARY_S, library_limit_s
from aar_opt.solvers.watchdog import kill_at_s
from tests.helpers import REPO
from tests.limits import latest_end_s

INSTANCE = REPO / "instances/hard/wave-n300-k6-s20.json"  # open at 40 s for all of these
LIMIT_S = 3.0
SOLVERS = ["highs", "scip", "cpsat", "pulp-highs", "cvxpy-highs", "ortools-scip", "pulp-cbc",
           "ortools-cbc"]


@pytest.mark.parametrize("solver", SOLVERS)
def test_solve_keeps_its_time_limit(solver: str, capsys: pytest.CaptureFixture[str]) -> None:
    started = time.perf_counter()
    code = main(["solve", str(INSTANCE), "--solver", solver, "--order", "classes",
                 "--objective", "mean_fuel", "--time-limit", str(LIMIT_S), "--json"])
    wall_s = time.perf_counter() - started
    answer = json.loads(capsys.readouterr().out)
    # stopped by the limit: a schedule without a proof (exit 0) or none (exit 1), never a
    # crash (a killed solve is a time limit without a schedule)
    assert answer["status"] in ("feasible", "time_limit_no_solution"), answer["message"]
    assert code == (0 if answer["status"] == "feasible" else 1)
    spent_s = answer["build_s"] + answer["solve_s"]
    assert spent_s <= latest_end_s(LIMIT_S), f"{solver} took {spent_s:.1f} s on {LIMIT_S} s"
    # the whole command, reading the instance and building the problem included
    assert wall_s <= latest_end_s(kill_at_s(LIMIT_S)), f"{solver}: {wall_s:.1f} s in all"


def test_the_library_gets_the_limit_less_the_build() -> None:
    assert library_limit_s(SolveOptions(time_limit_s=3.0), 1.0) == pytest.approx(2.0)
    # a build past the limit leaves the library its least, never 0 (some read it as none)
    assert library_limit_s(SolveOptions(time_limit_s=3.0), 5.0) == LEAST_LIBRARY_S
    assert library_limit_s(SolveOptions(time_limit_s=1e-9), 0.5) == 1e-9  # as asked
    assert library_limit_s(SolveOptions(), 1.0) is None  # no limit
