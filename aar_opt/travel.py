"""The route each receiver flies to a rendezvous point, and its length (metres).

A receiver reaches rendezvous point X by its queue's approach procedure
(:mod:`aar_opt.geometry`): it flies to the queue's gate G, arriving on the inbound heading of
the entry line, then the procedure (entry line and quarter circle, ``procedure_m`` long) into
X. The route length ``d(i, X)`` is the approach to the gate plus the procedure; the model
prices it (SPEC §3) and the simulation flies it, both through :func:`approach_paths`.

The approach to the gate, by the instance's travel:

- ``euclidean``: the receiver leaves its mission on any heading (the straight-line model does
  not use the release heading): a straight line joining the entry line with a turn of the
  receiver's turn radius (or, for a gate close beside the start, two turns). This is the
  shortest curvature-bounded path from a free start heading to the gate pose, computed as
  the free-heading path flown backwards from the gate.
- ``dubins``: the shortest Dubins path (turn radius, start heading) from the release pose
  to the gate pose: the six words LSL, RSR, LSR, RSL, RLR, LRL, the shortest kept.

Every turn is flown at the receiver's own turn radius; the procedure's at the loiter radius,
at least every receiver's. Paths are described by a *word* (pieces ``L``, ``R``, ``S``) and
the amount of each piece: radians for turns, metres for straights.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from aar_opt.geometry import Racetracks
from aar_opt.instance import Instance

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
TWO_PI = 2 * np.pi

#: words of the free-heading paths (turn then straight, two turns), flown from the start
FREE_WORDS = ("LS", "RS", "LR", "RL")
#: the six Dubins words between two poses
DUBINS_WORDS = ("LSL", "RSR", "LSR", "RSL", "RLR", "LRL")
# a turn this close to 2 pi is the round-off of no turn at all: where a straight between two
# circles shrinks to nothing its heading comes from the square root of a round-off, ~1e-8 rad
FULL_TURN_TOL_RAD = 1e-6
# a straight whose squared length (in radii) is this far below 0 is the round-off of none:
# it arises only for circles within a few radii of each other, where round-off is ~1e-15
TANGENT_TOL = 1e-9


def euclidean_m(start_m: FloatArray, targets_m: FloatArray) -> FloatArray:
    """Straight-line distances (m), shape (n, P), from start (n, 2) to targets (P, 2)."""
    delta = targets_m[None, :, :] - start_m[:, None, :]
    return np.hypot(delta[..., 0], delta[..., 1])


def _mod(angle: FloatArray) -> FloatArray:
    return np.mod(angle, TWO_PI)


def _arc(angle: FloatArray) -> FloatArray:
    """Turn (rad) in [0, 2 pi) flown to change a heading by ``angle``; a turn within
    :data:`FULL_TURN_TOL_RAD` of a full circle is the round-off of no turn at all."""
    turn = _mod(angle)
    return np.where(turn > TWO_PI - FULL_TURN_TOL_RAD, 0.0, turn)


def _turn_straight(x: FloatArray, y: FloatArray, rho: FloatArray) -> tuple[FloatArray, ...]:
    """Left turn then straight to local (x, y): (length, turn angle, straight); inf if none.

    Start at the origin heading +x; the left turning circle has centre (0, rho). After turning
    by theta the position is c + rho*(sin θ, -cos θ) and the point must lie ahead on the
    tangent: (x, y) - c = Rot(θ)·(t, -rho) with t >= 0, so t = sqrt(|v|² - rho²) and
    θ = atan2(v) + atan2(rho, t).
    """
    vx, vy = x, y - rho
    dc2 = vx * vx + vy * vy
    t = np.sqrt(np.maximum(dc2 - rho * rho, 0.0))
    theta = _arc(np.arctan2(vy, vx) + np.arctan2(rho, t))
    return np.where(dc2 >= rho * rho, rho * theta + t, np.inf), theta, t


def _turn_turn(x: FloatArray, y: FloatArray, rho: FloatArray) -> tuple[FloatArray, ...]:
    """Shortest left-then-right two-arc path to local (x, y): (length, alpha, beta); inf if none.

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
    shape = np.broadcast(x, rho).shape
    best, best_a, best_b = np.full(shape, np.inf), np.zeros(shape), np.zeros(shape)
    for sign in (-1.0, 1.0):
        psi = np.arctan2(vy, vx) + sign * spread  # direction of u
        alpha = _arc(psi + np.pi / 2)
        c2x, c2y = 2 * rho * np.cos(psi), rho + 2 * rho * np.sin(psi)
        start_angle = psi + np.pi  # where the first arc ends, seen from c2
        end_angle = np.arctan2(y - c2y, x - c2x)
        beta = _arc(start_angle - end_angle)
        length = np.where(feasible, rho * (alpha + beta), np.inf)
        better = length < best
        best = np.where(better, length, best)
        best_a, best_b = np.where(better, alpha, best_a), np.where(better, beta, best_b)
    return best, best_a, best_b


