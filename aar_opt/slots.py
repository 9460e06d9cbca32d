"""Tanker passes as slots, arrival windows, fuel, the sparse allowed pairs and the sequence.

Everything a model needs is computed here once per instance and held in a frozen
:class:`Problem`: the route length ``d(i, P)`` of every receiver to every rendezvous point P
(P = 2k + side; :func:`aar_opt.travel.route_lengths_m`, gate and procedure included), the
earliest arrival ``e = r + d / v_max`` and the latest arrival without holding
``ebar = r + d / v_min`` (s), the slots (one per tanker pass over A or B, sorted by time)
and the allowed pairs (i, s): the slot can be flown (``e <= tau`` and, when the receiver
holds, ``tau - hold >= e``) and ``phi(i, s) = f - d / k - w * hold >= reserve``. Cost and
memory grow with the number of allowed pairs, not with n × slots.

**Holding is flown in whole loiter circles** (:func:`hold_s`). A receiver that must lose
``wait = tau - ebar > 0`` seconds flies N whole circles of the loiter radius r, each in
``[2πr/v_max, 2πr/v_min]``; with N the fewest circles that can last ``wait``, the hold is
``max(wait, N * 2πr/v_max)``. It equals ``wait`` except where no whole number of circles
lasts exactly ``wait`` (a wait shorter than the fastest circle, or between N slowest and
N + 1 fastest circles): then the receiver cruises faster to fit the shortest such hold, and
burns for it. That is the hold ``phi`` prices and the simulation flies.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from aar_opt.geometry import Racetracks, racetracks
from aar_opt.instance import Instance
from aar_opt.travel import route_lengths_m

TIME_TOL_S = 1e-6
FUEL_TOL_KG = 1e-6

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


def _frozen(*arrays: NDArray[np.generic]) -> None:
    for array in arrays:
        array.flags.writeable = False


@dataclass(frozen=True, slots=True)
class Slots:
    """Every tanker pass over a rendezvous point within the horizon, sorted by time.

    Arrays of shape (S,): ``tanker`` index, ``side`` (0 = A, 1 = B), ``passes`` (pass number
    p), ``time_s`` (tau), and ``queue`` = 2 * tanker + side, the queue the slot serves.
    Ties in time are broken by tanker, then side.
    """

    tanker: IntArray
    side: IntArray
    passes: IntArray
    time_s: FloatArray
    queue: IntArray
    horizon_passes: int

    def __len__(self) -> int:
        return len(self.time_s)

    def index(self, tanker: IntArray, side: IntArray, passes: IntArray) -> IntArray:
        """Slot indices of (tanker, side, pass) triples; -1 where a pass is outside the horizon."""
        h = self.horizon_passes
        inside = (passes >= 0) & (passes < h)
        flat = (2 * np.asarray(tanker) + np.asarray(side)) * h + np.where(inside, passes, 0)
        position = np.empty(len(self.time_s), dtype=np.int64)
        position[(2 * self.tanker + self.side) * h + self.passes] = np.arange(len(self.time_s))
        return np.where(inside, position[flat], -1)


@dataclass(frozen=True, slots=True)
class Pairs:
    """The allowed (receiver, slot) pairs, sorted by receiver then slot; arrays of shape (E,).

    ``fuel_kg`` is phi at refuel start, ``hold_s`` the time spent holding at a queue point,
    ``time_s`` the slot time tau, ``latest_s`` the receiver's ebar at the slot's point.
    ``start`` (n + 1,) gives the pairs of receiver i as ``start[i]:start[i+1]``.
    """

    receiver: IntArray
    slot: IntArray
    time_s: FloatArray
    fuel_kg: FloatArray
    hold_s: FloatArray
    latest_s: FloatArray
    start: IntArray

    def __len__(self) -> int:
        return len(self.slot)


@dataclass(frozen=True, slots=True)
class Problem:
    """An instance with everything derived from it that the solvers share.

    ``distance_m``, ``earliest_s`` and ``latest_s`` have shape (n, 2K), column 2k + side.
    ``priority_fuel_kg`` is the fuel at the nearest tanker's A (Eq. 12, second case);
    ``sequence`` lists receiver indices in refuelling order (class, then fuel, then id),
    ``rank`` is its inverse and ``class_rank`` the position of each receiver's priority class
    among the distinct classes (0 for all when no classes are given; unclassed last).
    """

    instance: Instance
    tracks: Racetracks
    distance_m: FloatArray
    earliest_s: FloatArray
    latest_s: FloatArray
    slots: Slots
    pairs: Pairs
    priority_fuel_kg: FloatArray
    sequence: IntArray
    rank: IntArray
    class_rank: IntArray

    @property
    def n_receivers(self) -> int:
        """Number of receivers n."""
        return self.instance.n_receivers


def arrival_windows(
    instance: Instance, tracks: Racetracks
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Route lengths (m), earliest and latest no-hold arrivals (s), each (n, 2K), column 2k+side."""
    distance = route_lengths_m(instance, tracks)
    r = instance.receivers
    earliest = r.release_s[:, None] + distance / r.speed_max_m_s[:, None]
    latest = r.release_s[:, None] + distance / r.speed_min_m_s[:, None]
    return distance, earliest, latest


