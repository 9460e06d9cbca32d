"""The free order's assignment as a bound of the fixed and classes orders with capacity
(the ``assignment`` phase of their plans, :mod:`aar_opt.solvers.bnb.plan`).

Every schedule of the fixed or classes order is one of the free order on the same pairs, so
the assignment without capacity (the free order's optimum without capacity, on the pairs the
capacity bans leave) is never better than the optimum of the fixed or classes order with
capacity, and never worse than the free order's optimum without capacity on every pair:
checked against brute force (stream and tight, 5 and 6 receivers) and HiGHS (every family,
up to 24 receivers), with 8 and 16 tankers.
"""

from __future__ import annotations

import math

import pytest

from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.bnb.search import Search
from aar_opt.solvers.registry import get_solver
from tests.helpers import brute_optima, problem_of, slack

OBJECTIVES = [Objective.TOTAL_TIME, Objective.MEAN_FUEL, Objective.MIN_FUEL,
              Objective.MAKESPAN]
ORDERS = [Order.FIXED, Order.CLASSES]
BRUTE = ["generate:stream:6:8:1", "generate:tight:6:8:1", "generate:stream:5:16:0",
         "generate:tight:5:16:1"]  # 1e5 to 5e5 assignments each: brute force in seconds
BY_HIGHS = ["generate:wave:12:8:0", "generate:stream:24:8:0", "generate:tight:24:8:0",
            "generate:wave:10:16:1", "generate:stream:24:16:0", "generate:tight:24:16:0"]


def assignment_bound(problem: Problem, order: Order, objective: Objective) -> float:
    """The ``assignment`` phase's bound of a ``bnb`` run (capacity on), in the objective's
    units and sense."""
    search = Search(problem, SolveOptions(objective=objective, order=order))
    found = search.phases()["assignment"](search.root, math.inf)
    assert found is not None
    return -found.bound if objective.maximise else found.bound


def no_better(bound: float, optimum: float, objective: Objective) -> bool:
    """``bound`` is a valid bound of ``optimum`` (within the agreement tolerance)."""
    if objective.maximise:
        return bound >= optimum - slack(optimum)
    return bound <= optimum + slack(optimum)


@pytest.mark.parametrize("source", BRUTE)
@pytest.mark.parametrize("order", ORDERS)
def test_the_assignment_bounds_the_order_against_brute_force(source: str,
                                                             order: Order) -> None:
    """Between the free order's optimum without capacity and the order's with capacity, by
    brute force, for every objective; the free order without capacity is that assignment,
    so where no pair is banned the two are equal."""
    problem = problem_of(source)
    with_capacity = brute_optima(source, order, True)
    free = brute_optima(source, Order.FREE, False)
    for objective in OBJECTIVES:
        optimum, loosest = with_capacity[objective], free[objective]
        assert optimum is not None and loosest is not None, (source, order, objective)
        bound = assignment_bound(problem, order, objective)
        assert no_better(bound, optimum, objective), (objective, bound, optimum)
        assert no_better(loosest, bound, objective), (objective, loosest, bound)


@pytest.mark.parametrize("source", BY_HIGHS)
def test_the_assignment_bounds_the_order_against_highs(source: str) -> None:
    """Never better than HiGHS's proven optimum of the fixed and classes orders with
    capacity, for every objective, and finite: a bound, not a guess."""
    problem = problem_of(source)
    highs = get_solver("highs")
    for order in ORDERS:
        for objective in OBJECTIVES:
            result = highs.solve(problem, SolveOptions(objective=objective, order=order,
                                                       time_limit_s=60.0))
            assert result.status.value == "optimal", (order, objective, result.status)
            bound = assignment_bound(problem, order, objective)
            assert math.isfinite(bound)
            assert no_better(bound, result.objective, objective), (
                order, objective, bound, result.objective)
