"""Hand-worked values of :mod:`aar_opt.slots` that the mutation run showed unchecked
(results/mutation/README.md names each mutant these tests kill).

The sample tanker has the period T = 800.106 s and passes A at pT, B at T/2 + pT. A receiver
at ``ELEVEN_KM_FROM_A`` has d(A) = 11,000 m: e = 100 s, ebar = 183.333 s, and its cruise to
A costs 11,000 / 400 = 27.5 kg; point B is more than 50 km away.
"""

from __future__ import annotations

import numpy as np
import pytest

from aar_opt.checks.flight import FUEL_TOL_KG, routes
from aar_opt.checks.racetrack import gates
from aar_opt.geometry import racetracks
from aar_opt.instance_format import instance_from_dict
from aar_opt.slots import (
    TIME_TOL_S,
    build_problem,
    derived_horizon,
    flyable,
    hold_s,
    slot_instants,
)
from tests.helpers import ELEVEN_KM_FROM_A, TANKER, instance_dict, receiver


def _horizon(**fields: object) -> int:
    data = instance_dict([receiver("R1", position_m=ELEVEN_KM_FROM_A, **fields)],
                         horizon_passes=None)
    return derived_horizon(instance_from_dict(data))


def test_horizon_of_a_receiver_that_never_runs_short() -> None:
    """No loiter burn: the deadline is unbounded, so the horizon is the latest first
    reachable pass plus n = 1 plus one. The first candidate pass by window (one before the
    first pass at or after e, at least 0) is 0 at A (e = 100 s < T) and 0 at B
    (e(B) < T/2 + T for any d(B) below 130 km): 0 + 1 + 1 = 2 passes."""
    assert _horizon(loiter_burn_kg_s=0.0) == 2


def test_horizon_of_a_receiver_short_of_fuel() -> None:
    """Reserve 1,420 kg: at A the slack is 1,500 - 27.5 - 1,420 = 52.5 kg, 437.5 s of
    holding, so the deadline ebar + 437.5 = 620.8 s falls before A's pass 1 (800.1 s): one
    past the last pass is 0 + 1 = 1. At B the cruise alone (over 125 kg) leaves less than
    the reserve: no pass. The horizon is 1 pass (and nothing is allowed in it)."""
    assert _horizon(reserve_kg=1420.0) == 1


def test_horizon_when_no_receiver_reaches_any_pass() -> None:
    """Reserve 1,480 kg: the cruise to A (27.5 kg) already leaves 1,472.5 kg, below it, and
    B is farther: no deadline anywhere, the horizon is the minimum, 1 pass."""
    assert _horizon(reserve_kg=1480.0) == 1


def test_slot_instants_cluster_from_the_first_time() -> None:
    """Three tankers alike but for their phases 50 s plus 0, 0.6 and 1.2 microseconds: at
    each pass the first two are within TIME_TOL_S = 1e-6 s of the first and share its
    instant; the third is 1.2e-6 s past it and starts a new one, though 0.6e-6 s from the
    second."""
    data = instance_dict([receiver("R1", position_m=ELEVEN_KM_FROM_A)], horizon_passes=4)
    data["tankers"][0]["phase_s"] = 50.0
    data["tankers"] += [dict(data["tankers"][0], id="T2", phase_s=50.0 + 0.6e-6),
                        dict(data["tankers"][0], id="T3", phase_s=50.0 + 1.2e-6)]
    problem = build_problem(instance_from_dict(data))
    groups = np.arange(8)  # A0, B0, A1, B1, ... of the three tankers, in time order
    expected = np.stack([2 * groups, 2 * groups, 2 * groups + 1], axis=1).ravel()
    instants = slot_instants(problem)
    np.testing.assert_array_equal(instants, expected)
    assert instants.dtype == np.int64  # ids, used as indices


def test_slot_instants_of_one_tanker_and_of_simultaneous_tankers() -> None:
    """One tanker: every slot is its own instant. Two tankers with the same phase: each
    pair of slots at one time shares an instant, 0, 0, 1, 1, ..."""
    one = build_problem(instance_from_dict(instance_dict(horizon_passes=3)))
    np.testing.assert_array_equal(slot_instants(one), np.arange(6))
    data = instance_dict(horizon_passes=3)
    data["tankers"].append(dict(data["tankers"][0], id="T2"))
    two = build_problem(instance_from_dict(data))
    np.testing.assert_array_equal(slot_instants(two), np.repeat(np.arange(6), 2))