def _local(start_m: FloatArray, heading_rad: FloatArray, targets_m: FloatArray
           ) -> tuple[FloatArray, FloatArray]:
    """Targets (..., 2) in the frame of the start (along the heading, to its left)."""
    dx, dy = targets_m[..., 0] - start_m[..., 0], targets_m[..., 1] - start_m[..., 1]
    cos, sin = np.cos(heading_rad), np.sin(heading_rad)
    return cos * dx + sin * dy, -sin * dx + cos * dy


def free_heading_paths(x: FloatArray, y: FloatArray, rho: FloatArray
                       ) -> tuple[FloatArray, IntArray, FloatArray]:
    """Shortest path from the origin heading +x to local (x, y), free final heading.

    Returns the length (m), the word index into :data:`FREE_WORDS` and the amounts (..., 3)
    of its pieces (third one 0). Broadcasts over ``x``, ``y``, ``rho``.
    """
    x, y, rho = np.broadcast_arrays(x, y, rho)
    ls, ls_a, ls_t = _turn_straight(x, y, rho)
    rs, rs_a, rs_t = _turn_straight(x, -y, rho)  # right turn: mirror image
    lr, lr_a, lr_b = _turn_turn(x, y, rho)
    rl, rl_a, rl_b = _turn_turn(x, -y, rho)
    lengths = np.stack([ls, rs, lr, rl])
    first = np.stack([ls_a, rs_a, lr_a, rl_a])
    second = np.stack([ls_t, rs_t, lr_b, rl_b])
    word = np.argmin(lengths, axis=0)
    pick = word[None]
    amounts = np.stack([np.take_along_axis(first, pick, 0)[0],
                        np.take_along_axis(second, pick, 0)[0], np.zeros(x.shape)], axis=-1)
    return np.take_along_axis(lengths, pick, 0)[0], word.astype(np.int64), amounts


def dubins_free_heading_m(
    start_m: FloatArray, heading_rad: FloatArray, radius_m: FloatArray, targets_m: FloatArray
) -> FloatArray:
    """Shortest Dubins path lengths (m), shape (n, P), to targets with free final heading.

    ``start_m`` (n, 2), ``heading_rad`` (n,), ``radius_m`` (n,), ``targets_m`` (P, 2).
    """
    x, y = _local(start_m[:, None, :], heading_rad[:, None], targets_m[None, :, :])
    return free_heading_paths(x, y, radius_m[:, None])[0]


def _straight(p2: FloatArray) -> FloatArray:
    """Straight length (radii) from its square; a square below 0 by round-off is 0."""
    return np.sqrt(np.maximum(p2, 0.0))


