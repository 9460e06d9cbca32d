"""Simulation: state table, controller, kinematics, paper scenario, docking failure, CLI."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from aar_opt.cli import main
from aar_opt.diagnose import earliest_slots_in_sequence
from aar_opt.generate import generate
from aar_opt.geometry import racetracks
from aar_opt.instance import instance_from_dict, save_instance
from aar_opt.options import SolveOptions
from aar_opt.schedule import make_schedule, schedule_to_dict
from aar_opt.sim import FUEL_TOL_KG, SLOT_TOL_S, parse_failure, simulate
from aar_opt.sim.controller import split_hold
from aar_opt.sim.engine import Engine, Slot
from aar_opt.sim.kinematics import tanker_pose, turn_then_straight
from aar_opt.sim.machine import TRANSITIONS, Event, State, next_state
from aar_opt.slots import build_problem
from aar_opt.solvers.base import schedule_from_slots
from aar_opt.solvers.run import solve
from aar_opt.travel import dubins_free_heading_m
from aar_opt.validate import validate
from tests.helpers import instance_dict, receiver

TWO_PI = 2 * math.pi


@pytest.fixture(scope="module")
def paper():
    """The paper scenario and its mean-fuel optimal plan (HiGHS)."""
    inst = generate("paper", 11, 1, seed=0).instance
    problem = build_problem(inst)
    run = solve(problem, "highs", SolveOptions(objective="mean_fuel"))
    assert run.result.status == "optimal", run.result.message
    schedule = run.result.schedule(problem)
    return inst, schedule, run.validation, simulate(inst, schedule)


def _one_receiver(**changes):
    return instance_from_dict(instance_dict([receiver("R1", **changes)]))


# 60 km west of the sample tanker's A = (-26400, -2294.4): e = 545 s, ebar = 1000 s around
# A's pass 1 at 800 s, and B is 113 km away (e = 1025 s): straight to A without holding
WEST_OF_A = [-86400.0, -2294.4]


# ------------------------------------------------------------------ state table


def test_every_table_action_exists_and_unknown_pairs_raise():
    for (state, event), (target, action) in TRANSITIONS.items():
        assert isinstance(state, State) and isinstance(event, Event)
        assert isinstance(target, State)
        assert callable(getattr(Engine, "_" + action)), action
    assert next_state(State.WAITING, Event.DEPART) == (State.RENDEZVOUS, "fly_lane")
    with pytest.raises(ValueError, match="no transition from state return on event depart"):
        next_state(State.RETURN, Event.DEPART)


# ------------------------------------------------------------------ controller and kinematics


@pytest.mark.parametrize("remaining", [30.0, 100.0, 140.0, 400.0, 1234.5])
def test_split_hold_fills_the_time_within_the_bounds(remaining):
    v_min, v_max, radius, legs = 60.0, 110.0, 800.0, 3000.0
    split = split_hold(remaining, legs, v_min, v_max, radius, 0)
    p_min, p_max = TWO_PI * radius / v_max, TWO_PI * radius / v_min
    if remaining < legs / v_max:
        assert not split.on_time and split.circles == 0
        return
    assert split.on_time
    assert split.circles * split.period_s + split.legs_s == pytest.approx(remaining)
    assert legs / v_max - 1e-9 <= split.legs_s <= legs / v_min + 1e-9
    if split.circles:
        assert p_min - 1e-9 <= split.period_s <= p_max + 1e-9
        # fewest circles: one fewer would not fit even with the slowest legs
        assert (split.circles - 1) * p_max + legs / v_min < remaining


def test_split_hold_reports_when_no_circle_fits():
    # 20 s left cannot hold a whole 45.7 s circle before a 1900 m leg
    split = split_hold(20.0, 1900.0, 60.0, 110.0, 800.0, 1)
    assert not split.on_time


def test_tanker_passes_a_and_b_at_the_slot_times():
    inst = instance_from_dict(instance_dict(tankers=[{
        "id": "T1", "speed_m_s": 150.0, "thrust_factor": 1.5, "refuel_time_s": 200.0,
        "operation_time_s": 120.0, "margin": 1.1, "center_m": [1000.0, -2000.0],
        "heading_rad": 0.7, "phase_s": 35.0}]))
    tracks = racetracks(inst)
    period = tracks.period_s[0]
    times = np.array([35.0, 35.0 + period / 2, 35.0 + 3 * period, 35.0 + tracks.leg_time_s[0]])
    position, heading = tanker_pose(tracks, 0, times)
    np.testing.assert_allclose(position[0], tracks.points_m[0, 0], atol=1e-6)  # A
    np.testing.assert_allclose(position[1], tracks.points_m[0, 1], atol=1e-6)  # B
    np.testing.assert_allclose(position[2], tracks.points_m[0, 0], atol=1e-6)  # A again
    np.testing.assert_allclose(position[3], tracks.points_m[0, 2], atol=1e-6)  # C
    assert heading[0] == pytest.approx(0.7)  # along the leg A→C


def test_turn_then_straight_matches_the_dubins_length():
    start, heading, radius = (0.0, 0.0), 0.3, 900.0
    for target in [(-5000.0, 2000.0), (4000.0, -6000.0), (100.0, 3000.0)]:
        turn, straight, _ = turn_then_straight(start, heading, radius, target)
        expected = dubins_free_heading_m(np.array([start]), np.array([heading]),
                                         np.array([radius]), np.array([target]))[0, 0]
        assert abs(turn) * radius + straight == pytest.approx(expected, rel=1e-9)


# ------------------------------------------------------------------ single receivers


def test_single_receiver_flying_straight_to_a_meets_the_tanker_on_time():
    inst = _one_receiver(position_m=WEST_OF_A)
    problem = build_problem(inst)
    schedule = schedule_from_slots(problem, earliest_slots_in_sequence(problem))
    check = validate(inst, schedule)
    assert schedule.side[0] == 0 and check.queue_points[0] == 0  # A, without holding
    result = simulate(inst, schedule)
    report = result.receivers[0]
    assert report.met_slot and abs(report.time_error_s) < 1e-6
    assert report.fuel_at_refuel_kg == pytest.approx(check.fuel_kg[0], abs=1e-6)
    meet = next(e for e in result.log if e.event == "reach_rendezvous")
    assert meet.time_s == pytest.approx(check.time_s[0], abs=1e-6)
    tracks = racetracks(inst)
    np.testing.assert_allclose(meet.position_m, tracks.points_m[0, 0], atol=1e-6)
    tanker, _ = tanker_pose(tracks, 0, np.array([meet.time_s]))
    np.testing.assert_allclose(tanker[0], meet.position_m, atol=1e-6)
    assert report.phase_s["waiting"] == 0.0 and report.circles == 0
    assert report.phase_s["refueling"] == pytest.approx(tracks.leg_time_s[0])


def test_dubins_receiver_flies_the_planned_length():
    inst = instance_from_dict(instance_dict(
        [receiver("R1", position_m=WEST_OF_A, heading_rad=2.5)], travel="dubins"))
    problem = build_problem(inst)
    schedule = schedule_from_slots(problem, earliest_slots_in_sequence(problem))
    check = validate(inst, schedule)
    assert check.queue_points[0] == 0
    report = simulate(inst, schedule).receivers[0]
    assert report.met_slot
    # same length as the plan's Dubins path: same cruise fuel
    assert report.fuel_at_refuel_kg == pytest.approx(check.fuel_kg[0], abs=1e-6)


def test_holding_receiver_flies_whole_circles():
    inst = _one_receiver(position_m=[-30000.0, -20000.0])
    problem = build_problem(inst)
    first = earliest_slots_in_sequence(problem)[0]
    s = problem.slots
    # three passes later at the same point: it must hold
    late = int(s.index(s.tanker[[first]], s.side[[first]], s.passes[[first]] + 3)[0])
    schedule = schedule_from_slots(problem, np.array([late]))
    check = validate(inst, schedule)
    assert check.queue_points[0] == 1
    result = simulate(inst, schedule)
    report = result.receivers[0]
    assert report.met_slot and abs(report.time_error_s) < SLOT_TOL_S
    arrive = next(e for e in result.log if e.event == "reach_point")
    leave = next(e for e in result.log if e.event == "depart")
    turned = arrive.heading_rad - leave.heading_rad  # clockwise circles
    circles = turned / TWO_PI
    assert circles >= 1 and circles == pytest.approx(round(circles), abs=1e-9)
    assert round(circles) == report.circles
    assert report.phase_s["waiting"] > 0
    assert abs(report.fuel_error_kg) <= FUEL_TOL_KG


# ------------------------------------------------------------------ paper scenario


def test_paper_plan_every_receiver_meets_its_slot_with_the_planned_fuel(paper):
    inst, schedule, validation, result = paper
    assert result.all_met
    for a, report in enumerate(result.receivers):
        assert report.receiver == inst.receivers.ids[schedule.receiver[a]]
        assert abs(report.time_error_s) <= SLOT_TOL_S
        assert report.planned_fuel_kg == pytest.approx(validation.fuel_kg[a])
        assert abs(report.fuel_error_kg) <= FUEL_TOL_KG, report.receiver
        if validation.queue_points[a] == 0:  # no holding: exactly the planned path
            assert report.fuel_error_kg == pytest.approx(0.0, abs=1e-6)
    assert any(r.circles > 0 for r in result.receivers)


def test_paper_plan_fuel_is_cruise_distance_and_loiter_time(paper):
    inst, schedule, _, result = paper
    r = inst.receivers
    problem = build_problem(inst)
    for a, report in enumerate(result.receivers):
        i = int(schedule.receiver[a])
        burnt = report.cruise_m / r.range_m_per_kg[i] + r.loiter_burn_kg_s[i] * report.loiter_s
        assert report.fuel_at_refuel_kg == pytest.approx(r.fuel_kg[i] - burnt, abs=1e-6)
        # never shorter than the planned straight path; the excess is the queue detour
        direct = problem.distance_m[i, 2 * schedule.tanker[a] + schedule.side[a]]
        assert report.cruise_m >= direct - 1e-6
        assert (report.loiter_s > 0) == (report.circles > 0)


def test_paper_plan_waits_in_whole_circles_between_moves(paper):
    result = paper[3]
    for i in range(result.instance.n_receivers):
        events = [e for e in result.log if e.receiver == i]
        for arrive, after in zip(events, events[1:], strict=False):
            if arrive.event == "reach_point":
                leave = next(e for e in events if e.time_s >= arrive.time_s
                             and e.event in ("move_up", "depart"))
                circles = (arrive.heading_rad - leave.heading_rad) / TWO_PI
                assert circles >= 1 - 1e-9
                assert circles == pytest.approx(round(circles), abs=1e-6)
                assert after.event == "circle_done"


def test_paper_plan_keeps_separation_in_the_refuelling_area(paper):
    inst, _, _, result = paper
    assert result.separation.distance_m >= inst.queue_offset_m - 1e-6
    assert result.separation_ok and result.separation.pair is not None
    assert not result.warnings


def test_forced_docking_failure_replans_every_receiver(paper):
    inst, schedule, validation, _ = paper
    failure = parse_failure(inst, schedule, "R03")
    result = simulate(inst, schedule, failures=[failure])
    assert len(result.replans) == 1
    record = result.replans[0]
    assert record.cause == "docking failed" and record.outcome.status == "optimal"
    failed = result.receivers[inst.receiver_index("R03")]
    assert failed.attempts == 2 and failed.final != failed.planned
    for report in result.receivers:
        assert report.refuelled or report.reason
        if report.refuelled:
            assert report.met_slot
    summary = result.to_dict()["replans"][0]
    assert summary["receiver"] == "R03" and summary["extra_time_s"] > 0
    # the cost: every later refuel start moves by the reported extra time in total
    ix = result.indexes()
    assert ix["flown_total_time_s"] - ix["planned_total_time_s"] == pytest.approx(
        summary["extra_time_s"])
    assert ix["refuelled"] == inst.n_receivers


def test_failure_of_the_first_receiver_relaxes_full_queues(paper):
    inst, schedule, _, _ = paper
    failures = [parse_failure(inst, schedule, "R01"), parse_failure(inst, schedule, "R05")]
    result = simulate(inst, schedule, failures=failures)
    (record,) = result.replans
    # R01 comes back to queues already holding their four receivers each
    assert record.outcome.status == "optimal"
    assert record.outcome.message.startswith("infeasible with order fixed, queue capacity on")
    assert record.outcome.message.endswith("solved with order fixed, queue capacity off")
    assert all(r.refuelled and r.met_slot for r in result.receivers)
    assert result.separation_ok
    # R05 was moved to another slot by the re-plan: its planned failure never happens
    assert any("R05" in w and "did not happen" in w for w in result.warnings)


def test_docking_failure_without_a_solver_reports_the_reason(paper):
    inst, schedule, _, _ = paper
    failure = parse_failure(inst, schedule, "R03")
    result = simulate(inst, schedule, failures=[failure], solver="no-such-solver")
    failed = result.receivers[inst.receiver_index("R03")]
    assert not failed.refuelled and "unknown solver 'no-such-solver'" in failed.reason
    for report in result.receivers:
        assert report.refuelled or "unknown solver" in report.reason


def test_parse_failure_rejects_a_bad_slot(paper):
    inst, schedule, _, _ = paper
    with pytest.raises(ValueError, match="TANKER-SIDE-PASS"):
        parse_failure(inst, schedule, "R03:T1-C-2")
    assert parse_failure(inst, schedule, "R03:T1-B-4")[1:] == (0, 1, 4)


# ------------------------------------------------------------------ command line


def test_simulate_cli_json_and_outputs(tmp_path, capsys):
    inst = _one_receiver(position_m=WEST_OF_A)
    problem = build_problem(inst)
    schedule = schedule_from_slots(problem, earliest_slots_in_sequence(problem))
    check = validate(inst, schedule)
    save_instance(inst, tmp_path / "i.json")
    (tmp_path / "s.json").write_text(json.dumps(
        schedule_to_dict(inst, schedule, check.time_s, check.queue_points)))
    status = main(["simulate", str(tmp_path / "i.json"), str(tmp_path / "s.json"), "--json",
                   "--step", "1", "--trajectories", str(tmp_path / "t.csv"),
                   "--plot", str(tmp_path / "f.png")])
    assert status == 0
    report = json.loads(capsys.readouterr().out)
    entry = report["receivers"][0]
    assert entry["receiver"] == "R1" and entry["met_slot"] is True
    assert {"time_error_s", "fuel_at_refuel_kg", "planned_fuel_kg"} <= set(entry)
    assert {"min_separation_m", "min_separation_pair", "min_separation_time_s"} <= set(report)
    header = (tmp_path / "t.csv").read_text().splitlines()[0]
    assert header.startswith("time_s,aircraft,kind,state,x_m,y_m")
    assert (tmp_path / "f.png").stat().st_size > 10_000


def test_simulate_cli_rejects_an_unknown_receiver(tmp_path, capsys):
    inst = _one_receiver()
    save_instance(inst, tmp_path / "i.json")
    schedule = make_schedule([0], [0], [0], [3])
    check = validate(inst, schedule)
    (tmp_path / "s.json").write_text(json.dumps(
        schedule_to_dict(inst, schedule, check.time_s, check.queue_points)))
    status = main(["simulate", str(tmp_path / "i.json"), str(tmp_path / "s.json"),
                   "--fail-docking", "R9"])
    assert status == 2
    assert "R9" in capsys.readouterr().err


@pytest.mark.parametrize(("margin_kg", "reason"), [
    (10.0, "below its reserve"),  # the failed attempt alone burns 45 kg
    (60.0, "receiver R1: "),  # above reserve, but no later pass is reachable on that fuel
])
def test_docking_failure_that_leaves_no_slot_is_reported(margin_kg, reason):
    loose = _one_receiver(position_m=WEST_OF_A, reserve_kg=100.0)
    problem = build_problem(loose)
    slot = earliest_slots_in_sequence(problem)
    phi = validate(loose, schedule_from_slots(problem, slot)).fuel_kg[0]
    inst = _one_receiver(position_m=WEST_OF_A, reserve_kg=float(phi - margin_kg))
    schedule = schedule_from_slots(build_problem(inst), slot)
    result = simulate(inst, schedule, failures=[parse_failure(inst, schedule, "R1")])
    report = result.receivers[0]
    assert not report.refuelled and not report.met_slot
    assert reason in report.reason
    assert report.phase_s["return"] > 0  # it flies home
    assert result.to_dict()["replans"][0]["not_refuellable"][0]["receiver"] == "R1"


def _waiting_at(point, remaining_s, taken=()):
    """An engine with receiver R1 just done with a circle at queue A ``point``."""
    inst = instance_from_dict(instance_dict([receiver("R1"), receiver("R2")]))
    tracks = racetracks(inst)
    slot = Slot(0, 0, 5, 5000.0, 1000.0)
    engine = Engine(inst, tracks, [slot, None], set(), None)
    a = engine.aircraft[0]
    a.state = State.WAITING
    engine.claims[0] = {point: 0, **{p: 1 for p in taken}}
    a.queue, a.point = 0, point
    engine.heap.clear()
    engine._decide(a, slot.time_s - remaining_s)
    event = engine.heap[0][-1]
    return engine, a, event


def test_controller_moves_up_two_points_when_both_are_free():
    _, a, event = _waiting_at(3, 1000.0)
    assert event is Event.MOVE_UP and a.move_to == 1


def test_controller_moves_up_one_point_when_the_front_is_taken():
    _, a, event = _waiting_at(3, 1000.0, taken=[1])
    assert event is Event.MOVE_UP and a.move_to == 2


def test_controller_holds_when_no_point_ahead_is_free():
    engine, a, event = _waiting_at(3, 1000.0, taken=[1, 2])
    assert event is Event.HOLD
    layout = engine.layouts[0]
    # the circles it will still fly, then the lane at the slowest speed, fill the time
    legs = layout.lane_length_m(3) / 60.0
    circles = (1000.0 - legs) / a.next_period_s
    assert circles == pytest.approx(round(circles))


def test_controller_stays_and_departs_when_a_move_leaves_no_whole_circle():
    # Fig. 7: the points ahead are free, but moving up would leave no time for a full circle
    # there before the tanker arrives, so the receiver leaves from where it is. The lane from
    # A3 is 8700 m (79-145 s at 110-60 m/s); a move up adds a 45.7 s circle at least: 124.8 s
    engine, a, event = _waiting_at(3, 110.0)
    layout = engine.layouts[0]
    assert layout.lane_length_m(3) == pytest.approx(8700.0)
    assert event is Event.DEPART
    assert a.leg_speed_m_s == pytest.approx(8700.0 / 110.0)
    assert 60.0 <= a.leg_speed_m_s <= 110.0


def test_replan_on_tight_fuel_relaxes_the_order_and_keeps_the_others():
    inst = generate("tight", 30, 2, seed=0).instance
    problem = build_problem(inst)
    run = solve(problem, "greedy", SolveOptions())
    schedule = run.result.schedule(problem)
    failed = inst.receivers.ids[int(problem.sequence[15])]
    result = simulate(inst, schedule, failures=[parse_failure(inst, schedule, failed)])
    (record,) = result.replans
    assert record.outcome.status == "optimal"
    # the returning receiver breaks the fixed order: only the free order serves everyone
    assert "infeasible with order fixed, queue capacity off" in record.outcome.message
    assert record.outcome.message.endswith("solved with order free, queue capacity off")
    lost = [r for r in result.receivers if not r.refuelled]
    assert [r.receiver for r in lost] == [failed]
    assert "below its reserve" in lost[0].reason  # the failed attempt burnt its margin
    assert all(r.met_slot for r in result.receivers if r.refuelled)


def test_too_fine_a_step_for_the_fleet_is_refused(paper):
    inst, schedule, _, _ = paper
    with pytest.raises(ValueError, match=r"use step_s >= 0\.00[0-9]"):
        simulate(inst, schedule, step_s=0.001)
    with pytest.raises(ValueError, match="step_s 0.0 must be > 0"):
        simulate(inst, schedule, step_s=0.0)


@pytest.mark.parametrize(("family", "n", "k"), [("wave", 40, 2), ("tight", 30, 2),
                                                ("stream", 60, 2), ("paper", 20, 2)])
def test_generated_plans_are_flown_on_time_with_separation(family, n, k):
    inst = generate(family, n, k, seed=0).instance
    problem = build_problem(inst)
    run = solve(problem, "greedy", SolveOptions())
    assert run.validation is not None and run.validation.valid
    result = simulate(inst, run.result.schedule(problem), step_s=1.0)
    assert result.all_met
    assert result.separation_ok, result.separation
    assert not result.warnings
    r = inst.receivers
    for i, report in enumerate(result.receivers):
        burnt = report.cruise_m / r.range_m_per_kg[i] + r.loiter_burn_kg_s[i] * report.loiter_s
        assert report.fuel_at_refuel_kg == pytest.approx(r.fuel_kg[i] - burnt, abs=1e-6)