def test_slot_index_outside_a_one_pass_horizon() -> None:
    """Horizon 1: slots A0 (index 0) and B0 (index 1); pass 1 of B and pass -1 of A are
    outside it and have no index."""
    problem = build_problem(instance_from_dict(instance_dict(horizon_passes=1)))
    index = problem.slots.index(np.array([0, 0, 0, 0]), np.array([0, 1, 1, 0]),
                                np.array([0, 0, 1, -1]))
    np.testing.assert_array_equal(index, [0, 1, -1, -1])


def test_problem_arrays_are_read_only() -> None:
    """Every solver shares one Problem: its arrays cannot be written through."""
    problem = build_problem(instance_from_dict(instance_dict()))
    s, p = problem.slots, problem.pairs
    for array in (s.tanker, s.side, s.passes, s.time_s, s.queue, p.receiver, p.slot, p.time_s,
                  p.fuel_kg, p.hold_s, p.latest_s, p.start, problem.distance_m,
                  problem.earliest_s, problem.latest_s, problem.priority_fuel_kg,
                  problem.sequence, problem.rank, problem.class_rank):
        assert not array.flags.writeable


def test_flyable_on_its_edges() -> None:
    """A slot is flyable when e <= tau - hold + TIME_TOL_S: at e = tau (no hold), at
    e = tau + TIME_TOL_S exactly (the edge itself), not with a 60 s hold 50 s after e."""
    e = np.array([100.0, 100.0 + TIME_TOL_S, 100.0])
    tau = np.array([100.0, 100.0, 150.0])
    hold = np.array([0.0, 0.0, 60.0])
    np.testing.assert_array_equal(flyable(e, tau, hold), [True, True, False])


def test_queues_of_a_second_tanker() -> None:
    """Queue 2k + side: tanker T1's slots serve queues 0 (A) and 1 (B), T2's 2 and 3."""
    data = instance_dict(horizon_passes=2)
    data["tankers"].append(dict(data["tankers"][0], id="T2", phase_s=100.0))
    s = build_problem(instance_from_dict(data)).slots
    np.testing.assert_array_equal(s.queue, 2 * s.tanker + s.side)
    # times 0 (T1 A0), 100 (T2 A0), T/2 (T1 B0), T/2 + 100 (T2 B0), T, T + 100, ...
    np.testing.assert_array_equal(s.queue, [0, 2, 1, 3, 0, 2, 1, 3])


def test_pairs_of_a_receiver_that_never_runs_short() -> None:
    """No loiter burn and a fixed horizon of 4 passes: the fuel deadline is unbounded, so
    every A pass the receiver can fly is allowed, 1, 2 and 3 (pass 0 at 0 s is before
    e = 100 s), up to the horizon."""
    data = instance_dict([receiver("R1", position_m=ELEVEN_KM_FROM_A, loiter_burn_kg_s=0.0)],
                         horizon_passes=4)
    problem = build_problem(instance_from_dict(data))
    p, s = problem.pairs, problem.slots
    at_a = s.side[p.slot] == 0
    np.testing.assert_array_equal(s.passes[p.slot[at_a]], [1, 2, 3])


def test_a_pair_with_the_fuel_at_the_reserve() -> None:
    """R1 meets A's pass 1 (800.106 s) with phi = 1,500 - 27.5 - 0.12 * 616.773 = 1,398.487
    kg (the fuel does not depend on the reserve): with the reserve at phi the pair is
    allowed, 1.1 FUEL_TOL_KG above it is not."""
    spot = {"position_m": ELEVEN_KM_FROM_A}

    def a1(reserve_kg: float) -> np.ndarray:
        data = instance_dict([receiver("R1", reserve_kg=reserve_kg, **spot)])
        problem = build_problem(instance_from_dict(data))
        slots, pairs = problem.slots, problem.pairs
        return pairs.fuel_kg[(slots.side[pairs.slot] == 0) & (slots.passes[pairs.slot] == 1)]

    phi = float(a1(600.0)[0])
    assert phi == pytest.approx(1398.487, abs=1e-3)
    assert len(a1(phi)) == 1
    assert len(a1(phi + 1.1 * FUEL_TOL_KG)) == 0


