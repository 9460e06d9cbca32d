"""The custom branch-and-bound: optima agree with HiGHS, bounds stay valid under a time limit,
and an exhausted search reports infeasibility."""

from __future__ import annotations

import dataclasses
import math
from functools import cache
from pathlib import Path

import numpy as np
import pytest

from aar_opt.generate import generate
from aar_opt.instance_format import load_instance
from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.slots import Problem, build_problem
from aar_opt.solvers.base import SolveResult, Status, schedule_from_slots
from aar_opt.solvers.bnb import BranchAndBound, class_cells
from aar_opt.solvers.bnb.capacity_lp import (
    ThresholdLP,
    capacity_matrix,
    capacity_threshold,
    overfill,
)
from aar_opt.solvers.bnb.exact_chain import ClassSetChain
from aar_opt.solvers.bnb.heuristics import greedy, repair
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.open_order import ClassLayout
from aar_opt.solvers.bnb.search import Search
from aar_opt.solvers.bnb.sequence_lagrangian import price_sequence
from aar_opt.solvers.bnb.tables import Tables
from aar_opt.solvers.run import solve
from aar_opt.validate import validate
from tests.helpers import agree, slack
from tests.limits import latest_end_s

INSTANCES = Path(__file__).parent.parent / "instances"


CASES = {
    "wave-8x2": ("wave", 8, 2, 1),
    "paper-7": ("paper", 7, 1, 0),
    "tight-8x2": ("tight", 8, 2, 2),
}


@cache
def problem_of(case: str) -> Problem:
    family, n, k, seed = CASES[case]
    return build_problem(generate(family, n, k, seed).instance)


def _proves_highs_optimum(problem: Problem, options: SolveOptions) -> SolveResult:
    """bnb's result on ``problem``, checked optimal and equal to HiGHS's proven optimum."""
    ours = solve(problem, "bnb", options).result
    reference = solve(problem, "highs", options).result
    assert ours.status is Status.OPTIMAL and reference.status is Status.OPTIMAL, ours.message
    assert agree(ours.objective, reference.objective)
    return ours


def _bound_is_valid(objective: Objective, bound: float, optimum: float) -> bool:
    """A proven bound may not cut off the optimum (lower for minimised objectives)."""
    margin = slack(optimum)
    return bound >= optimum - margin if objective.maximise else bound <= optimum + margin


@pytest.mark.parametrize("case", sorted(CASES))
@pytest.mark.parametrize("order", list(Order))
@pytest.mark.parametrize("capacity", [True, False])
@pytest.mark.parametrize("objective", list(Objective))
def test_agrees_with_highs(case: str, order: Order, capacity: bool, objective: Objective) -> None:
    problem = problem_of(case)
    options = SolveOptions(objective=objective, order=order, capacity=capacity)
    ours = solve(problem, "bnb", options).result
    reference = solve(problem, "highs", options).result
    assert reference.status in (Status.OPTIMAL, Status.INFEASIBLE), reference.message
    if reference.status is Status.INFEASIBLE:
        assert ours.status is Status.INFEASIBLE, ours.message
        return
    assert ours.status is Status.OPTIMAL, ours.message
    assert agree(ours.objective, reference.objective)
    # optimal means bound and incumbent meet within the gap
    assert ours.gap <= options.gap * (1 + 1e-9)
    assert ours.nodes >= 1


def test_binding_capacity_agrees_with_highs() -> None:
    """wave, 60 receivers, 2 tankers: capacity raises the optimum (by 3.6 %); both agree."""
    problem = build_problem(generate("wave", 60, 2, 0).instance)
    ours = _proves_highs_optimum(problem, SolveOptions())
    without = solve(problem, "bnb", SolveOptions(capacity=False)).result
    assert ours.objective > without.objective * (1 + 1e-3)


