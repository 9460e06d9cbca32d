"""Tanker racetracks (paper Eqs. 1–4), rendezvous points and queue points (Eq. 5).

In a tanker's own frame (centre at the origin, refuel legs along x) the rendezvous points are
``A = (-L/2, -R)`` and ``B = (L/2, R)``, the separation points ``C = (L/2, -R)`` and
``D = (-L/2, R)``. The tanker flies A→C (refuel leg), the arc C→B, B→D (refuel leg) and the
arc D→A, passing A at ``phase_s + p*T`` and B at ``phase_s + T/2 + p*T``.

Queue points Xj (j = 1..m) of rendezvous point X lie on a line outboard of the racetrack,
perpendicular to the leg, spaced ``l = 2*r + l_offset`` with X1 at distance l from X, where r
is the largest receiver turn radius.

**Approach procedure** (the route every receiver flies into X, and the one the model prices).
With ``u`` the unit vector outboard along the queue line and ``w = -rot90(u)`` the unit
vector on the side from which the tanker comes into X: the *entry line* runs inbound
(heading ``-u``) at ``r`` beside the queue centres, from the *gate* ``G = X + (m+1)*l*u + r*w``
to ``X + r*u + r*w``; there a clockwise quarter circle of radius r around ``X + r*u`` ends at
X on the tanker's heading ``-w`` (its circle touches the tanker's own turn at X from outside,
and keeps ``l_offset`` from the circle of X1). The entry line is tangent to every loiter
circle at ``Xj + r*w``, where the heading is ``-u``: a receiver holds by flying whole clockwise
circles there and goes on along the same line, so holding and moving up add no distance.
The procedure from the gate is ``(m+1)*l - r + pi*r/2`` long (:attr:`Racetracks.procedure_m`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from aar_opt.instance import Instance

SIDES = ("A", "B")
CLEARANCE_TOL_M = 1e-6

FloatArray = NDArray[np.float64]


@dataclass(frozen=True, slots=True)
class Racetracks:
    """Racetrack of every tanker, arrays of shape (K,) unless noted, SI units.

    ``points_m`` has shape (K, 4, 2): world-frame A, B, C, D of each tanker.
    ``queue_points_m`` has shape (K, 2, m, 2): queue point j of side A (0) or B (1).
    ``outboard`` (K, 2, 2) is the unit vector u of each queue (outboard along its line),
    ``gate_m`` (K, 2, 2) and ``gate_heading_rad`` (K, 2): the gate of each queue and the
    inbound heading there; ``procedure_m`` the length (m) of the procedure from a gate to its
    rendezvous point (module docstring).
    """

    leg_time_s: FloatArray
    leg_length_m: FloatArray
    turn_radius_m: FloatArray
    arc_time_s: FloatArray
    period_s: FloatArray
    phase_s: FloatArray
    center_m: FloatArray
    heading_rad: FloatArray
    points_m: FloatArray
    queue_spacing_m: float
    loiter_radius_m: float
    queue_points_m: FloatArray
    outboard: FloatArray
    gate_m: FloatArray
    gate_heading_rad: FloatArray
    procedure_m: float

    @property
    def rendezvous_m(self) -> FloatArray:
        """World-frame rendezvous points, shape (K, 2, 2): [tanker, side A/B, xy]."""
        return self.points_m[:, :2, :]

    def pass_time_s(
        self, tanker: NDArray[np.int64], side: NDArray[np.int64], passes: NDArray[np.int64]
    ) -> FloatArray:
        """Time (s) the tanker passes rendezvous point ``side`` (0 = A, 1 = B) on pass p."""
        period = self.period_s[tanker]
        return self.phase_s[tanker] + side * period / 2 + passes * period


def _rotate(points: FloatArray, heading: FloatArray) -> FloatArray:
    cos, sin = np.cos(heading), np.sin(heading)
    x, y = points[..., 0], points[..., 1]
    return np.stack([cos * x - sin * y, sin * x + cos * y], axis=-1)


def racetracks(instance: Instance) -> Racetracks:
    """Racetracks and queue points of every tanker of ``instance`` (Eqs. 1–5)."""
    t = instance.tankers
    leg_time = (t.refuel_time_s + t.operation_time_s) * t.margin  # Eq. 1
    leg_length = t.speed_m_s * leg_time  # Eq. 2
    radius = t.speed_m_s**2 / (instance.gravity_m_s2 * np.sqrt(2 * t.thrust_factor - 2))  # Eq. 3
    arc_time = np.pi * radius / t.speed_m_s  # Eq. 4
    period = 2 * (leg_time + arc_time)
    half, k = leg_length / 2, len(t)
    local = np.empty((k, 4, 2))
    local[:, 0] = np.stack([-half, -radius], axis=-1)  # A
    local[:, 1] = np.stack([half, radius], axis=-1)  # B
    local[:, 2] = np.stack([half, -radius], axis=-1)  # C
    local[:, 3] = np.stack([-half, radius], axis=-1)  # D
    points = _rotate(local, t.heading_rad[:, None]) + t.center_m[:, None, :]

    loiter_radius = float(instance.receivers.turn_radius_m.max())
    spacing = 2 * loiter_radius + instance.queue_offset_m  # Eq. 5
    m = instance.queue_points_per_side
    steps = spacing * np.arange(1, m + 1)
    queue_local = np.empty((k, 2, m, 2))
    queue_local[:, 0, :, 0] = -half[:, None]
    queue_local[:, 0, :, 1] = -radius[:, None] - steps  # outboard of A: -y
    queue_local[:, 1, :, 0] = half[:, None]
    queue_local[:, 1, :, 1] = radius[:, None] + steps  # outboard of B: +y
    queue = _rotate(queue_local, t.heading_rad[:, None, None]) + t.center_m[:, None, None, :]
    out = np.stack([np.zeros((k, 2)), np.stack([-np.ones(k), np.ones(k)], axis=1)], axis=-1)
    out = _rotate(out, t.heading_rad[:, None])  # u of each queue, (K, 2, 2)
    beside = np.stack([out[..., 1], -out[..., 0]], axis=-1)  # w = -rot90(u)
    gate = points[:, :2, :] + (m + 1) * spacing * out + loiter_radius * beside
    gate_heading = np.arctan2(-out[..., 1], -out[..., 0])
    procedure = (m + 1) * spacing - loiter_radius + np.pi * loiter_radius / 2
    for array in (leg_time, leg_length, radius, arc_time, period, points, queue, out, gate,
                  gate_heading):
        array.flags.writeable = False
    return Racetracks(
        leg_time_s=leg_time, leg_length_m=leg_length, turn_radius_m=radius, arc_time_s=arc_time,
        period_s=period, phase_s=t.phase_s, center_m=t.center_m, heading_rad=t.heading_rad,
        points_m=points, queue_spacing_m=spacing, loiter_radius_m=loiter_radius,
        queue_points_m=queue, outboard=out, gate_m=gate, gate_heading_rad=gate_heading,
        procedure_m=float(procedure),
    )


def distance_to_track_m(tracks: Racetracks, tanker: int, points_m: FloatArray) -> FloatArray:
    """Distance (m) from each world point (shape (..., 2)) to the closed racetrack of a tanker.

    The track is the two refuel legs (segments) and the two half circles at the ends.
    """
    local = _rotate(points_m - tracks.center_m[tanker], -tracks.heading_rad[tanker])
    x, y = local[..., 0], local[..., 1]
    half, radius = tracks.leg_length_m[tanker] / 2, tracks.turn_radius_m[tanker]
    legs = np.where(np.abs(x) <= half, np.abs(np.abs(y) - radius), np.inf)
    right = np.where(x >= half, np.abs(np.hypot(x - half, y) - radius), np.inf)
    left = np.where(x <= -half, np.abs(np.hypot(x + half, y) - radius), np.inf)
    # endpoints of the legs cover the boundary cases between the pieces
    corners = np.min(
        [np.hypot(x - cx, y - cy) for cx in (-half, half) for cy in (-radius, radius)], axis=0
    )
    return np.minimum.reduce([legs, right, left, corners])


@dataclass(frozen=True, slots=True)
class Clearance:
    """Clearance of the loiter circles, in metres (edge to edge, or edge to track).

    ``track_m``: smallest distance from any loiter circle to any tanker track;
    ``circles_m``: smallest distance between the edges of any two loiter circles;
    ``ok``: both at least ``required_m`` (the instance's ``queue_offset_m``).
    ``worst_track`` / ``worst_circles`` name where each minimum occurs.
    """

    track_m: float
    circles_m: float
    required_m: float
    worst_track: str
    worst_circles: str

    @property
    def ok(self) -> bool:
        """True when every loiter circle keeps at least ``required_m`` from tracks and circles."""
        return min(self.track_m, self.circles_m) >= self.required_m - CLEARANCE_TOL_M


def _queue_label(instance: Instance, flat_index: int, m: int) -> str:
    tanker, rest = divmod(flat_index, 2 * m)
    side, j = divmod(rest, m)
    return f"{instance.tankers.ids[tanker]} {SIDES[side]}{j + 1}"


def clearance(instance: Instance, tracks: Racetracks | None = None) -> Clearance:
    """Check every loiter circle against every tanker track and every other loiter circle."""
    tracks = racetracks(instance) if tracks is None else tracks
    m, r = instance.queue_points_per_side, tracks.loiter_radius_m
    centres = tracks.queue_points_m.reshape(-1, 2)
    to_track = np.stack(
        [distance_to_track_m(tracks, k, centres) for k in range(instance.n_tankers)], axis=1
    ) - r
    c, k = np.unravel_index(int(np.argmin(to_track)), to_track.shape)
    worst_track = f"circle {_queue_label(instance, int(c), m)} to track {instance.tankers.ids[k]}"
    track_m = float(to_track[c, k])
    if len(centres) > 1:
        gaps = np.hypot(*(centres[:, None, :] - centres[None, :, :]).transpose(2, 0, 1)) - 2 * r
        np.fill_diagonal(gaps, np.inf)
        a, b = np.unravel_index(int(np.argmin(gaps)), gaps.shape)
        circles_m = float(gaps[a, b])
        worst_circles = (
            f"circles {_queue_label(instance, int(a), m)} and {_queue_label(instance, int(b), m)}"
        )
    else:
        circles_m, worst_circles = float("inf"), "only one circle"
    return Clearance(
        track_m=track_m, circles_m=circles_m, required_m=instance.queue_offset_m,
        worst_track=worst_track, worst_circles=worst_circles,
    )
