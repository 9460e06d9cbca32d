"""Fly a schedule: the plan per receiver, the engine, the trajectories and the report.

Each receiver's slot time tau, point and planned fuel phi come from the validator
(:func:`aar_opt.validate.validate`). The engine (:mod:`aar_opt.sim.engine`) flies them with
exact event times; motion is then sampled every ``step_s`` seconds (default
:data:`DEFAULT_STEP_S`) for the trajectories and the separation check.

**Agreement with the plan.** A receiver meets its slot when it reaches the rendezvous point
within :data:`SLOT_TOL_S` of tau. Its fuel on meeting the tanker is its release fuel minus
``cruise_m / k`` and ``w * loiter_s`` (both reported); it is compared with phi against
:data:`FUEL_TOL_KG` (``fuel_within_tolerance``), which every receiver of the paper scenario
meets. A receiver that meets the tanker without holding flies exactly the
planned path and agrees to rounding. One that holds flies via the queue gate, its point and
the departure lane, a detour of D metres over the straight path phi prices: flown at
``v_min`` in place of loitering it changes the fuel by ``D * (w/v_min - 1/k)`` kg (a few kg
either way); a short hold cannot absorb the detour's time, the legs are flown faster and the
detour costs up to ``D/k`` (the largest differences, tens of kg on short holds in
``wave``). Each receiver's ``fuel_error_kg`` is reported.
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from aar_opt.geometry import SIDES, Racetracks, racetracks
from aar_opt.instance import Instance
from aar_opt.options import SolveOptions
from aar_opt.schedule import Schedule
from aar_opt.sim.controller import QueueLayout
from aar_opt.sim.engine import SLOT_TOL_S, Aircraft, Engine, ReplanRecord, Slot
from aar_opt.sim.kinematics import ARC, Samples, sample_receivers
from aar_opt.sim.machine import State
from aar_opt.sim.replan import make_replanner
from aar_opt.sim.separation import Separation, min_separation
from aar_opt.validate import validate

DEFAULT_STEP_S = 0.5
FUEL_TOL_KG = 20.0
#: samples (aircraft × steps) held in memory at most, about 60 bytes each
MAX_SAMPLES = 40_000_000

FloatArray = NDArray[np.float64]

__all__ = ["DEFAULT_STEP_S", "FUEL_TOL_KG", "SLOT_TOL_S", "ReceiverReport", "SimResult",
           "parse_failure", "simulate"]


@dataclass(frozen=True, slots=True)
class ReceiverReport:
    """What one receiver did against its plan.

    ``planned`` is the slot of the schedule, ``final`` the slot it last aimed at (a re-plan
    may change it; ``None`` when it has none). ``time_error_s`` is the arrival at the
    rendezvous point minus the final slot time; ``fuel_at_refuel_kg`` the fuel on arrival,
    ``planned_fuel_kg`` phi of the schedule and ``final_fuel_kg`` phi of the final slot.
    ``phase_s`` maps each state to the seconds spent in it; ``circles`` counts whole loiter
    circles; ``entry_point`` is the queue point it first took (0: met the tanker without
    holding) and ``planned_point`` the validator's. ``cruise_m`` is the distance flown
    before meeting the tanker outside loiter circles (burnt at 1/k per metre) and
    ``loiter_s`` the time on loiter circles (burnt at w per second): the fuel on meeting the
    tanker is the release fuel minus both.
    """

    receiver: str
    planned: Slot | None
    final: Slot | None
    met_slot: bool
    time_error_s: float
    fuel_at_refuel_kg: float
    planned_fuel_kg: float
    final_fuel_kg: float
    refuelled: bool
    reason: str | None
    phase_s: dict[str, float]
    circles: int
    entry_point: int
    planned_point: int
    attempts: int
    cruise_m: float
    loiter_s: float

    @property
    def fuel_error_kg(self) -> float:
        """Simulated minus planned fuel at refuel start (kg), against the final slot."""
        return self.fuel_at_refuel_kg - self.final_fuel_kg

    def to_dict(self, instance: Instance) -> dict[str, Any]:
        """JSON-ready dict (SPEC §8 fields first)."""
        return {
            "receiver": self.receiver, "met_slot": self.met_slot,
            "time_error_s": _num(self.time_error_s),
            "fuel_at_refuel_kg": _num(self.fuel_at_refuel_kg),
            "planned_fuel_kg": _num(self.planned_fuel_kg),
            "fuel_error_kg": _num(self.fuel_error_kg),
            "fuel_within_tolerance": bool(abs(self.fuel_error_kg) <= FUEL_TOL_KG),
            "final_fuel_kg": _num(self.final_fuel_kg),
            "planned_slot": _slot(instance, self.planned),
            "final_slot": _slot(instance, self.final),
            "refuelled": self.refuelled, "reason": self.reason,
            "planned_queue_point": self.planned_point, "entry_queue_point": self.entry_point,
            "loiter_circles": self.circles, "attempts": self.attempts,
            "cruise_m": _num(self.cruise_m), "loiter_s": _num(self.loiter_s),
            "phase_s": {k: round(v, 3) for k, v in self.phase_s.items()},
        }


@dataclass(frozen=True, slots=True, eq=False)
class SimResult:
    """A simulation: per receiver reports, separations, re-plans, trajectories and the log.

    ``layouts`` holds the queue geometry flown (index 2k + side), for drawing.
    """

    instance: Instance
    tracks: Racetracks
    step_s: float
    receivers: tuple[ReceiverReport, ...]
    separation: Separation
    receiver_separation: Separation
    replans: tuple[ReplanRecord, ...]
    warnings: tuple[str, ...]
    samples: Samples
    tankers_m: FloatArray
    log: tuple[Any, ...]
    plan_violations: tuple[str, ...]
    wall_s: float
    layouts: tuple[QueueLayout, ...] = field(default=())

    @property
    def all_met(self) -> bool:
        """True when every receiver met its final slot."""
        return all(r.met_slot for r in self.receivers)

    @property
    def separation_ok(self) -> bool:
        """True when the refuelling-area separation is at least ``offset_m``."""
        return self.separation.distance_m >= self.instance.queue_offset_m - 1e-6

    def indexes(self) -> dict[str, float]:
        """The paper's two indexes and the total time, planned and flown.

        Planned: over the schedule's slots (phi); flown: over the receivers refuelled, fuel
        on meeting the tanker and time from release to refuel start.
        """
        r = self.instance.receivers
        planned = [x for x in self.receivers if x.planned is not None]
        flown = [(i, x) for i, x in enumerate(self.receivers) if x.refuelled]
        plan_fuel = np.array([x.planned_fuel_kg for x in planned])
        fuel = np.array([x.fuel_at_refuel_kg for _, x in flown])
        plan_time = sum(x.planned.time_s - r.release_s[self.instance.receiver_index(x.receiver)]
                        for x in planned if x.planned is not None)
        time_s = sum(x.final.time_s - r.release_s[i] for i, x in flown if x.final is not None)
        return {
            "planned_min_fuel_kg": float(plan_fuel.min()) if plan_fuel.size else math.nan,
            "planned_mean_fuel_kg": float(plan_fuel.mean()) if plan_fuel.size else math.nan,
            "planned_total_time_s": float(plan_time),
            "flown_min_fuel_kg": float(fuel.min()) if fuel.size else math.nan,
            "flown_mean_fuel_kg": float(fuel.mean()) if fuel.size else math.nan,
            "flown_total_time_s": float(time_s),
            "refuelled": float(len(flown)),
        }

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready summary (SPEC §8 fields and more)."""
        sep, rsep = self.separation, self.receiver_separation
        return {
            "instance": self.instance.name,
            "step_s": self.step_s,
            "duration_s": float(self.samples.time_s[-1]),
            "wall_s": self.wall_s,
            "all_met_slot": self.all_met,
            "fuel_tolerance_kg": FUEL_TOL_KG,
            "slot_tolerance_s": SLOT_TOL_S,
            "receivers": [r.to_dict(self.instance) for r in self.receivers],
            "min_separation_m": _num(sep.distance_m),
            "min_separation_pair": list(sep.pair) if sep.pair else None,
            "min_separation_time_s": _num(sep.time_s),
            "offset_m": self.instance.queue_offset_m,
            "separation_ok": self.separation_ok,
            "separation_scope": "refuelling area: waiting and lane receivers, tankers",
            "min_receiver_separation_m": _num(rsep.distance_m),
            "min_receiver_separation_pair": list(rsep.pair) if rsep.pair else None,
            "min_receiver_separation_time_s": _num(rsep.time_s),
            "indexes": {k: _num(v) for k, v in self.indexes().items()},
            "replans": [_replan_dict(self.instance, r) for r in self.replans],
            "plan_violations": list(self.plan_violations),
            "warnings": list(self.warnings),
        }


