import numpy as np
import pytest

from aar_opt.geometry import racetracks
from aar_opt.instance_format import instance_from_dict
from aar_opt.slots import arrival_windows, build_problem, derived_horizon, hold_s
from tests.helpers import ELEVEN_KM_FROM_A, instance_dict, receiver, three_receivers


def test_windows_and_fuel_by_hand():
    # d = 11,000 m (ELEVEN_KM_FROM_A): e = 100 s, ebar = 183.333 s.
    # A pass 1 at T = 800.106 s: wait 616.773 s, 8 circles of 77.1 s (in [45.70, 83.78] s),
    # so hold 616.773 s and phi = 1500 - 27.5 - 0.12 * 616.773 = 1398.487 kg
    problem = build_problem(instance_from_dict(instance_dict([receiver(
        "R1", position_m=ELEVEN_KM_FROM_A)])))
    assert problem.distance_m[0, 0] == pytest.approx(11_000.0, abs=1e-3)
    assert problem.earliest_s[0, 0] == pytest.approx(100.0, abs=1e-4)
    assert problem.latest_s[0, 0] == pytest.approx(183.3333, abs=1e-3)
    pairs, slots = problem.pairs, problem.slots
    a_pass1 = np.flatnonzero((slots.side[pairs.slot] == 0) & (slots.passes[pairs.slot] == 1))[0]
    assert pairs.time_s[a_pass1] == pytest.approx(800.106, abs=1e-3)
    assert pairs.hold_s[a_pass1] == pytest.approx(616.773, abs=1e-3)
    assert pairs.fuel_kg[a_pass1] == pytest.approx(1398.487, abs=1e-3)
    # A pass 0 at t = 0 is before e = 100 s: not allowed
    assert not np.any((slots.side[pairs.slot] == 0) & (slots.passes[pairs.slot] == 0))


def test_holds_are_whole_circles_by_hand():
    # loiter radius 800 m, 60..110 m/s: fastest circle 2π800/110 = 45.696 s, slowest
    # 2π800/60 = 83.776 s. Wait 20 s: one fastest circle; 90 s: one circle is too short and two
    # last at least 91.392 s; 95 s: two circles of 47.5 s; 0 or less: no hold.
    instance = instance_from_dict(instance_dict([receiver("R1")]))
    tracks = racetracks(instance)
    waits = np.array([20.0, 90.0, 95.0, 0.0, -5.0])
    hold, circles = hold_s(instance, tracks, np.zeros(5, dtype=np.int64), np.zeros(5), waits)
    np.testing.assert_allclose(hold, [45.696, 91.392, 95.0, 0.0, 0.0], atol=1e-3)
    np.testing.assert_array_equal(circles, [1, 2, 2, 0, 0])


def _dense_pairs(instance, problem):
    """Every (receiver, slot) checked one by one: the definition of an allowed pair."""
    r, s = instance.receivers, problem.slots
    found = set()
    for i in range(instance.n_receivers):
        for q in range(len(s)):
            p = 2 * s.tanker[q] + s.side[q]
            d, e, eb = problem.distance_m[i, p], problem.earliest_s[i, p], problem.latest_s[i, p]
            tau = s.time_s[q]
            hold = hold_s(instance, problem.tracks, np.array([i]), np.array([eb]),
                          np.array([tau]))[0][0]
            fuel = r.fuel_kg[i] - d / r.range_m_per_kg[i] - r.loiter_burn_kg_s[i] * hold
            if e <= tau - hold and fuel >= r.reserve_kg[i]:
                found.add((i, q))
    return found


@pytest.mark.parametrize("travel", ["euclidean", "dubins"])
def test_sparse_pairs_equal_dense_definition(travel):
    data = three_receivers()
    data["travel"] = travel
    data["tankers"].append(dict(data["tankers"][0], id="T2", center_m=[0.0, 40_000.0],
                                heading_rad=0.7, phase_s=123.0))
    instance = instance_from_dict(data)
    problem = build_problem(instance)
    sparse = set(zip(problem.pairs.receiver.tolist(), problem.pairs.slot.tolist(), strict=True))
    assert sparse == _dense_pairs(instance, problem)
    assert len(sparse) == len(problem.pairs)
    # sorted by receiver, then slot; CSR offsets consistent
    key = problem.pairs.receiver * len(problem.slots) + problem.pairs.slot
    assert np.all(np.diff(key) > 0)
    assert problem.pairs.start[-1] == len(problem.pairs)


def test_slots_sorted_by_time_and_indexed():
    data = three_receivers()
    data["tankers"].append(dict(data["tankers"][0], id="T2", center_m=[0.0, 40_000.0]))
    problem = build_problem(instance_from_dict(data))
    s = problem.slots
    assert len(s) == 2 * 2 * 16
    assert np.all(np.diff(s.time_s) >= 0)
    idx = s.index(s.tanker, s.side, s.passes)
    np.testing.assert_array_equal(idx, np.arange(len(s)))
    assert s.index(np.array([0]), np.array([1]), np.array([16]))[0] == -1


def test_derived_horizon_covers_every_deadline():
    # R1 can hold (1500 - 600 - 27.5) / 0.12 = 7,270.8 s past ebar = 183.3 s: until 7,454.2 s,
    # A passes up to 9 (9 * 800.106 = 7,200.95 s), B passes up to 8 (400.05 + 8 * 800.1 = 7,201)
    data = instance_dict([receiver("R1", position_m=ELEVEN_KM_FROM_A)], horizon_passes=None)
    instance = instance_from_dict(data)
    horizon = derived_horizon(instance)
    problem = build_problem(instance)
    assert horizon == 10
    assert problem.slots.horizon_passes == 10
    assert problem.slots.passes[problem.pairs.slot].max() == 9
    longer = build_problem(instance.replace(horizon_passes=30))
    assert len(longer.pairs) == len(problem.pairs)


def test_zero_loiter_burn_gives_finite_horizon():
    data = instance_dict([receiver("R1", loiter_burn_kg_s=0.0), receiver("R2")],
                         horizon_passes=None)
    instance = instance_from_dict(data)
    assert 2 <= derived_horizon(instance) <= 20


def test_sequence_by_fuel_then_class():
    # fuel at A: R1 1500 - d1/400, R2 1450 - d2/400, R3 1550 - d3/400 (d from the positions)
    instance = instance_from_dict(three_receivers())
    problem = build_problem(instance)
    distance, _, _ = arrival_windows(instance, racetracks(instance))
    fuel_at_a = instance.receivers.fuel_kg - distance[:, 0] / 400.0
    np.testing.assert_allclose(problem.priority_fuel_kg, fuel_at_a)
    np.testing.assert_array_equal(problem.sequence, np.argsort(fuel_at_a))
    np.testing.assert_array_equal(problem.rank[problem.sequence], np.arange(3))
    data = three_receivers()
    data["receivers"][2]["priority_class"] = 1  # R3 first, the unclassed after it
    classed = build_problem(instance_from_dict(data))
    assert classed.sequence[0] == 2
    np.testing.assert_array_equal(classed.class_rank, [1, 1, 0])


def test_ties_broken_by_id():
    same = [receiver(rid, position_m=ELEVEN_KM_FROM_A) for rid in ("R3", "R1", "R2")]
    problem = build_problem(instance_from_dict(instance_dict(same)))
    assert [problem.instance.receivers.ids[i] for i in problem.sequence] == ["R1", "R2", "R3"]