@pytest.mark.parametrize(("n", "k", "seed"), [(20, 1, 0), (30, 2, 2), (40, 2, 3)])
def test_binding_capacity_mean_fuel_agrees_with_highs(n: int, k: int, seed: int) -> None:
    """mean_fuel where capacity lowers the optimum: the optimum without capacity is not a
    schedule; the capacity multipliers of the priced sequence DP meet HiGHS's optimum at the
    root, with no branching."""
    problem = build_problem(generate("wave", n, k, seed).instance)
    options = SolveOptions(objective=Objective.MEAN_FUEL)
    ours = _proves_highs_optimum(problem, options)
    without = solve(problem, "dp", SolveOptions(objective=Objective.MEAN_FUEL,
                                                capacity=False)).result
    assert ours.objective < without.objective * (1 - 1e-5)
    assert ours.nodes == 1


def test_priced_sequence_bound_lies_between_both_optima() -> None:
    """tight 50x1 s0, fixed, mean_fuel (capacity lowers the optimum by 3.4 %): the priced
    sequence DP's bound is valid, and far nearer the optimum than the optimum without
    capacity, the bound it starts from; the search closes the rest."""
    problem = build_problem(generate("tight", 50, 1, 0).instance)
    options = SolveOptions(objective=Objective.MEAN_FUEL)
    search = Search(problem, options)
    greedy(problem, search.tables, search.state, search.best)
    assert search.fixed is not None
    priced = price_sequence(problem, search.tables, search.state, search.best,
                            search.fixed.order, search.fixed.tanker_bit, math.inf)
    assert priced is not None
    optimum = _proves_highs_optimum(problem, options).objective
    without = solve(problem, "dp", SolveOptions(objective=Objective.MEAN_FUEL,
                                                capacity=False)).result.objective
    bound = -priced.value  # the search minimises minus the mean fuel
    assert _bound_is_valid(Objective.MEAN_FUEL, bound, optimum)
    assert bound - optimum < 0.01 * (without - optimum)


@pytest.mark.parametrize(("name", "objective"), [
    ("stream-n50-k1-s0", Objective.TOTAL_TIME), ("stream-n100-k2-s0", Objective.TOTAL_TIME),
    ("tight-n100-k2-s0", Objective.TOTAL_TIME), ("tight-n100-k2-s1", Objective.TOTAL_TIME),
    ("stream-n50-k1-s0", Objective.MEAN_FUEL)])
def test_classes_order_agrees_with_highs_on_medium_sets(name: str, objective: Objective,
                                                        ) -> None:
    """13-37 classes in a row: a class that ends at a bucket holds the slots its members
    cannot leave for earlier ones, which the chain of later classes must leave out (without
    that the bound is the free order's); for fuel the chain also chooses where each class
    ends, as its least-cost assignment may end later than it could."""
    family = name.split("-")[0]
    problem = build_problem(load_instance(INSTANCES / family / "medium" / f"{name}.json"))
    options = SolveOptions(objective=objective, order=Order.CLASSES, time_limit_s=30.0)
    ours = _proves_highs_optimum(problem, options)
    free = solve(problem, "lap", SolveOptions(objective=objective, order=Order.FREE,
                                              capacity=False)).result
    assert not math.isclose(ours.objective, free.objective, rel_tol=1e-3)


def test_time_limit_returns_schedule_and_valid_bound() -> None:
    problem = build_problem(generate("wave", 500, 8, 0).instance)  # seconds to optimum
    full = solve(problem, "bnb", SolveOptions()).result
    assert full.status is Status.OPTIMAL, full.message
    limited = solve(problem, "bnb", SolveOptions(time_limit_s=0.05)).result
    assert limited.status in (Status.FEASIBLE, Status.TIME_LIMIT_NO_SOLUTION), limited.message
    # stopped by the limit, which counts the build, and kept it
    assert limited.build_s + limited.solve_s >= 0.05
    assert limited.solve_s <= latest_end_s(0.05)
    assert math.isfinite(limited.bound)
    assert _bound_is_valid(Objective.TOTAL_TIME, limited.bound, full.objective)
    if limited.status is Status.FEASIBLE:
        assert limited.objective >= full.objective - slack(full.objective)
        assert limited.bound <= limited.objective + slack(limited.objective)
        assert limited.message == "time limit"


