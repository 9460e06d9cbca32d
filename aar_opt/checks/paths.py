"""Lengths (m) of the shortest curvature-bounded paths the validator prices (SPEC §3).

Turning at radius ``rho`` with sense ``s`` (+1 left, -1 right) from position p on heading h,
an aircraft circles the centre ``p + s rho n(h)``, ``n(h) = (-sin h, cos h)`` its left normal;
seen from that centre, a point of the circle at angle a is flown on heading ``a + s pi/2``.
A straight that leaves a circle of sense s on heading phi and touches a circle of sense e
(or reaches a point: a circle of radius 0) joins their centres by ``V = t dir(phi) - o n(phi)``
with the lateral offset ``o = (s - e) rho`` (``s rho`` for a point), so
``t = sqrt(|V|**2 - o**2)`` and ``phi = angle(V) + atan2(o, t)`` (:func:`_tangent`).

- :func:`free_start_m`: from a point on any heading to a pose (``travel = "euclidean"``),
  found as the path from the pose, heading reversed, to the point: a turn and a straight,
  or two turns of opposite sense (the second circle 2 rho from the first, through the
  point), both senses and both placements of the second circle tried.
- :func:`dubins_m`: from a pose to a pose (``travel = "dubins"``): turn-straight-turn with
  the four sense pairs, and turn-turn-turn of one sense outside and the other in the middle,
  both placements of the middle circle; the shortest kept.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

TWO_PI = 2 * np.pi
FULL_TURN_TOL_RAD = 1e-9  # a turn this close to 2 pi is the round-off of no turn at all
SENSES = (1.0, -1.0)


def _arc(angle: FloatArray) -> FloatArray:
    """Turn (rad) in [0, 2 pi) that takes a heading by ``angle`` in the sense flown."""
    turn = np.mod(angle, TWO_PI)
    return np.where(turn > TWO_PI - FULL_TURN_TOL_RAD, 0.0, turn)


def _centre(x: FloatArray, y: FloatArray, heading: FloatArray, rho: FloatArray, sense: float
            ) -> tuple[FloatArray, FloatArray]:
    return x - sense * rho * np.sin(heading), y + sense * rho * np.cos(heading)


def _tangent(vx: FloatArray, vy: FloatArray, offset: FloatArray
             ) -> tuple[FloatArray, FloatArray, BoolArray]:
    """Straight length, its heading and whether it exists, for centres ``V`` apart."""
    square = vx * vx + vy * vy - offset * offset
    t = np.sqrt(np.maximum(square, 0.0))
    return t, np.arctan2(vy, vx) + np.arctan2(offset, t), square >= 0


def _circle_through(cx: FloatArray, cy: FloatArray, px: FloatArray, py: FloatArray,
                    apart: FloatArray, radius: FloatArray, side: float
                    ) -> tuple[FloatArray, FloatArray, BoolArray]:
    """Centre ``apart`` from (cx, cy) and ``radius`` from (px, py), left (+1) or right (-1) of
    the line from c to p; and whether it exists."""
    vx, vy = px - cx, py - cy
    d = np.hypot(vx, vy)
    with np.errstate(divide="ignore", invalid="ignore"):
        along = (apart * apart - radius * radius + d * d) / (2 * d)
        across = np.sqrt(np.maximum(apart * apart - along * along, 0.0))
        ux, uy = vx / d, vy / d
    ok = (d > 0) & (d >= np.abs(apart - radius)) & (d <= apart + radius)
    return cx + along * ux - side * across * uy, cy + along * uy + side * across * ux, ok


def _to_point_m(x: FloatArray, y: FloatArray, heading: FloatArray, px: FloatArray,
                py: FloatArray, rho: FloatArray) -> FloatArray:
    """Shortest path from pose (x, y, heading) to point (px, py), any final heading."""
    best = np.full(np.broadcast(x, px, rho).shape, np.inf)
    for s in SENSES:
        cx, cy = _centre(x, y, heading, rho, s)
        t, phi, ok = _tangent(px - cx, py - cy, s * rho)
        best = np.minimum(best, np.where(ok, rho * _arc(s * (phi - heading)) + t, np.inf))
        for side in SENSES:
            mx, my, ok = _circle_through(cx, cy, px, py, 2 * rho, rho, side)
            switch = np.arctan2(my - cy, mx - cx) + s * np.pi / 2
            end = np.arctan2(py - my, px - mx) - s * np.pi / 2
            length = rho * (_arc(s * (switch - heading)) + _arc(-s * (end - switch)))
            best = np.minimum(best, np.where(ok, length, np.inf))
    return best


def free_start_m(start_m: FloatArray, gate_m: FloatArray, gate_heading_rad: FloatArray,
                 rho_m: FloatArray) -> FloatArray:
    """Shortest path (m) from each start point on any heading to each gate pose, (n, P).

    ``start_m`` (n, 2) and ``rho_m`` (n,) per receiver, ``gate_m`` (P, 2) and
    ``gate_heading_rad`` (P,) per gate.
    """
    return _to_point_m(gate_m[None, :, 0], gate_m[None, :, 1], gate_heading_rad[None, :] + np.pi,
                       start_m[:, None, 0], start_m[:, None, 1], rho_m[:, None])


def dubins_m(start_m: FloatArray, start_heading_rad: FloatArray, gate_m: FloatArray,
             gate_heading_rad: FloatArray, rho_m: FloatArray) -> FloatArray:
    """Shortest Dubins path (m) from each start pose to each gate pose, (n, P).

    ``start_m`` (n, 2), ``start_heading_rad`` and ``rho_m`` (n,) per receiver; ``gate_m``
    (P, 2) and ``gate_heading_rad`` (P,) per gate.
    """
    x, y, h0 = start_m[:, None, 0], start_m[:, None, 1], start_heading_rad[:, None]
    gx, gy, h1 = gate_m[None, :, 0], gate_m[None, :, 1], gate_heading_rad[None, :]
    rho = rho_m[:, None]
    best = np.full(np.broadcast(x, gx).shape, np.inf)
    for s in SENSES:
        sx, sy = _centre(x, y, h0, rho, s)
        for e in SENSES:
            ex, ey = _centre(gx, gy, h1, rho, e)
            t, phi, ok = _tangent(ex - sx, ey - sy, (s - e) * rho)
            length = rho * (_arc(s * (phi - h0)) + _arc(e * (h1 - phi))) + t
            best = np.minimum(best, np.where(ok, length, np.inf))
        ex, ey = _centre(gx, gy, h1, rho, s)
        for side in SENSES:
            mx, my, ok = _circle_through(sx, sy, ex, ey, 2 * rho, 2 * rho, side)
            first = np.arctan2(my - sy, mx - sx) + s * np.pi / 2
            second = np.arctan2(my - ey, mx - ex) + s * np.pi / 2
            length = rho * (_arc(s * (first - h0)) + _arc(-s * (second - first))
                            + _arc(s * (h1 - second)))
            best = np.minimum(best, np.where(ok, length, np.inf))
    return best
