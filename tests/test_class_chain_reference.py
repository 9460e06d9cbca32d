"""The class chains of ``bnb`` (classes order, no capacity, where they are exact) against the
brute force (:mod:`tests.brute_force`) on tiny instances.

Each chain's least cost is compared with the least cost, over every assignment the brute force
finds meeting the classes order, of the same pair costs (summed, or their maximum for the
bottleneck objectives): the chain's own tables give the costs, the brute force the schedules.
Without prices that is the objective's optimum, checked against the brute force's own
objective values too. The chains: the forward DP of the root (over buckets, and over the
undominated states of the classes), the memoised backward chain of the nodes, the class ends
by each of their enumerations, and a chain that takes an earlier one's class moves after some
pair costs changed.
"""

from __future__ import annotations

import dataclasses
import math
from functools import cache

import numpy as np
import pytest

from aar_opt.generate import generate
from aar_opt.instance_format import instance_from_dict, instance_to_dict
from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.slots import Problem, build_problem
from aar_opt.solvers.bnb import class_cells
from aar_opt.solvers.bnb.exact_chain import ClassSetChain
from aar_opt.solvers.bnb.search import Search
from aar_opt.solvers.bnb.tables import Tables
from tests.brute_force import BruteForce
from tests.helpers import agree, approx

# name: (family, receivers, tankers, seed, classes by release or None for the generator's)
# two to eight tankers, two to four classes of one to four receivers; at most 220,000
# assignments each (a tenth of a second of brute force). The reclassed two put three classes
# in one instant of four or eight slots (the generator spreads its classes out).
CASES = {
    "tight-7x2-s5": ("tight", 7, 2, 5, None), "tight-7x2-s1": ("tight", 7, 2, 1, None),
    "tight-6x2-s2": ("tight", 6, 2, 2, None), "tight-6x4-s0": ("tight", 6, 4, 0, None),
    "tight-5x4-s1": ("tight", 5, 4, 1, None),
    "tight-4x4-s2-0122": ("tight", 4, 4, 2, (0, 1, 2, 2)),
    "tight-4x8-s3-0123": ("tight", 4, 8, 3, (0, 1, 2, 3)),
}
OBJECTIVES = [Objective.TOTAL_TIME, Objective.MEAN_FUEL, Objective.MIN_FUEL]
Optima = dict[Objective, float | None]


@cache
def _problem(case: str) -> Problem:
    """The case's instance; with classes given, the i-th receiver released is in class i."""
    family, n, k, seed, classes = CASES[case]
    instance = generate(family, n, k, seed).instance
    if classes is not None:
        data = instance_to_dict(instance)
        released = np.argsort([r["release_s"] for r in data["receivers"]], kind="stable")
        for i, c in zip(released.tolist(), classes, strict=True):
            data["receivers"][i]["priority_class"] = c
        instance = instance_from_dict(data)
    return build_problem(instance)


@cache
def _brute(case: str) -> BruteForce:
    return BruteForce(_problem(case))


@cache
def _optima(case: str, order: Order) -> Optima:
    return _brute(case).optima(order, False)


def _search(case: str, objective: Objective) -> Search:
    return Search(_problem(case), SolveOptions(objective=objective, order=Order.CLASSES,
                                                   capacity=False))


def _chain(search: Search, buckets: bool, tables: Tables | None = None) -> ClassSetChain:
    """The class chain of ``search`` (on ``tables``, its own by default); its root runs the
    DP over buckets, or the one over the states of the classes."""
    chain = ClassSetChain(tables or search.tables, search.state, search.open.layout)
    assert chain.small_classes  # tiny classes: the DP over buckets is the default
    chain.small_classes = buckets
    return chain


def _classes_rows(brute: BruteForce) -> np.ndarray:
    """The brute force's assignments (slot index per receiver) meeting the classes order."""
    return brute.rows[brute.feasible(brute.rows, Order.CLASSES, capacity=False)]


def _least_cost(brute: BruteForce, cost: np.ndarray, is_max: bool) -> float:
    """The least cost of ``cost`` (one per allowed pair) over the classes order's schedules:
    the sum of the pairs' costs, or their maximum."""
    terms = cost[brute.pair_index(_classes_rows(brute))]
    return float((terms.max(axis=1) if is_max else terms.sum(axis=1)).min())


def _objective(objective: Objective, value: float) -> float:
    """A chain's cost in the objective's units and sense: the fuel objectives cost -kg (the
    mean's terms divided by n)."""
    return -value if objective.maximise else value


def _brute_row(brute: BruteForce, pairs: list[int]) -> np.ndarray:
    """The brute force's assignment row (its slot index per receiver) of chosen pairs."""
    problem = brute.problem
    s, h = problem.slots, problem.slots.horizon_passes
    chosen = np.asarray(pairs)
    slot = problem.pairs.slot[chosen]
    row = np.full(problem.n_receivers, -1, dtype=np.int64)
    row[problem.pairs.receiver[chosen]] = s.tanker[slot] * 2 * h + s.side[slot] * h + s.passes[slot]
    return row


def _a_classes_schedule(brute: BruteForce, pairs: list[int] | None) -> bool:
    """``pairs`` give every receiver a slot, and the brute force accepts the assignment in the
    classes order without capacity."""
    if pairs is None or len(pairs) != brute.problem.n_receivers:
        return False
    row = _brute_row(brute, pairs)
    return bool((row >= 0).all() and brute.accepts(row[None, :], Order.CLASSES, False)[0])


