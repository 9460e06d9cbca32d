"""The validator's tolerance edges: accepted on the edge and within the tolerance, rejected
just past it.

The tolerances are :data:`~aar_opt.checks.flight.FUEL_TOL_KG` below a reserve,
:data:`~aar_opt.checks.flight.TIME_TOL_S` for instants (a window met, two slots at one
instant in the order, an arrival as a receiver leaves its queue, a wait too short to
hold) and :data:`~aar_opt.validate.STATED_TIME_TOL_S` for a file's stated slot time; a queue
holds at most its m points. Each edge is set from the receiver's route length ``d`` as the
validator computes it (11 km on A's entry line of the sample tanker with three queue points:
``e = r + 100 s``, ``ebar = r + 183.3 s``), so the edge is the tolerance up to round-off
(about 1e-13 s).
"""

from __future__ import annotations

import math
from typing import Any

import pytest

from aar_opt.checks.flight import FUEL_TOL_KG, TIME_TOL_S, routes
from aar_opt.checks.racetrack import gates
from aar_opt.instance import Instance
from aar_opt.instance_format import instance_from_dict
from aar_opt.schedule import make_schedule
from aar_opt.validate import STATED_TIME_TOL_S, validate
from tests.helpers import ELEVEN_KM_FROM_A, PERIOD_S, TANKER, instance_dict, receiver

ON_EDGE, WITHIN, PAST = 0.0, 0.9, 1.1  # offsets in units of the tolerance
BELOW_T2 = [ELEVEN_KM_FROM_A[0], ELEVEN_KM_FROM_A[1] + 60000.0]  # the same spot at tanker T2


def _instance(*receivers: dict[str, Any], tankers: list[dict[str, Any]] | None = None,
              m: int = 3) -> Instance:
    data = instance_dict(list(receivers), tankers=tankers or [dict(TANKER)])
    data["queue"]["points_per_side"] = m
    return instance_from_dict(data)


def _route_m(m: int = 3, **fields: Any) -> float:
    """Route length (m) to A of the sample receiver with ``fields`` changed, m queue points."""
    instance = _instance(receiver("R1", **fields), m=m)
    return float(routes(instance, gates(instance)).distance_m[0, 0])


def _kinds(instance: Instance, receivers: list[int], passes: list[int], order: str = "free",
           tankers: list[int] | None = None, time_s: list[float] | None = None) -> list[str]:
    schedule = make_schedule(receivers, tankers or [0] * len(receivers), [0] * len(receivers),
                             passes, time_s)
    return sorted(v.kind for v in validate(instance, schedule, order).violations)


@pytest.mark.parametrize(("offset", "kinds"), [(ON_EDGE, []), (WITHIN, []), (PAST, ["fuel"])])
def test_fuel_at_the_reserve(offset: float, kinds: list[str]) -> None:
    """Fuel at refuel start exactly at, or FUEL_TOL_KG-close below, the reserve meets it."""
    spot = {"position_m": ELEVEN_KM_FROM_A}
    fuel = validate(_instance(receiver("R1", **spot)), make_schedule([0], [0], [0], [1])).fuel_kg
    instance = _instance(receiver("R1", reserve_kg=float(fuel[0]) + offset * FUEL_TOL_KG, **spot))
    assert _kinds(instance, [0], [1]) == kinds


@pytest.mark.parametrize(("offset", "kinds"), [(ON_EDGE, []), (WITHIN, []), (PAST, ["window"])])
def test_arrival_flat_out_at_the_slot(offset: float, kinds: list[str]) -> None:
    """e = tau (no holding: tau < ebar) is a window met; e TIME_TOL_S past tau is not."""
    d = _route_m(position_m=ELEVEN_KM_FROM_A)
    release = PERIOD_S - d / 110.0 + offset * TIME_TOL_S  # e = release + d / v_max
    instance = _instance(receiver("R1", position_m=ELEVEN_KM_FROM_A, release_s=release))
    assert _kinds(instance, [0], [1]) == kinds


@pytest.mark.parametrize(("offset", "kinds"), [(ON_EDGE, []), (WITHIN, []), (PAST, ["window"])])
def test_one_loiter_circle_that_just_fits(offset: float, kinds: list[str]) -> None:
    """A wait shorter than the fastest circle (2 pi 800 / 110 = 45.696 s) is held for one
    whole circle: flyable while tau - 45.7 s >= e. With v_min 100 m/s, ebar - e is 10 s, so
    the wait is 35.7 s."""
    spot = {"position_m": ELEVEN_KM_FROM_A, "speed_min_m_s": 100.0}
    d = _route_m(**spot)
    circle_s = 2 * math.pi * 800.0 / 110.0
    release = PERIOD_S - circle_s - d / 110.0 + offset * TIME_TOL_S
    instance = _instance(receiver("R1", release_s=release, **spot))
    assert _kinds(instance, [0], [1]) == kinds
    if kinds:
        [violation] = validate(instance, make_schedule([0], [0], [0], [1])).violations
        assert "must hold 45.696 s in whole loiter circles" in violation.message