def _dubins_words(d: FloatArray, alpha: FloatArray, beta: FloatArray) -> FloatArray:
    """Normalised (t, p, q) of the six Dubins words (6, ..., 3); inf where a word has none.

    ``d`` is the distance over the radius, ``alpha`` and ``beta`` the start and end headings
    relative to the line from start to end (Shkel and Lumelsky's classification).
    """
    sa, sb, ca, cb = np.sin(alpha), np.sin(beta), np.cos(alpha), np.cos(beta)
    c_ab = np.cos(alpha - beta)
    inf = np.full(d.shape, np.inf)
    words = []
    with np.errstate(invalid="ignore"):
        p2 = 2 + d * d - 2 * c_ab + 2 * d * (sa - sb)  # LSL
        phi = np.arctan2(cb - ca, d + sa - sb)
        words.append((_arc(phi - alpha), _straight(p2), _arc(beta - phi), p2 >= -TANGENT_TOL))
        p2 = 2 + d * d - 2 * c_ab + 2 * d * (sb - sa)  # RSR
        phi = np.arctan2(ca - cb, d - sa + sb)
        words.append((_arc(alpha - phi), _straight(p2), _arc(phi - beta), p2 >= -TANGENT_TOL))
        p2 = -2 + d * d + 2 * c_ab + 2 * d * (sa + sb)  # LSR
        p = _straight(p2)
        phi = np.arctan2(-ca - cb, d + sa + sb) - np.arctan2(-2.0, p)
        words.append((_arc(phi - alpha), p, _arc(phi - beta), p2 >= -TANGENT_TOL))
        p2 = -2 + d * d + 2 * c_ab - 2 * d * (sa + sb)  # RSL
        p = _straight(p2)
        phi = np.arctan2(ca + cb, d - sa - sb) - np.arctan2(2.0, p)
        words.append((_arc(alpha - phi), p, _arc(beta - phi), p2 >= -TANGENT_TOL))
        c = (6 - d * d + 2 * c_ab + 2 * d * (sa - sb)) / 8  # RLR
        p = _mod(TWO_PI - np.arccos(np.clip(c, -1.0, 1.0)))
        t = _arc(alpha - np.arctan2(ca - cb, d - sa + sb) + p / 2)
        words.append((t, p, _arc(alpha - beta - t + p), np.abs(c) <= 1))
        c = (6 - d * d + 2 * c_ab + 2 * d * (sb - sa)) / 8  # LRL
        p = _mod(TWO_PI - np.arccos(np.clip(c, -1.0, 1.0)))
        t = _arc(-alpha - np.arctan2(ca - cb, d + sa - sb) + p / 2)
        words.append((t, p, _arc(beta - alpha - t + p), np.abs(c) <= 1))
    return np.stack([np.stack([np.where(ok, t, inf), np.where(ok, p, inf),
                               np.where(ok, q, inf)], axis=-1) for t, p, q, ok in words])


def dubins_paths(
    start_m: FloatArray, start_rad: FloatArray, end_m: FloatArray, end_rad: FloatArray,
    rho: FloatArray,
) -> tuple[FloatArray, IntArray, FloatArray]:
    """Shortest Dubins paths between poses (broadcast arrays; positions with a last axis 2).

    Returns the length (m), the word index into :data:`DUBINS_WORDS` and the amounts
    (..., 3): radians for turns, metres for the straight.
    """
    dx, dy = end_m[..., 0] - start_m[..., 0], end_m[..., 1] - start_m[..., 1]
    d = np.hypot(dx, dy) / rho
    theta = np.arctan2(dy, dx)
    words = _dubins_words(d, _mod(start_rad - theta), _mod(end_rad - theta))
    total = words.sum(axis=-1)
    word = np.argmin(total, axis=0)
    amounts = np.take_along_axis(words, word[None, ..., None], 0)[0]
    amounts[..., 1] = np.where(word < 4, amounts[..., 1] * rho, amounts[..., 1])  # S in metres
    length = np.take_along_axis(total, word[None], 0)[0] * rho
    return length, word.astype(np.int64), amounts


@dataclass(frozen=True, slots=True)
class Path:
    """One curvature-bounded path: start pose, turn radius, word and piece amounts.

    ``word`` is a string of ``L`` (left turn), ``R`` (right turn) and ``S`` (straight);
    ``amounts`` gives radians for turns and metres for straights; ``length_m`` the total.
    """

    start_m: tuple[float, float]
    heading_rad: float
    radius_m: float
    word: str
    amounts: tuple[float, ...]
    length_m: float


