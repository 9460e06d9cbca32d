"""``auto``: the rule table, the fall-through to the next exact method, the result it returns.

Its optima against brute force in every order × capacity × objective are checked by
``tests/test_cross_solver.py``, which takes it from the registry like every other solver.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

import aar_opt.solvers.auto as auto
from aar_opt.bench.record import MAX_EXTRA_CHARS
from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.base import BuiltInSolver, Features, SolveResult
from aar_opt.solvers.registry import get_solver
from aar_opt.solvers.run import solve
from tests.helpers import approx, fixture_path, problem_of

REPO = Path(__file__).resolve().parents[1]
REPORT = re.compile(r"results/[\w-]+/[\w-]+\.md")
CASES = [(order, capacity, objective) for order in Order for capacity in (True, False)
         for objective in Objective]

# what the reports on main say (results/special, results/bnb, results/bnb_orders)
EXPECTED = {(Order.FIXED, False): "dp", (Order.FREE, False): "lap",
            (Order.FIXED, True): "bnb", (Order.CLASSES, True): "bnb", (Order.FREE, True): "bnb",
            (Order.CLASSES, False): "bnb"}


def _problem() -> Problem:
    return problem_of(str(fixture_path("two_tankers")))


def _options(order: Order, capacity: bool, objective: Objective) -> SolveOptions:
    return SolveOptions(objective=objective, order=order, capacity=capacity)


def _id(case: tuple[Order, bool, Objective]) -> str:
    order, capacity, objective = case
    return f"{order}-{'cap' if capacity else 'nocap'}-{objective}"


@pytest.mark.parametrize("case", CASES, ids=[_id(c) for c in CASES])
def test_rule_table_picks_the_benchmarked_method_and_names_its_report(
    case: tuple[Order, bool, Objective],
) -> None:
    order, capacity, objective = case
    expected = EXPECTED[order, capacity]
    options = _options(order, capacity, objective)
    for n in (1, 11, 100_000):  # every size: no report shows another method overtaking
        matching = [rule for rule in auto.RULES if rule.matches(options, n)]
        assert len(matching) == 1, f"{len(matching)} rows cover {case} at n={n}"
        assert matching[0].solver == expected
    rule = auto.rule_for(options, 11)
    assert rule is not None
    choice = auto.choose(_problem(), options)
    assert choice.solver == expected
    assert f"-> {expected}: " in choice.reason
    assert choice.reason.startswith(f"{order} order, capacity {'on' if capacity else 'off'}, "
                                    f"{objective}, {_problem().n_receivers} receivers")
    cited = REPORT.findall(choice.reason)
    assert cited, f"reason names no benchmark report: {choice.reason}"
    if rule.source is None:
        assert "not measured" in choice.reason
    else:
        assert choice.reason.endswith(f"({rule.source})")
    assert len(choice.reason) < MAX_EXTRA_CHARS  # the bench store keeps it whole


def test_every_report_the_rules_cite_exists() -> None:
    cited = {path for rule in auto.RULES
             for path in REPORT.findall(f"{rule.source} {rule.evidence}")}
    assert {"results/special/report.md", "results/bnb/report.md",
            "results/bnb_orders/report.md"} <= cited
    missing = [path for path in cited if not (REPO / path).is_file()]
    assert not missing


def test_rule_size_ranges_select_the_row() -> None:
    options = _options(Order.FIXED, True, Objective.TOTAL_TIME)
    small = auto.Rule(frozenset({Order.FIXED}), True, frozenset(Objective), (0, 50), "highs",
                      "results/milp/report.md", "small")
    large = auto.Rule(frozenset({Order.FIXED}), True, frozenset(Objective), (50, math.inf),
                      "bnb", "results/bnb/report.md", "large")
    rules = (small, large)
    assert auto.rule_for(options, 49, rules) is small
    assert auto.rule_for(options, 50, rules) is large
    assert auto.rule_for(_options(Order.FREE, True, Objective.TOTAL_TIME), 10, rules) is None


class _Refuser(BuiltInSolver):
    """An exact solver whose ``supports`` refuses everything."""

    name = "refuser"
    features = Features(exact=True)

    def supports(self, problem: Problem, options: SolveOptions) -> str | None:
        return "refuses every problem"

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        raise AssertionError("a refusing solver must not be run")


@pytest.fixture
def with_refuser(monkeypatch: pytest.MonkeyPatch) -> None:
    """``get_solver("refuser")`` inside ``auto`` gives :class:`_Refuser`."""
    monkeypatch.setattr(auto, "get_solver", lambda name: _Refuser() if name == "refuser"
                        else get_solver(name))


def test_falls_through_when_the_rule_solver_refuses_by_features() -> None:
    # dp takes only the fixed order without capacity: a row pointing it at the classes order
    # with capacity must fall to the first of FALLBACK that takes it, bnb
    rules = (auto.Rule(frozenset(Order), True, frozenset(Objective), auto.ANY_SIZE, "dp",
                       None, "test"),)
    choice = auto.choose(_problem(), _options(Order.CLASSES, True, Objective.MEAN_FUEL), rules)
    assert choice.solver == "bnb"
    assert "the next exact method that applies" in choice.reason
    assert "dp: order classes not supported" in choice.reason


def test_falls_through_when_supports_refuses_and_keeps_the_result(
    monkeypatch: pytest.MonkeyPatch, with_refuser: None
) -> None:
    monkeypatch.setattr(auto, "RULES", (auto.Rule(
        frozenset(Order), False, frozenset(Objective), auto.ANY_SIZE, "refuser", None, "test"),))
    problem = _problem()
    options = _options(Order.FIXED, False, Objective.MEAN_FUEL)
    run = solve(problem, "auto", options)
    direct = solve(problem, "bnb", options).result
    result = run.result
    assert run.applies and run.validation is not None and run.validation.valid
    assert result.extra["chosen"] == "bnb"
    assert "refuser: refuses every problem" in result.extra["reason"]
    assert result.solver == "auto" and result.solver_version == direct.solver_version
    assert result.status is direct.status
    assert result.objective == approx(direct.objective)
    assert np.array_equal(result.slot, direct.slot)


def test_refuses_only_when_no_exact_method_applies(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(auto, "get_solver", lambda name: _Refuser())
    problem = _problem()
    options = _options(Order.FIXED, True, Objective.TOTAL_TIME)
    assert auto.choose(problem, options).solver is None
    run = solve(problem, "auto", options)
    assert not run.applies
    assert "no exact method applies" in run.result.message
    assert "bnb: refuses every problem" in run.result.message


@pytest.mark.parametrize(("order", "capacity", "chosen"), [
    (Order.FIXED, False, "dp"), (Order.FREE, False, "lap"), (Order.FIXED, True, "bnb")])
def test_result_is_the_chosen_solvers_own(order: Order, capacity: bool, chosen: str) -> None:
    problem = problem_of(str(fixture_path("two_sides")))
    options = _options(order, capacity, Objective.MIN_FUEL)
    result = solve(problem, "auto", options).result
    direct = solve(problem, chosen, options).result
    assert result.extra["chosen"] == chosen and result.solver == "auto"
    assert (result.status, result.objective, result.bound, result.nodes,
            result.solver_version) == (direct.status, direct.objective, direct.bound,
                                       direct.nodes, direct.solver_version)
    assert np.array_equal(result.slot, direct.slot)
    assert auto.AutoSolver().features.refusal(options) is None
