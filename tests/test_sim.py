"""Simulation: state table, routes, plan-vs-flight agreement, separation, re-plans, CLI."""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest

from aar_opt.cli import main
from aar_opt.diagnose import earliest_slots_in_sequence
from aar_opt.generate import generate
from aar_opt.geometry import racetracks
from aar_opt.instance_format import instance_from_dict, save_instance
from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.schedule import make_schedule, schedule_to_dict
from aar_opt.sim import FUEL_TOL_KG, SLOT_TOL_S, parse_failure, simulate
from aar_opt.sim.engine import Engine
from aar_opt.sim.kinematics import ARC, DOCKED, LINE, path_segments, tanker_pose
from aar_opt.sim.machine import TRANSITIONS, Event, State, next_state
from aar_opt.slots import build_problem
from aar_opt.solvers.base import Status, schedule_from_slots
from aar_opt.solvers.run import solve
from aar_opt.travel import approach_path, route_lengths_m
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


# 60 km west of the sample tanker's A = (-26400, -2294.4): reaches A's pass 1 at 800 s
WEST_OF_A = [-86400.0, -2294.4]


def test_every_table_action_exists_and_unknown_pairs_raise():
    for (state, event), (target, action) in TRANSITIONS.items():
        assert isinstance(state, State) and isinstance(event, Event)
        assert isinstance(target, State)
        assert callable(getattr(Engine, "_" + action)), action
    assert next_state(State.WAITING, Event.DEPART) == (State.RENDEZVOUS, "fly_in")
    with pytest.raises(ValueError, match="no transition from state return on event depart"):
        next_state(State.RETURN, Event.DEPART)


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

# ------------------------------------------------------------------ routes


@pytest.mark.parametrize("travel", ["euclidean", "dubins"])
def test_approach_paths_end_on_the_gate_pose_with_the_priced_length(travel):
    inst = generate("wave", 12, 2, seed=0).instance.replace(travel=travel)
    tracks = racetracks(inst)
    routes = route_lengths_m(inst, tracks)
    r = inst.receivers
    for i in range(inst.n_receivers):
        for q in range(2 * inst.n_tankers):
            start = (float(r.position_m[i, 0]), float(r.position_m[i, 1]))
            path = approach_path(tracks, q, start, float(r.heading_rad[i]),
                                 float(r.turn_radius_m[i]), travel)
            segments = path_segments(path, 0.0, 100.0, State.CRUISE, 0.0, 1.0)
            (x, y), heading, fuel = segments[-1].at(segments[-1].t1_s, None)
            gate = tracks.gate_m.reshape(-1, 2)[q]
            assert math.hypot(x - gate[0], y - gate[1]) < 1e-6
            assert math.remainder(heading - tracks.gate_heading_rad.reshape(-1)[q],
                                  TWO_PI) == pytest.approx(0.0, abs=1e-9)
            # fuel at 1 kg per metre: the flown distance is the priced approach
            assert -fuel + tracks.procedure_m == pytest.approx(routes[i, q], abs=1e-6)
            if travel == "dubins":
                assert segments[0].heading_rad == pytest.approx(float(r.heading_rad[i]))


def _turns_and_corners(result):
    """Every arc radius (with the receiver's turn radius) and every heading jump (rad) between
    consecutive moving segments."""
    radii, jumps = [], []
    for i, segments in enumerate(result.segments):
        rho = float(result.instance.receivers.turn_radius_m[i])
        moving = [s for s in segments if s.kind in (LINE, ARC)]
        for s in moving:
            if s.kind == ARC:
                radii.append((math.dist(s.start_m, s.center_m), rho))
        for a, b in zip(moving, moving[1:], strict=False):
            if abs(a.t1_s - b.t0_s) < 1e-9:
                end = a.at(a.t1_s, None)
                jumps.append(abs(math.remainder(end[1] - b.heading_rad, TWO_PI)))
                assert math.dist(end[0], b.start_m) < 1e-6
    return radii, jumps


# ------------------------------------------------------------------ the plan is what is flown


FAMILIES = [("wave", 9, 2), ("tight", 8, 2), ("stream", 10, 2)]


@pytest.mark.parametrize("travel", ["euclidean", "dubins"])
@pytest.mark.parametrize(("family", "n", "k"), FAMILIES)
@pytest.mark.parametrize("objective", list(Objective))
def test_every_optimum_is_flown_as_planned(family, n, k, travel, objective):
    inst = generate(family, n, k, seed=1).instance.replace(travel=travel)
    problem = build_problem(inst)
    options = SolveOptions(objective=objective, order=Order.FIXED)
    run = solve(problem, "bnb", options)
    if not run.result.status.has_schedule:
        # nothing to fly only where the instance has no schedule, as a second exact solver
        # proves (dubins routes are longer than the euclidean ones the reserves were set by)
        second = solve(problem, "highs", options).result
        assert run.result.status is Status.INFEASIBLE and second.status is Status.INFEASIBLE, (
            f"{inst.name} {travel} {objective}: bnb says {run.result.status} "
            f"({run.result.message}), highs {second.status} ({second.message})")
        return
    schedule = run.result.schedule(problem)
    result = simulate(inst, schedule)
    assert not result.replans and result.all_met
    for report in result.receivers:
        assert report.met_slot and report.replan_cause is None
        assert abs(report.time_error_s) <= SLOT_TOL_S
        assert abs(report.fuel_error_kg) <= 1.0
    assert result.separation.distance_m >= inst.queue_offset_m - 1e-6
    radii, jumps = _turns_and_corners(result)
    assert all(radius >= rho - 1e-6 for radius, rho in radii)
    assert max(jumps, default=0.0) < 1e-6  # no point turns