@pytest.mark.parametrize(("offset", "holds"), [(WITHIN, False), (PAST, True)])
def test_a_wait_within_the_time_tolerance_is_no_hold(offset: float, holds: bool) -> None:
    """ebar TIME_TOL_S-close before tau: no hold, queue point 0, fuel f - d / k; further
    before, one whole circle (45.7 s at 0.12 kg/s = 5.5 kg), which a reserve 1 kg under
    f - d / k does not allow."""
    d = _route_m(position_m=ELEVEN_KM_FROM_A)
    release = PERIOD_S - offset * TIME_TOL_S - d / 60.0  # ebar = release + d / v_min
    spot = {"position_m": ELEVEN_KM_FROM_A, "release_s": release}
    verdict = validate(_instance(receiver("R1", **spot)), make_schedule([0], [0], [0], [1]))
    cruise_kg = 1500.0 - d / 400.0
    burn_kg = 0.12 * 2 * math.pi * 800.0 / 110.0 if holds else 0.0
    assert verdict.fuel_kg[0] == pytest.approx(cruise_kg - burn_kg, abs=1e-9)
    assert verdict.queue_points.tolist() == [int(holds)]
    tight = _instance(receiver("R1", reserve_kg=cruise_kg - 1.0, **spot))
    assert _kinds(tight, [0], [1]) == (["fuel"] if holds else [])


@pytest.mark.parametrize(("offset", "kinds"), [(ON_EDGE, []), (WITHIN, []), (PAST, ["time"])])
def test_stated_slot_time(offset: float, kinds: list[str]) -> None:
    instance = _instance(receiver("R1", position_m=ELEVEN_KM_FROM_A))
    stated = PERIOD_S + offset * STATED_TIME_TOL_S
    assert _kinds(instance, [0], [1], time_s=[stated]) == kinds


@pytest.mark.parametrize("order", ["fixed", "classes"])
@pytest.mark.parametrize(("offset", "kinds"), [(ON_EDGE, []), (WITHIN, []), (PAST, ["order"])])
def test_the_next_in_order_served_at_the_same_instant(order: str, offset: float,
                                                      kinds: list[str]) -> None:
    """R1 (less fuel, class 1) comes before R2 (class 2); R2 is served at tanker T2's pass,
    ``offset`` tolerances before R1's at T1: at one instant is in order, earlier is not."""
    tankers = [dict(TANKER, phase_s=100.0),
               dict(TANKER, id="T2", center_m=[0.0, 60000.0],
                    phase_s=100.0 - offset * TIME_TOL_S)]
    instance = _instance(
        receiver("R1", position_m=ELEVEN_KM_FROM_A, fuel_kg=1450.0, priority_class=1),
        receiver("R2", position_m=BELOW_T2, priority_class=2), tankers=tankers)
    assert _kinds(instance, [0, 1], [1, 1], order, tankers=[0, 1]) == kinds


@pytest.mark.parametrize(("held", "kinds"), [(3, []), (4, ["capacity"])])
def test_a_queue_exactly_full(held: int, kinds: list[str]) -> None:
    """Receivers on A's line, each served a pass later: just before pass 1 all of them hold
    at queue A, whose three points take three."""
    instance = _instance(*(receiver(f"R{i + 1}", position_m=ELEVEN_KM_FROM_A)
                           for i in range(held)))
    assert _kinds(instance, list(range(held)), list(range(1, held + 1))) == kinds


@pytest.mark.parametrize(("offset", "kinds", "points"), [
    (ON_EDGE, [], [1, 1]), (WITHIN, [], [1, 1]), (PAST, ["capacity"], [1, 2])])
def test_an_arrival_as_the_queue_empties(offset: float, kinds: list[str], points: list[int]
                                         ) -> None:
    """One queue point: R1 holds until pass 1; R2 reaches the queue (ebar) ``offset``
    tolerances before R1 leaves and holds until pass 2. Arriving as it leaves, R2 finds the
    point free and takes it; earlier, both hold at once and R2 waits behind R1."""
    release = PERIOD_S - offset * TIME_TOL_S - _route_m(m=1, position_m=ELEVEN_KM_FROM_A) / 60.0
    instance = _instance(receiver("R1", position_m=ELEVEN_KM_FROM_A),
                         receiver("R2", position_m=ELEVEN_KM_FROM_A, release_s=release), m=1)
    assert _kinds(instance, [0, 1], [1, 2]) == kinds
    verdict = validate(instance, make_schedule([0, 1], [0, 0], [0, 0], [1, 2]))
    assert verdict.queue_points.tolist() == points
