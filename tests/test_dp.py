"""The exact DP (fixed order, no capacity): agreement with HiGHS, equal slot times, refusals.

Also the claims of SPEC §6 about the earliest-slot rule: optimal for the time objectives with
one tanker (property test), not for the fuel objectives nor with several tankers sharing an
instant (hand-built counterexamples, derived in the comments).
"""

from __future__ import annotations

import copy
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from aar_opt.diagnose import earliest_slots_in_sequence
from aar_opt.generate import FAMILIES
from aar_opt.instance_format import instance_from_dict, load_instance
from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.pair_index import PairTable, pair_index
from aar_opt.pair_objective import pair_costs, schedule_objective
from aar_opt.slots import Problem, build_problem, slot_instants
from aar_opt.solvers.base import Status
from aar_opt.solvers.dp import DynamicProgram
from aar_opt.solvers.instant_dp import CostToGo
from aar_opt.solvers.run import solve
from tests.helpers import TANKER, agree, approx, instance_dict, receiver, tiny_problem

TIME_OBJECTIVES = (Objective.TOTAL_TIME, Objective.WEIGHTED_TIME, Objective.MAKESPAN)


def no_capacity(objective: Objective, order: Order = Order.FIXED) -> SolveOptions:
    return SolveOptions(objective=objective, order=order, capacity=False)


def assert_same_optimum(problem: Problem, options: SolveOptions, name: str) -> None:
    reference = solve(problem, "highs", options).result
    result = solve(problem, name, options).result
    assert result.status is reference.status, (result.message, reference.message)
    if reference.status is Status.OPTIMAL:
        assert agree(result.objective, reference.objective)
        assert result.bound == result.objective


instances = st.tuples(st.sampled_from(FAMILIES), st.integers(1, 6), st.integers(0, 10**6),
                      st.floats(0.0, 1.0))


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(instances, st.sampled_from(list(Objective)))
def test_dp_and_earliest_rule_match_highs_one_tanker(case: tuple[str, int, int, float],
                                                     objective: Objective):
    """DP = HiGHS for every objective; for the time objectives the earliest-slot rule too."""
    family, n, seed, tightness = case
    problem = tiny_problem(family, n, 1, seed, tightness)
    reference = solve(problem, "highs", no_capacity(objective)).result
    result = solve(problem, "dp", no_capacity(objective)).result
    assert result.status is reference.status, (result.message, reference.message)
    if reference.status is not Status.OPTIMAL:
        return
    assert agree(result.objective, reference.objective)
    assert result.bound == result.objective
    if objective in TIME_OBJECTIVES:
        chosen = earliest_slots_in_sequence(problem)
        assert agree(schedule_objective(problem, chosen, objective), reference.objective)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(instances, st.integers(2, 3), st.sampled_from(list(Objective)))
def test_dp_matches_highs_several_tankers(case: tuple[str, int, int, float], k: int,
                                          objective: Objective):
    family, n, seed, tightness = case
    assert_same_optimum(tiny_problem(family, n, k, seed, tightness), no_capacity(objective), "dp")


SHARED_INSTANTS = sorted(Path(__file__).parent.parent.glob("instances/tight/medium/*-k2-*.json"))


