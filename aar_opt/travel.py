"""Path lengths from each receiver's release pose to the rendezvous points (metres).

Two travel models, both vectorised over receivers × points:

- ``euclidean``: the straight line;
- ``dubins``: the shortest curvature-bounded path from the release position and heading,
  with the receiver's turn radius, to the point with a free final heading. Such a path is a
  turn followed by a straight line (CS) or, for points close beside the start, two turns in
  opposite directions (CC); every candidate of both kinds is computed and the shortest kept.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from aar_opt.instance import Instance

FloatArray = NDArray[np.float64]
TWO_PI = 2 * np.pi


def euclidean_m(start_m: FloatArray, targets_m: FloatArray) -> FloatArray:
    """Straight-line distances (m), shape (n, P), from start (n, 2) to targets (P, 2)."""
    delta = targets_m[None, :, :] - start_m[:, None, :]
    return np.hypot(delta[..., 0], delta[..., 1])


def _turn_straight(x: FloatArray, y: FloatArray, rho: FloatArray) -> FloatArray:
    """Length of the left-turn-then-straight path to local (x, y); inf where not possible.

    Start at the origin heading +x; the left turning circle has centre (0, rho). After turning
    by theta the position is c + rho*(sin θ, -cos θ) and the point must lie ahead on the
    tangent: (x, y) - c = Rot(θ)·(t, -rho) with t >= 0, so t = sqrt(|v|² - rho²) and
    θ = atan2(v) + atan2(rho, t).
    """
    vx, vy = x, y - rho
    dc2 = vx * vx + vy * vy
    t = np.sqrt(np.maximum(dc2 - rho * rho, 0.0))
    theta = np.mod(np.arctan2(vy, vx) + np.arctan2(rho, t), TWO_PI)
    return np.where(dc2 >= rho * rho, rho * theta + t, np.inf)


def _turn_turn(x: FloatArray, y: FloatArray, rho: FloatArray) -> FloatArray:
    """Length of the shortest left-then-right two-arc path to local (x, y); inf if none.

    After a left arc α the right circle's centre is c1 + 2·rho·u with u = (sin α, -cos α);
    the point must lie on that circle: v·u = (|v|² + 3rho²) / (4 rho |v|) · |v|, with
    v = (x, y) - c1. Both roots of α are tried, and the clockwise arc β to the point.
    """
    vx, vy = x, y - rho
    dc = np.hypot(vx, vy)
    with np.errstate(divide="ignore", invalid="ignore"):
        cos_arg = (dc * dc + 3 * rho * rho) / (4 * rho * dc)
    feasible = cos_arg <= 1.0
    spread = np.arccos(np.clip(cos_arg, -1.0, 1.0))
    best = np.full(np.broadcast(x, rho).shape, np.inf)
    for sign in (-1.0, 1.0):
        psi = np.arctan2(vy, vx) + sign * spread  # direction of u
        alpha = np.mod(psi + np.pi / 2, TWO_PI)
        c2x, c2y = 2 * rho * np.cos(psi), rho + 2 * rho * np.sin(psi)
        start_angle = psi + np.pi  # where the first arc ends, seen from c2
        end_angle = np.arctan2(y - c2y, x - c2x)
        beta = np.mod(start_angle - end_angle, TWO_PI)
        best = np.minimum(best, np.where(feasible, rho * (alpha + beta), np.inf))
    return best


def dubins_free_heading_m(
    start_m: FloatArray, heading_rad: FloatArray, radius_m: FloatArray, targets_m: FloatArray
) -> FloatArray:
    """Shortest Dubins path lengths (m), shape (n, P), to targets with free final heading.

    ``start_m`` (n, 2), ``heading_rad`` (n,), ``radius_m`` (n,), ``targets_m`` (P, 2).
    """
    delta = targets_m[None, :, :] - start_m[:, None, :]
    cos, sin = np.cos(heading_rad)[:, None], np.sin(heading_rad)[:, None]
    x = cos * delta[..., 0] + sin * delta[..., 1]  # along the heading
    y = -sin * delta[..., 0] + cos * delta[..., 1]  # to the left
    rho = np.broadcast_to(radius_m[:, None], x.shape)
    candidates = [
        _turn_straight(x, y, rho),
        _turn_straight(x, -y, rho),  # right turn: mirror image
        _turn_turn(x, y, rho),
        _turn_turn(x, -y, rho),
    ]
    return np.minimum.reduce(candidates)


def path_lengths_m(instance: Instance, targets_m: FloatArray) -> FloatArray:
    """Path length (m), shape (n, P), of every receiver to every target by the instance's travel."""
    r = instance.receivers
    if instance.travel == "dubins":
        return dubins_free_heading_m(r.position_m, r.heading_rad, r.turn_radius_m, targets_m)
    return euclidean_m(r.position_m, targets_m)
