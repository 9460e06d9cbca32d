"""The class chain's DP over buckets: the optimum of the classes order without capacity, as
brute force and the chain over classes find it, on schedules that cost what it says."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from aar_opt.generate import generate
from aar_opt.instance_format import load_instance
from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.pair_objective import objective_of_pairs
from aar_opt.slots import Problem, build_problem
from aar_opt.solvers.bnb.bucket_chain import BucketChain
from aar_opt.solvers.bnb.exact_chain import ClassSetChain
from aar_opt.solvers.bnb.search import Search
from tests.brute_force import BruteForce

INSTANCES = Path(__file__).parent.parent / "instances"
OBJECTIVES = [Objective.TOTAL_TIME, Objective.MEAN_FUEL, Objective.MIN_FUEL]


def _chain(problem: Problem, objective: Objective) -> Search:
    return Search(problem, SolveOptions(objective=objective, order=Order.CLASSES,
                                        capacity=False))


def _solve(search: Search, beam: int | None = None) -> tuple[float, list[int] | None]:
    layout = search.open.layout
    return BucketChain(search.tables, search.state.banned, layout.members,
                       math.inf).solve(beam)


def _is_schedule(problem: Problem, pairs: list[int]) -> bool:
    """One pair per receiver, on distinct slots."""
    receivers, slots = problem.pairs.receiver[pairs], problem.pairs.slot[pairs]
    return (sorted(receivers.tolist()) == list(range(problem.n_receivers))
            and len(set(slots.tolist())) == len(pairs))


@pytest.mark.parametrize(("family", "n", "k", "seed"), [
    ("tight", 7, 2, 5), ("tight", 7, 2, 3), ("tight", 6, 2, 0), ("tight", 7, 2, 1),
    ("stream", 6, 2, 1)])
def test_the_optimum_is_brute_force(family: str, n: int, k: int, seed: int) -> None:
    """Tiny instances of two or three classes (one of six for stream), every objective: the
    DP's schedule meets the classes order and its value is the brute-force optimum of the
    classes order without capacity."""
    problem = build_problem(generate(family, n, k, seed).instance)
    brute = BruteForce(problem).optima(Order.CLASSES, False)
    for objective in OBJECTIVES:
        search = _chain(problem, objective)
        value, pairs = _solve(search)
        assert pairs is not None and _is_schedule(problem, pairs)
        order = search.open.layout.classes[problem.pairs.receiver[pairs]]
        times = problem.pairs.time_s[pairs]
        later = order[:, None] < order[None, :]
        assert not (later & (times[:, None] > times[None, :] + 1e-6)).any()
        optimum = brute[objective]
        assert optimum is not None
        assert objective_of_pairs(problem, objective, np.asarray(pairs)) == pytest.approx(
            optimum, rel=1e-9)


@pytest.mark.parametrize("name", ["wave/medium/wave-n200-k4-s0", "tight/medium/tight-n100-k2-s1",
                                  "stream/medium/stream-n50-k1-s0"])
@pytest.mark.parametrize("objective", OBJECTIVES)
def test_equals_the_chain_over_classes(name: str, objective: Objective) -> None:
    """Differential, on medium sets of small classes: the DP's least cost is the forward
    chain over classes', and its pairs cost exactly that; a beam of 16 states a bucket finds
    a schedule costing what it says, no cheaper. Both against the brute force on tiny
    instances: :func:`test_the_optimum_is_brute_force` and
    ``tests/test_class_chain_reference.py``."""
    problem = build_problem(load_instance(INSTANCES / f"{name}.json"))
    search = _chain(problem, objective)
    tb = search.tables
    over_classes = ClassSetChain(tb, search.state, search.open.layout)
    over_classes.small_classes = False
    expected, _ = over_classes.root()
    value, pairs = _solve(search)
    assert pairs is not None and _is_schedule(problem, pairs)
    assert value == pytest.approx(expected, rel=1e-12)
    costs = [tb.cost[e] for e in pairs]
    assert (max(costs) if tb.is_max else sum(costs)) == pytest.approx(value, rel=1e-12)
    beamed, beam_pairs = _solve(search, beam=16)
    assert beam_pairs is not None and _is_schedule(problem, beam_pairs)
    assert beamed >= value - 1e-9 * abs(value)
    beam_costs = [tb.cost[e] for e in beam_pairs]
    assert (max(beam_costs) if tb.is_max else sum(beam_costs)) == pytest.approx(beamed,
                                                                               rel=1e-12)


def test_banned_pairs_are_left_out() -> None:
    """With the optimum's pair of one receiver banned, the DP finds a schedule without it,
    no cheaper than before."""
    problem = build_problem(load_instance(INSTANCES / "tight/medium/tight-n50-k1-s0.json"))
    search = _chain(problem, Objective.MEAN_FUEL)
    value, pairs = _solve(search)
    assert pairs is not None
    search.state.banned[pairs[0]] = 1
    again, other = _solve(search)
    assert other is not None and pairs[0] not in other and _is_schedule(problem, other)
    assert again >= value


def test_no_schedule_when_a_class_cannot_fit() -> None:
    """Every pair of one receiver banned: no schedule, at an infinite cost."""
    problem = build_problem(generate("wave", 6, 2, 0).instance)
    search = _chain(problem, Objective.TOTAL_TIME)
    tb = search.tables
    for e in range(tb.start[0], tb.start[1]):
        search.state.banned[e] = 1
    assert _solve(search) == (math.inf, None)