def test_paper_plan_every_receiver_meets_its_slot_with_the_planned_fuel(paper):
    inst, _, validation, result = paper
    assert result.all_met and not result.plan_violations and not result.warnings
    for i, report in enumerate(result.receivers):
        assert report.met_slot
        assert report.fuel_at_refuel_kg == pytest.approx(report.planned_fuel_kg, abs=1e-6)
        # cruise distance is the priced route, loiter time the priced hold
        r = inst.receivers
        burnt = report.cruise_m / r.range_m_per_kg[i] + report.loiter_s * r.loiter_burn_kg_s[i]
        assert report.fuel_at_refuel_kg == pytest.approx(r.fuel_kg[i] - burnt, abs=1e-6)
    assert FUEL_TOL_KG == 1.0


def test_paper_plan_waits_in_whole_circles_at_the_refuelling_level(paper):
    _, _, _, result = paper
    assert sum(r.circles for r in result.receivers) > 0
    for segments in result.segments:
        for s in segments:
            if s.kind == ARC and s.state == State.WAITING:
                assert abs(s.rate_rad_s * (s.t1_s - s.t0_s)) == pytest.approx(TWO_PI)
                assert s.low
            if s.kind == DOCKED:
                assert s.low


def test_whole_flight_separation_and_levels(paper):
    inst, _, _, result = paper
    summary = result.to_dict()
    assert summary["separation_scope"].startswith("whole flight")
    assert summary["min_separation_m"] >= inst.queue_offset_m - 1e-6
    assert summary["refuelling_level_min_separation_m"] >= summary["min_separation_m"] - 1e-9
    levels = summary["levels"]
    assert levels["spacing_m"] >= inst.queue_offset_m
    for pair in levels["resolved_pairs"]:
        assert pair["levels"][0] != pair["levels"][1]


# ------------------------------------------------------------------ broken agreement


def test_a_receiver_released_too_late_misses_its_slot_and_is_replanned():
    # planned for A pass 1 (800 s) as if released at 0, but released at 400 s: the route
    # takes at least 545 s, so it arrives near 945 s and misses the slot
    early = _one_receiver(position_m=WEST_OF_A)
    problem = build_problem(early)
    schedule = schedule_from_slots(problem, earliest_slots_in_sequence(problem))
    late = _one_receiver(position_m=WEST_OF_A, release_s=400.0)
    result = simulate(late, schedule)
    report = result.receivers[0]
    assert not report.met_slot and not result.all_met
    assert report.time_error_s > SLOT_TOL_S
    assert report.replan_cause.startswith("missed the slot by +")
    assert report.planned.passes == 1 and report.final is not None and report.final.passes >= 2
    assert report.refuelled and abs(report.final_time_error_s) <= SLOT_TOL_S
    entry = result.to_dict()["receivers"][0]
    assert entry["met_slot"] is False and entry["final_slot"]["pass"] >= 2
    assert result.plan_violations  # the validator says so too


def test_forced_docking_failure_is_reported_against_the_plan(paper):
    inst, schedule, _, _ = paper
    failure = parse_failure(inst, schedule, "R03")
    result = simulate(inst, schedule, failures=[failure])
    assert len(result.replans) == 1 and not result.all_met
    record = result.replans[0]
    assert record.cause == "docking failed" and record.outcome.status == "optimal"
    failed = result.receivers[inst.receiver_index("R03")]
    assert not failed.met_slot and failed.replan_cause == "docking failed"
    assert failed.attempts == 2 and failed.final != failed.planned and failed.refuelled
    for report in result.receivers:
        moved = report.final != report.planned
        assert report.met_slot != (moved or report.receiver == "R03")
        if moved:
            assert report.replan_cause and "re-planned" in report.replan_cause or (
                report.receiver == "R03")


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


def test_dense_trajectories_of_too_fine_a_step_are_refused(paper):
    _, _, _, result = paper
    # 7,126 s at 0.1 ms for 12 aircraft: 855 million samples
    fine = dataclasses.replace(result, step_s=1e-4, times_s=np.arange(0.0, 7126.0, 1e-4))
    with pytest.raises(ValueError, match="use step_s >="):
        fine.samples()

