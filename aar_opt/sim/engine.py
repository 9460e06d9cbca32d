"""Event engine: flies every receiver through the state table, with exact event times.

Transitions happen at events computed exactly (arrival at a point, a circle complete, the
slot time); the motion between events is a list of :class:`~aar_opt.sim.kinematics.Segment`
pieces, sampled afterwards on a fixed grid. A receiver meeting its tanker later than
:data:`SLOT_TOL_S` after the slot time has missed it and, like a failed docking, goes back
to a queue while the plan for all receivers not yet committed is solved again
(:mod:`aar_opt.sim.replan`).
"""

from __future__ import annotations

import dataclasses
import heapq
import itertools
import logging
import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from aar_opt.geometry import Racetracks
from aar_opt.instance import Instance
from aar_opt.sim.controller import QueueLayout, queue_layouts, split_hold
from aar_opt.sim.kinematics import (
    DOCKED,
    STAND,
    Segment,
    arc,
    line,
    tanker_pose,
    turn_then_straight,
)
from aar_opt.sim.machine import Event, State, next_state

logger = logging.getLogger(__name__)

SLOT_TOL_S = 1.0
MAX_ATTEMPTS = 4
HOLD_TOL_S = 1e-6
Point = tuple[float, float]


@dataclass(frozen=True, slots=True)
class Slot:
    """A planned rendezvous: tanker, side (0 = A, 1 = B), pass, time (s), planned fuel (kg)."""

    tanker: int
    side: int
    passes: int
    time_s: float
    fuel_kg: float

    @property
    def queue(self) -> int:
        """Queue index 2k + side."""
        return 2 * self.tanker + self.side


@dataclass(frozen=True, slots=True)
class LogEntry:
    """One transition: time, receiver index, event, states, position, unwrapped heading, fuel."""

    time_s: float
    receiver: int
    event: str
    state: str
    next_state: str
    position_m: Point
    heading_rad: float
    fuel_kg: float


@dataclass(slots=True)
class Aircraft:
    """Mutable run-time state of one receiver inside the engine."""

    index: int
    state: State
    slot: Slot | None
    segments: list[Segment]
    generation: int = 0
    queue: int = -1
    point: int = 0
    circles: int = 0
    entry_point: int = 0
    next_period_s: float = 0.0
    move_to: int = 0
    leg_speed_m_s: float = 0.0
    arrival_s: float = math.nan
    fuel_at_refuel_kg: float = math.nan
    refuelled: bool = False
    reason: str | None = None
    attempts: list[tuple[Slot, float, str]] = field(default_factory=list)
    pending_no_slot: str | None = None


Replanner = Callable[[float, list[int]], "ReplanOutcome"]


@dataclass(frozen=True, slots=True)
class ReplanOutcome:
    """New slots for the receivers of a re-plan (``None`` where none), and what was done."""

    slots: dict[int, Slot | None]
    solver: str
    status: str
    message: str
    reasons: dict[int, str] = field(default_factory=dict)


@dataclass(frozen=True, slots=True)
class ReplanRecord:
    """A docking failure or missed slot and the re-plan that followed."""

    receiver: int
    slot: Slot
    time_s: float
    cause: str
    outcome: ReplanOutcome
    before: dict[int, Slot]


