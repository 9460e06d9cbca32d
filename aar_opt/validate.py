"""The independent validator: checks a schedule against an instance and recomputes objectives.

It uses only the instance and the schedule. Everything it checks (pass times, route lengths,
windows, holds, fuel, the refuelling sequence) it computes itself in :mod:`aar_opt.checks`,
from the formulas of SPEC §2–5; it imports nothing of the stages that build the solvers'
allowed pairs. It lists every violation by receiver and slot:

- ``missing`` / ``duplicate`` (C1): a receiver with no assignment, or more than one;
- ``pass`` / ``time``: a pass outside the horizon, a stated ``time_s`` more than
  :data:`STATED_TIME_TOL_S` from the slot's;
- ``slot`` (C2): two receivers in one slot;
- ``window``: the receiver cannot fly the slot: it cannot reach the point by the slot time
  (e > tau), or it must hold and its whole loiter circles leave too little time to get there
  (tau - hold < e; :func:`aar_opt.checks.flight.hold_s`);
- ``fuel``: the fuel at refuel start is below the reserve;
- ``order`` (C3): the sequencing of the order mode is broken;
- ``capacity`` (C4): more receivers hold at a queue than it has points.

Times within :data:`~aar_opt.checks.flight.TIME_TOL_S` of each other count as one instant
(windows, order, queue occupancy), fuel within :data:`~aar_opt.checks.flight.FUEL_TOL_KG`
below a reserve meets it.

Queue points: a receiver that holds (tau > ebar) joins its queue at point 1 + the number of
receivers holding there at its arrival that are served before it; 0 means it met the tanker
without holding.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from aar_opt.checks.flight import FUEL_TOL_KG, TIME_TOL_S, fuel_kg, hold_s, routes, sequence
from aar_opt.checks.racetrack import gates
from aar_opt.geometry import SIDES
from aar_opt.instance import Instance
from aar_opt.options import Objective, Order
from aar_opt.schedule import Schedule

IntArray = NDArray[np.int64]
FloatArray = NDArray[np.float64]

STATED_TIME_TOL_S = 1e-3  # a file's time_s rounded to the millisecond still names its slot


@dataclass(frozen=True, slots=True)
class Violation:
    """One broken constraint: its kind, the receiver id and slot label (when it has them)."""

    kind: str
    receiver: str | None
    slot: str | None
    message: str

    def to_dict(self) -> dict[str, str | None]:
        """JSON-ready dict."""
        return {"kind": self.kind, "receiver": self.receiver, "slot": self.slot,
                "message": self.message}


@dataclass(frozen=True, slots=True)
class Objectives:
    """Every objective of a complete schedule, in its own units (s or kg)."""

    total_time_s: float
    mean_fuel_kg: float
    min_fuel_kg: float
    makespan_s: float
    weighted_time_s: float

    def value(self, objective: Objective) -> float:
        """The value of one objective, in its own units and sense."""
        return {
            Objective.TOTAL_TIME: self.total_time_s,
            Objective.MEAN_FUEL: self.mean_fuel_kg,
            Objective.MIN_FUEL: self.min_fuel_kg,
            Objective.MAKESPAN: self.makespan_s,
            Objective.WEIGHTED_TIME: self.weighted_time_s,
        }[Objective(objective)]

    def to_dict(self) -> dict[str, float]:
        """JSON-ready dict keyed by field name."""
        return {name: getattr(self, name) for name in self.__slots__}


@dataclass(frozen=True, slots=True)
class Validation:
    """Verdict on a schedule.

    Per assignment (aligned with the schedule): ``time_s`` slot time, ``fuel_kg`` fuel at
    refuel start, ``queue_points`` queue point at arrival. ``objectives`` is ``None`` unless
    every receiver has exactly one assignment with a pass inside the horizon.
    """

    violations: tuple[Violation, ...]
    objectives: Objectives | None
    time_s: FloatArray
    fuel_kg: FloatArray
    queue_points: IntArray

    @property
    def valid(self) -> bool:
        """True when no constraint is broken."""
        return not self.violations

    def to_dict(self) -> dict[str, object]:
        """JSON-ready dict with ``valid``, ``violations`` and ``objectives``."""
        return {
            "valid": self.valid,
            "violations": [v.to_dict() for v in self.violations],
            "objectives": None if self.objectives is None else self.objectives.to_dict(),
        }


def _slot_label(instance: Instance, tanker: int, side: int, passes: int) -> str:
    return f"{instance.tankers.ids[tanker]} {SIDES[side]} pass {passes}"


def queue_points(
    queue: IntArray, latest_s: FloatArray, time_s: FloatArray
) -> IntArray:
    """Queue point at arrival of each assignment (0 = no holding), see the module docstring.

    ``queue`` identifies the queue (2k + side), ``latest_s`` is ebar at that point and
    ``time_s`` the slot time, all aligned. Per queue, the receivers ahead of i are those served
    before it that arrived no later (counted in service order with a sorted list) minus
    those already gone when it arrives (left by then, within ``TIME_TOL_S``, as the capacity
    check counts them); O(n log n) per queue.
    """
    points = np.zeros(len(queue), dtype=np.int64)
    holds = time_s > latest_s + TIME_TOL_S
    for q in np.unique(queue[holds]):
        members = np.flatnonzero(holds & (queue == q))
        arrive, leave = latest_s[members], time_s[members]
        gone = np.searchsorted(np.sort(leave), arrive + TIME_TOL_S, side="right")
        earlier_arrivals = np.empty(len(members), dtype=np.int64)
        served: list[float] = []
        order = np.argsort(leave, kind="stable")
        start = 0
        while start < len(order):
            stop = start
            while stop < len(order) and leave[order[stop]] == leave[order[start]]:
                stop += 1
            group = order[start:stop]
            for i in group:
                earlier_arrivals[i] = bisect.bisect_right(served, arrive[i])
            for i in group:
                bisect.insort(served, float(arrive[i]))
            start = stop
        points[members] = 1 + earlier_arrivals - gone
    return points


def _check_order(
    instance: Instance, order: Order, receiver: IntArray, time_s: FloatArray,
    distance_m: FloatArray,
) -> list[Violation]:
    if order is Order.FREE:
        return []
    ids = instance.receivers.ids
    in_order, class_rank = sequence(instance, distance_m)
    tau = np.full(instance.n_receivers, np.nan)
    tau[receiver] = time_s
    found: list[Violation] = []
    if order is Order.FIXED:
        a, b = in_order[:-1], in_order[1:]
        for i, j in zip(a[tau[a] > tau[b] + TIME_TOL_S], b[tau[a] > tau[b] + TIME_TOL_S],
                        strict=True):
            found.append(Violation(
                "order", ids[j], None,
                f"receiver {ids[j]} refuels at {tau[j]:.3f} s, before its predecessor "
                f"{ids[i]} in the sequence at {tau[i]:.3f} s",
            ))
        return found
    for c in range(int(class_rank.max())):
        earlier, later = np.flatnonzero(class_rank == c), np.flatnonzero(class_rank == c + 1)
        last = earlier[np.argmax(tau[earlier])]
        for j in later[tau[later] < tau[last] - TIME_TOL_S]:
            found.append(Violation(
                "order", ids[j], None,
                f"receiver {ids[j]} of class rank {c + 1} refuels at {tau[j]:.3f} s, before "
                f"{ids[last]} of class rank {c} at {tau[last]:.3f} s",
            ))
    return found


def _check_capacity(
    instance: Instance, receiver: IntArray, queue: IntArray, latest_s: FloatArray,
    time_s: FloatArray,
) -> list[Violation]:
    m, ids = instance.queue_points_per_side, instance.receivers.ids
    found: list[Violation] = []
    holds = time_s > latest_s + TIME_TOL_S
    for q in np.unique(queue[holds]):
        members = np.flatnonzero(holds & (queue == q))
        arrive, leave = latest_s[members], time_s[members]
        times = np.unique(leave) - TIME_TOL_S
        occupancy = (np.searchsorted(np.sort(arrive), times, side="left")
                     - np.searchsorted(np.sort(leave), times, side="left"))
        for t in times[occupancy > m]:
            holding = members[(arrive < t) & (leave >= t)]
            names = ", ".join(ids[int(i)] for i in receiver[holding])
            tanker, side = divmod(int(q), 2)
            found.append(Violation(
                "capacity", None, f"{instance.tankers.ids[tanker]} {SIDES[side]}",
                f"queue {instance.tankers.ids[tanker]} {SIDES[side]} holds "
                f"{len(holding)} receivers ({names}) just before {t + TIME_TOL_S:.3f} s; it "
                f"has {m} points",
            ))
    return found


def validate(
    instance: Instance, schedule: Schedule, order: Order | str = Order.FIXED,
    capacity: bool = True,
) -> Validation:
    """Check ``schedule`` against every constraint of SPEC §5 and recompute its objectives."""
    order = Order(order)
    ids, r = instance.receivers.ids, instance.receivers
    tracks = gates(instance)
    route = routes(instance, tracks)
    receiver, tanker, side, passes = (
        schedule.receiver, schedule.tanker, schedule.side, schedule.passes
    )
    point = 2 * tanker + side
    tau = tracks.pass_time_s(point, passes)
    latest_at = route.latest_s[receiver, point]
    hold = hold_s(instance, tracks, receiver, latest_at, tau)
    fuel = fuel_kg(instance, receiver, route.distance_m[receiver, point], hold)
    found: list[Violation] = []

    counts = np.bincount(receiver, minlength=instance.n_receivers)
    for i in np.flatnonzero(counts == 0):
        found.append(Violation("missing", ids[i], None, f"receiver {ids[i]} has no slot"))
    for i in np.flatnonzero(counts > 1):
        found.append(Violation("duplicate", ids[i], None,
                               f"receiver {ids[i]} has {counts[i]} slots"))
    labels = [_slot_label(instance, int(k), int(s), int(p))
              for k, s, p in zip(tanker, side, passes, strict=True)]
    horizon = instance.horizon_passes
    outside = (passes < 0) | (passes >= horizon if horizon is not None else False)
    for a in np.flatnonzero(outside):
        found.append(Violation("pass", ids[receiver[a]], labels[a],
                               f"pass {passes[a]} is outside the horizon of {horizon} passes"))
    stated = schedule.time_s
    for a in np.flatnonzero(~np.isnan(stated) & (np.abs(stated - tau) > STATED_TIME_TOL_S)):
        found.append(Violation("time", ids[receiver[a]], labels[a],
                               f"time_s {stated[a]} is not the slot time {tau[a]:.3f} s"))
    slot_key = (point * (int(passes.max(initial=0)) + 1) + passes) if len(passes) else passes
    _, first, slot_counts = np.unique(slot_key, return_index=True, return_counts=True)
    for a in first[slot_counts > 1]:
        sharing = np.flatnonzero(slot_key == slot_key[a])
        names = ", ".join(ids[receiver[b]] for b in sharing)
        found.append(Violation("slot", ids[receiver[a]], labels[a],
                               f"slot {labels[a]} serves {len(sharing)} receivers ({names})"))
    early = route.earliest_s[receiver, point]
    for a in np.flatnonzero(early > tau - hold + TIME_TOL_S):
        if early[a] > tau[a] + TIME_TOL_S:
            text = (f"reaches {labels[a]} at the earliest at {early[a]:.3f} s, after the "
                    f"tanker at {tau[a]:.3f} s")
        else:
            text = (f"must hold {hold[a]:.3f} s in whole loiter circles before {labels[a]} at "
                    f"{tau[a]:.3f} s and then cannot arrive by then (earliest arrival "
                    f"{early[a]:.3f} s)")
        found.append(Violation("window", ids[receiver[a]], labels[a],
                               f"receiver {ids[receiver[a]]} {text}"))
    for a in np.flatnonzero(fuel < r.reserve_kg[receiver] - FUEL_TOL_KG):
        found.append(Violation(
            "fuel", ids[receiver[a]], labels[a],
            f"receiver {ids[receiver[a]]} has {fuel[a]:.3f} kg at {labels[a]}, below its "
            f"reserve {r.reserve_kg[receiver[a]]:.3f} kg",
        ))
    complete = bool(np.all(counts == 1)) and not np.any(outside)
    if complete:
        found += _check_order(instance, order, receiver, tau, route.distance_m)
    if capacity:
        found += _check_capacity(instance, receiver, point, latest_at, tau)
    objectives = None
    if complete:
        wait = tau - r.release_s[receiver]
        objectives = Objectives(
            total_time_s=float(wait.sum()),
            mean_fuel_kg=float(fuel.mean()),
            min_fuel_kg=float(fuel.min()),
            makespan_s=float(tau.max()),
            weighted_time_s=float((r.weight[receiver] * wait).sum()),
        )
    return Validation(
        violations=tuple(found), objectives=objectives, time_s=tau, fuel_kg=fuel,
        queue_points=queue_points(point, latest_at, tau),
    )