@pytest.mark.parametrize("limit_s", [1e-3, 0.2])
def test_time_limit_bound_for_a_maximised_objective(limit_s: float) -> None:
    """wave 300x8, fixed, mean_fuel (seconds to optimum): stopped by the limit, in the tree
    (0.2 s) or before the tree expanded the root (1 ms, the root's bounds take the time),
    the bound is an upper bound on the optimum; an unexplored root is not bounded by the
    incumbent."""
    problem = build_problem(generate("wave", 300, 8, 0).instance)
    options = SolveOptions(objective=Objective.MEAN_FUEL, time_limit_s=limit_s)
    limited = solve(problem, "bnb", options).result
    assert limited.status in (Status.FEASIBLE, Status.TIME_LIMIT_NO_SOLUTION), limited.message
    assert limited.build_s + limited.solve_s >= options.time_limit_s  # stopped by the limit
    full = solve(problem, "bnb", dataclasses.replace(options, time_limit_s=60.0)).result
    assert full.status is Status.OPTIMAL, full.message
    assert _bound_is_valid(Objective.MEAN_FUEL, limited.bound, full.objective)
    if limited.status.has_schedule:
        assert limited.bound > limited.objective + slack(limited.objective)


def test_infeasible_when_slots_run_out() -> None:
    """Seven receivers, one tanker with three passes (six slots): C2 cannot hold."""
    instance = generate("paper", 7, 1, 0).instance.replace(horizon_passes=3)
    problem = build_problem(instance)
    assert len(problem.slots) == 6
    assert np.diff(problem.pairs.start).min() >= 1  # every receiver has a slot: only the
    result = solve(problem, "bnb", SolveOptions(order=Order.FREE)).result  # search can tell
    assert result.status is Status.INFEASIBLE, result.message
    assert result.nodes >= 1
    assert math.isinf(result.objective)


def test_receiver_without_any_slot_is_infeasible() -> None:
    """One pass per side: every receiver arrives after it, none has an allowed slot.

    The search itself is asked (``run.solve`` answers such a problem before any solver)."""
    instance = generate("paper", 7, 1, 0).instance.replace(horizon_passes=1)
    problem = build_problem(instance)
    assert len(problem.pairs) == 0
    result = BranchAndBound().solve(problem, SolveOptions())
    assert result.status is Status.INFEASIBLE
    assert result.message == "receivers without an allowed slot: " + ", ".join(
        problem.instance.receivers.ids)
    assert result.slot is None and math.isinf(result.objective)


def test_capacity_only_infeasibility() -> None:
    """One queue point per side: schedulable without capacity, not with it (HiGHS agrees)."""
    instance = generate("wave", 10, 1, 0).instance.replace(queue_points_per_side=1)
    problem = build_problem(instance)
    assert solve(problem, "bnb", SolveOptions(capacity=False)).result.status is Status.OPTIMAL
    ours = solve(problem, "bnb", SolveOptions(capacity=True)).result
    reference = solve(problem, "highs", SolveOptions(capacity=True)).result
    assert reference.status is Status.INFEASIBLE, reference.message
    assert ours.status is Status.INFEASIBLE, ours.message


@pytest.mark.parametrize(("name", "order", "objective"), [
    ("wave-n50-k1-s0", Order.FREE, Objective.MEAN_FUEL),
    ("wave-n100-k2-s0", Order.FREE, Objective.MEAN_FUEL),
    ("tight-n50-k1-s0", Order.FREE, Objective.MEAN_FUEL),
    ("wave-n50-k1-s0", Order.CLASSES, Objective.TOTAL_TIME),
    ("tight-n50-k1-s0", Order.CLASSES, Objective.TOTAL_TIME),
    ("tight-n50-k1-s0", Order.CLASSES, Objective.MEAN_FUEL),
    ("wave-n50-k1-s0", Order.CLASSES, Objective.MIN_FUEL)])
