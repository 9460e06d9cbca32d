"""The simulation's re-plans and separation, against what must hold whatever the plan:

- the slots a re-plan gives are flown one receiver per tanker pass, met on time, with fuel
  above each reserve; a re-plan whose schedule the validator rejects is not flown;
- a re-plan infeasible with queue capacity falls back to one without, and says so;
- two aircraft closer than the queue offset are caught as a separation conflict, by name.

The plan is HiGHS's mean-fuel optimum of wave 6 x 1 seed 0 (fixed order, capacity on).
Docking failures there: R3's re-plan solves as given; R4's is infeasible with capacity (the
failed receiver comes back to a queue the plan filled) and solves without it.
"""

from __future__ import annotations

import copy
import math

import pytest

from aar_opt.diagnose import earliest_slots_in_sequence
from aar_opt.generate import generate
from aar_opt.instance import Instance
from aar_opt.instance_format import instance_from_dict
from aar_opt.options import Objective, SolveOptions
from aar_opt.schedule import Schedule
from aar_opt.sim import FUEL_TOL_KG, SLOT_TOL_S, parse_failure, simulate
from aar_opt.sim.report import SimResult
from aar_opt.slots import build_problem
from aar_opt.solvers import registry
from aar_opt.solvers.base import Status, schedule_from_slots
from aar_opt.solvers.run import solve
from tests.helpers import TANKER, instance_dict, receiver


@pytest.fixture(scope="module")
def wave() -> tuple[Instance, Schedule]:
    inst = generate("wave", 6, 1, seed=0).instance
    problem = build_problem(inst)
    run = solve(problem, "highs", SolveOptions(objective=Objective.MEAN_FUEL))
    assert run.result.status is Status.OPTIMAL, run.result.message
    return inst, run.result.schedule(problem)


def _fly_failing(wave: tuple[Instance, Schedule], receiver_id: str,
                 solver: str = "highs") -> SimResult:
    inst, schedule = wave
    return simulate(inst, schedule, failures=[parse_failure(inst, schedule, receiver_id)],
                    solver=solver)


def _assert_flown_one_per_pass(result: SimResult) -> None:
    """Every receiver refuelled in its final slot, on time, above its reserve, and no two
    receivers in one tanker pass."""
    reserve = result.instance.receivers.reserve_kg
    finals = []
    for i, report in enumerate(result.receivers):
        assert report.refuelled and report.final is not None, (report.receiver, report.reason)
        assert abs(report.final_time_error_s) <= SLOT_TOL_S, report.receiver
        assert report.final_fuel_at_refuel_kg >= reserve[i] - FUEL_TOL_KG, report.receiver
        finals.append((report.final.tanker, report.final.side, report.final.passes))
    assert len(set(finals)) == len(finals), finals
    assert not result.warnings, result.warnings


def test_replanned_slots_are_flown_one_receiver_per_pass(
        wave: tuple[Instance, Schedule]) -> None:
    result = _fly_failing(wave, "R3")
    (record,) = result.replans
    assert record.cause == "docking failed"
    assert (record.outcome.status, record.outcome.message) == ("optimal", "")
    moved = [r.receiver for r in result.receivers if r.final != r.planned]
    assert "R3" in moved
    _assert_flown_one_per_pass(result)


def test_replan_infeasible_with_capacity_falls_back_to_none(
        wave: tuple[Instance, Schedule]) -> None:
    result = _fly_failing(wave, "R4")
    (record,) = result.replans
    assert record.outcome.status == "optimal"
    assert record.outcome.message == (
        "infeasible with order fixed, queue capacity on (no feasible schedule); "
        "solved with order fixed, queue capacity off")
    _assert_flown_one_per_pass(result)


def test_a_replan_the_validator_rejects_is_not_flown(
        wave: tuple[Instance, Schedule], monkeypatch: pytest.MonkeyPatch) -> None:
    """The re-planning solver gives two receivers one slot (``tests.harness_solvers``'
    Doubler): the re-plan is an error naming the validator's verdict, its receivers get no
    slot from it, and none of them refuels in a pass another took."""
    monkeypatch.setitem(registry.SOLVERS, "doubler", "tests.harness_solvers:Doubler")
    result = _fly_failing(wave, "R3", solver="doubler")
    (record,) = result.replans
    assert record.outcome.status == "error"
    assert record.outcome.message.startswith("validator rejects"), record.outcome.message
    assert record.outcome.slots and all(s is None for s in record.outcome.slots.values())
    failed = result.receivers[result.instance.receiver_index("R3")]
    assert not failed.refuelled and "validator rejects" in (failed.reason or "")
    taken = [(r.final.tanker, r.final.side, r.final.passes) for r in result.receivers
             if r.refuelled and r.final is not None]
    assert len(set(taken)) == len(taken), taken


def test_a_separation_conflict_is_caught() -> None:
    """Two tankers on one racetrack one second apart (150 m along it, 149.97 m across the
    turns: the chord 2 R sin(75 m / R) of the 2,294 m turn radius) are closer than the
    300 m queue offset: the whole-flight separation names them and is not ok."""
    second = copy.deepcopy(TANKER) | {"id": "T2", "phase_s": 1.0}
    inst = instance_from_dict(instance_dict(
        [receiver("R1", position_m=[-86400.0, -2294.4])], tankers=[TANKER, second]))
    problem = build_problem(inst)
    result = simulate(inst, schedule_from_slots(problem, earliest_slots_in_sequence(problem)))
    radius = 150.0**2 / 9.80665
    summary = result.to_dict()
    assert summary["min_separation_pair"] == ["T1", "T2"]
    assert summary["min_separation_m"] == pytest.approx(
        2 * radius * math.sin(75.0 / radius), abs=0.01)
    assert summary["separation_ok"] is False and not result.separation_ok
    assert result.all_met  # the receiver's own flight is as planned
