"""Event engine: flies every receiver through the state table, with exact event times.

Transitions happen at events computed exactly (arrival at a point, a circle complete, the
slot time); the motion between events is a list of :class:`~aar_opt.sim.kinematics.Segment`
pieces, sampled afterwards on a fixed grid. Each receiver flies the route and hold the model
priced for its slot (:func:`aar_opt.sim.controller.plan_flight`). A receiver meeting its
tanker more than :data:`SLOT_TOL_S` away from the slot time (it was released too late for
it, say) has missed it and, like a failed docking, goes back to a queue while the plan for
all receivers not yet committed is solved again (:mod:`aar_opt.sim.replan`); re-planned
receivers fly Dubins paths from where they are, as the re-plan prices them.
"""

from __future__ import annotations

import dataclasses
import heapq
import itertools
import logging
import math

from aar_opt.geometry import Racetracks
from aar_opt.instance import Instance
from aar_opt.sim.controller import QueueLayout, plan_flight, queue_layouts
from aar_opt.sim.kinematics import DOCKED, LINE, STAND, Segment, arc, path_segments
from aar_opt.sim.machine import Event, State, next_state
from aar_opt.sim.records import (
    Aircraft,
    LogEntry,
    Replanner,
    ReplanOutcome,
    ReplanRecord,
    Slot,
)
from aar_opt.travel import free_heading_path

logger = logging.getLogger(__name__)