def test_priced_capacity_agrees_with_highs_where_capacity_binds(
        name: str, order: Order, objective: Objective) -> None:
    """Queue capacity binds (the optimum differs from the one without it): the bounds that
    price every queue pass by the LP's duals prove HiGHS's optimum."""
    family = name.split("-")[0]
    problem = build_problem(load_instance(INSTANCES / family / "medium" / f"{name}.json"))
    options = SolveOptions(objective=objective, order=order, time_limit_s=30.0)
    ours = _proves_highs_optimum(problem, options)
    without = solve(problem, "highs", SolveOptions(objective=objective, order=order,
                                                   capacity=False, time_limit_s=30.0)).result
    assert without.status is Status.OPTIMAL
    assert not agree(ours.objective, without.objective)


def test_capacity_threshold_is_the_least_feasible_lp_threshold() -> None:
    """wave-n50-k1-s0, classes, min_fuel, where capacity binds: with no incumbent the
    threshold is the least pair cost whose LP is feasible (the next smaller one is not); with
    the incumbent's prune level at the optimum it only proves that level (no solution)."""
    problem = build_problem(load_instance(INSTANCES / "wave" / "medium" / "wave-n50-k1-s0.json"))
    cost = -problem.pairs.fuel_kg  # the search minimises, a fuel objective negated
    banned = np.zeros(len(cost), dtype=bool)
    found = capacity_threshold(problem, cost, banned, -math.inf, math.inf, Order.CLASSES)
    assert found is not None and found.x is not None
    values = np.unique(cost)
    below = values[values < found.value].max()
    lp = ThresholdLP(problem, cost, banned, Order.CLASSES, 1)
    assert lp.solution(found.value, 30.0) is not None
    assert lp.solution(float(below), 30.0) is None
    optimum = solve(problem, "highs", SolveOptions(objective=Objective.MIN_FUEL,
                                                   order=Order.CLASSES)).result.objective
    assert -found.value >= optimum - slack(optimum)  # a bound of the maximised fuel
    level = float(values[np.abs(values + optimum).argmin()])  # the optimum's pair cost
    proof = capacity_threshold(problem, cost, banned, -math.inf, level, Order.CLASSES)
    assert proof is not None and proof.x is None
    assert proof.value == level


@pytest.mark.parametrize("capacity", [True, False])
@pytest.mark.parametrize("objective", [Objective.TOTAL_TIME, Objective.MIN_FUEL])
def test_free_order_assignment_is_proven_at_the_root(capacity: bool,
                                                     objective: Objective) -> None:
    """tight-n200-k4-s0, free order: the assignment of the root's matching (priced by the
    LP's capacity duals when capacity is on, within the bottleneck threshold for min_fuel)
    is an optimum here, so the search proves HiGHS's optimum without branching."""
    problem = build_problem(load_instance(INSTANCES / "tight" / "medium"
                                          / "tight-n200-k4-s0.json"))
    options = SolveOptions(objective=objective, order=Order.FREE, capacity=capacity)
    assert _proves_highs_optimum(problem, options).nodes == 1


def test_the_class_chain_schedule_is_repaired_where_capacity_breaks_it() -> None:
    """wave-n200-k4-s0, classes, mean_fuel: the chain's optimum without capacity (1196.844 kg)
    overfills a queue; kept where it fits and repaired elsewhere it is a schedule within 1e-4
    of that bound at the root (the best schedule a 60 s bnb run finds is 1196.763 kg)."""
    problem = build_problem(load_instance(INSTANCES / "wave" / "medium" / "wave-n200-k4-s0.json"))
    options = SolveOptions(objective=Objective.MEAN_FUEL, order=Order.CLASSES)
    search = Search(problem, options)
    assert search.open_root is not None
    found = search.open_root.root_chain(search.root, math.inf)
    assert found is not None
    bound = -found.bound
    assert bound == pytest.approx(1196.8444034, rel=1e-9)
    assert search.best.pairs is not None
    fuel = -search.best.value
    assert bound * (1 - 1e-4) <= fuel < bound - slack(bound)


