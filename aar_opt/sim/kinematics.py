"""Kinematics: path segments of the receivers, the tankers on their racetracks, sampling.

A receiver's motion is a list of :class:`Segment` pieces, each flown at constant speed: a
straight line, an arc of a circle (signed angular rate, so the heading is kept unwrapped and
whole loiter circles show as multiples of 2π), docked to a tanker, or standing (before
release: the aircraft is away on its mission). Segments are planned at events with exact
times; :func:`sample_receivers` evaluates them on a fixed time grid for the trajectories and
the separation check. Routes are curvature-bounded paths (:func:`path_segments`): turns of
the receiver's own radius on the approach and the flight home, of the loiter radius (at least
every receiver's) in the procedure and the loiter circles; there are no point turns.
``low`` marks the pieces flown at the refuelling level (loiter circles, the final turn into
the rendezvous point, docked); the rest is flown at the receiver's cruise level.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from aar_opt.geometry import Racetracks
from aar_opt.travel import Path

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

STAND, LINE, ARC, DOCKED = 0, 1, 2, 3


@dataclass(frozen=True, slots=True)
class Segment:
    """One piece of a receiver's motion over ``[t0_s, t1_s]``.

    ``kind`` is STAND, LINE, ARC or DOCKED. ``start_m`` and ``heading_rad`` (unwrapped) hold at
    ``t0_s``; ``speed_m_s`` is constant. For ARC, ``center_m`` and ``rate_rad_s`` (signed,
    negative clockwise); for DOCKED, ``tanker``. ``state`` is the state-machine code while
    flying it; fuel is ``fuel0_kg + fuel_rate_kg_s * (t - t0_s)``, capped by ``fuel_cap_kg``.
    ``low``: flown at the refuelling level (else at the receiver's cruise level).
    """

    kind: int
    t0_s: float
    t1_s: float
    start_m: tuple[float, float]
    heading_rad: float
    speed_m_s: float
    state: int
    fuel0_kg: float
    fuel_rate_kg_s: float
    fuel_cap_kg: float = math.inf
    center_m: tuple[float, float] = (0.0, 0.0)
    rate_rad_s: float = 0.0
    tanker: int = -1
    low: bool = False

    def at(self, t: float, tracks: Racetracks | None
           ) -> tuple[tuple[float, float], float, float]:
        """Position (m), unwrapped heading (rad) and fuel (kg) at time ``t`` within the segment.

        ``tracks`` is needed for docked segments only."""
        dt = t - self.t0_s
        fuel = min(self.fuel_cap_kg, self.fuel0_kg + self.fuel_rate_kg_s * dt)
        if self.kind == LINE:
            x = self.start_m[0] + self.speed_m_s * dt * math.cos(self.heading_rad)
            y = self.start_m[1] + self.speed_m_s * dt * math.sin(self.heading_rad)
            return (x, y), self.heading_rad, fuel
        if self.kind == ARC:
            angle = math.atan2(self.start_m[1] - self.center_m[1],
                               self.start_m[0] - self.center_m[0]) + self.rate_rad_s * dt
            radius = math.hypot(self.start_m[0] - self.center_m[0],
                                self.start_m[1] - self.center_m[1])
            x = self.center_m[0] + radius * math.cos(angle)
            y = self.center_m[1] + radius * math.sin(angle)
            return (x, y), self.heading_rad + self.rate_rad_s * dt, fuel
        if self.kind == DOCKED:
            if tracks is None:
                raise ValueError("a docked segment needs the racetracks to be evaluated")
            position, heading = tanker_pose(tracks, self.tanker, np.array([t]))
            return (float(position[0, 0]), float(position[0, 1])), float(heading[0]), fuel
        return self.start_m, self.heading_rad, fuel


def line(t0: float, start: tuple[float, float], end: tuple[float, float], speed: float,
         state: int, fuel0: float, range_m_per_kg: float, tanker: int = -1) -> Segment:
    """A straight leg from ``start`` to ``end`` at ``speed``; burns distance / range."""
    length = math.hypot(end[0] - start[0], end[1] - start[1])
    heading = math.atan2(end[1] - start[1], end[0] - start[0])
    return Segment(LINE, t0, t0 + length / speed, start, heading, speed, state, fuel0,
                   -speed / range_m_per_kg, tanker=tanker)


def arc(t0: float, start: tuple[float, float], heading: float, center: tuple[float, float],
        sweep_rad: float, speed: float, state: int, fuel0: float, burn_kg_s: float) -> Segment:
    """An arc from ``start`` around ``center`` through the signed angle ``sweep_rad``."""
    radius = math.hypot(start[0] - center[0], start[1] - center[1])
    rate = math.copysign(speed / radius, sweep_rad)
    duration = abs(sweep_rad) / abs(rate)
    return Segment(ARC, t0, t0 + duration, start, heading, speed, state, fuel0, -burn_kg_s,
                   center_m=center, rate_rad_s=rate)


def path_segments(
    path: Path, t0: float, speed: float, state: int, fuel0: float, range_m_per_kg: float,
) -> list[Segment]:
    """Segments flying ``path`` (start pose, radius, word) at ``speed``, burning distance / k."""
    segments: list[Segment] = []
    position, heading, t, fuel = path.start_m, path.heading_rad, t0, fuel0
    burn = speed / range_m_per_kg
    for piece, amount in zip(path.word, path.amounts, strict=True):
        if amount <= 1e-12:
            continue
        if piece == "S":
            seg = Segment(LINE, t, t + amount / speed, position, heading, speed, state, fuel,
                          -burn)
        else:
            side = 1.0 if piece == "L" else -1.0
            center = (position[0] - side * path.radius_m * math.sin(heading),
                      position[1] + side * path.radius_m * math.cos(heading))
            seg = arc(t, position, heading, center, side * amount, speed, state, fuel, burn)
        segments.append(seg)
        t = seg.t1_s
        position, heading, fuel = seg.at(t, None)
    return segments


def tanker_pose(
    tracks: Racetracks, tanker: int, times_s: FloatArray
) -> tuple[FloatArray, FloatArray]:
    """World position (T, 2) and heading (T,) of a tanker flying its racetrack at ``times_s``.

    A→C along the leg, arc C→B, B→D, arc D→A; at A at ``phase_s + p*T``.
    """
    leg_t, arc_t = tracks.leg_time_s[tanker], tracks.arc_time_s[tanker]
    period, radius = tracks.period_s[tanker], tracks.turn_radius_m[tanker]
    half = tracks.leg_length_m[tanker] / 2
    speed = tracks.leg_length_m[tanker] / leg_t
    s = np.mod(times_s - tracks.phase_s[tanker], period)
    x, y, h = np.empty_like(s), np.empty_like(s), np.empty_like(s)
    leg1 = s < leg_t
    arc1 = (s >= leg_t) & (s < leg_t + arc_t)
    leg2 = (s >= leg_t + arc_t) & (s < 2 * leg_t + arc_t)
    arc2 = s >= 2 * leg_t + arc_t
    x[leg1], y[leg1], h[leg1] = -half + speed * s[leg1], -radius, 0.0
    angle = -np.pi / 2 + (s[arc1] - leg_t) * speed / radius
    x[arc1], y[arc1] = half + radius * np.cos(angle), radius * np.sin(angle)
    h[arc1] = angle + np.pi / 2
    x[leg2] = half - speed * (s[leg2] - leg_t - arc_t)
    y[leg2], h[leg2] = radius, np.pi
    angle = np.pi / 2 + (s[arc2] - 2 * leg_t - arc_t) * speed / radius
    x[arc2], y[arc2] = -half + radius * np.cos(angle), radius * np.sin(angle)
    h[arc2] = angle + np.pi / 2
    cos, sin = math.cos(tracks.heading_rad[tanker]), math.sin(tracks.heading_rad[tanker])
    world = np.stack([cos * x - sin * y, sin * x + cos * y], axis=-1) + tracks.center_m[tanker]
    return world, h + tracks.heading_rad[tanker]


@dataclass(frozen=True, slots=True)
class Samples:
    """Receiver motion on the time grid: ``time_s`` (T,), ``position_m`` (T, n, 2),
    ``heading_rad`` (T, n, unwrapped), ``speed_m_s``, ``fuel_kg``, ``state``, ``partner``
    (T, n): the tanker the receiver is joining or docked to (-1 when none), ``kind`` (the
    segment kind) and ``low`` (at the refuelling level)."""

    time_s: FloatArray
    position_m: FloatArray
    heading_rad: FloatArray
    speed_m_s: FloatArray
    fuel_kg: FloatArray
    state: IntArray
    partner: IntArray
    kind: IntArray
    low: NDArray[np.bool_]


def sample_receivers(
    segments: list[list[Segment]], tracks: Racetracks, times_s: FloatArray
) -> Samples:
    """Evaluate every receiver's segments at ``times_s`` (vectorised per receiver)."""
    steps, n = len(times_s), len(segments)
    # filled receiver-major (contiguous per receiver), returned as (T, n) views
    position = np.zeros((n, steps, 2))
    heading = np.zeros((n, steps))
    speed = np.zeros((n, steps))
    fuel = np.zeros((n, steps))
    state = np.zeros((n, steps), dtype=np.int64)
    partner = np.full((n, steps), -1, dtype=np.int64)
    kind = np.zeros((n, steps), dtype=np.int64)
    low = np.zeros((n, steps), dtype=bool)
    for i, pieces in enumerate(segments):
        # segment k covers the samples with t0[k] <= t < t0[k+1] (times are sorted)
        t0 = np.array([p.t0_s for p in pieces])
        edges = np.searchsorted(times_s, t0, side="left")
        edges[0] = 0
        edges = np.append(edges, steps)
        for k, seg in enumerate(pieces):
            mask = slice(int(edges[k]), int(max(edges[k], edges[k + 1])))
            if mask.stop <= mask.start:
                continue
            dt = np.maximum(np.minimum(times_s[mask], seg.t1_s) - seg.t0_s, 0.0)
            if seg.kind == LINE:
                run = seg.speed_m_s * dt
                position[i, mask, 0] = seg.start_m[0] + run * math.cos(seg.heading_rad)
                position[i, mask, 1] = seg.start_m[1] + run * math.sin(seg.heading_rad)
                heading[i, mask] = seg.heading_rad
            elif seg.kind == ARC:
                cx, cy = seg.center_m
                radius = math.hypot(seg.start_m[0] - cx, seg.start_m[1] - cy)
                angle = math.atan2(seg.start_m[1] - cy, seg.start_m[0] - cx) + seg.rate_rad_s * dt
                position[i, mask, 0] = cx + radius * np.cos(angle)
                position[i, mask, 1] = cy + radius * np.sin(angle)
                heading[i, mask] = seg.heading_rad + seg.rate_rad_s * dt
            elif seg.kind == DOCKED:
                pos, head = tanker_pose(tracks, seg.tanker, seg.t0_s + dt)
                position[i, mask] = pos
                heading[i, mask] = head
            else:
                position[i, mask] = seg.start_m
                heading[i, mask] = seg.heading_rad
            speed[i, mask] = seg.speed_m_s
            fuel[i, mask] = np.minimum(seg.fuel_cap_kg, seg.fuel0_kg + seg.fuel_rate_kg_s * dt)
            state[i, mask] = seg.state
            partner[i, mask] = seg.tanker
            kind[i, mask] = seg.kind
            low[i, mask] = seg.low
    return Samples(time_s=times_s, position_m=position.transpose(1, 0, 2),
                   heading_rad=heading.T, speed_m_s=speed.T, fuel_kg=fuel.T, state=state.T,
                   partner=partner.T, kind=kind.T, low=low.T)