def test_a_pair_with_the_fuel_within_the_tolerance_below_the_reserve() -> None:
    """The validator accepts fuel up to FUEL_TOL_KG below the reserve
    (tests/test_validate_edges.py); the allowed pairs hold the same pair (mutation testing
    found that the fuel deadline had cut it at 1e-9 of a period, about 1e-7 kg)."""
    spot = {"position_m": ELEVEN_KM_FROM_A}
    base = build_problem(instance_from_dict(instance_dict([receiver("R1", **spot)])))
    slots, pairs = base.slots, base.pairs
    a1 = (slots.side[pairs.slot] == 0) & (slots.passes[pairs.slot] == 1)
    phi = float(pairs.fuel_kg[a1][0])
    data = instance_dict([receiver("R1", reserve_kg=phi + 0.9 * FUEL_TOL_KG, **spot)])
    problem = build_problem(instance_from_dict(data))
    s, p = problem.slots, problem.pairs
    assert np.any((s.side[p.slot] == 0) & (s.passes[p.slot] == 1))


def test_priority_fuel_at_the_nearest_point_a() -> None:
    """Priority fuel counts the A points only (columns 2k): T2, turned round (heading pi),
    has its B where the sample's A is, so R1 is 11 km from T2's B but farther from every
    A (T1 is 100 km off). Its priority fuel is 1,500 - d(A of T2) / 400 (d from the
    validator's own routes), well below the 1,472.5 kg that T2's B would give."""
    far = dict(TANKER, center_m=[0.0, 100_000.0])
    turned = dict(TANKER, id="T2", heading_rad=float(np.pi))
    data = instance_dict([receiver("R1", position_m=ELEVEN_KM_FROM_A)], tankers=[far, turned])
    instance = instance_from_dict(data)
    route = routes(instance, gates(instance))
    problem = build_problem(instance)
    assert route.distance_m[0, 3] == pytest.approx(11_000.0, abs=1e-3)
    expected = 1500.0 - min(route.distance_m[0, 0], route.distance_m[0, 2]) / 400.0
    assert expected < 1400.0
    assert problem.priority_fuel_kg[0] == pytest.approx(expected, abs=1e-6)


def test_hold_of_exactly_one_slowest_circle() -> None:
    """A wait of one slowest circle, 2 pi 800 / 60 = 83.776 s, is flown as that one circle
    (N = 1, hold = the wait), not as two fastest circles (91.392 s); circle counts are
    integers."""
    instance = instance_from_dict(instance_dict())
    slowest = 2 * np.pi * 800.0 / 60.0
    hold, circles = hold_s(instance, racetracks(instance), np.zeros(1, dtype=np.int64),
                           np.zeros(1), np.array([slowest]))
    np.testing.assert_allclose(hold, [83.7758], atol=1e-4)
    np.testing.assert_array_equal(circles, [1])
    assert circles.dtype == np.int64


def test_a_receiver_arriving_unheld_with_the_fuel_at_the_reserve() -> None:
    """Released at T - 183.333 s, R1 reaches A at ebar = T, just as the tanker's pass 1:
    no hold, phi = 1,500 - 27.5 = 1,472.5 kg. With the reserve at 1,472.5 kg (its slack
    0), the pair is allowed."""
    period = 2 * (352.0 + np.pi * 150.0 / 9.80665)
    data = instance_dict([receiver("R1", position_m=ELEVEN_KM_FROM_A, reserve_kg=1472.5,
                                   release_s=period - 11_000.0 / 60.0)])
    problem = build_problem(instance_from_dict(data))
    p, s = problem.pairs, problem.slots
    assert s.passes[p.slot].tolist() == [1] and s.side[p.slot].tolist() == [0]
    assert p.hold_s[0] == 0.0
    assert p.fuel_kg[0] == pytest.approx(1472.5, abs=1e-6)


def test_slot_instants_with_the_second_slot_a_new_instant() -> None:
    """Phases 0, 100 and 100 s: T1's A0 alone at 0 s, then T2's and T3's A0 together."""
    data = instance_dict(horizon_passes=1)
    data["tankers"] += [dict(data["tankers"][0], id="T2", phase_s=100.0),
                        dict(data["tankers"][0], id="T3", phase_s=100.0)]
    problem = build_problem(instance_from_dict(data))
    np.testing.assert_array_equal(slot_instants(problem)[:3], [0, 1, 1])
