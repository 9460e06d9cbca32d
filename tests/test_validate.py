import json

import numpy as np
import pytest

from aar_opt.cli import main
from aar_opt.instance_format import instance_from_dict, save_instance
from aar_opt.schedule import load_schedule, make_schedule, schedule_from_dict, schedule_to_dict
from aar_opt.validate import queue_points, validate
from tests.helpers import ELEVEN_KM_FROM_A, instance_dict, receiver

BELOW_A = ELEVEN_KM_FROM_A  # d = 11 km along the route: e = 100 s, ebar = 183.333 s
T = 800.10599  # period (s), see test_geometry


def _pair(m=3, **second):
    """R1 (more fuel) and R2 (less fuel, so first in the sequence), both 11 km below A."""
    data = instance_dict([
        receiver("R1", position_m=BELOW_A, fuel_kg=1500.0),
        receiver("R2", position_m=BELOW_A, fuel_kg=1450.0, **second),
    ])
    data["queue"]["points_per_side"] = m
    return instance_from_dict(data)


def _kinds(validation):
    return sorted(v.kind for v in validation.violations)


def test_valid_schedule_and_objectives_by_hand():
    # R2 at A pass 1 (800.106 s), R1 at A pass 2 (1600.212 s).
    # fuel: R2 1450 - 27.5 - 0.12 * (800.106 - 183.333) = 1348.487 kg
    #       R1 1500 - 27.5 - 0.12 * (1600.212 - 183.333) = 1302.475 kg
    instance = _pair()
    v = validate(instance, make_schedule([1, 0], [0, 0], [0, 0], [1, 2]))
    assert v.valid, v.violations
    o = v.objectives
    assert o.total_time_s == pytest.approx(3 * T, abs=1e-3)
    assert o.makespan_s == pytest.approx(2 * T, abs=1e-3)
    assert o.weighted_time_s == pytest.approx(3 * T, abs=1e-3)
    assert o.min_fuel_kg == pytest.approx(1302.475, abs=1e-3)
    assert o.mean_fuel_kg == pytest.approx((1348.487 + 1302.475) / 2, abs=1e-3)
    # both hold in queue A; R1 arrives with R2 waiting ahead of it: points 1 and 2
    np.testing.assert_array_equal(v.queue_points, [1, 2])


def test_missing_and_duplicate():
    v = validate(_pair(), make_schedule([1, 1], [0, 0], [0, 0], [1, 2]))
    assert _kinds(v) == ["duplicate", "missing"]
    assert {x.receiver for x in v.violations} == {"R1", "R2"}
    assert v.objectives is None


def test_two_receivers_one_slot():
    v = validate(_pair(), make_schedule([1, 0], [0, 0], [0, 0], [1, 1]))
    assert _kinds(v) == ["slot"]
    assert "T1 A pass 1" in v.violations[0].message


def test_window_violation():
    # A pass 0 is at t = 0, before e = 100 s
    v = validate(_pair(), make_schedule([1, 0], [0, 0], [0, 0], [0, 1]), order="free")
    assert _kinds(v) == ["window"]
    assert v.violations[0].receiver == "R2"


def test_fuel_violation():
    # pass 12 (9,601 s): R1 would hold 9,418 s and burn 1,130 kg: below its 600 kg reserve
    instance = _pair().replace(horizon_passes=20)
    v = validate(instance, make_schedule([1, 0], [0, 0], [0, 0], [1, 12]))
    assert _kinds(v) == ["fuel"]
    assert v.violations[0].receiver == "R1"


def test_order_violation_fixed_but_not_free():
    schedule = make_schedule([0, 1], [0, 0], [0, 0], [1, 2])  # R1 before R2: wrong order
    assert _kinds(validate(_pair(), schedule, order="fixed")) == ["order"]
    assert validate(_pair(), schedule, order="free").valid


def test_order_between_classes():
    # classes: R1 class 0 must come before R2 class 1, whatever their fuel
    data = instance_dict([
        receiver("R1", position_m=BELOW_A, fuel_kg=1500.0, priority_class=0),
        receiver("R2", position_m=BELOW_A, fuel_kg=1450.0, priority_class=1),
    ])
    instance = instance_from_dict(data)
    good = make_schedule([0, 1], [0, 0], [0, 0], [1, 2])
    bad = make_schedule([1, 0], [0, 0], [0, 0], [1, 2])
    assert validate(instance, good, order="classes").valid
    assert _kinds(validate(instance, bad, order="classes")) == ["order"]


