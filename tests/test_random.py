"""The random baseline (Fig. 9): seeded, valid after repair, never better than the optimum."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from aar_opt.generate import FAMILIES, generate
from aar_opt.instance_format import instance_from_dict
from aar_opt.options import Objective, SolveOptions
from aar_opt.slots import build_problem
from aar_opt.solvers.base import Status
from aar_opt.solvers.random_assign import first_per_queue, latest_starts
from aar_opt.solvers.run import solve
from tests.helpers import AGREE_RTOL, ELEVEN_KM_FROM_A, instance_dict, receiver, tiny_problem

instances = st.tuples(st.sampled_from(FAMILIES), st.integers(1, 6), st.integers(0, 10**6),
                      st.floats(0.0, 1.0))


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(instances, st.integers(1, 3), st.sampled_from(list(Objective)), st.booleans(),
       st.integers(0, 1000))
def test_random_valid_and_never_better_than_optimum(case: tuple[str, int, int, float], k: int,
                                                    objective: Objective, capacity: bool,
                                                    seed: int):
    family, n, instance_seed, tightness = case
    problem = tiny_problem(family, n, k, instance_seed, tightness)
    options = SolveOptions(objective=objective, capacity=capacity, seed=seed)
    result = solve(problem, "random", options).result
    assert result.status is Status.FEASIBLE, result.message
    reference = solve(problem, "highs", options).result
    assert reference.status is Status.OPTIMAL
    assert not objective.better(result.objective, reference.objective * (
        1 + AGREE_RTOL if objective.maximise else 1 - AGREE_RTOL))


def test_same_seed_same_schedule_other_seeds_differ():
    problem = build_problem(generate("paper", 11, 1, 0, 0.0).instance)
    runs = [solve(problem, "random", SolveOptions(seed=seed)).result for seed in (1, 1, 2, 3)]
    assert all(r.status is Status.FEASIBLE for r in runs), [r.message for r in runs]
    assert np.array_equal(runs[0].slot, runs[1].slot)
    assert len({tuple(r.slot.tolist()) for r in runs}) >= 2
    best = solve(problem, "highs", SolveOptions()).result
    assert all(r.objective >= best.objective * (1 - AGREE_RTOL) for r in runs)


def test_draws_among_the_first_m_places_of_each_queue():
    # candidates in time order on queues 0, 1, 0, 1, 0, 0, 2; two places per queue
    candidates = np.array([10, 11, 12, 13, 14, 15, 16])
    queue = np.array([0, 1, 0, 1, 0, 0, 2])
    assert first_per_queue(candidates, queue, 2).tolist() == [10, 11, 12, 13, 16]


def test_look_ahead_bounds_each_place_by_the_last_slot_of_the_rest():
    problem = build_problem(generate("tight", 6, 1, 4, 1.0).instance)
    latest, blocked = latest_starts(problem)
    assert blocked == -1
    pairs = problem.pairs
    last = problem.sequence[-1]
    assert latest[-1] == pairs.time_s[pairs.start[last + 1] - 1]
    assert np.all(np.diff(latest) > 0)  # one tanker: strictly increasing instants


def test_fixed_order_that_cannot_be_served_is_infeasible():
    # R1 (least fuel at A) comes first but reaches A only at 2559 s (pass 4, 3200.4 s);
    # R2's reserve leaves it only A pass 1 (800.1 s): R1 cannot be served before it
    data = instance_dict([
        receiver("R1", position_m=[-300000.0, 0.0], fuel_kg=1400.0, reserve_kg=300.0,
                 loiter_burn_kg_s=0.0),
        receiver("R2", position_m=ELEVEN_KM_FROM_A, fuel_kg=2800.0, reserve_kg=2690.0),
    ])
    problem = build_problem(instance_from_dict(data))
    assert problem.sequence.tolist() == [0, 1]
    result = solve(problem, "random", SolveOptions(capacity=False)).result
    assert result.status is Status.INFEASIBLE
    assert "receiver R1" in result.message
