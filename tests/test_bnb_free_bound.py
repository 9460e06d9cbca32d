"""The free order's assignment as a bound of the fixed and classes orders with capacity
(the ``assignment`` phase of their plans, :mod:`aar_opt.solvers.bnb.plan`), and what keeps
that phase and the others quick at 16 tankers.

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

from aar_opt.generate import generate
from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.slots import Problem, build_problem
from aar_opt.solvers.bnb.count_chain import ClassChain
from aar_opt.solvers.bnb.heuristics import offer_assignment
from aar_opt.solvers.bnb.plan import Found, Skip
from aar_opt.solvers.bnb.search import BranchAndBound, Search
from aar_opt.solvers.bnb.tables import SUBSET_SLOTS_MOST
from aar_opt.solvers.bnb.tree import Incumbent
from aar_opt.solvers.registry import get_solver
from tests.helpers import brute_optima, problem_of, slack

OBJECTIVES = [Objective.TOTAL_TIME, Objective.MEAN_FUEL, Objective.MIN_FUEL,
              Objective.MAKESPAN]
ORDERS = [Order.FIXED, Order.CLASSES]
BRUTE = ["generate:stream:6:8:1", "generate:tight:6:8:1", "generate:stream:5:16:0",
         "generate:tight:5:16:1"]  # 1e5 to 5e5 assignments each: brute force in seconds
# HiGHS proves each in seconds of CPU (wave's pairs grow fastest: wave 10 x 16 took 29 s for
# the eight solves, 8 x 16 takes 14 s)
BY_HIGHS = ["generate:wave:6:8:0", "generate:stream:24:8:0", "generate:tight:24:8:0",
            "generate:wave:8:16:1", "generate:stream:24:16:0", "generate:tight:24:16:0"]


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
                                                       time_limit_s=600.0))
            assert result.status.value == "optimal", (order, objective, result.status)
            bound = assignment_bound(problem, order, objective)
            assert math.isfinite(bound)
            assert no_better(bound, result.objective, objective), (
                order, objective, bound, result.objective)


def test_sixteen_tankers_at_an_instant_skip_the_dps_over_its_subsets() -> None:
    """wave 20 x 16 (and 10 x 16 where HiGHS proves the optimum): every instant holds 16
    slots, past ``SUBSET_SLOTS_MOST``. The fixed
    order's mean_fuel run takes no priced sequence nor cost-to-go (each would walk 2^16
    tanker sets an instant) and has its bound from the assignment and the bucket
    Lagrangian; the classes order's root chain runs no exact chain: it hands the nodes the
    chain of slot counts, and its root bound, which lies between the assignment's and
    HiGHS's optimum."""
    problem = build_problem(generate("wave", 20, 16, 0).instance)
    fixed = Search(problem, SolveOptions(objective=Objective.MEAN_FUEL, order=Order.FIXED))
    assert max(fixed.tables.bucket_slots) == 16 > SUBSET_SLOTS_MOST
    assert not fixed.tables.subsets_tractable
    result = BranchAndBound().solve(problem, SolveOptions(objective=Objective.MEAN_FUEL,
                                                          order=Order.FIXED,
                                                          time_limit_s=20.0))
    phases = {phase["name"]: phase for phase in result.extra["phases"]}
    crowded = "skipped: 16 slots at one instant, more than 10: the DP walks their subsets"
    assert phases["priced sequence"]["outcome"] == phases["cost-to-go"]["outcome"] == crowded
    assert phases["assignment"]["bound"] is not None
    assert phases["bucket lagrangian"]["bound"] is not None
    problem = problem_of("generate:wave:10:16:1")
    classes = Search(problem, SolveOptions(objective=Objective.MEAN_FUEL, order=Order.CLASSES))
    assert not classes.tables.subsets_tractable
    found = classes.phases()["root chain"](classes.root, math.inf)
    assert found is not None and found.bounds is not None
    assert any(isinstance(bound, ClassChain) for bound in found.bounds)
    optimum = get_solver("highs").solve(problem, SolveOptions(
        objective=Objective.MEAN_FUEL, order=Order.CLASSES, time_limit_s=600.0))
    assert optimum.status.value == "optimal"
    assert -found.bound == pytest.approx(1373.2303056721103)  # kg
    assert assignment_bound(problem, Order.CLASSES, Objective.MEAN_FUEL) > -found.bound
    assert no_better(-found.bound, optimum.objective, Objective.MEAN_FUEL)