SLOT_TOL_S = 1.0
MAX_ATTEMPTS = 4
Point = tuple[float, float]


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

    def _append(self, a: Aircraft, segments: list[Segment]) -> float:
        """Append segments (headings kept continuous); returns the end time."""
        for seg in segments:
            last = a.segments[-1].heading_rad if a.segments else seg.heading_rad
            turn = (seg.heading_rad - last + math.pi) % (2 * math.pi) - math.pi
            if seg.kind == LINE:
                seg = dataclasses.replace(seg, heading_rad=last + turn)
            a.segments.append(seg)
        return a.segments[-1].t1_s

    def _straight(self, a: Aircraft, time_s: float, target: Point, state: State) -> float:
        """Fly straight to ``target`` at the plan's cruise speed; returns the arrival time."""
        position, heading, fuel = self.pose(a, time_s)
        self._cut(a, time_s)
        length = math.hypot(target[0] - position[0], target[1] - position[1])
        if length < 1e-9:
            return time_s
        assert a.plan is not None
        speed = a.plan.speed_m_s
        direction = math.atan2(target[1] - position[1], target[0] - position[0])
        k = float(self.instance.receivers.range_m_per_kg[a.index])
        return self._append(a, [Segment(LINE, time_s, time_s + length / speed, position,
                                        direction, speed, state, fuel, -speed / k)])

    def _final_turn(self, a: Aircraft, time_s: float, layout: QueueLayout) -> float:
        """The clockwise quarter circle from the end of the entry line into X."""
        assert a.plan is not None and a.slot is not None
        position, heading, fuel = self.pose(a, time_s)
        self._cut(a, time_s)
        k = float(self.instance.receivers.range_m_per_kg[a.index])
        seg = arc(time_s, position, heading, layout.turn_center(), -math.pi / 2,
                  a.plan.speed_m_s, State.RENDEZVOUS, fuel, a.plan.speed_m_s / k)
        return self._append(a, [dataclasses.replace(seg, tanker=a.slot.tanker, low=True)])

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
        """Cruise: fly the priced route to the slot's gate at the plan's speed."""
        self._release(a)
        slot = a.slot
        assert slot is not None
        r = self.instance.receivers
        position, heading, fuel = self.pose(a, time_s)
        self._cut(a, time_s)
        travel = "dubins" if a.replanned else self.instance.travel
        a.planned_for = slot
        a.plan = plan = plan_flight(self.instance, self.tracks, a.index, slot.queue,
                                    slot.time_s, time_s, position, heading, travel)
        if not plan.feasible:
            self.warnings.append(
                f"receiver {r.ids[a.index]}: cannot reach its slot at {slot.time_s:.1f} s from "
                f"{time_s:.1f} s (earliest {plan.arrival_s:.1f} s); flying there flat out")
        k = float(r.range_m_per_kg[a.index])
        at_gate = self._append(a, path_segments(plan.approach, time_s, plan.speed_m_s,
                                                State.CRUISE, fuel, k))
        if plan.circles:
            self._post(a, at_gate, Event.REACH_GATE)
            return
        layout = self.layouts[slot.queue]
        end = self._straight(a, at_gate, layout.turn_start(), State.CRUISE)
        self._post(a, self._final_turn(a, end, layout), Event.REACH_RENDEZVOUS)

    def _enter_queue(self, a: Aircraft, time_s: float) -> None:
        """At the gate: take the point behind the last one in use and fly in to it."""
        slot, plan = a.slot, a.plan
        assert slot is not None and plan is not None
        layout = self.layouts[slot.queue]
        point = 1 + max(self.claims[slot.queue], default=0)
        if point > layout.gate_index:
            self.warnings.append(
                f"receiver {self.instance.receivers.ids[a.index]}: queue "
                f"{'AB'[layout.side]} of tanker {self.instance.tankers.ids[layout.tanker]} "
                f"full at {time_s:.1f} s; holding at the gate")
            point = layout.gate_index
        self._claim(a, slot.queue, point)
        a.entry_point = a.entry_point or point
        a.circles_left = plan.circles
        self._post(a, self._straight(a, time_s, layout.entry(point), State.CRUISE),
                   Event.REACH_POINT)

    def _loiter(self, a: Aircraft, time_s: float) -> None:
        """Fly one full clockwise circle around the current queue point."""
        assert a.plan is not None
        layout = self.layouts[a.queue]
        speed = 2 * math.pi * layout.radius_m / a.plan.period_s
        position, heading, fuel = self.pose(a, time_s)
        self._cut(a, time_s)
        seg = arc(time_s, position, heading, layout.center(a.point), -2 * math.pi, speed,
                  State.WAITING, fuel, float(self.instance.receivers.loiter_burn_kg_s[a.index]))
        self._post(a, self._append(a, [dataclasses.replace(seg, low=True)]), Event.CIRCLE_DONE)

    def _decide(self, a: Aircraft, time_s: float) -> None:
        """The velocity decision: move up two, one, hold another circle, or depart."""
        a.circles += 1
        a.circles_left -= 1
        slot = a.slot
        if a.pending_no_slot is not None or slot is None:
            self._post(a, time_s, Event.NO_SLOT)
            return
        if slot.queue != a.queue or slot != a.planned_for:
            self._post(a, time_s, Event.REASSIGNED)
            return
        if a.circles_left <= 0:
            self._post(a, time_s, Event.DEPART)
            return
        used = self.claims[a.queue]
        for target in (a.point - 2, a.point - 1):
            if target >= 1 and not any(p in used for p in range(target, a.point)):
                a.move_to = target
                self._post(a, time_s, Event.MOVE_UP)
                return
        self._post(a, time_s, Event.HOLD)

    def _move_up(self, a: Aircraft, time_s: float) -> None:
        """Fly forward along the entry line to a freed point."""
        layout = self.layouts[a.queue]
        self._claim(a, a.queue, a.move_to)
        self._post(a, self._straight(a, time_s, layout.entry(a.point), State.WAITING),
                   Event.REACH_POINT)

    def _fly_in(self, a: Aircraft, time_s: float) -> None:
        """Leave the queue along the entry line and the final turn, meeting the tanker on time."""
        layout = self.layouts[a.queue]
        self._release(a)
        end = self._straight(a, time_s, layout.turn_start(), State.RENDEZVOUS)
        self._post(a, self._final_turn(a, end, layout), Event.REACH_RENDEZVOUS)

    def _dock(self, a: Aircraft, time_s: float) -> None:
        """Join the tanker; a failed docking or a missed slot re-plans, else refuel the leg."""
        slot = a.slot
        assert slot is not None
        r, t = self.instance.receivers, self.instance.tankers
        _, _, fuel = self.pose(a, time_s)
        a.arrival_s, a.fuel_at_refuel_kg = time_s, fuel
        if not a.attempts:
            a.first_arrival_s, a.first_fuel_kg = time_s, fuel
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
                                      tanker=slot.tanker, low=True))
            self._post(a, time_s + duration, Event.DOCK_FAILED)
            return
        a.attempts.append((slot, time_s, "refuelled"))
        leg = float(self.tracks.leg_time_s[slot.tanker])
        rate = float(r.capacity_kg[a.index] / t.refuel_time_s[slot.tanker])
        a.segments.append(Segment(DOCKED, time_s, time_s + leg, position, heading,
                                  float(t.speed_m_s[slot.tanker]), State.REFUELING, fuel, rate,
                                  fuel_cap_kg=float(r.capacity_kg[a.index]),
                                  tanker=slot.tanker, low=True))
        a.refuelled = True
        self._post(a, time_s + leg, Event.REFUEL_DONE)

    def _fly_home(self, a: Aircraft, time_s: float) -> None:
        """Fly back to the mission area (the release position) at top speed."""
        self._release(a)
        if not a.refuelled and a.reason is None:
            a.reason = a.pending_no_slot or "no slot after re-planning"
        r = self.instance.receivers
        position, heading, fuel = self.pose(a, time_s)
        self._cut(a, time_s)
        home = (float(r.position_m[a.index, 0]), float(r.position_m[a.index, 1]))
        path = free_heading_path(position, heading, float(r.turn_radius_m[a.index]), home)
        segments = path_segments(path, time_s, float(r.speed_max_m_s[a.index]), State.RETURN,
                                 fuel, float(r.range_m_per_kg[a.index]))
        self._post(a, self._append(a, segments) if segments else time_s, Event.REACH_HOME)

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
        ids = self.instance.receivers.ids
        for i in free:
            b = self.aircraft[i]
            b.replanned = True
            new = outcome.slots.get(i)
            if b.replan_cause is None and (b is a or new != b.slot):
                b.replan_cause = (cause if b is a else
                                  f"re-planned at {time_s:.1f} s after {cause} of {ids[a.index]}")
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
            if b is a or b.state is State.CRUISE:
                b.generation += int(b is not a)
                self._post(b, time_s, Event.REASSIGNED)
            elif b.state is State.MISSION:
                self._post(b, time_s, Event.REASSIGNED)
