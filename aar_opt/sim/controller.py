"""Queue geometry and the velocity controller of the waiting receivers (paper Sec. IV.C).

**Queue layout.** For the queue of rendezvous point X, ``u`` is the unit vector outboard
along the line of queue points (Xj = X + j*l*u) and ``w = -rot90(u)`` the unit vector beside
it, on the side from which the tanker comes into X. Loiter circles of radius r are flown
clockwise around Xj, entered and left at the point ``Xj + r*w`` where the heading is ``-u``
(inboard), so a whole number of circles returns the heading to its start.

- **Entry**: holders cruise to the queue's gate ``X + (m+1)*l*u + r*w`` and fly inboard along
  the line ``r`` beside the centres to their point. Points are taken at the back of the queue
  (one past the highest point in use), so the way in passes only free circles. The plan's
  queue point counts only receivers served earlier; a late arrival served early would find
  its point taken by an early arrival served later, so the simulation keeps arrival order in
  space and lets receivers leave from any point.
- **Moving up** (Fig. 3b, Fig. 7): along the same line from ``Xj + r*w`` to ``Xj' + r*w``,
  one or two points, only through free points.
- **Departure lane**: from ``Xj + r*w`` straight out to ``Xj + l*w``, inboard along the lane
  ``l`` beside the centres to ``X + l*w`` and along the tanker's direction into X. The lane keeps
  ``l - r = r + l_offset`` from every loiter circle, so a receiver leaves from any point
  without crossing the circles ahead of it.

**Velocity controller.** Decisions are taken only when a circle is complete (a full circle
before any other move). With ``R`` seconds left until the slot time, the controller splits
``R`` into ``N`` whole circles of period in ``[2πr/v_max, 2πr/v_min]`` and the straight legs
still to fly (length ``D``, time in ``[D/v_max, D/v_min]``), taking the fewest circles, i.e.
the slowest legs: cruise fuel depends on distance only and holding fuel on time only, so this
holds the least. It moves up two points, else one, when those points are free (a point is
freed when its receiver departs for the rendezvous — the head of the queue leaving — or
moves up itself) and the move still leaves a whole circle there and an on-time arrival
(else it stays: Fig. 7), and departs when no further circle fits.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from aar_opt.geometry import Racetracks

FloatArray = NDArray[np.float64]
Point = tuple[float, float]
EPS_S = 1e-9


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
        """Index of the gate: one past the last queue point."""
        return self.points + 1

    def _at(self, along: float, beside: float) -> Point:
        return (self.point_m[0] + along * self.out[0] + beside * self.beside[0],
                self.point_m[1] + along * self.out[1] + beside * self.beside[1])

    def center(self, j: int) -> Point:
        """Centre of queue point j (j >= 1)."""
        return self._at(j * self.spacing_m, 0.0)

    def entry(self, j: int) -> Point:
        """Where circles around point j start and end (heading inboard)."""
        return self._at(j * self.spacing_m, self.radius_m)

    def gate(self) -> Point:
        """The queue's entry gate, beyond the last point."""
        return self.entry(self.gate_index)

    def lane(self, j: int) -> list[Point]:
        """Corners of the departure lane from point j to the rendezvous point (excluding start)."""
        return [self._at(j * self.spacing_m, self.spacing_m), self._at(0.0, self.spacing_m),
                self.point_m]

    def lane_length_m(self, j: int) -> float:
        """Length (m) of the departure lane from point j."""
        return (self.spacing_m - self.radius_m) + j * self.spacing_m + self.spacing_m


def queue_layouts(tracks: Racetracks, points: int) -> list[QueueLayout]:
    """Layouts of every queue, indexed 2k + side."""
    layouts = []
    for k in range(len(tracks.period_s)):
        for side in (0, 1):
            x = tracks.rendezvous_m[k, side]
            first = tracks.queue_points_m[k, side, 0]
            out = (first - x) / np.hypot(*(first - x))
            beside = (out[1], -out[0])  # -rot90(out)
            layouts.append(QueueLayout(
                tanker=k, side=side, point_m=(float(x[0]), float(x[1])),
                out=(float(out[0]), float(out[1])),
                beside=(float(beside[0]), float(beside[1])), spacing_m=tracks.queue_spacing_m,
                radius_m=tracks.loiter_radius_m, points=points,
            ))
    return layouts


@dataclass(frozen=True, slots=True)
class Split:
    """How to fill ``R`` seconds: ``circles`` whole circles of ``period_s`` each, then the
    straight legs in ``legs_s``. ``on_time`` is False when no split within the bounds exists
    (the nearest one is returned)."""

    circles: int
    period_s: float
    legs_s: float
    on_time: bool


def split_hold(
    remaining_s: float, legs_m: float, v_min: float, v_max: float, radius_m: float,
    min_circles: int,
) -> Split:
    """Fewest whole circles (at least ``min_circles``) and slowest legs that fill ``remaining_s``.

    Circles have period in ``[2πr/v_max, 2πr/v_min]``, the legs of length ``legs_m`` take a
    time in ``[legs_m/v_max, legs_m/v_min]``.
    """
    p_min, p_max = 2 * math.pi * radius_m / v_max, 2 * math.pi * radius_m / v_min
    f_min, f_max = legs_m / v_max, legs_m / v_min
    if min_circles == 0 and f_min - EPS_S <= remaining_s <= f_max + EPS_S:
        return Split(0, p_max, min(max(remaining_s, f_min), f_max), True)
    lo = max(min_circles, 1, math.ceil((remaining_s - f_max) / p_max - 1e-9))
    hi = math.floor((remaining_s - f_min) / p_min + 1e-9)
    if lo <= hi:
        legs = min(f_max, remaining_s - lo * p_min)
        return Split(lo, (remaining_s - legs) / lo, legs, True)
    if remaining_s - f_min < max(min_circles, 1) * p_min:
        # too little time: fastest possible
        n = max(min_circles, 0)
        return Split(n, p_min, f_min, False)
    n = max(lo - 1, 1)
    return Split(n, p_max, f_max, False)