def test_capacity_violation_and_switch():
    # m = 1: just before 800.1 s both R2 (leaving) and R1 (waiting) hold at queue A
    schedule = make_schedule([1, 0], [0, 0], [0, 0], [1, 2])
    v = validate(_pair(m=1), schedule)
    assert _kinds(v) == ["capacity"]
    assert "R1" in v.violations[0].message and "R2" in v.violations[0].message
    assert validate(_pair(m=1), schedule, capacity=False).valid
    assert validate(_pair(m=2), schedule).valid


def test_stated_time_and_pass_outside_horizon():
    instance = _pair()
    wrong_time = make_schedule([1, 0], [0, 0], [0, 0], [1, 2], time_s=[800.0, 2 * T])
    assert _kinds(validate(instance, wrong_time)) == ["time"]
    outside = make_schedule([1, 0], [0, 0], [0, 0], [1, 16])
    v = validate(instance, outside)
    assert "pass" in _kinds(v)
    assert v.objectives is None


def test_every_violation_listed():
    # R1 twice (one in R2's slot), R2 once: duplicate, slot
    v = validate(_pair(), make_schedule([1, 0, 0], [0, 0, 0], [0, 0, 0], [1, 1, 2]))
    assert _kinds(v) == ["duplicate", "slot"]


def test_queue_points_by_hand():
    # three receivers at one queue: arrive 0, 10, 20; leave 100, 50, 200
    queue = np.array([0, 0, 0, 1])
    points = queue_points(queue, np.array([0.0, 10.0, 20.0, 5.0]),
                          np.array([100.0, 50.0, 200.0, 5.0]))
    # first: nobody ahead -> 1; second: first still there but served later -> 1;
    # third: first (leaves 100 > 20) and second (leaves 50 > 20) ahead -> 3; fourth never holds
    np.testing.assert_array_equal(points, [1, 1, 3, 0])


def test_json_round_trip_and_cli(tmp_path, capsys):
    instance = _pair()
    schedule = make_schedule([1, 0], [0, 0], [0, 0], [1, 2])
    v = validate(instance, schedule)
    data = schedule_to_dict(instance, schedule, v.time_s, v.queue_points, v.objectives.to_dict())
    assert data["assignments"][0] == {"receiver": "R2", "tanker": "T1", "side": "A", "pass": 1,
                                      "time_s": pytest.approx(T), "queue_point": 1}
    assert schedule_from_dict(data, instance) == make_schedule(
        [1, 0], [0, 0], [0, 0], [1, 2], time_s=v.time_s)
    ipath, spath = tmp_path / "i.json", tmp_path / "s.json"
    save_instance(instance, ipath)
    spath.write_text(json.dumps(data))
    assert load_schedule(spath, instance) == schedule_from_dict(data, instance)
    assert main(["validate", str(ipath), str(spath), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["valid"] is True and out["objectives"]["makespan_s"] == pytest.approx(2 * T)
    data["assignments"][1]["pass"] = 1
    spath.write_text(json.dumps(data))
    assert main(["validate", str(ipath), str(spath)]) == 1
    assert "[slot]" in capsys.readouterr().out


def test_schedule_loading_errors(tmp_path):
    instance = _pair()
    with pytest.raises(ValueError, match="receiver 'R9'"):
        schedule_from_dict({"format": "aar-opt/schedule@1", "assignments": [
            {"receiver": "R9", "tanker": "T1", "side": "A", "pass": 1}]}, instance)
    with pytest.raises(ValueError, match="side 'C'"):
        schedule_from_dict({"format": "aar-opt/schedule@1", "assignments": [
            {"receiver": "R1", "tanker": "T1", "side": "C", "pass": 1}]}, instance)
    with pytest.raises(TypeError, match="pass '1'"):
        schedule_from_dict({"format": "aar-opt/schedule@1", "assignments": [
            {"receiver": "R1", "tanker": "T1", "side": "A", "pass": "1"}]}, instance)
    with pytest.raises(ValueError, match="format"):
        schedule_from_dict({"assignments": []}, instance)


def test_queue_points_match_the_pairwise_definition():
    rng = np.random.default_rng(7)
    queue = rng.integers(0, 3, size=300)
    arrive = rng.integers(0, 50, size=300).astype(float)
    leave = arrive + rng.integers(0, 30, size=300)
    holds = leave > arrive
    expected = np.zeros(300, dtype=int)
    for i in np.flatnonzero(holds):
        ahead = holds & (queue == queue[i]) & (arrive <= arrive[i]) & (leave > arrive[i]) & (
            leave < leave[i])
        expected[i] = 1 + ahead.sum()
    np.testing.assert_array_equal(queue_points(queue, arrive, leave), expected)