@pytest.mark.parametrize("path", SHARED_INSTANTS, ids=lambda p: p.stem)
@pytest.mark.parametrize("objective", list(Objective))
def test_dp_matches_highs_with_100_receivers_sharing_instants(path: Path, objective: Objective):
    """Blocks of receivers at one instant on two tankers, a hundred layers deep."""
    problem = build_problem(load_instance(path))
    assert len(np.unique(slot_instants(problem))) < len(problem.slots)
    assert_same_optimum(problem, no_capacity(objective), "dp")


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(instances, st.integers(1, 3), st.sampled_from(list(Objective)))
def test_cost_to_go_completes_every_prefix_of_the_optimum(
        case: tuple[str, int, int, float], k: int, objective: Objective):
    """Backward cost-to-go = the forward DP: at every position d of the forward optimum, its
    prefix cost combined with the cost-to-go from the prefix's last instant and tankers is
    the optimum; the root is the optimum and the backward path attains it."""
    family, n, seed, tightness = case
    problem = tiny_problem(family, n, k, seed, tightness)
    bottleneck = objective in (Objective.MIN_FUEL, Objective.MAKESPAN)
    table = PairTable.of(problem, pair_costs(problem, objective), bottleneck)
    sequence = problem.sequence.tolist()
    to_go = CostToGo.build(table, sequence)
    assert to_go is not None
    forward = solve(problem, "dp", no_capacity(objective)).result
    if forward.status is Status.INFEASIBLE:
        assert to_go.root() == math.inf and to_go.path() is None
        return
    chosen = pair_index(problem, forward.slot)[problem.sequence]  # pairs in sequence order
    cost = np.asarray(table.cost)[chosen]

    def combine(values: np.ndarray) -> float:
        if not len(values):
            return -math.inf if bottleneck else 0.0
        return float(values.max() if bottleneck else values.sum())

    optimum = combine(cost)
    assert to_go.root() == approx(optimum)
    assert combine(np.asarray(table.cost)[to_go.path()]) == approx(optimum)
    instant = np.asarray(table.instant)[chosen]
    bit = np.asarray(table.bit)[chosen]
    for d in range(1, n + 1):
        block = bit[:d][instant[:d] == instant[d - 1]]
        mask = int(np.bitwise_or.reduce(block))
        rest = to_go.value(d, int(instant[d - 1]), mask)
        total = max(combine(cost[:d]), rest) if bottleneck else combine(cost[:d]) + rest
        assert total == approx(optimum)


def test_cost_to_go_gives_up_past_its_deadline():
    problem = build_problem(load_instance(SHARED_INSTANTS[0]))
    table = PairTable.of(problem, pair_costs(problem, Objective.TOTAL_TIME), False)
    assert CostToGo.build(table, problem.sequence.tolist(), deadline=0.0) is None


def fuel_counterexample() -> Problem:
    """One receiver north of the track centre, released at 100 s, burning 0.01 kg/s holding.

    Period T = 800.1 s; A at 0 and 800.1 s, B at 400.05 s and 1200.2 s. Routes (gate and
    procedure included): 41,987 m to B, whose queue lies north, and 57,947 m to A, whose
    queue lies south. It reaches B at the earliest at 481.7 s (misses B's first pass) and A
    at 626.8 s, so the earliest slot is A at 800.1 s. B's route is 15,961 m shorter (39.90 kg
    less cruise at 400 m/kg); holding at B from ebar 799.8 s to 1200.2 s costs 4.00 kg: B's
    pass leaves 35.90 kg more fuel.
    """
    data = instance_dict([receiver("R1", release_s=100.0, position_m=[0.0, 30000.0],
                                   loiter_burn_kg_s=0.01, reserve_kg=300.0)])
    return build_problem(instance_from_dict(data))


@pytest.mark.parametrize("objective", [Objective.MEAN_FUEL, Objective.MIN_FUEL])
def test_earliest_slot_rule_is_not_optimal_for_fuel(objective: Objective):
    problem = fuel_counterexample()
    slots = problem.slots
    earliest = earliest_slots_in_sequence(problem)
    assert (slots.side[earliest[0]], slots.passes[earliest[0]]) == (0, 1)
    result = solve(problem, "dp", no_capacity(objective)).result
    assert result.status is Status.OPTIMAL
    assert (slots.side[result.slot[0]], slots.passes[result.slot[0]]) == (1, 1)
    assert result.objective == pytest.approx(
        schedule_objective(problem, earliest, objective) + 35.90, abs=0.01)
    assert_same_optimum(problem, no_capacity(objective), "dp")


