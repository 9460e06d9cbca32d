"""What a simulation reports: per receiver against the schedule given, separation, re-plans.

**Against the plan.** ``met_slot``, ``time_error_s`` and ``fuel_at_refuel_kg`` describe the
receiver's first meeting with the slot of the schedule given to the simulation: it meets it
when it refuels there within :data:`SLOT_TOL_S` of tau, with no re-plan having touched it.
A receiver that needed a re-plan (its own missed slot or failed docking, or another's) has
``met_slot`` false and the cause in ``replan_cause``; what it flew after the re-plan is
reported beside (``final_slot``, ``final_time_error_s``, ``final_fuel_at_refuel_kg``),
never in place of the planned figures. ``all_met_slot`` is true only when every receiver met
its planned slot and nothing was re-planned.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from aar_opt.geometry import SIDES, Racetracks
from aar_opt.instance import Instance
from aar_opt.sim.controller import QueueLayout
from aar_opt.sim.engine import SLOT_TOL_S
from aar_opt.sim.kinematics import Samples, Segment, sample_receivers, tanker_pose
from aar_opt.sim.records import ReplanRecord, Slot
from aar_opt.sim.separation import Levels, Separation

FUEL_TOL_KG = 1.0
"""Largest difference (kg) between flown and planned fuel at refuel start counted as agreement."""

FloatArray = NDArray[np.float64]
#: samples (aircraft × steps) a dense trajectory may hold, about 60 bytes each
MAX_SAMPLES = 40_000_000


@dataclass(frozen=True, slots=True)
class ReceiverReport:
    """What one receiver did against the schedule given (module docstring).

    ``planned`` is the schedule's slot; ``time_error_s`` the first arrival at its rendezvous
    point minus its time and ``fuel_at_refuel_kg`` the fuel then (NaN when the receiver never
    flew to it, re-planned before); ``planned_fuel_kg`` is phi. ``final`` is the slot it last
    aimed at after re-plans (``None`` when it has none), with ``final_time_error_s`` and
    ``final_fuel_at_refuel_kg``. ``phase_s`` maps each state to the seconds spent in it;
    ``circles`` counts whole loiter circles; ``entry_point`` is the queue point it first took
    (0: met the tanker without holding) and ``planned_point`` the validator's. ``cruise_m`` is
    the distance flown before refuelling outside loiter circles and ``loiter_s`` the time on
    them. ``level`` is its cruise level.
    """

    receiver: str
    planned: Slot | None
    final: Slot | None
    met_slot: bool
    time_error_s: float
    fuel_at_refuel_kg: float
    planned_fuel_kg: float
    replan_cause: str | None
    final_time_error_s: float
    final_fuel_at_refuel_kg: float
    refuelled: bool
    reason: str | None
    phase_s: dict[str, float]
    circles: int
    entry_point: int
    planned_point: int
    attempts: int
    cruise_m: float
    loiter_s: float
    level: int

    @property
    def fuel_error_kg(self) -> float:
        """Flown minus planned fuel at the planned slot's start (kg); NaN if never flown."""
        return self.fuel_at_refuel_kg - self.planned_fuel_kg

    def to_dict(self, instance: Instance) -> dict[str, Any]:
        """JSON-ready dict (SPEC §8 fields first)."""
        return {
            "receiver": self.receiver, "met_slot": self.met_slot,
            "time_error_s": _num(self.time_error_s),
            "fuel_at_refuel_kg": _num(self.fuel_at_refuel_kg),
            "planned_fuel_kg": _num(self.planned_fuel_kg),
            "fuel_error_kg": _num(self.fuel_error_kg),
            "fuel_within_tolerance": bool(abs(self.fuel_error_kg) <= FUEL_TOL_KG),
            "planned_slot": _slot(instance, self.planned),
            "replan_cause": self.replan_cause,
            "final_slot": _slot(instance, self.final),
            "final_time_error_s": _num(self.final_time_error_s),
            "final_fuel_at_refuel_kg": _num(self.final_fuel_at_refuel_kg),
            "refuelled": self.refuelled, "reason": self.reason,
            "planned_queue_point": self.planned_point, "entry_queue_point": self.entry_point,
            "loiter_circles": self.circles, "attempts": self.attempts,
            "cruise_m": _num(self.cruise_m), "loiter_s": _num(self.loiter_s),
            "cruise_level": self.level,
            "phase_s": {k: round(v, 3) for k, v in self.phase_s.items()},
        }