def approach_paths(
    tracks: Racetracks, start_m: FloatArray, heading_rad: FloatArray, radius_m: FloatArray,
    travel: str,
) -> tuple[FloatArray, IntArray, FloatArray, FloatArray]:
    """Approach from each start pose to every queue's gate, shape (n, 2K), column 2k + side.

    ``start_m`` (n, 2), ``heading_rad`` and ``radius_m`` (n,). Returns the length (m), the
    word index (into :data:`FREE_WORDS` for euclidean, :data:`DUBINS_WORDS` for dubins), the
    amounts (n, 2K, 3) and the heading (n, 2K) the path leaves on. Euclidean paths are
    computed from the gate backwards: their word and amounts describe the path flown from the
    gate on the reversed heading (:func:`approach_path` turns it round).
    """
    gate = tracks.gate_m.reshape(-1, 2)[None, :, :]
    gate_heading = tracks.gate_heading_rad.reshape(-1)[None, :]
    rho = radius_m[:, None]
    if travel == "dubins":
        length, word, amounts = dubins_paths(start_m[:, None, :], heading_rad[:, None], gate,
                                             gate_heading, rho)
        return length, word, amounts, np.broadcast_to(heading_rad[:, None], length.shape)
    x, y = _local(gate, gate_heading + np.pi, start_m[:, None, :])
    length, word, amounts = free_heading_paths(x, y, rho)
    # flown forwards, the path leaves on the reverse of the backward path's final heading
    sign = np.where(np.isin(word, (0, 2)), 1.0, -1.0)  # first backward turn: L (+) or R (-)
    last = np.where(word < 2, sign * amounts[..., 0],
                    sign * (amounts[..., 0] - amounts[..., 1]))
    return length, word, amounts, np.mod(gate_heading + last, TWO_PI)


def approach_path(
    tracks: Racetracks, queue: int, start_m: tuple[float, float], heading_rad: float,
    radius_m: float, travel: str,
) -> Path:
    """The approach from one start pose to the gate of ``queue`` (2k + side), flown forwards."""
    length, word, amounts, leave = approach_paths(
        tracks, np.array([start_m], dtype=np.float64), np.array([heading_rad]),
        np.array([radius_m]), travel)
    w, a = int(word[0, queue]), amounts[0, queue]
    if travel == "dubins":
        return Path(start_m, heading_rad, radius_m, DUBINS_WORDS[w],
                    tuple(float(v) for v in a), float(length[0, queue]))
    # the backward path reversed: pieces in the opposite order, each turn the other way
    swap = {"L": "R", "R": "L", "S": "S"}
    word_forward = "".join(swap[c] for c in reversed(FREE_WORDS[w]))
    return Path(start_m, float(leave[0, queue]), radius_m, word_forward,
                tuple(float(v) for v in reversed(a[:2])), float(length[0, queue]))


def route_lengths_m(instance: Instance, tracks: Racetracks) -> FloatArray:
    """Route length ``d(i, X)`` (m), shape (n, 2K): approach to the gate plus the procedure.

    The one definition of travel: the model's windows and fuel, the validator, the
    generator's witnesses and the simulation all use it.
    """
    r = instance.receivers
    length = approach_paths(tracks, r.position_m, r.heading_rad, r.turn_radius_m,
                            instance.travel)[0]
    return length + tracks.procedure_m


def free_heading_path(start_m: tuple[float, float], heading_rad: float, radius_m: float,
                      target_m: tuple[float, float]) -> Path:
    """The shortest path from a pose to a point, free final heading (e.g. the flight home)."""
    x, y = _local(np.array(start_m), np.array(heading_rad), np.array(target_m))
    length, word, amounts = free_heading_paths(x, y, np.array(radius_m))
    return Path(start_m, heading_rad, radius_m, FREE_WORDS[int(word)],
                tuple(float(v) for v in amounts[:2]), float(length))
