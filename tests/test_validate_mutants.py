"""Hand-worked verdicts of :mod:`aar_opt.validate` that the mutation run showed unchecked
(results/mutation/README.md names each mutant these tests kill).

Receivers sit at ``ELEVEN_KM_FROM_A`` of the sample tanker (period T = 800.106 s): e = 100 s,
ebar = 183.333 s at A, so any A pass p >= 1 (at pT) is flown holding from ebar on.
"""

from __future__ import annotations

from typing import Any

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