@pytest.mark.parametrize(("order", "n", "k", "seed"), [(Order.CLASSES, 30, 2, 2),
                                                      (Order.FREE, 20, 1, 0)])
def test_repair_mends_a_schedule_that_overfills_a_queue(order: Order, n: int, k: int,
                                                        seed: int) -> None:
    """mean_fuel on wave instances where capacity binds: the optimum of the order without
    capacity (class chain, assignment) overfills a queue; moving holders mends it into a
    schedule the validator accepts in that order, costing what the search records, no
    better than the optimum with capacity."""
    problem = build_problem(generate("wave", n, k, seed).instance)
    options = SolveOptions(objective=Objective.MEAN_FUEL, order=order)
    search = Search(problem, options)
    relaxed = solve(problem, "bnb", dataclasses.replace(options, capacity=False)).result
    assert relaxed.slot is not None
    chosen = [int(np.flatnonzero((problem.pairs.receiver == i)
                                 & (problem.pairs.slot == s))[0])
              for i, s in enumerate(relaxed.slot.tolist())]
    rows, m = capacity_matrix(problem)
    assert np.any(overfill(rows, m, chosen, np.zeros(rows.shape[0])) > 0)
    repair(search.tables, search.state, search.open.layout, search.best, chosen)
    assert search.best.pairs is not None
    slot = np.empty(problem.n_receivers, dtype=np.int64)
    slot[problem.pairs.receiver[search.best.pairs]] = problem.pairs.slot[search.best.pairs]
    verdict = validate(problem.instance, schedule_from_slots(problem, slot), order)
    assert verdict.valid, verdict.violations
    assert verdict.objectives is not None
    assert -search.best.value == pytest.approx(verdict.objectives.mean_fuel_kg, rel=1e-12)
    optimum = solve(problem, "highs", options).result
    assert verdict.objectives.mean_fuel_kg <= optimum.objective + slack(optimum.objective)


def _chain(tables: Tables, state: Occupancy, layout: ClassLayout, buckets: bool
           ) -> ClassSetChain:
    """A class chain whose root runs the DP over buckets, or the one over classes."""
    chain = ClassSetChain(tables, state, layout)
    assert chain.small_classes
    chain.small_classes = buckets
    return chain


@pytest.mark.parametrize("buckets", [True, False])
@pytest.mark.parametrize("objective", [Objective.TOTAL_TIME, Objective.MEAN_FUEL,
                                       Objective.MIN_FUEL])
def test_forward_class_chain_equals_the_memoised_chain(objective: Objective,
                                                       buckets: bool) -> None:
    """Differential, on a medium set: wave-n200-k4-s0, classes, no capacity: the root's
    forward DP (over buckets, or over undominated states of the classes) finds the least cost
    of the memoised backward chain, and its pairs cost exactly that; a beam of two states per
    class finds a schedule costing what it says, no cheaper. Both chains against the brute
    force on tiny instances: ``tests/test_class_chain_reference.py``."""
    problem = build_problem(load_instance(INSTANCES / "wave" / "medium" / "wave-n200-k4-s0.json"))
    search = Search(problem, SolveOptions(objective=objective, order=Order.CLASSES,
                                          capacity=False))
    tb, layout = search.tables, search.open.layout
    backward = ClassSetChain(tb, search.state, layout).lower_bound(0, tb.empty, [], math.inf)
    value, pairs = _chain(tb, search.state, layout, buckets).root()
    assert pairs is not None and len(pairs) == problem.n_receivers
    assert value == pytest.approx(backward, rel=1e-12)
    costs = [tb.cost[e] for e in pairs]
    assert (max(costs) if tb.is_max else sum(costs)) == pytest.approx(value, rel=1e-12)
    assert sorted(problem.pairs.receiver[pairs].tolist()) == list(range(problem.n_receivers))
    beamed, beam_pairs = _chain(tb, search.state, layout, buckets).root(beam=2)
    assert beam_pairs is not None and beamed >= value - slack(value)
    beam_costs = [tb.cost[e] for e in beam_pairs]
    assert (max(beam_costs) if tb.is_max else sum(beam_costs)) == pytest.approx(beamed,
                                                                               rel=1e-12)