@dataclass(frozen=True, slots=True, eq=False)
class SimResult:
    """A simulation: per receiver reports, separations, levels, re-plans, motion and the log.

    ``segments`` holds each receiver's motion; :meth:`samples` evaluates it on the time grid
    ``times_s`` (for trajectories and figures). ``layouts`` holds the queue geometry flown.
    """

    instance: Instance
    tracks: Racetracks
    step_s: float
    times_s: FloatArray
    receivers: tuple[ReceiverReport, ...]
    separation: Separation
    area_separation: Separation
    levels: Levels
    replans: tuple[ReplanRecord, ...]
    warnings: tuple[str, ...]
    segments: tuple[list[Segment], ...]
    log: tuple[Any, ...]
    plan_violations: tuple[str, ...]
    wall_s: float
    layouts: tuple[QueueLayout, ...] = field(default=())

    @property
    def all_met(self) -> bool:
        """True when every receiver met its planned slot and nothing was re-planned."""
        return not self.replans and all(r.met_slot for r in self.receivers)

    @property
    def separation_ok(self) -> bool:
        """True when the whole-flight separation is at least ``offset_m``."""
        return self.separation.distance_m >= self.instance.queue_offset_m - 1e-6

    def samples(self) -> Samples:
        """Receiver motion on the time grid (T × n arrays); ``ValueError`` past
        :data:`MAX_SAMPLES` samples, naming the coarsest step that fits."""
        n = self.instance.n_receivers + self.instance.n_tankers
        if len(self.times_s) * n > MAX_SAMPLES:
            coarser = float(self.times_s[-1]) * n / MAX_SAMPLES
            raise ValueError(
                f"step_s {self.step_s!r} over {self.times_s[-1]:.0f} s for "
                f"{self.instance.n_receivers} receivers needs more than {MAX_SAMPLES:,} "
                f"samples for the trajectories; use step_s >= {coarser:.3g}")
        return sample_receivers(list(self.segments), self.tracks, self.times_s)

    def tanker_positions(self) -> FloatArray:
        """Positions (T, K, 2) of every tanker on the time grid."""
        return np.stack([tanker_pose(self.tracks, k, self.times_s)[0]
                         for k in range(self.instance.n_tankers)], axis=1)

    def indexes(self) -> dict[str, float]:
        """The paper's two indexes and the total time, planned and flown at the plan.

        Planned: over the schedule's slots (phi); flown: over the receivers that met them.
        """
        r = self.instance.receivers
        planned = [x for x in self.receivers if x.planned is not None]
        met = [x for x in self.receivers if x.met_slot]
        plan_fuel = np.array([x.planned_fuel_kg for x in planned])
        fuel = np.array([x.fuel_at_refuel_kg for x in met])
        plan_time = sum(x.planned.time_s - r.release_s[self.instance.receiver_index(x.receiver)]
                        for x in planned if x.planned is not None)
        return {
            "planned_min_fuel_kg": float(plan_fuel.min()) if plan_fuel.size else math.nan,
            "planned_mean_fuel_kg": float(plan_fuel.mean()) if plan_fuel.size else math.nan,
            "planned_total_time_s": float(plan_time),
            "flown_min_fuel_kg": float(fuel.min()) if fuel.size else math.nan,
            "flown_mean_fuel_kg": float(fuel.mean()) if fuel.size else math.nan,
            "met": float(len(met)),
            "refuelled": float(sum(x.refuelled for x in self.receivers)),
        }

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready summary (SPEC §8 fields and more)."""
        sep, area, ids = self.separation, self.area_separation, self.instance.receivers.ids
        errors = [abs(x.fuel_error_kg) for x in self.receivers if math.isfinite(x.fuel_error_kg)]
        return {
            "instance": self.instance.name,
            "step_s": self.step_s,
            "duration_s": float(self.times_s[-1]),
            "wall_s": self.wall_s,
            "all_met_slot": self.all_met,
            "fuel_tolerance_kg": FUEL_TOL_KG,
            "slot_tolerance_s": SLOT_TOL_S,
            "max_fuel_error_kg": max(errors) if errors else None,
            "receivers": [r.to_dict(self.instance) for r in self.receivers],
            "min_separation_m": _num(sep.distance_m),
            "min_separation_pair": list(sep.pair) if sep.pair else None,
            "min_separation_time_s": _num(sep.time_s),
            "separation_scope": "whole flight, any two aircraft, 3-D with cruise levels",
            "offset_m": self.instance.queue_offset_m,
            "separation_ok": self.separation_ok,
            "refuelling_level_min_separation_m": _num(area.distance_m),
            "refuelling_level_min_separation_pair": list(area.pair) if area.pair else None,
            "refuelling_level_min_separation_time_s": _num(area.time_s),
            "levels": {
                "rule": "cruise level by receiver: receivers whose cruise comes within the "
                        "conflict distance at the same time get different levels",
                "spacing_m": self.levels.spacing_m,
                "count": int(self.levels.level.max(initial=0)),
                "resolved_pairs": [
                    {"pair": [ids[a], ids[b]], "levels": [int(self.levels.level[a]),
                                                          int(self.levels.level[b])],
                     "closest_horizontal_m": round(g, 1), "time_s": t}
                    for a, b, g, t in self.levels.resolved],
            },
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