class Engine:
    """Runs the state machine of every receiver for one plan.

    ``plan`` gives each receiver's slot; ``failures`` the (receiver, tanker, side, pass)
    whose docking fails; ``replanner(time_s, receivers)`` solves again for those receivers
    from their states at ``time_s`` (it reads them through :meth:`pose`).
    """

    def __init__(
        self, instance: Instance, tracks: Racetracks, plan: list[Slot | None],
        failures: set[tuple[int, int, int, int]], replanner: Replanner | None,
    ) -> None:
        self.instance, self.tracks = instance, tracks
        self.layouts: list[QueueLayout] = queue_layouts(tracks, instance.queue_points_per_side)
        self.failures = set(failures)
        self.replanner = replanner
        self.claims: list[dict[int, int]] = [{} for _ in self.layouts]
        self.heap: list[tuple[float, int, int, int, Event]] = []
        self.counter = itertools.count()
        self.log: list[LogEntry] = []
        self.replans: list[ReplanRecord] = []
        self.warnings: list[str] = []
        r = instance.receivers
        self.aircraft = []
        for i in range(instance.n_receivers):
            start = (float(r.position_m[i, 0]), float(r.position_m[i, 1]))
            stand = Segment(STAND, 0.0, math.inf, start, float(r.heading_rad[i]), 0.0,
                            State.MISSION, float(r.fuel_kg[i]), 0.0)
            a = Aircraft(index=i, state=State.MISSION, slot=plan[i], segments=[stand])
            self.aircraft.append(a)
            if plan[i] is None:
                a.reason = "no slot in the plan"
            else:
                self._post(a, float(r.release_s[i]), Event.RELEASE)

    # ------------------------------------------------------------------ event loop

    def _post(self, a: Aircraft, time_s: float, event: Event) -> None:
        heapq.heappush(self.heap, (time_s, next(self.counter), a.index, a.generation, event))

    def run(self) -> float:
        """Process every event; returns the time of the last one (s)."""
        last = 0.0
        while self.heap:
            time_s, _, index, generation, event = heapq.heappop(self.heap)
            a = self.aircraft[index]
            if generation != a.generation:
                continue
            last = max(last, time_s)
            state, action = next_state(a.state, event)
            position, heading, fuel = self.pose(a, time_s)
            self.log.append(LogEntry(time_s, index, event.value, a.state.name.lower(),
                                     state.name.lower(), position, heading, fuel))
            a.state = state
            getattr(self, "_" + action)(a, time_s)
        for a in self.aircraft:
            final = a.segments[-1]
            if math.isinf(final.t1_s):
                a.segments[-1] = dataclasses.replace(final, t1_s=max(last, final.t0_s))
        return last

    # ------------------------------------------------------------------ helpers

    def pose(self, a: Aircraft, time_s: float) -> tuple[Point, float, float]:
        """Position (m), unwrapped heading (rad) and fuel (kg) of a receiver at ``time_s``."""
        for segment in reversed(a.segments):
            if segment.t0_s <= time_s + 1e-9:
                return segment.at(min(time_s, segment.t1_s), self.tracks)
        return a.segments[0].at(a.segments[0].t0_s, self.tracks)

    def _cut(self, a: Aircraft, time_s: float) -> None:
        """End the motion at ``time_s``: later segments are dropped, the current one shortened."""
        kept = [s for s in a.segments if s.t0_s < time_s - 1e-9] or a.segments[:1]
        last = kept[-1]
        kept[-1] = dataclasses.replace(last, t1_s=max(last.t0_s, min(last.t1_s, time_s)))
        a.segments = kept

    def _fly(self, a: Aircraft, time_s: float, points: list[Point], speed: float,
             state: State, dubins_start: bool = False, tanker: int = -1) -> float:
        """Append straight legs through ``points`` at ``speed``; returns the arrival time."""
        r = self.instance.receivers
        position, heading, fuel = self.pose(a, time_s)
        self._cut(a, time_s)
        t = time_s
        if dubins_start and self.instance.travel == "dubins":
            path = turn_then_straight(position, heading, float(r.turn_radius_m[a.index]),
                                      points[0])
            if path is not None and abs(path[0]) > 1e-9:
                radius = float(r.turn_radius_m[a.index])
                side = math.copysign(1.0, path[0])
                center = (position[0] - side * radius * math.sin(heading),
                          position[1] + side * radius * math.cos(heading))
                seg = arc(t, position, heading, center, path[0], speed, state, fuel,
                          speed / float(r.range_m_per_kg[a.index]))
                a.segments.append(seg)
                t = seg.t1_s
                position, heading, fuel = seg.at(t, self.tracks)
        for target in points:
            if math.hypot(target[0] - position[0], target[1] - position[1]) < 1e-6:
                continue
            seg = line(t, position, target, speed, state, fuel,
                       float(r.range_m_per_kg[a.index]), tanker)
            # keep the heading continuous across corners (unwrapped)
            turn = (seg.heading_rad - heading + math.pi) % (2 * math.pi) - math.pi
            seg = dataclasses.replace(seg, heading_rad=heading + turn)
            a.segments.append(seg)
            t = seg.t1_s
            position, heading, fuel = target, seg.heading_rad, seg.at(t, self.tracks)[2]
        return t

    def _path_length(self, a: Aircraft, time_s: float, points: list[Point],
                     dubins_start: bool = False) -> float:
        position, heading, _ = self.pose(a, time_s)
        length, current = 0.0, position
        if dubins_start and self.instance.travel == "dubins":
            radius = float(self.instance.receivers.turn_radius_m[a.index])
            path = turn_then_straight(position, heading, radius, points[0])
            if path is not None:
                length += abs(path[0]) * radius + path[1]
                current, points = points[0], points[1:]
        for target in points:
            length += math.hypot(target[0] - current[0], target[1] - current[1])
            current = target
        return length

    def _speeds(self, a: Aircraft) -> tuple[float, float]:
        r = self.instance.receivers
        return float(r.speed_min_m_s[a.index]), float(r.speed_max_m_s[a.index])

    def _claim(self, a: Aircraft, queue: int, point: int) -> None:
        self._release(a)
        holder = self.claims[queue].get(point)
        if holder is not None and holder != a.index:
            layout = self.layouts[queue]
            self.warnings.append(
                f"receiver {self.instance.receivers.ids[a.index]} shares queue point "
                f"{'AB'[layout.side]}{point} of tanker {self.instance.tankers.ids[layout.tanker]} "
                f"with {self.instance.receivers.ids[holder]}")
        self.claims[queue][point] = a.index
        a.queue, a.point = queue, point
        a.next_period_s = 0.0

    def _release(self, a: Aircraft) -> None:
        if a.queue >= 0 and self.claims[a.queue].get(a.point) == a.index:
            del self.claims[a.queue][a.point]
        a.queue, a.point = -1, 0

    # ------------------------------------------------------------------ actions

    def _fly_to_tanker(self, a: Aircraft, time_s: float) -> None:
        """Cruise: straight (or Dubins) to the rendezvous point on time, or to the queue gate."""
        self._release(a)
        slot = a.slot
        assert slot is not None
        layout = self.layouts[slot.queue]
        v_min, v_max = self._speeds(a)
        direct = self._path_length(a, time_s, [layout.point_m], dubins_start=True)
        remaining = slot.time_s - time_s
        if remaining <= direct / v_min + HOLD_TOL_S:
            speed = min(v_max, max(v_min, direct / max(remaining, 1e-9)))
            arrive = self._fly(a, time_s, [layout.point_m], speed, State.CRUISE, True)
            self._post(a, arrive, Event.REACH_RENDEZVOUS)
            return
        to_gate = self._path_length(a, time_s, [layout.gate()], dubins_start=True)
        if to_gate < 1e-6:  # already at the gate
            self._post(a, time_s, Event.REACH_GATE)
            return
        queue_legs = (layout.gate_index + 2) * layout.spacing_m - layout.radius_m
        p_max = 2 * math.pi * layout.radius_m / v_min
        latest_gate = slot.time_s - queue_legs / v_min - p_max
        gate_time = min(time_s + to_gate / v_min, latest_gate)
        if gate_time < time_s + to_gate / v_max:
            self.warnings.append(
                f"receiver {self.instance.receivers.ids[a.index]}: too little time to hold at "
                f"the queue before {slot.time_s:.1f} s; flying there flat out")
            gate_time = time_s + to_gate / v_max
        arrive = self._fly(a, time_s, [layout.gate()], to_gate / (gate_time - time_s),
                           State.CRUISE, True)
        self._post(a, arrive, Event.REACH_GATE)

    def _enter_queue(self, a: Aircraft, time_s: float) -> None:
        """At the gate: take the point behind the last one in use and fly in to it."""
        slot = a.slot
        assert slot is not None
        layout = self.layouts[slot.queue]
        used = self.claims[slot.queue]
        point = 1 + max(used, default=0)
        if point > layout.points:
            self.warnings.append(
                f"receiver {self.instance.receivers.ids[a.index]}: queue "
                f"{'AB'[layout.side]} of tanker {self.instance.tankers.ids[layout.tanker]} "
                f"full at {time_s:.1f} s; holding at point {min(point, layout.gate_index)}")
            point = min(point, layout.gate_index)
        self._claim(a, slot.queue, point)
        a.entry_point = a.entry_point or point
        v_min, v_max = self._speeds(a)
        inbound = (layout.gate_index - point) * layout.spacing_m
        legs = inbound + layout.lane_length_m(point)
        split = split_hold(slot.time_s - time_s, legs, v_min, v_max, layout.radius_m, 1)
        speed = min(v_max, max(v_min, legs / split.legs_s))
        arrive = self._fly(a, time_s, [layout.entry(point)], speed, State.CRUISE)
        self._post(a, arrive, Event.REACH_POINT)

    def _loiter(self, a: Aircraft, time_s: float) -> None:
        """Fly one full clockwise circle around the current queue point."""
        slot = a.slot
        assert slot is not None
        layout = self.layouts[a.queue]
        v_min, v_max = self._speeds(a)
        if a.next_period_s == 0.0:  # just arrived: at least one whole circle here
            split = split_hold(slot.time_s - time_s, layout.lane_length_m(a.point), v_min,
                               v_max, layout.radius_m, 1)
            a.next_period_s = split.period_s
        speed = min(v_max, max(v_min, 2 * math.pi * layout.radius_m / a.next_period_s))
        position, heading, fuel = self.pose(a, time_s)
        self._cut(a, time_s)
        seg = arc(time_s, position, heading, layout.center(a.point), -2 * math.pi, speed,
                  State.WAITING, fuel, float(self.instance.receivers.loiter_burn_kg_s[a.index]))
        a.segments.append(seg)
        self._post(a, seg.t1_s, Event.CIRCLE_DONE)

    def _decide(self, a: Aircraft, time_s: float) -> None:
        """The velocity controller: move up two, one, hold another circle, or depart."""
        a.circles += 1
        slot = a.slot
        if a.pending_no_slot is not None or slot is None:
            self._post(a, time_s, Event.NO_SLOT)
            return
        if slot.queue != a.queue:
            self._post(a, time_s, Event.REASSIGNED)
            return
        layout = self.layouts[a.queue]
        v_min, v_max = self._speeds(a)
        remaining = slot.time_s - time_s
        used = self.claims[a.queue]
        for target in (a.point - 2, a.point - 1):
            if target < 1 or any(p in used for p in range(target, a.point)):
                continue
            legs = (a.point - target) * layout.spacing_m + layout.lane_length_m(target)
            split = split_hold(remaining, legs, v_min, v_max, layout.radius_m, 1)
            if split.on_time:
                a.move_to, a.leg_speed_m_s = target, legs / split.legs_s
                self._post(a, time_s, Event.MOVE_UP)
                return
        legs = layout.lane_length_m(a.point)
        split = split_hold(remaining, legs, v_min, v_max, layout.radius_m, 0)
        if split.circles == 0:
            a.leg_speed_m_s = legs / split.legs_s
            self._post(a, time_s, Event.DEPART)
        else:
            a.next_period_s = split.period_s
            self._post(a, time_s, Event.HOLD)

    def _move_up(self, a: Aircraft, time_s: float) -> None:
        """Fly forward along the queue line to a freed point."""
        layout = self.layouts[a.queue]
        self._claim(a, a.queue, a.move_to)
        arrive = self._fly(a, time_s, [layout.entry(a.point)], a.leg_speed_m_s, State.WAITING)
        self._post(a, arrive, Event.REACH_POINT)

    def _fly_lane(self, a: Aircraft, time_s: float) -> None:
        """Leave the queue by the departure lane to meet the tanker at the slot time."""
        layout = self.layouts[a.queue]
        lane = layout.lane(a.point)
        self._release(a)
        assert a.slot is not None
        arrive = self._fly(a, time_s, lane, a.leg_speed_m_s, State.RENDEZVOUS,
                           tanker=a.slot.tanker)
        self._post(a, arrive, Event.REACH_RENDEZVOUS)

    def _dock(self, a: Aircraft, time_s: float) -> None:
        """Join the tanker; a failed docking or a missed slot re-plans, else refuel the leg."""
        slot = a.slot
        assert slot is not None
        r, t = self.instance.receivers, self.instance.tankers
        _, _, fuel = self.pose(a, time_s)
        a.arrival_s, a.fuel_at_refuel_kg = time_s, fuel
        key = (a.index, slot.tanker, slot.side, slot.passes)
        self._cut(a, time_s)
        if abs(time_s - slot.time_s) > SLOT_TOL_S:
            cause = f"missed the slot by {time_s - slot.time_s:+.1f} s"
            a.attempts.append((slot, time_s, cause))
            self._post(a, time_s, Event.DOCK_FAILED)
            return
        position, heading, _ = self.pose(a, time_s)
        if key in self.failures:
            self.failures.discard(key)
            duration = float(t.operation_time_s[slot.tanker])
            a.attempts.append((slot, time_s, "docking failed"))
            # flying alongside the tanker during the attempt: cruise burn at its speed
            speed = float(t.speed_m_s[slot.tanker])
            a.segments.append(Segment(DOCKED, time_s, time_s + duration, position, heading,
                                      speed, State.REFUELING, fuel,
                                      -speed / float(r.range_m_per_kg[a.index]),
                                      tanker=slot.tanker))
            self._post(a, time_s + duration, Event.DOCK_FAILED)
            return
        a.attempts.append((slot, time_s, "refuelled"))
        leg = float(self.tracks.leg_time_s[slot.tanker])
        rate = float(r.capacity_kg[a.index] / t.refuel_time_s[slot.tanker])
        a.segments.append(Segment(DOCKED, time_s, time_s + leg, position, heading,
                                  float(t.speed_m_s[slot.tanker]), State.REFUELING, fuel, rate,
                                  fuel_cap_kg=float(r.capacity_kg[a.index]),
                                  tanker=slot.tanker))
        a.refuelled = True
        self._post(a, time_s + leg, Event.REFUEL_DONE)

    def _fly_home(self, a: Aircraft, time_s: float) -> None:
        """Fly back to the mission area (the release position) at top speed."""
        self._release(a)
        if not a.refuelled and a.reason is None:
            a.reason = a.pending_no_slot or "no slot after re-planning"
        r = self.instance.receivers
        home = (float(r.position_m[a.index, 0]), float(r.position_m[a.index, 1]))
        arrive = self._fly(a, time_s, [home], float(r.speed_max_m_s[a.index]), State.RETURN)
        self._post(a, arrive, Event.REACH_HOME)

    def _leave_queue(self, a: Aircraft, time_s: float) -> None:
        """Re-planned to another queue: leave this one and cruise there."""
        self._release(a)
        self._fly_to_tanker(a, time_s)

    def _leave_queue_home(self, a: Aircraft, time_s: float) -> None:
        """No slot any more: leave the queue and go home."""
        self._fly_home(a, time_s)

    def _end_track(self, a: Aircraft, time_s: float) -> None:
        """Back in the mission area: the track ends."""
        position, heading, fuel = self.pose(a, time_s)
        self._cut(a, time_s)
        a.segments.append(Segment(STAND, time_s, math.inf, position, heading, 0.0,
                                  State.MISSION, fuel, 0.0))

    def _keep_course(self, a: Aircraft, time_s: float) -> None:
        """Not yet released: the new slot is flown from the release."""

    def _stand_down(self, a: Aircraft, time_s: float) -> None:
        """Not yet released and no slot: the receiver does not come to refuel."""
        a.generation += 1
        a.reason = a.pending_no_slot or "no slot after re-planning"

    def _replan(self, a: Aircraft, time_s: float) -> None:
        """Docking failed or slot missed: solve again for every receiver not yet committed."""
        slot = a.slot
        assert slot is not None
        cause = a.attempts[-1][2]
        # the docked segment ends here; the receiver flies on from beside the tanker
        position, heading, fuel = self.pose(a, time_s)
        self._cut(a, time_s)
        a.segments.append(Segment(STAND, time_s, math.inf, position, heading,
                                  0.0, State.CRUISE, fuel, 0.0))
        a.refuelled = False
        if len(a.attempts) >= MAX_ATTEMPTS:
            a.pending_no_slot = (f"{len(a.attempts)} rendezvous attempts failed "
                                 f"(last: {cause})")
        free = [b.index for b in self.aircraft
                if b.slot is not None and not b.refuelled and b.reason is None
                and b.pending_no_slot is None
                and b.state in (State.MISSION, State.CRUISE, State.WAITING)]
        if a.pending_no_slot is not None:
            self._post(a, time_s, Event.NO_SLOT)
        before = {i: self.aircraft[i].slot for i in free}
        if self.replanner is None:
            outcome = ReplanOutcome({i: None for i in free}, "", "error",
                                    "no re-planning solver given")
        else:
            outcome = self.replanner(time_s, free)
        committed = {(b.slot.tanker, b.slot.side, b.slot.passes): b.index for b in self.aircraft
                     if b.slot is not None and b.state is State.RENDEZVOUS}
        for i, new_slot in outcome.slots.items():
            key = None if new_slot is None else (new_slot.tanker, new_slot.side,
                                                 new_slot.passes)
            if new_slot is not None and key in committed:
                ids = self.instance.receivers.ids
                self.warnings.append(
                    f"re-plan at {time_s:.1f} s gives receiver {ids[i]} the slot at "
                    f"{new_slot.time_s:.1f} s that {ids[committed[key]]} is already flying to")
        self.replans.append(ReplanRecord(a.index, slot, time_s, cause, outcome,
                                         {i: s for i, s in before.items() if s is not None}))
        for i in free:
            b = self.aircraft[i]
            new = outcome.slots.get(i)
            if new is None:
                why = outcome.reasons.get(i) or (
                    f"re-plan after {cause} of {self.instance.receivers.ids[a.index]}: "
                    f"{outcome.status} ({outcome.message})")
                b.pending_no_slot = why
                if b.state is not State.WAITING:
                    b.generation += int(b is not a)
                    self._post(b, time_s, Event.NO_SLOT)
                continue
            b.slot = new
            if b is not a and b.state is State.CRUISE and b.queue == new.queue:
                continue  # flying in from the gate to its point: the new time is kept there
            if b is a or b.state is State.CRUISE:
                b.generation += int(b is not a)
                self._post(b, time_s, Event.REASSIGNED)
            elif b.state is State.MISSION:
                self._post(b, time_s, Event.REASSIGNED)

    # ------------------------------------------------------------------ tankers

    def tanker_positions(self, times_s: np.ndarray) -> np.ndarray:
        """Positions (T, K, 2) of every tanker at ``times_s``."""
        return np.stack([tanker_pose(self.tracks, k, times_s)[0]
                         for k in range(self.instance.n_tankers)], axis=1)