def test_the_tiny_instances_order_their_classes() -> None:
    """The classes order costs more than the free order on most of them (so its C3 matters),
    and each has two classes at least."""
    binding = 0
    for case in CASES:
        assert len(set(_problem(case).instance.receivers.priority_class.tolist())) >= 2
        classes, free = _optima(case, Order.CLASSES), _optima(case, Order.FREE)
        for objective in OBJECTIVES:
            ordered, unordered = classes[objective], free[objective]
            assert ordered is not None and unordered is not None
            binding += not agree(ordered, unordered)
    assert binding >= 6


@pytest.mark.parametrize("buckets", [True, False], ids=["over-buckets", "over-classes"])
@pytest.mark.parametrize("objective", OBJECTIVES, ids=str)
@pytest.mark.parametrize("case", CASES)
def test_forward_and_memoised_chains_are_the_brute_force_optimum(
        case: str, objective: Objective, buckets: bool) -> None:
    """The root's forward DP and the nodes' memoised backward chain from the root both find
    the brute force's optimum of the classes order without capacity, the forward one on a
    schedule the brute force accepts; a beam of two states a class finds one no better."""
    search, brute = _search(case, objective), _brute(case)
    tb = search.tables
    optimum = _optima(case, Order.CLASSES)[objective]
    assert optimum is not None
    least = _least_cost(brute, tb.cost_array, tb.is_max)
    assert _objective(objective, least) == approx(optimum)
    value, pairs = _chain(search, buckets).root()
    assert value == pytest.approx(least, rel=1e-12)
    assert _a_classes_schedule(brute, pairs)
    assert pairs is not None and brute.objectives(_brute_row(brute, pairs)[None, :])[
        objective][0] == approx(optimum)
    backward = ClassSetChain(tb, search.state, search.open.layout).lower_bound(
        0, tb.empty, [], math.inf)
    assert backward == pytest.approx(least, rel=1e-12)
    beamed, beam_pairs = _chain(search, buckets).root(beam=2)
    assert _a_classes_schedule(brute, beam_pairs)
    assert beamed >= least - 1e-9 * abs(least)


# each way the class ends are found: by depth-first search (the default on tiny classes),
# by numpy arrays alone (``SEARCHED_MOST`` 0), by one assignment per set of slots
# (``ENUMERATED_MOST`` 0)
ENDS = {"searched": {}, "arrays": {"SEARCHED_MOST": 0},
        "assigned": {"ENUMERATED_MOST": 0}}


@pytest.mark.parametrize("ends", ENDS, ids=str)
@pytest.mark.parametrize("objective", [Objective.MEAN_FUEL, Objective.MIN_FUEL], ids=str)
@pytest.mark.parametrize("case", CASES)
def test_class_ends_of_every_enumeration_give_the_brute_force_optimum(
        monkeypatch: pytest.MonkeyPatch, case: str, objective: Objective, ends: str) -> None:
    """The chain over the classes' states, on the class ends of each enumeration, finds the
    brute force's optimum (mean fuel: slot costs differ within an instant; min fuel: the
    bottleneck)."""
    for name, value in ENDS[ends].items():
        monkeypatch.setattr(class_cells, name, value)
    monkeypatch.setattr(class_cells, "COMBINATIONS_PER_ASSIGNMENT", math.inf)
    search, brute = _search(case, objective), _brute(case)
    tb = search.tables
    value, pairs = _chain(search, False).root()
    assert value == pytest.approx(_least_cost(brute, tb.cost_array, tb.is_max), rel=1e-12)
    optimum = _optima(case, Order.CLASSES)[objective]
    assert optimum is not None and _objective(objective, value) == approx(optimum)
    assert _a_classes_schedule(brute, pairs)


@pytest.mark.parametrize("buckets", [True, False], ids=["over-buckets", "over-classes"])
@pytest.mark.parametrize("case", CASES)
def test_a_chain_that_reuses_class_moves_is_the_brute_force_least_cost(
        case: str, buckets: bool) -> None:
    """mean_fuel costs, then the pairs of the first class priced up by a few kg (as a step of
    capacity multipliers would): the chain that takes the earlier chain's moves of the other
    classes finds the least priced cost over the brute force's schedules of the classes
    order, on a schedule the brute force accepts and that costs that."""
    search, brute = _search(case, Objective.MEAN_FUEL), _brute(case)
    tb, layout = search.tables, search.open.layout
    earlier = _chain(search, buckets)
    earlier.root()
    changed = layout.pair_class == 0
    # a receiver's pairs priced by different amounts (0.5 to 4.5 kg over n), so the class's
    # least-cost assignment moves
    shift = np.where(changed, (np.arange(len(changed)) % 5 + 0.5) / search.problem.n_receivers,
                     0.0)
    priced = dataclasses.replace(tb, cost=(tb.cost_array + shift).tolist(),
                                 cost_array=tb.cost_array + shift)
    reused = _chain(search, buckets, priced)
    reused.reuse_moves(earlier, changed)
    if buckets:
        assert reused.earlier is not None
    else:
        assert len(reused.root_moves) > 0
    value, pairs = reused.root()
    least = _least_cost(brute, priced.cost_array, False)
    assert least > _least_cost(brute, tb.cost_array, False)
    assert value == pytest.approx(least, rel=1e-12)
    assert _a_classes_schedule(brute, pairs)
    assert pairs is not None and sum(priced.cost[e] for e in pairs) == pytest.approx(
        least, rel=1e-12)
