"""``aar-opt solve --time-limit T`` keeps the limit with every general exact solver: the model
build and the library's search together, on an instance none of them closes in T.

The limit is asserted as a limit kept (``tests.limits``), never as a speed. The CBC front ends
get more: CBC checks its clock only between its own phases and overran a 3 s limit by up to
5 s on this instance with the machine loaded (pre-processing alone takes seconds here).
``bnb`` proves this instance in a fraction of a second (its limits are tested in
``tests/test_bnb*.py``); ``dp``, ``lap`` and the heuristics take milliseconds; the commercial
solvers refuse a model of this size (their limits: ``tests/test_callback_milp.py``).
"""

from __future__ import annotations

import json

import pytest

from aar_opt.cli import main
from aar_opt.options import SolveOptions
from aar_opt.solvers.base import LEAST_LIBRARY_S, library_limit_s
from tests.helpers import REPO
from tests.limits import latest_end_s

INSTANCE = REPO / "instances/hard/wave-n300-k6-s20.json"  # open at 40 s for all of these
LIMIT_S = 3.0
CBC_OVERRUN_S = 10.0  # CBC's own overrun past what it was given (see the module docstring)
GENERAL_SOLVERS = ["highs", "scip", "cpsat", "pulp-highs", "cvxpy-highs", "ortools-scip"]
CBC_SOLVERS = ["pulp-cbc", "ortools-cbc"]


@pytest.mark.parametrize("solver", GENERAL_SOLVERS + CBC_SOLVERS)
def test_solve_keeps_its_time_limit(solver: str, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["solve", str(INSTANCE), "--solver", solver, "--order", "classes",
                 "--objective", "mean_fuel", "--time-limit", str(LIMIT_S), "--json"])
    answer = json.loads(capsys.readouterr().out)
    # stopped by the limit: a schedule without a proof (exit 0) or none (exit 1)
    assert answer["status"] in ("feasible", "time_limit_no_solution"), answer["message"]
    assert code == (0 if answer["status"] == "feasible" else 1)
    spent_s = answer["build_s"] + answer["solve_s"]
    latest_s = latest_end_s(LIMIT_S) + (CBC_OVERRUN_S if solver in CBC_SOLVERS else 0.0)
    assert spent_s <= latest_s, f"{solver} took {spent_s:.1f} s on a {LIMIT_S} s limit"


def test_the_library_gets_the_limit_less_the_build() -> None:
    assert library_limit_s(SolveOptions(time_limit_s=3.0), 1.0) == pytest.approx(2.0)
    # a build past the limit leaves the library its least, never 0 (some read it as none)
    assert library_limit_s(SolveOptions(time_limit_s=3.0), 5.0) == LEAST_LIBRARY_S
    assert library_limit_s(SolveOptions(time_limit_s=1e-9), 0.5) == 1e-9  # as asked
    assert library_limit_s(SolveOptions(), 1.0) is None  # no limit