def _num(value: float) -> float | None:
    return None if value is None or not math.isfinite(value) else float(value)


def _slot(instance: Instance, slot: Slot | None) -> dict[str, Any] | None:
    if slot is None:
        return None
    return {"tanker": instance.tankers.ids[slot.tanker], "side": SIDES[slot.side],
            "pass": slot.passes, "time_s": slot.time_s, "fuel_kg": slot.fuel_kg}


def _replan_dict(instance: Instance, record: ReplanRecord) -> dict[str, Any]:
    ids = instance.receivers.ids
    changes, extra_time, fuel_change, lost = [], 0.0, 0.0, []
    for i, before in record.before.items():
        after = record.outcome.slots.get(i)
        if after is None:
            lost.append({"receiver": ids[i], "reason": record.outcome.reasons.get(i) or
                         f"{record.outcome.status}: {record.outcome.message}"})
            continue
        if i == record.receiver:
            delay = after.time_s - record.slot.time_s
            fuel = after.fuel_kg - record.slot.fuel_kg
        else:
            delay, fuel = after.time_s - before.time_s, after.fuel_kg - before.fuel_kg
        extra_time += delay
        fuel_change += fuel
        changes.append({"receiver": ids[i], "before": _slot(instance, before),
                        "after": _slot(instance, after), "delay_s": delay,
                        "fuel_change_kg": fuel})
    return {
        "receiver": ids[record.receiver], "slot": _slot(instance, record.slot),
        "time_s": record.time_s, "cause": record.cause, "solver": record.outcome.solver,
        "status": record.outcome.status, "message": record.outcome.message,
        "extra_time_s": extra_time, "fuel_change_kg": fuel_change,
        "changes": changes, "not_refuellable": lost,
    }


