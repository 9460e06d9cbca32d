"""Queue layout and the flight plan of each receiver (paper Sec. IV.C, SPEC §8).

**Queue layout** (:class:`QueueLayout`): the geometry of :mod:`aar_opt.geometry` for one
queue. ``u`` is outboard along the line of queue points, ``w = -rot90(u)`` beside it on the
side the tanker comes from; the entry line runs inbound at ``r`` beside the centres and
touches each loiter circle at ``entry(j) = Xj + r*w``; the gate is ``entry(m + 1)``. From
``entry(j)`` the way in is ``j*l - r`` along the line and the final quarter circle into X.

**Flight plan** (:func:`plan_flight`). At release (or after a re-plan) a receiver fixes the
route it flies (:func:`aar_opt.travel.approach_path` to the gate, then the procedure), its
hold and number of whole circles (:func:`aar_opt.slots.hold_s`, as the model prices it) and
one cruise speed ``v = d / (tau - t - hold)`` for every straight and turn of the route.
Circles last ``hold / N`` each. Cruise fuel depends on distance only and holding fuel on time
only, so the fuel at refuel start is phi whatever the order of circles and moves.

**Velocity decision** (Fig. 7). Decisions are taken when a circle is complete: with circles
left, the receiver moves up two points, else one, when those points are free (freed when their
receiver departs or moves up), flying the entry line at its cruise speed, which leaves its
arrival time unchanged; otherwise it flies another circle where it is. With no circle left it
departs along the entry line. Points are taken at the back of the queue (one past the highest
in use), so arrival order is kept in space; a receiver may leave from any point (the entry
line is flown at its cruise level, above the circles: :mod:`aar_opt.sim.separation`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from aar_opt.geometry import Racetracks
from aar_opt.instance import Instance
from aar_opt.slots import hold_s
from aar_opt.travel import Path, approach_path

Point = tuple[float, float]
SPEED_TOL = 1e-9


@dataclass(frozen=True, slots=True)
class QueueLayout:
    """Geometry of one queue (tanker, side): rendezvous point, directions, spacing, radius."""

    tanker: int
    side: int
    point_m: Point
    out: Point
    beside: Point
    spacing_m: float
    radius_m: float
    points: int

    @property
    def gate_index(self) -> int:
        """Index of the gate: one past the last queue point (its circle takes an overflow)."""
        return self.points + 1

    @property
    def inbound_rad(self) -> float:
        """Heading along the entry line, towards the rendezvous point (-u)."""
        return math.atan2(-self.out[1], -self.out[0])

    def _at(self, along: float, beside: float) -> Point:
        return (self.point_m[0] + along * self.out[0] + beside * self.beside[0],
                self.point_m[1] + along * self.out[1] + beside * self.beside[1])

    def center(self, j: int) -> Point:
        """Centre of queue point j (j >= 1)."""
        return self._at(j * self.spacing_m, 0.0)

    def entry(self, j: int) -> Point:
        """Where the entry line touches the circle of point j (heading inbound there)."""
        return self._at(j * self.spacing_m, self.radius_m)

    def turn_start(self) -> Point:
        """End of the entry line, where the final quarter circle into X begins."""
        return self._at(self.radius_m, self.radius_m)

    def turn_center(self) -> Point:
        """Centre of the final quarter circle."""
        return self._at(self.radius_m, 0.0)

    def inbound_m(self, j: int) -> float:
        """Length (m) from ``entry(j)`` along the entry line and the final turn into X."""
        return j * self.spacing_m - self.radius_m + math.pi * self.radius_m / 2


def queue_layouts(tracks: Racetracks, points: int) -> list[QueueLayout]:
    """Layouts of every queue, indexed 2k + side."""
    layouts = []
    for k in range(len(tracks.period_s)):
        for side in (0, 1):
            x, out = tracks.rendezvous_m[k, side], tracks.outboard[k, side]
            layouts.append(QueueLayout(
                tanker=k, side=side, point_m=(float(x[0]), float(x[1])),
                out=(float(out[0]), float(out[1])), beside=(float(out[1]), float(-out[0])),
                spacing_m=tracks.queue_spacing_m, radius_m=tracks.loiter_radius_m,
                points=points,
            ))
    return layouts


@dataclass(frozen=True, slots=True)
class FlightPlan:
    """How a receiver flies to a slot from ``start_s``: the approach, one cruise speed, the
    hold split into ``circles`` whole circles of ``period_s``. ``feasible`` is False when the
    slot cannot be met (the plan then flies flat out without holding and arrives late)."""

    approach: Path
    route_m: float
    speed_m_s: float
    hold_s: float
    circles: int
    period_s: float
    feasible: bool
    arrival_s: float


def plan_flight(
    instance: Instance, tracks: Racetracks, receiver: int, queue: int, slot_s: float,
    start_s: float, position: Point, heading_rad: float, travel: str,
) -> FlightPlan:
    """The flight of ``receiver`` from ``position`` at ``start_s`` to its slot at ``slot_s``."""
    r = instance.receivers
    v_min, v_max = float(r.speed_min_m_s[receiver]), float(r.speed_max_m_s[receiver])
    path = approach_path(tracks, queue, position, heading_rad,
                         float(r.turn_radius_m[receiver]), travel)
    route = path.length_m + tracks.procedure_m
    index = np.array([receiver])
    hold, circles = hold_s(instance, tracks, index, np.array([start_s + route / v_min]),
                           np.array([slot_s]))
    cruise_s = slot_s - start_s - float(hold[0])
    speed = route / cruise_s if cruise_s > 0 else math.inf
    if speed <= v_max * (1 + SPEED_TOL):
        n = int(circles[0])
        return FlightPlan(path, route, min(max(speed, v_min), v_max), float(hold[0]), n,
                          float(hold[0]) / n if n else 0.0, True, slot_s)
    return FlightPlan(path, route, v_max, 0.0, 0, 0.0, False, start_s + route / v_max)
