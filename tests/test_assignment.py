"""The linear-assignment solver (free order, no capacity) against HiGHS; bottleneck cases."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from aar_opt.generate import FAMILIES
from aar_opt.instance_format import instance_from_dict
from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.slots import Problem, build_problem
from aar_opt.solvers.base import Status
from aar_opt.solvers.run import solve
from tests.helpers import agree, instance_dict, receiver, tiny_problem

instances = st.tuples(st.sampled_from(FAMILIES), st.integers(1, 7), st.integers(1, 3),
                      st.integers(0, 10**6), st.floats(0.0, 1.0))


def free(objective: Objective) -> SolveOptions:
    return SolveOptions(objective=objective, order=Order.FREE, capacity=False)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(instances, st.sampled_from(list(Objective)))
def test_lap_matches_highs(case: tuple[str, int, int, int, float], objective: Objective):
    problem = tiny_problem(*case)
    reference = solve(problem, "highs", free(objective)).result
    result = solve(problem, "lap", free(objective)).result
    assert result.status is reference.status, (result.message, reference.message)
    if reference.status is Status.OPTIMAL:
        assert agree(result.objective, reference.objective)
        assert result.bound == result.objective


def crowd() -> Problem:
    """Four receivers (1400..1430 kg) released together at one spot near one tanker.

    Each can first reach A on pass 1 (800.1 s), then B (1200.2 s), A (1600.2 s), B (2000.3 s):
    four receivers need these four slots at least.
    """
    data = instance_dict([receiver(f"R{j}", fuel_kg=1400.0 + 10 * j) for j in range(4)])
    return build_problem(instance_from_dict(data))


def test_makespan_is_the_fourth_reachable_slot():
    problem = crowd()
    result = solve(problem, "lap", free(Objective.MAKESPAN)).result
    pairs = problem.pairs
    assert result.status is Status.OPTIMAL
    assert result.objective == pytest.approx(pairs.time_s[pairs.start[0] + 3])
    assert result.objective == pytest.approx(2000.265, abs=1e-3)


def test_min_fuel_puts_the_fullest_receiver_on_the_latest_slot():
    # routes (gate and procedure included): 53,713 m to A, 96,213 m to B. The latest of the
    # four slots (B pass 2, 2000.265 s) is the worst; R3 (most fuel) holds 396.7 s there:
    # 1430 - 96,213/400 - 0.12 * 396.7 = 1141.86 kg, and the others fit above it (R0 at A1
    # 1265.7, R2 at B1 1179.5, R1 at A2 1191.1)
    problem = crowd()
    result = solve(problem, "lap", free(Objective.MIN_FUEL)).result
    pairs = problem.pairs
    assert result.objective == pytest.approx(pairs.fuel_kg[pairs.start[3] + 3])
    assert result.objective == pytest.approx(1141.86, abs=0.01)


def test_infeasible_when_receivers_outnumber_their_slots():
    data = instance_dict([receiver(f"R{j}") for j in range(5)], horizon_passes=2)
    problem = build_problem(instance_from_dict(data))
    result = solve(problem, "lap", free(Objective.TOTAL_TIME)).result
    assert result.status is Status.INFEASIBLE
    assert solve(problem, "highs", free(Objective.TOTAL_TIME)).result.status is Status.INFEASIBLE


def test_refuses_fixed_order():
    result = solve(crowd(), "lap", SolveOptions(capacity=False)).result
    assert result.status is Status.ERROR
    assert "order fixed" in result.message
