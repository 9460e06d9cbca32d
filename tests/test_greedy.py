"""The greedy (Algorithm 1): Eq. 13 side choice, optimality where it is the earliest rule,
valid schedules elsewhere, never better than the optimum, honest failure reports."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from aar_opt.diagnose import earliest_slots_in_sequence
from aar_opt.generate import FAMILIES, generate
from aar_opt.instance_format import instance_from_dict
from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.slots import Problem, build_problem
from aar_opt.solvers.base import Status
from aar_opt.solvers.greedy import Greedy
from aar_opt.solvers.run import solve
from aar_opt.validate import validate
from tests.helpers import AGREE_RTOL, agree, instance_dict, receiver, tiny_problem

TIME_OBJECTIVES = (Objective.TOTAL_TIME, Objective.WEIGHTED_TIME, Objective.MAKESPAN)

instances = st.tuples(st.sampled_from(FAMILIES), st.integers(1, 6), st.integers(0, 10**6),
                      st.floats(0.0, 1.0))


def first_earliest_at_a(problem: Problem) -> bool:
    """True when the first receiver's earliest allowed slot is over A (Algorithm 1's start)."""
    first = problem.sequence[0]
    return bool(problem.slots.side[problem.pairs.slot[problem.pairs.start[first]]] == 0)


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(instances, st.sampled_from(TIME_OBJECTIVES))
def test_greedy_optimal_where_it_is_the_earliest_rule(case: tuple[str, int, int, float],
                                                      objective: Objective):
    """One tanker, fixed order, no capacity, first receiver's earliest slot at A.

    Then every branch of Algorithm 1 picks the earliest allowed slot after the predecessor
    (module docstring of :mod:`aar_opt.solvers.greedy`), optimal for the time objectives.
    """
    family, n, seed, tightness = case
    problem = tiny_problem(family, n, 1, seed, tightness)
    assume(first_earliest_at_a(problem))
    options = SolveOptions(objective=objective, capacity=False)
    reference = solve(problem, "highs", options).result
    assume(reference.status is Status.OPTIMAL)
    result = solve(problem, "greedy", options).result
    assert result.status is Status.FEASIBLE, result.message
    assert np.array_equal(result.slot, earliest_slots_in_sequence(problem))
    assert agree(result.objective, reference.objective)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(instances, st.integers(1, 3), st.sampled_from(list(Objective)), st.booleans())
def test_greedy_valid_and_never_better_than_optimum(case: tuple[str, int, int, float], k: int,
                                                    objective: Objective, capacity: bool):
    family, n, seed, tightness = case
    problem = tiny_problem(family, n, k, seed, tightness)
    options = SolveOptions(objective=objective, capacity=capacity)
    result = solve(problem, "greedy", options).result
    # generated instances have a fixed-order witness with capacity: the greedy must find one
    assert result.status is Status.FEASIBLE, result.message
    reference = solve(problem, "highs", options).result
    assert reference.status is Status.OPTIMAL
    assert not objective.better(result.objective, reference.objective * (
        1 + AGREE_RTOL if objective.maximise else 1 - AGREE_RTOL))


def two_receivers(second_m: list[float], second_fuel_kg: float) -> Problem:
    """R1 (least fuel at A, first in the sequence) 33.6 km west of A; R2 at ``second_m``.

    T = 800.1 s; R1 reaches A at 305 s and meets the tanker there on pass 1 at 800.1 s;
    the tanker passes B 400.05 s later (1200.2 s) and A again at 1600.2 s.
    """
    data = instance_dict([
        receiver("R1", position_m=[-60000.0, -2000.0], fuel_kg=1400.0, reserve_kg=300.0),
        receiver("R2", position_m=second_m, fuel_kg=second_fuel_kg, reserve_kg=300.0),
    ])
    return build_problem(instance_from_dict(data))


def test_eq13_second_receiver_goes_to_b_when_it_beats_the_tanker():
    # R2 3.6 km from B reaches it at 33 s: dt = 33 - 800.1 < T/2, so B at 1200.2 s
    problem = two_receivers([30000.0, 2294.0], 1600.0)
    result = solve(problem, "greedy", SolveOptions(capacity=True)).result
    slots = problem.slots
    assert problem.sequence.tolist() == [0, 1]
    assert slots.side[result.slot].tolist() == [0, 1]
    assert slots.passes[result.slot].tolist() == [1, 1]
    assert result.extra["rules"] == {"first at A": 1, "other side": 1}


def test_eq13_second_receiver_stays_at_a_when_b_is_out_of_reach():
    # R2 176 km from B reaches it at 1604 s: dt = 804 s > T/2, so A one period after R1
    # (1600.2 s), which it reaches at 1124 s
    problem = two_receivers([-150000.0, -2294.0], 1650.0)
    result = solve(problem, "greedy", SolveOptions(capacity=True)).result
    slots = problem.slots
    assert problem.sequence.tolist() == [0, 1]
    assert slots.side[result.slot].tolist() == [0, 0]
    assert slots.passes[result.slot].tolist() == [1, 2]
    assert result.extra["rules"] == {"first at A": 1, "same side": 1}


def test_queue_points_follow_the_validator():
    problem = build_problem(generate("paper", 11, 1, 3, 0.0).instance)
    result = solve(problem, "greedy", SolveOptions()).result
    assert result.status is Status.FEASIBLE
    verdict = validate(problem.instance, result.schedule(problem), Order.FIXED, True)
    assert verdict.valid
    assert result.extra["queue_point"] == verdict.queue_points.tolist()
    assert max(result.extra["queue_point"]) <= problem.instance.queue_points_per_side


def test_receiver_without_a_slot_is_reported():
    # 700 - 650 = 50 kg over reserve, and the nearest point costs more cruise fuel than that;
    # the greedy itself is asked (``run.solve`` answers such a problem before any solver)
    data = instance_dict([receiver("R1"), receiver("R2", fuel_kg=700.0, reserve_kg=650.0)])
    problem = build_problem(instance_from_dict(data))
    assert np.diff(problem.pairs.start).tolist()[1] == 0
    result = Greedy().solve(problem, SolveOptions())
    assert result.status is Status.INFEASIBLE
    assert result.message == "receiver R2 has no allowed slot (window or fuel deadline)"
    assert result.slot is None
