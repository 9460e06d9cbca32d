"""Separation over the whole flight, and the cruise levels that provide it.

**Levels.** Tankers, loiter circles, the final turn into the rendezvous point and docked
receivers are at the refuelling level (height 0). Every other piece of a receiver's flight
(the cruise to the gate, the entry line, moves up, the flight home) is at its own cruise
level, ``level * spacing`` above, with ``spacing`` = max(1,000 ft, ``offset_m``). Cruise
levels are given **by receiver**: two receivers whose cruise pieces come within the conflict
distance (``offset_m`` plus what two aircraft can close in one sampling step) at the same
time get different levels (greedy colouring of that conflict graph in receiver order,
levels from 1). No planned slot or speed changes; :class:`Levels` lists every pair resolved
so. The refuelling level is deconflicted in the plane: loiter circles keep the clearance of
:func:`aar_opt.geometry.clearance`, and the final turn keeps ``offset_m`` from the circle of
X1.

**What is measured.** ``min_separation``: the smallest 3-D distance between any two aircraft,
anywhere, over the sampled flight. A docked receiver is one aircraft with its tanker (not
counted apart), and a receiver on its final turn is not measured against the tanker it is
joining (the join itself closes to zero). ``area_separation``: the same among the aircraft
at the refuelling level only (in the plane).

Positions are sampled in blocks of time, each holding only the receivers airborne in it, and
closest pairs found with k-d trees, so the cost follows the aircraft present together, not
the fleet size times the steps.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import cKDTree

from aar_opt.geometry import Racetracks
from aar_opt.sim.kinematics import DOCKED, STAND, Segment, sample_receivers, tanker_pose

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

LEVEL_SPACING_M = 304.8
"""Vertical distance between flight levels (1,000 ft, the usual vertical separation)."""
_BLOCK_STEPS = 1000
_STEP_GAP_M = 1e9  # samples of different steps are this far apart in the k-d tree
_NEIGHBOURS = 4  # self, a partner excluded from the check, and the next ones


@dataclass(frozen=True, slots=True)
class Separation:
    """Smallest distance (m), the pair (aircraft labels) and the time (s) it occurs."""

    distance_m: float
    pair: tuple[str, str] | None
    time_s: float


@dataclass(frozen=True, slots=True)
class Levels:
    """Cruise level per receiver (>= 1), the spacing (m), and the resolved pairs:
    (receiver a, receiver b, closest horizontal distance (m), time (s))."""

    level: IntArray
    spacing_m: float
    resolved: tuple[tuple[int, int, float, float], ...]


def _span(segments: list[Segment]) -> tuple[float, float]:
    """First and last time a receiver is airborne (inf, -inf when never)."""
    flying = [s for s in segments if s.kind != STAND]
    if not flying:
        return np.inf, -np.inf
    return flying[0].t0_s, flying[-1].t1_s


def _blocks(segments: list[list[Segment]], tracks: Racetracks, times_s: FloatArray):
    """Yield (step offset, receiver indices, samples) per block of time steps."""
    spans = np.array([_span(s) for s in segments]).reshape(-1, 2)
    for s0 in range(0, len(times_s), _BLOCK_STEPS):
        block = times_s[s0:s0 + _BLOCK_STEPS]
        users = np.flatnonzero((spans[:, 0] <= block[-1]) & (spans[:, 1] >= block[0]))
        if users.size:
            yield s0, users, sample_receivers([segments[i] for i in users], tracks, block)


def _airborne(samples) -> NDArray[np.bool_]:
    return (samples.kind != STAND) & (samples.kind != DOCKED)


def _tree(points: FloatArray) -> cKDTree:
    # sliding-midpoint splits build several times faster here than median splits
    return cKDTree(points, balanced_tree=False, compact_nodes=False)


def _keyed(xy: FloatArray, steps: IntArray, z: FloatArray | None = None) -> FloatArray:
    columns = [xy[:, 0], xy[:, 1]] + ([z] if z is not None else []) + [steps * _STEP_GAP_M]
    return np.stack(columns, axis=1)


def assign_levels(
    segments: list[list[Segment]], tracks: Racetracks, times_s: FloatArray, offset_m: float,
    conflict_m: float,
) -> Levels:
    """Cruise levels by receiver (module docstring); ``conflict_m`` is the conflict distance."""
    n = len(segments)
    closest: dict[tuple[int, int], tuple[float, float]] = {}
    for s0, users, smp in _blocks(segments, tracks, times_s):
        cruise = _airborne(smp) & ~smp.low
        step, col = np.nonzero(cruise)
        if step.size < 2:
            continue
        points = _keyed(smp.position_m[step, col], step)
        pairs = _tree(points).query_pairs(conflict_m, output_type="ndarray")
        if not len(pairs):
            continue
        a, b = users[col[pairs[:, 0]]], users[col[pairs[:, 1]]]
        gap = np.hypot(*(points[pairs[:, 0], :2] - points[pairs[:, 1], :2]).T)
        when = times_s[s0 + step[pairs[:, 0]]]
        for i, j, g, t in zip(np.minimum(a, b), np.maximum(a, b), gap, when, strict=True):
            key = (int(i), int(j))
            if key[0] != key[1] and (key not in closest or g < closest[key][0]):
                closest[key] = (float(g), float(t))
    neighbours: list[list[int]] = [[] for _ in range(n)]
    for i, j in closest:
        neighbours[j].append(i)
    level = np.ones(n, dtype=np.int64)
    for j in range(n):
        taken = {int(level[i]) for i in neighbours[j]}
        while level[j] in taken:
            level[j] += 1
    resolved = tuple((i, j, g, t) for (i, j), (g, t) in sorted(closest.items()))
    return Levels(level, max(LEVEL_SPACING_M, offset_m), resolved)


def _nearest(points: FloatArray, owner: IntArray, partner: IntArray, bound_m: float
             ) -> tuple[float, int, int]:
    """Closest valid pair under ``bound_m``: (distance, point a, point b), inf when none;
    pairs of one step only, a receiver not measured against the tanker it joins
    (``partner`` is that tanker's owner id)."""
    if len(points) < 2:
        return np.inf, -1, -1
    k = min(_NEIGHBOURS, len(points))
    dist, index = _tree(points).query(points, k=k,
                                      distance_upper_bound=min(bound_m, _STEP_GAP_M / 2))
    index = np.minimum(index, len(points) - 1)  # misses (inf distance) point past the end
    best, pa, pb = np.inf, -1, -1
    for c in range(1, k):
        other = index[:, c]
        ok = (dist[:, c] < _STEP_GAP_M / 2) & (owner[other] != partner) & (
            partner[other] != owner) & (owner[other] != owner)
        if ok.any():
            d = np.where(ok, dist[:, c], np.inf)
            i = int(np.argmin(d))
            if d[i] < best:
                best, pa, pb = float(d[i]), i, int(other[i])
    return best, pa, pb


def min_separation(
    segments: list[list[Segment]], tracks: Racetracks, times_s: FloatArray, levels: Levels,
    labels: list[str],
) -> tuple[Separation, Separation]:
    """(whole-flight 3-D separation, refuelling-level separation); ``labels`` names the n
    receivers then the K tankers."""
    n, k = len(segments), len(tracks.period_s)
    results = [Separation(np.inf, None, np.nan), Separation(np.inf, None, np.nan)]
    for _, users, smp in _blocks(segments, tracks, times_s):
        steps = np.arange(smp.time_s.size)
        tankers = np.stack([tanker_pose(tracks, t, smp.time_s)[0] for t in range(k)], axis=1)
        airborne = _airborne(smp)
        for which, keep in enumerate((airborne, airborne & smp.low)):
            step, col = np.nonzero(keep)
            z = np.where(smp.low[step, col], 0.0, levels.level[users[col]] * levels.spacing_m)
            t_step = np.repeat(steps, k)
            xy = np.concatenate([smp.position_m[step, col], tankers.reshape(-1, 2)])
            owner = np.concatenate([users[col], n + np.tile(np.arange(k), len(steps))])
            partner = np.concatenate([np.where(smp.partner[step, col] >= 0,
                                               n + smp.partner[step, col], -1),
                                      np.full(len(t_step), -2)])
            all_steps = np.concatenate([step, t_step])
            points = _keyed(xy, all_steps, np.concatenate([z, np.zeros(len(t_step))]))
            d, a, b = _nearest(points, owner, partner, results[which].distance_m)
            if d < results[which].distance_m:
                results[which] = Separation(d, (labels[owner[a]], labels[owner[b]]),
                                            float(smp.time_s[all_steps[a]]))
    return results[0], results[1]