def parse_failure(instance: Instance, schedule: Schedule, text: str) -> tuple[int, int, int, int]:
    """``RECEIVER`` or ``RECEIVER:planned`` (its planned slot) or ``RECEIVER:TANKER-SIDE-PASS``.

    Returns (receiver, tanker, side, pass); ``ValueError`` naming the bad part.
    """
    rid, _, slot = text.partition(":")
    i = instance.receiver_index(rid)
    if slot in ("", "planned"):
        rows = np.flatnonzero(schedule.receiver == i)
        if not rows.size:
            raise ValueError(f"--fail-docking {text!r}: receiver {rid} has no planned slot")
        a = int(rows[0])
        return i, int(schedule.tanker[a]), int(schedule.side[a]), int(schedule.passes[a])
    parts = slot.rsplit("-", 2)
    if len(parts) != 3 or parts[1] not in SIDES or not parts[2].isdigit():
        raise ValueError(f"--fail-docking {text!r}: slot must be TANKER-SIDE-PASS, e.g. "
                         f"{instance.tankers.ids[0]}-A-3")
    return i, instance.tanker_index(parts[0]), SIDES.index(parts[1]), int(parts[2])


def _stored_options(schedule: Schedule) -> SolveOptions:
    """The options a schedule file records (the known fields of them), else the defaults."""
    stored = schedule.meta.get("options")
    if not isinstance(stored, dict):
        return SolveOptions()
    known = {k: v for k, v in stored.items() if k in SolveOptions.__dataclass_fields__}
    try:
        return SolveOptions.from_dict(known)
    except (TypeError, ValueError) as error:
        raise ValueError(f"schedule: options {stored!r} cannot be read ({error})") from None