def circle_periods_s(instance: Instance, tracks: Racetracks, receiver: IntArray
                     ) -> tuple[FloatArray, FloatArray]:
    """Fastest and slowest loiter circle (s) of each receiver: 2πr/v_max and 2πr/v_min."""
    r, circle = instance.receivers, 2 * np.pi * tracks.loiter_radius_m
    return circle / r.speed_max_m_s[receiver], circle / r.speed_min_m_s[receiver]


def hold_s(
    instance: Instance, tracks: Racetracks, receiver: IntArray, latest_s: FloatArray,
    time_s: FloatArray,
) -> tuple[FloatArray, IntArray]:
    """Hold (s) and number of whole loiter circles of each receiver meeting its tanker at
    ``time_s`` (aligned arrays); see the module docstring. 0 and 0 when it need not wait."""
    fastest, slowest = circle_periods_s(instance, tracks, receiver)
    wait = np.asarray(time_s - latest_s, dtype=np.float64)
    holds = wait > TIME_TOL_S
    circles = np.where(holds, np.maximum(1, np.ceil(wait / slowest - 1e-12)), 0)
    return np.where(holds, np.maximum(wait, circles * fastest), 0.0), circles.astype(np.int64)


def fuel_at_refuel_kg(
    instance: Instance, tracks: Racetracks, receiver: IntArray, distance_m: FloatArray,
    latest_s: FloatArray, time_s: FloatArray,
) -> tuple[FloatArray, FloatArray]:
    """(phi (kg), hold (s)) of each receiver meeting the tanker at ``time_s`` (aligned arrays).

    ``distance_m`` is the route length and ``latest_s`` ebar at the slot's point.
    """
    r = instance.receivers
    hold = hold_s(instance, tracks, receiver, latest_s, time_s)[0]
    fuel = r.fuel_kg[receiver] - distance_m / r.range_m_per_kg[receiver] - (
        r.loiter_burn_kg_s[receiver] * hold
    )
    return fuel, hold


def flyable(earliest_s: FloatArray, time_s: FloatArray, hold_s: FloatArray) -> NDArray[np.bool_]:
    """True where a slot at ``time_s`` can be flown: the cruise before the hold fits at top
    speed (``tau - hold >= e``; for no hold, the tanker window ``e <= tau``)."""
    return earliest_s <= time_s - hold_s + TIME_TOL_S