def equal_times_counterexample() -> Problem:
    """Two identical tankers 100 km apart (north-south), same phase: equal slot times.

    Both A queues lie south of their A, their gates 100 km apart on x = -27.2 km. R1 (less
    fuel, first in the sequence) sits halfway between the two gates and reaches both tankers'
    A by pass 1 (800.1 s), R2 reaches only T1's A by then. The earliest-slot rule gives R1 the first
    listed slot, T1 A, and pushes R2 to T1 B at 1200.2 s (total 2000.3 s). Serving R1 at T2 A
    and R2 at T1 A at the same instant gives 1600.2 s, the optimum.
    """
    second = copy.deepcopy(TANKER)
    second.update(id="T2", center_m=[0.0, 100000.0])
    data = instance_dict([
        receiver("R1", position_m=[-27200.0, 40106.0], fuel_kg=1400.0, reserve_kg=300.0),
        receiver("R2", position_m=[-30000.0, -20000.0], fuel_kg=1500.0, reserve_kg=300.0),
    ])
    data["tankers"].append(second)
    return build_problem(instance_from_dict(data))


def test_earliest_slot_rule_is_not_optimal_with_equal_times_of_two_tankers():
    problem = equal_times_counterexample()
    assert len(np.unique(slot_instants(problem))) < len(problem.slots)
    earliest = earliest_slots_in_sequence(problem)
    assert schedule_objective(problem, earliest, Objective.TOTAL_TIME) == pytest.approx(
        2000.265, abs=1e-3)
    result = solve(problem, "dp", no_capacity(Objective.TOTAL_TIME)).result
    assert result.status is Status.OPTIMAL
    assert result.objective == pytest.approx(1600.212, abs=1e-3)
    slots = problem.slots
    assert slots.time_s[result.slot[0]] == slots.time_s[result.slot[1]]
    assert slots.tanker[result.slot].tolist() == [1, 0]
    assert_same_optimum(problem, no_capacity(Objective.TOTAL_TIME), "dp")


def test_three_receivers_at_one_instant_need_three_tankers():
    """Three receivers released together, three tankers in phase: only two may share T1/T2.

    With tankers T1 and T2 at one instant, the third receiver must wait for a later slot.
    """
    second = copy.deepcopy(TANKER)
    second.update(id="T2", center_m=[0.0, 8000.0])
    data = instance_dict([receiver(f"R{j}", fuel_kg=1400.0 + j) for j in range(1, 4)])
    data["tankers"].append(second)
    problem = build_problem(instance_from_dict(data))
    result = solve(problem, "dp", no_capacity(Objective.MAKESPAN)).result
    times = problem.slots.time_s[result.slot]
    assert result.status is Status.OPTIMAL
    assert len(set(problem.slots.tanker[result.slot][times == times.min()].tolist())) == 2
    assert_same_optimum(problem, no_capacity(Objective.MAKESPAN), "dp")
    assert_same_optimum(problem, no_capacity(Objective.MEAN_FUEL), "dp")


def test_infeasible_when_a_receiver_has_no_slot():
    # the DP itself is asked: ``run.solve`` answers such a problem before any solver
    data = instance_dict([receiver("R1"), receiver("R2", fuel_kg=700.0, reserve_kg=650.0)])
    problem = build_problem(instance_from_dict(data))
    assert np.diff(problem.pairs.start).tolist()[1] == 0
    result = DynamicProgram().solve(problem, no_capacity(Objective.TOTAL_TIME))
    assert result.status is Status.INFEASIBLE
    assert result.message == "receiver R2 has no allowed slot"
    assert result.slot is None


@pytest.mark.parametrize(("options", "reason"), [
    (SolveOptions(capacity=True), "capacity on"),
    (SolveOptions(order=Order.FREE, capacity=False), "order free"),
])
def test_refuses_outside_its_case(options: SolveOptions, reason: str):
    problem = fuel_counterexample()
    result = solve(problem, "dp", options).result
    assert result.status is Status.ERROR
    assert reason in result.message