def _burn_split(a: Aircraft) -> tuple[float, float]:
    """(distance flown outside loiter circles, time on loiter circles) before the refuel."""
    cruise = loiter = 0.0
    for seg in a.segments:
        if not a.refuelled or seg.t0_s >= a.arrival_s - 1e-9 or not math.isfinite(seg.t1_s):
            continue
        duration = min(seg.t1_s, a.arrival_s) - seg.t0_s
        if seg.kind == ARC and seg.state == State.WAITING:
            loiter += duration
        elif seg.fuel_rate_kg_s < 0:
            cruise += seg.speed_m_s * duration
    return (cruise, loiter) if a.refuelled else (math.nan, math.nan)


def _phase_times(a: Aircraft) -> dict[str, float]:
    totals = {s.name.lower(): 0.0 for s in State}
    for seg in a.segments:
        if math.isfinite(seg.t1_s):
            totals[State(seg.state).name.lower()] += seg.t1_s - seg.t0_s
    return totals


def simulate(
    instance: Instance, schedule: Schedule, step_s: float = DEFAULT_STEP_S,
    failures: Iterable[tuple[int, int, int, int]] = (), solver: str = "highs",
    options: SolveOptions | None = None,
) -> SimResult:
    """Fly ``schedule`` on ``instance`` and report it against the plan.

    ``failures`` lists (receiver, tanker, side, pass) whose docking fails; the remaining
    receivers are then re-planned with ``solver`` and ``options`` (by default those stored
    in the schedule, else the defaults).
    """
    if not step_s > 0:
        raise ValueError(f"step_s {step_s!r} must be > 0")
    started = time.perf_counter()
    if options is None:
        options = _stored_options(schedule)
    tracks = racetracks(instance)
    check = validate(instance, schedule, options.order, options.capacity)
    plan: list[Slot | None] = [None] * instance.n_receivers
    planned_point = [0] * instance.n_receivers
    for row, i in enumerate(schedule.receiver):
        if plan[int(i)] is None:
            plan[int(i)] = Slot(int(schedule.tanker[row]), int(schedule.side[row]),
                                int(schedule.passes[row]), float(check.time_s[row]),
                                float(check.fuel_kg[row]))
            planned_point[int(i)] = int(check.queue_points[row])
    engine = Engine(instance, tracks, plan, set(failures), None)
    make_replanner(engine, solver, options)
    end = engine.run()
    for i, k, side, passes in sorted(engine.failures):
        engine.warnings.append(
            f"docking failure of {instance.receivers.ids[i]} at {instance.tankers.ids[k]}-"
            f"{SIDES[side]}-{passes} did not happen: that slot was not flown by it")
    steps = int(end // step_s) + 2
    if steps * (instance.n_receivers + instance.n_tankers) > MAX_SAMPLES:
        coarser = end * (instance.n_receivers + instance.n_tankers) / MAX_SAMPLES
        raise ValueError(
            f"step_s {step_s!r} over {end:.0f} s for {instance.n_receivers} receivers needs "
            f"more than {MAX_SAMPLES:,} samples; use step_s >= {coarser:.3g}")
    times = np.arange(0.0, end + step_s, step_s)
    samples = sample_receivers([a.segments for a in engine.aircraft], tracks, times)
    tankers = engine.tanker_positions(times)
    labels = list(instance.receivers.ids) + list(instance.tankers.ids)
    area, receivers_only = min_separation(samples, tankers, labels)
    reports = []
    for a in engine.aircraft:
        final = a.slot if a.reason is None else None
        error = a.arrival_s - final.time_s if final is not None else math.nan
        planned = plan[a.index]
        burn = _burn_split(a)
        reports.append(ReceiverReport(
            receiver=instance.receivers.ids[a.index], planned=planned, final=final,
            met_slot=bool(a.refuelled and abs(error) <= SLOT_TOL_S), time_error_s=error,
            fuel_at_refuel_kg=a.fuel_at_refuel_kg if a.refuelled else math.nan,
            planned_fuel_kg=planned.fuel_kg if planned else math.nan,
            final_fuel_kg=final.fuel_kg if final else math.nan,
            refuelled=a.refuelled, reason=a.reason, phase_s=_phase_times(a),
            circles=sum(1 for e in engine.log if e.receiver == a.index
                        and e.event == "circle_done"),
            entry_point=a.entry_point, planned_point=planned_point[a.index],
            attempts=len(a.attempts), cruise_m=burn[0], loiter_s=burn[1],
        ))
    return SimResult(
        instance=instance, tracks=tracks, step_s=step_s, receivers=tuple(reports),
        separation=area, receiver_separation=receivers_only, replans=tuple(engine.replans),
        warnings=tuple(engine.warnings), samples=samples, tankers_m=tankers,
        log=tuple(engine.log), plan_violations=tuple(v.message for v in check.violations),
        wall_s=time.perf_counter() - started, layouts=tuple(engine.layouts),
    )


def write_trajectories(result: SimResult, path: str | Path) -> None:
    """Write the sampled trajectories: ``.npz`` (arrays) or CSV (one row per aircraft-step).

    CSV columns: time_s, aircraft, kind (receiver/tanker), state, x_m, y_m, heading_rad
    (unwrapped), speed_m_s, fuel_kg (heading and fuel empty for tankers).
    """
    import pyarrow as pa  # only needed here; kept out of the command line's start-up
    import pyarrow.csv as pa_csv

    path = Path(path)
    s, inst = result.samples, result.instance
    states = np.array([st.name.lower() for st in State])
    if path.suffix == ".npz":
        np.savez_compressed(
            path, time_s=s.time_s, receiver_ids=np.array(inst.receivers.ids),
            tanker_ids=np.array(inst.tankers.ids), position_m=s.position_m,
            heading_rad=s.heading_rad, speed_m_s=s.speed_m_s, fuel_kg=s.fuel_kg,
            state=states[s.state], tanker_position_m=result.tankers_m)
        return
    steps, n, k = len(s.time_s), inst.n_receivers, inst.n_tankers
    ids = np.array(list(inst.receivers.ids) + list(inst.tankers.ids))
    position = np.concatenate([s.position_m, result.tankers_m], axis=1)
    nan = np.full((steps, k), np.nan)
    table = pa.table({
        "time_s": np.repeat(s.time_s, n + k),
        "aircraft": np.tile(ids, steps),
        "kind": np.tile(np.array(["receiver"] * n + ["tanker"] * k), steps),
        "state": np.concatenate([states[s.state], np.full((steps, k), "racetrack")],
                                axis=1).ravel(),
        "x_m": position[..., 0].ravel().round(1),
        "y_m": position[..., 1].ravel().round(1),
        "heading_rad": pa.array(np.concatenate([s.heading_rad, nan], axis=1).ravel(),
                                from_pandas=True),
        "speed_m_s": np.concatenate(
            [s.speed_m_s, np.broadcast_to(inst.tankers.speed_m_s, (steps, k))], axis=1).ravel(),
        "fuel_kg": pa.array(np.concatenate([s.fuel_kg, nan], axis=1).ravel(),
                            from_pandas=True),
    })
    with path.open("wb") as out:
        out.write((",".join(table.column_names) + "\n").encode())
        pa_csv.write_csv(table, out, pa_csv.WriteOptions(include_header=False,
                                                         quoting_style="none"))