@pytest.mark.parametrize("searched_most", [class_cells.SEARCHED_MOST, 0])
def test_enumerated_class_ends_equal_one_assignment_per_set(
        monkeypatch: pytest.MonkeyPatch, searched_most: int) -> None:
    """Differential, on a medium set: the class chain's ends from enumerating the rows'
    options (by depth-first search on small grids and numpy arrays on larger ones; numpy
    alone with ``searched_most`` 0) are those of one least-cost assignment per set of slots
    (the path of large classes), on every class of wave-n200-k4-s0 at mean_fuel (slot costs
    differ within an instant). The chain on the ends of each way against the brute force on
    tiny instances: ``tests/test_class_chain_reference.py``."""
    problem = build_problem(load_instance(INSTANCES / "wave" / "medium" / "wave-n200-k4-s0.json"))
    search = Search(problem, SolveOptions(objective=Objective.MEAN_FUEL, order=Order.CLASSES,
                                          capacity=False))
    chain = ClassSetChain(search.tables, search.state, search.open.layout)
    members = search.open.layout.members
    floors = sorted(set(search.tables.bucket))[::7]
    monkeypatch.setattr(class_cells, "SEARCHED_MOST", searched_most)
    monkeypatch.setattr(class_cells, "COMBINATIONS_PER_ASSIGNMENT", math.inf)
    enumerated = [chain._ends(m, f, frozenset(), False) for m in members for f in floors]
    chain.cells.clear()  # the enumerations are remembered with the cells
    monkeypatch.setattr(class_cells, "ENUMERATED_MOST", 0)
    assigned = [chain._ends(m, f, frozenset(), False) for m in members for f in floors]
    assert sum(len(moves) for moves in enumerated) > len(members)
    for ours, theirs in zip(enumerated, assigned, strict=True):
        assert [(end, slots) for _, end, slots, _ in ours] == [
            (end, slots) for _, end, slots, _ in theirs]
        assert [c for c, *_ in ours] == pytest.approx([c for c, *_ in theirs], rel=1e-12)


@pytest.mark.parametrize("compared_most", [class_cells.COMPARED_MOST, 0])
def test_sets_of_slots_kept_are_those_no_cheaper_strict_subset_dominates(
        monkeypatch: pytest.MonkeyPatch, compared_most: int) -> None:
    """The class ends kept, by plain Python on few sets and numpy's pairwise arrays on more
    (numpy alone with ``compared_most`` 0), are exactly the sets of slots with no strict
    subset of no greater cost, on random sets of 6 slots with tied costs."""
    monkeypatch.setattr(class_cells, "COMPARED_MOST", compared_most)
    rng = np.random.default_rng(7)
    for size in (16, 24, 40):
        masks = rng.choice(64, size=size, replace=False).tolist()
        best = {m: (float(rng.integers(0, 6)), (m,)) for m in masks}
        expected = {m for m in masks if not any(
            s != m and s & m == s and best[s][0] <= best[m][0] for s in masks)}
        assert set(class_cells._undominated(best)) == expected
        assert 0 < len(expected) < size