def test_the_assignment_is_mended_only_until_its_stop() -> None:
    """wave 30 x 2, free order: the least-cost assignment overfills a queue; mended, it is
    offered, but not once the stop has passed (the mending at 5,000 x 32 took minutes)."""
    problem = build_problem(generate("wave", 30, 2, 0).instance)
    search = Search(problem, SolveOptions(objective=Objective.TOTAL_TIME, order=Order.FREE))
    assert search.open_root is not None
    layout, cost = search.open_root.layout, search.tables.cost_array
    mended, late = Incumbent(1e-6), Incumbent(1e-6)
    offer_assignment(problem, search.tables, search.state, layout, mended, cost)
    offer_assignment(problem, search.tables, search.state, layout, late, cost, -math.inf)
    assert mended.value == pytest.approx(54752.78127443763)
    assert late.pairs is None


def test_the_classes_lp_is_left_out_past_its_pairs(monkeypatch: pytest.MonkeyPatch) -> None:
    """wave 12 x 2, classes, mean_fuel: the classes LP solves within a limit of its pairs,
    and is left out (its build cannot be stopped) with a limit one below."""
    from aar_opt.solvers.bnb import open_root

    problem = build_problem(generate("wave", 12, 2, 0).instance)
    options = SolveOptions(objective=Objective.MEAN_FUEL, order=Order.CLASSES)
    pairs = len(problem.pairs)
    monkeypatch.setattr(open_root, "CLASSES_LP_PAIRS_MOST", pairs)
    search = Search(problem, options)
    found = search.phases()["classes LP"](search.root, math.inf)
    assert isinstance(found, Found) and found.prices is not None
    monkeypatch.setattr(open_root, "CLASSES_LP_PAIRS_MOST", pairs - 1)
    search = Search(problem, options)
    assert search.phases()["classes LP"](search.root, math.inf) == Skip(
        f"{pairs:,} pairs, more than {pairs - 1:,}: the classes LP's build cannot be stopped")


@pytest.mark.parametrize("objective", [Objective.MIN_FUEL, Objective.MAKESPAN])
@pytest.mark.parametrize(("family", "n", "k", "seed"), [("stream", 5, 2, 0), ("tight", 6, 2, 1)])
def test_past_its_pairs_the_classes_threshold_is_the_free_order_s_and_bounds_the_optimum(
        monkeypatch: pytest.MonkeyPatch, objective: Objective, family: str, n: int, k: int,
        seed: int) -> None:
    """Classes order, capacity, bottleneck objectives: past ``CLASSES_LP_PAIRS_MOST`` pairs
    the threshold phase takes the free order's LP, says so, and its bound is at most the
    classes order's own threshold and the brute-force optimum (both minimised inside)."""
    from aar_opt.solvers.bnb import open_root

    source = f"generate:{family}:{n}:{k}:{seed}"
    problem = problem_of(source)
    options = SolveOptions(objective=objective, order=Order.CLASSES)
    own = Search(problem, options)
    own_found = own.phases()["threshold"](own.root, math.inf)
    monkeypatch.setattr(open_root, "CLASSES_LP_PAIRS_MOST", len(problem.pairs) - 1)
    free = Search(problem, options)
    free_found = free.phases()["threshold"](free.root, math.inf)
    assert isinstance(own_found, Found) and isinstance(free_found, Found)
    assert own_found.note == "" and free_found.note.startswith("the free order's LP (")
    optimum = brute_optima(source, Order.CLASSES, True)[objective]
    assert optimum is not None
    inside = -optimum if objective.maximise else optimum
    assert free_found.bound <= own_found.bound + 1e-9
    assert own_found.bound <= inside + slack(inside)
