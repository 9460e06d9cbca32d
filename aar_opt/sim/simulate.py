"""Fly a schedule: the plan per receiver, the engine, the levels, separation and the report.

Each receiver's slot time tau, point and planned fuel phi come from the validator
(:func:`aar_opt.validate.validate`). The engine (:mod:`aar_opt.sim.engine`) flies them with
exact event times along the routes the model prices; motion is sampled every ``step_s``
seconds (default :data:`DEFAULT_STEP_S`) for the cruise levels and the separation check
(:mod:`aar_opt.sim.separation`), and for trajectories on request. The report is
:mod:`aar_opt.sim.report`.
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterable
from pathlib import Path

import numpy as np

from aar_opt.geometry import SIDES, racetracks
from aar_opt.instance import Instance
from aar_opt.options import SolveOptions
from aar_opt.schedule import Schedule
from aar_opt.sim.engine import SLOT_TOL_S, Engine
from aar_opt.sim.kinematics import ARC
from aar_opt.sim.machine import State
from aar_opt.sim.records import Aircraft, Slot
from aar_opt.sim.replan import make_replanner
from aar_opt.sim.report import FUEL_TOL_KG, ReceiverReport, SimResult
from aar_opt.sim.separation import assign_levels, min_separation
from aar_opt.validate import validate

DEFAULT_STEP_S = 0.5

__all__ = ["DEFAULT_STEP_S", "FUEL_TOL_KG", "SLOT_TOL_S", "ReceiverReport", "SimResult",
           "parse_failure", "simulate"]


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


def _report(instance: Instance, a: Aircraft, planned: Slot | None, planned_point: int,
            circles: int, level: int) -> ReceiverReport:
    first = a.attempts[0] if a.attempts else None
    at_plan = first is not None and planned is not None and first[0] == planned
    error = a.first_arrival_s - planned.time_s if at_plan and planned else math.nan
    met = bool(first is not None and first[2] == "refuelled" and at_plan
               and a.replan_cause is None and abs(error) <= SLOT_TOL_S)
    final = a.slot if a.reason is None else None
    final_error = a.arrival_s - final.time_s if final is not None and a.refuelled else math.nan
    cause = a.replan_cause
    if not met and cause is None:
        cause = a.reason or (first[2] if first else "never reached its slot")
    burn = _burn_split(a)
    return ReceiverReport(
        receiver=instance.receivers.ids[a.index], planned=planned, final=final, met_slot=met,
        time_error_s=error, fuel_at_refuel_kg=a.first_fuel_kg if at_plan else math.nan,
        planned_fuel_kg=planned.fuel_kg if planned else math.nan, replan_cause=cause,
        final_time_error_s=final_error,
        final_fuel_at_refuel_kg=a.fuel_at_refuel_kg if a.refuelled else math.nan,
        refuelled=a.refuelled, reason=a.reason, phase_s=_phase_times(a), circles=circles,
        entry_point=a.entry_point, planned_point=planned_point, attempts=len(a.attempts),
        cruise_m=burn[0], loiter_s=burn[1], level=level,
    )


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
    times = np.arange(0.0, end + step_s, step_s)
    segments = [a.segments for a in engine.aircraft]
    closing = 2 * float(instance.receivers.speed_max_m_s.max(initial=0.0)) * step_s
    levels = assign_levels(segments, tracks, times, instance.queue_offset_m,
                           instance.queue_offset_m + closing)
    labels = list(instance.receivers.ids) + list(instance.tankers.ids)
    whole, area = min_separation(segments, tracks, times, levels, labels)
    circles = np.bincount([e.receiver for e in engine.log if e.event == "circle_done"],
                          minlength=instance.n_receivers)
    reports = tuple(_report(instance, a, plan[a.index], planned_point[a.index],
                            int(circles[a.index]), int(levels.level[a.index]))
                    for a in engine.aircraft)
    return SimResult(
        instance=instance, tracks=tracks, step_s=step_s, times_s=times, receivers=reports,
        separation=whole, area_separation=area, levels=levels, replans=tuple(engine.replans),
        warnings=tuple(engine.warnings), segments=tuple(segments), log=tuple(engine.log),
        plan_violations=tuple(v.message for v in check.violations),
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
    s, inst = result.samples(), result.instance
    tankers_m = result.tanker_positions()
    states = np.array([st.name.lower() for st in State])
    if path.suffix == ".npz":
        np.savez_compressed(
            path, time_s=s.time_s, receiver_ids=np.array(inst.receivers.ids),
            tanker_ids=np.array(inst.tankers.ids), position_m=s.position_m,
            heading_rad=s.heading_rad, speed_m_s=s.speed_m_s, fuel_kg=s.fuel_kg,
            state=states[s.state], tanker_position_m=tankers_m)
        return
    steps, n, k = len(s.time_s), inst.n_receivers, inst.n_tankers
    ids = np.array(list(inst.receivers.ids) + list(inst.tankers.ids))
    position = np.concatenate([s.position_m, tankers_m], axis=1)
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