def _pass_range(
    instance: Instance, tracks: Racetracks, distance: FloatArray, earliest: FloatArray,
    latest: FloatArray,
) -> tuple[IntArray, FloatArray]:
    """First allowed pass (by window) and last allowed pass (by fuel, may be inf) per (i, P)."""
    r = instance.receivers
    period = np.repeat(tracks.period_s, 2)[None, :]
    first_time = (np.repeat(tracks.phase_s, 2) + np.tile([0.0, 0.5], len(tracks.phase_s)) *
                  np.repeat(tracks.period_s, 2))[None, :]
    lo = np.maximum(0, np.ceil((earliest - first_time) / period - 1e-9)).astype(np.int64) - 1
    # the fuel left above the reserve on arrival, less the validator's tolerance on it: the
    # pairs offered are exactly those whose fuel the validator accepts
    slack = (r.fuel_kg[:, None] - distance / r.range_m_per_kg[:, None] - r.reserve_kg[:, None]
             + FUEL_TOL_KG)
    burn = r.loiter_burn_kg_s[:, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        deadline = np.where(burn > 0, latest + slack / burn, np.inf)
    deadline = np.where(slack >= 0, deadline, -np.inf)
    hi = np.floor((deadline - first_time) / period + 1e-9) + 1
    return np.maximum(lo, 0), hi


def derived_horizon(instance: Instance, tracks: Racetracks | None = None) -> int:
    """Passes per tanker past which no receiver's fuel deadline reaches.

    When some receiver burns nothing while holding, its deadline is unbounded; the horizon is
    then the latest first reachable pass plus n, enough to serve every receiver one per pass.
    """
    tracks = racetracks(instance) if tracks is None else tracks
    distance, earliest, latest = arrival_windows(instance, tracks)
    lo, hi = _pass_range(instance, tracks, distance, earliest, latest)
    finite = np.isfinite(hi)
    reachable = hi >= lo
    bound = int(hi[finite & reachable].max()) if np.any(finite & reachable) else 1
    if np.any(~finite & reachable):
        bound = max(bound, int(lo.max()) + instance.n_receivers + 1)
    return max(bound, 1)


def _slots(tracks: Racetracks, horizon: int) -> Slots:
    k = len(tracks.period_s)
    tanker = np.repeat(np.arange(k, dtype=np.int64), 2 * horizon)
    side = np.tile(np.repeat(np.arange(2, dtype=np.int64), horizon), k)
    passes = np.tile(np.arange(horizon, dtype=np.int64), 2 * k)
    time = tracks.pass_time_s(tanker, side, passes)
    order = np.lexsort((side, tanker, time))
    tanker, side, passes, time = tanker[order], side[order], passes[order], time[order]
    queue = 2 * tanker + side
    _frozen(tanker, side, passes, time, queue)
    return Slots(tanker=tanker, side=side, passes=passes, time_s=time, queue=queue,
                 horizon_passes=horizon)


def _pairs(
    instance: Instance, tracks: Racetracks, slots: Slots, distance: FloatArray,
    earliest: FloatArray, latest: FloatArray,
) -> Pairs:
    n, points = distance.shape
    h = slots.horizon_passes
    lo, hi = _pass_range(instance, tracks, distance, earliest, latest)
    hi = np.clip(hi, 0, h).astype(np.int64)  # one past the last candidate pass
    count = np.maximum(hi - lo, 0).ravel()
    cell = np.repeat(np.arange(n * points, dtype=np.int64), count)
    offsets = np.cumsum(count) - count
    passes = np.arange(len(cell), dtype=np.int64) - np.repeat(offsets, count) + lo.ravel()[cell]
    receiver, point = np.divmod(cell, points)
    slot = slots.index(point // 2, point % 2, passes)
    tau = slots.time_s[slot]
    d, e, eb = distance[receiver, point], earliest[receiver, point], latest[receiver, point]
    fuel, hold = fuel_at_refuel_kg(instance, tracks, receiver, d, eb, tau)
    keep = (flyable(e, tau, hold)
            & (fuel >= instance.receivers.reserve_kg[receiver] - FUEL_TOL_KG))
    receiver, slot, tau, fuel, eb = receiver[keep], slot[keep], tau[keep], fuel[keep], eb[keep]
    hold = hold[keep]
    order = np.argsort(receiver * len(slots) + slot, kind="stable")
    receiver, slot = receiver[order], slot[order]
    tau, fuel, eb, hold = tau[order], fuel[order], eb[order], hold[order]
    start = np.searchsorted(receiver, np.arange(n + 1)).astype(np.int64)
    _frozen(receiver, slot, tau, fuel, hold, eb, start)
    return Pairs(receiver=receiver, slot=slot, time_s=tau, fuel_kg=fuel, hold_s=hold,
                 latest_s=eb, start=start)


def refuelling_sequence(
    instance: Instance, priority_fuel_kg: FloatArray
) -> tuple[IntArray, IntArray, IntArray]:
    """Sequence (receiver indices), rank (inverse) and class rank per receiver (Eq. 12).

    Receivers sort by ascending priority class (unclassed last), then ascending fuel at A,
    then id.
    """
    classes = instance.receivers.priority_class
    class_key = np.where(np.isnan(classes), np.inf, classes)
    id_rank = np.argsort(np.argsort(np.array(instance.receivers.ids)))
    sequence = np.lexsort((id_rank, priority_fuel_kg, class_key)).astype(np.int64)
    rank = np.empty_like(sequence)
    rank[sequence] = np.arange(len(sequence))
    _, class_rank = np.unique(class_key, return_inverse=True)
    class_rank = class_rank.astype(np.int64)
    _frozen(sequence, rank, class_rank)
    return sequence, rank, class_rank


def build_problem(instance: Instance) -> Problem:
    """Derive slots, windows, allowed pairs and the refuelling sequence of an instance."""
    tracks = racetracks(instance)
    distance, earliest, latest = arrival_windows(instance, tracks)
    horizon = instance.horizon_passes or derived_horizon(instance, tracks)
    slots = _slots(tracks, horizon)
    pairs = _pairs(instance, tracks, slots, distance, earliest, latest)
    r = instance.receivers
    to_a = distance[:, 0::2]  # column 2k is point A of tanker k
    priority_fuel = r.fuel_kg - to_a.min(axis=1) / r.range_m_per_kg
    sequence, rank, class_rank = refuelling_sequence(instance, priority_fuel)
    _frozen(distance, earliest, latest, priority_fuel)
    return Problem(
        instance=instance, tracks=tracks, distance_m=distance, earliest_s=earliest,
        latest_s=latest, slots=slots, pairs=pairs, priority_fuel_kg=priority_fuel,
        sequence=sequence, rank=rank, class_rank=class_rank,
    )


def slot_instants(problem: Problem) -> IntArray:
    """Instant id of every slot: slots within ``TIME_TOL_S`` of a cluster's first time share it.

    Tankers passing at one instant share an id; the order constraints compare these ids, as
    the validator compares times within that tolerance.
    """
    times = problem.slots.time_s
    instant = np.zeros(len(times), dtype=np.int64)
    first = times[0] if len(times) else 0.0
    current = 0
    # slots are sorted by time; a new instant starts past the tolerance of the cluster's start
    gaps = np.flatnonzero(np.diff(times) > TIME_TOL_S) + 1
    if gaps.size == len(times) - 1:
        return np.arange(len(times), dtype=np.int64)
    for s in range(1, len(times)):
        if times[s] > first + TIME_TOL_S:
            current += 1
            first = times[s]
        instant[s] = current
    return instant
