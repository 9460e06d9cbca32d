"""Hand-worked verdicts of :mod:`aar_opt.validate` that the mutation run showed unchecked
(results/mutation/README.md names each mutant these tests kill).

Receivers sit at ``ELEVEN_KM_FROM_A`` of the sample tanker (period T = 800.106 s): e = 100 s,
ebar = 183.333 s at A, so any A pass p >= 1 (at pT) is flown holding from ebar on.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from aar_opt.instance import Instance
from aar_opt.instance_format import instance_from_dict
from aar_opt.schedule import make_schedule
from aar_opt.validate import validate
from tests.helpers import ELEVEN_KM_FROM_A, instance_dict, receiver


def _instance(*fields: dict[str, Any], m: int = 3) -> Instance:
    data = instance_dict([receiver(f"R{i + 1}", position_m=ELEVEN_KM_FROM_A, **f)
                          for i, f in enumerate(fields)])
    data["queue"]["points_per_side"] = m
    return instance_from_dict(data)


def test_an_order_violation_names_the_receiver_and_its_predecessor() -> None:
    """Fixed order: R2 (1,400 kg) comes before R1 (1,500 kg); R1 at A pass 1 (800.106 s)
    refuels before R2 at pass 2 (1,600.212 s)."""
    instance = _instance({}, {"fuel_kg": 1400.0})
    result = validate(instance, make_schedule([0, 1], [0, 0], [0, 0], [1, 2]), "fixed",
                      capacity=False)
    assert [v.to_dict() for v in result.violations] == [{
        "kind": "order", "receiver": "R1", "slot": None,
        "message": "receiver R1 refuels at 800.106 s, before its predecessor R2 in the "
                   "sequence at 1600.212 s"}]


def test_a_class_violation_is_against_the_last_of_the_class_before() -> None:
    """Classes: R1 and R2 of class 0 at passes 1 and 3 (2,400.318 s), R3 of class 1 at
    pass 2: R3 refuels before R2, the last of class 0, though after R1."""
    instance = _instance({"priority_class": 0}, {"priority_class": 0}, {"priority_class": 1})
    result = validate(instance, make_schedule([0, 1, 2], [0, 0, 0], [0, 0, 0], [1, 3, 2]),
                      "classes", capacity=False)
    assert [v.to_dict() for v in result.violations] == [{
        "kind": "order", "receiver": "R3", "slot": None,
        "message": "receiver R3 of class rank 1 refuels at 1600.212 s, before R2 of class "
                   "rank 0 at 2400.318 s"}]


def test_a_capacity_violation_names_the_queue_and_who_holds() -> None:
    """One queue point: R1, R2, R3 (passes 1, 2, 3) all hold at A from 183.333 s, so just
    before 800.106 s three receivers hold there, just before 1,600.212 s two (R1 gone)."""
    instance = _instance({}, {}, {}, m=1)
    result = validate(instance, make_schedule([0, 1, 2], [0, 0, 0], [0, 0, 0], [1, 2, 3]),
                      "free")
    assert [v.to_dict() for v in result.violations] == [
        {"kind": "capacity", "receiver": None, "slot": "T1 A",
         "message": "queue T1 A holds 3 receivers (R1, R2, R3) just before 800.106 s; it "
                    "has 1 points"},
        {"kind": "capacity", "receiver": None, "slot": "T1 A",
         "message": "queue T1 A holds 2 receivers (R2, R3) just before 1600.212 s; it "
                    "has 1 points"},
    ]


def test_verdict_as_json() -> None:
    """A missing receiver: no objectives; the JSON form has its three keys."""
    instance = _instance({}, {})
    result = validate(instance, make_schedule([0], [0], [0], [1]), "free")
    assert result.to_dict() == {
        "valid": False,
        "violations": [{"kind": "missing", "receiver": "R2", "slot": None,
                        "message": "receiver R2 has no slot"}],
        "objectives": None,
    }


def test_a_capacity_violation_at_a_second_tanker() -> None:
    """T2, the sample tanker 60 km further north, with one queue point: R1 and R2 at the same
    spot of its A entry line hold from 183.333 s for its passes 1 and 2, two receivers just
    before 800.106 s at queue T2 A."""
    data = instance_dict([receiver(f"R{i}", position_m=[ELEVEN_KM_FROM_A[0],
                                                        ELEVEN_KM_FROM_A[1] + 60_000.0])
                          for i in (1, 2)])
    data["tankers"].append(dict(data["tankers"][0], id="T2", center_m=[0.0, 60_000.0]))
    data["queue"]["points_per_side"] = 1
    result = validate(instance_from_dict(data),
                      make_schedule([0, 1], [1, 1], [0, 0], [1, 2]), "free")
    assert [(v.kind, v.slot) for v in result.violations] == [("capacity", "T2 A")]
    assert result.violations[0].message.startswith("queue T2 A holds 2 receivers (R1, R2)")


def test_a_duplicate_is_named() -> None:
    """R1 given passes 1 and 2: a duplicate, and no objectives."""
    instance = _instance({})
    result = validate(instance, make_schedule([0, 0], [0, 0], [0, 0], [1, 2]), "free")
    assert [v.to_dict() for v in result.violations] == [{
        "kind": "duplicate", "receiver": "R1", "slot": None,
        "message": "receiver R1 has 2 slots"}]
    assert result.objectives is None


def test_slot_time_and_window_violations_named() -> None:
    """R1 and R2 both at A pass 0 (0 s), before their earliest arrival 100 s; R1's file
    states 5 s for it."""
    instance = _instance({}, {})
    result = validate(instance, make_schedule([0, 1], [0, 0], [0, 0], [0, 0], [5.0, 0.0]),
                      "free")
    window = ("receiver {} reaches T1 A pass 0 at the earliest at 100.000 s, after the tanker "
              "at 0.000 s")
    assert [v.to_dict() for v in result.violations] == [
        {"kind": "time", "receiver": "R1", "slot": "T1 A pass 0",
         "message": "time_s 5.0 is not the slot time 0.000 s"},
        {"kind": "slot", "receiver": "R1", "slot": "T1 A pass 0",
         "message": "slot T1 A pass 0 serves 2 receivers (R1, R2)"},
        {"kind": "window", "receiver": "R1", "slot": "T1 A pass 0",
         "message": window.format("R1")},
        {"kind": "window", "receiver": "R2", "slot": "T1 A pass 0",
         "message": window.format("R2")},
    ]


def test_a_pass_outside_the_horizon_and_a_derived_horizon() -> None:
    """Pass 16 of a 16-pass horizon is outside it; with no horizon in the instance any pass
    counts (R1 at pass 1: valid)."""
    instance = _instance({})
    result = validate(instance, make_schedule([0], [0], [0], [16]), "free")
    assert [v.to_dict() for v in result.violations if v.kind == "pass"] == [{
        "kind": "pass", "receiver": "R1", "slot": "T1 A pass 16",
        "message": "pass 16 is outside the horizon of 16 passes"}]
    open_ended = instance.replace(horizon_passes=None)
    assert validate(open_ended, make_schedule([0], [0], [0], [1]), "free").valid


def test_a_capacity_violation_is_dated_at_the_slot_time() -> None:
    """The tanker's phase 0.000512 s puts pass 1 at T + 0.000512 = 800.1065009 s, which
    prints as 800.107 s (2 microseconds earlier it would print 800.106): R1 and R2 at one
    queue point, passes 1 and 2, both hold there just before pass 1."""
    data = instance_dict([receiver(f"R{i}", position_m=ELEVEN_KM_FROM_A) for i in (1, 2)])
    data["queue"]["points_per_side"] = 1
    data["tankers"][0]["phase_s"] = 0.000512
    result = validate(instance_from_dict(data), make_schedule([0, 1], [0, 0], [0, 0], [1, 2]),
                      "free")
    assert [v.message for v in result.violations] == [
        "queue T1 A holds 2 receivers (R1, R2) just before 800.107 s; it has 1 points"]


def test_a_fuel_violation_names_the_receiver_and_its_slot() -> None:
    """Reserve 1,420 kg. At A pass 1 (800.106 s) R1 waits 800.106 - 183.333 = 616.773 s from
    ebar; 8 slowest circles (2 pi 800 / 60 = 83.776 s each) last it, and 8 fastest ones
    (365.6 s) are shorter, so it holds the wait: 1,500 - 27.5 - 0.12 * 616.773 =
    1,398.487 kg, below the reserve."""
    instance = _instance({"reserve_kg": 1420.0})
    result = validate(instance, make_schedule([0], [0], [0], [1]), "free")
    assert [v.to_dict() for v in result.violations] == [{
        "kind": "fuel", "receiver": "R1", "slot": "T1 A pass 1",
        "message": "receiver R1 has 1398.487 kg at T1 A pass 1, below its reserve "
                   "1420.000 kg"}]


def test_queue_points_at_arrival() -> None:
    """R1, R2, R3 reach A together at ebar = 183.333 s and hold for passes 1, 2, 3: each
    joins behind those served before it, points 1, 2, 3. R4 at A pass 0 (0 s) is early (a
    window violation) and does not hold: point 0. R5, released at 1,000 s, holds from
    1,183.333 s for pass 4: of the three served before it R1 has gone (800.106 s), so it
    joins at point 1 + 3 - 1 = 3."""
    instance = _instance({}, {}, {}, {}, {"release_s": 1000.0}, m=3)
    result = validate(instance, make_schedule([0, 1, 2, 3, 4], [0] * 5, [0] * 5,
                                              [1, 2, 3, 0, 4]), "free")
    assert result.queue_points.dtype == np.int64
    assert result.queue_points.tolist() == [1, 2, 3, 0, 3]