@pytest.mark.parametrize("buckets", [True, False])
def test_a_chain_that_reuses_class_moves_equals_a_fresh_one(buckets: bool) -> None:
    """Differential, on a medium set: wave-n200-k4-s0, classes, mean_fuel: after a step of
    the capacity multipliers on a few rows, the chain that takes the earlier chain's class
    moves (or assignments of the DP over buckets for the receivers and buckets whose pair
    costs did not change) finds the least cost and schedule cost of a chain built afresh.
    Against the brute force's least priced cost on tiny instances:
    ``tests/test_class_chain_reference.py``."""
    problem = build_problem(load_instance(INSTANCES / "wave" / "medium" / "wave-n200-k4-s0.json"))
    search = Search(problem, SolveOptions(objective=Objective.MEAN_FUEL, order=Order.CLASSES))
    tb, layout = search.tables, search.open.layout
    earlier = _chain(tb, search.state, layout, buckets)
    earlier.root()
    rows, _ = capacity_matrix(problem)
    lam = np.zeros(rows.shape[0])
    lam[[rows.shape[0] // 3, 2 * rows.shape[0] // 3]] = 0.01
    shift = rows.T @ lam
    priced = dataclasses.replace(tb, cost=(tb.cost_array + shift).tolist(),
                                 cost_array=tb.cost_array + shift)
    changed = shift != 0
    moved = set(layout.pair_class[changed].tolist())
    assert 0 < len(moved) < len(layout.members)
    fresh = _chain(priced, search.state, layout, buckets)
    reused = _chain(priced, search.state, layout, buckets)
    reused.reuse_moves(earlier, changed)
    if buckets:
        assert reused.earlier is not None
    else:
        assert len(reused.root_moves) > 0
    (value, pairs), (again, pairs_again) = fresh.root(), reused.root()
    assert pairs is not None and pairs_again is not None
    assert again == pytest.approx(value, rel=1e-12)
    assert sum(priced.cost[e] for e in pairs_again) == pytest.approx(value, rel=1e-12)
    if buckets:
        assert reused.buckets is not None and fresh.buckets is not None
        taken = set(earlier.buckets.least) if earlier.buckets is not None else set()
        assert taken & set(reused.buckets.least)
        # the assignments taken include some of the moved classes, at buckets left alone
        assert any(layout.class_of[i] in moved for _, receivers in taken
                   & set(reused.buckets.least) for i in receivers)


def test_crowded_classes_order_with_capacity_is_proven_by_the_chain() -> None:
    """8 tankers (8 slots at an instant), classes, total_time, capacity on: the exact class
    chain runs at the root, and its schedule is HiGHS's optimum, proven without branching."""
    problem = build_problem(generate("wave", 16, 8, seed=0).instance)
    options = SolveOptions(objective=Objective.TOTAL_TIME, order=Order.CLASSES)
    assert _proves_highs_optimum(problem, options).nodes == 1


def test_lagrangian_proof_of_the_bottleneck_incumbent() -> None:
    """wave 20x1 s0, classes, makespan, capacity on (it binds: 9201 s against 8801 s
    without): from the greedy's incumbent, the Lagrangian dual of the capacity rows over the
    class chain takes the better schedules it meets until it proves one optimal, HiGHS's
    optimum, and makes the level the root's floor."""
    problem = build_problem(generate("wave", 20, 1, 0).instance)
    options = SolveOptions(objective=Objective.MAKESPAN, order=Order.CLASSES)
    search = Search(problem, options)
    greedy(problem, search.tables, search.state, search.best)
    reference = solve(problem, "highs", options).result
    assert reference.status is Status.OPTIMAL
    assert search.open_root is not None
    assert search.open_root.level_proof(search.root, math.inf).bound >= search.best.prune_level()
    assert agree(search.best.value, reference.objective)
    unpriced = solve(problem, "bnb", SolveOptions(objective=Objective.MAKESPAN,
                                                  order=Order.CLASSES, capacity=False))
    assert unpriced.result.objective < reference.objective - 1.0
