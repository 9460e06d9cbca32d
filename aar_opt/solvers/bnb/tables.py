"""Per-pair and per-bucket tables the search reads, as Python lists for the inner loops.

Times are grouped into *buckets*: slot times within ``TIME_TOL_S`` of a bucket's first time
(tankers passing at the same instant, :func:`aar_opt.slots.slot_instants`). The order
constraints compare buckets, as the validator compares times within that tolerance.

Capacity C4 is kept exactly as the validator reads it: a receiver holding at queue (k, X)
(``tau > ebar + TIME_TOL_S``) occupies the passes of that queue from the first with time
``> ebar + TIME_TOL_S`` up to its own; at most ``m`` occupy any pass. Each pair's passes are
the flat interval ``fa..fp`` (``fa > fp`` when it does not hold).

The objective is minimised internally: fuel objectives as minus fuel, ``mean_fuel`` divided
by the number of receivers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from aar_opt.options import Objective, SolveOptions
from aar_opt.pair_objective import BOTTLENECK, pair_costs
from aar_opt.slots import TIME_TOL_S, Problem, slot_instants

IntArray = NDArray[np.int64]
FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

INF = math.inf
NO_CAPACITY = 1 << 30  # holders per pass when C4 is off: more receivers than any instance has
MEMO_LIMIT = 1_000_000  # entries per memo (sweep tail, dominance) before it is cleared: memory
SUBSET_SLOTS_MOST = 10  # most slots at one instant for the DPs whose states are subsets of an
# instant's slots (the fixed order's sequence walk, the classes order's exact chain): their
# states grow as 2^slots; one walk took 0.26 ms a receiver at 8 slots an instant, 16 ms at 12
# and 0.7 s at 16 (wave 1,000 x 8, 1,500 x 12, 2,000 x 16), so from 12 on one walk takes most
# of a minute and the phases built on these DPs run out their budgets with nothing


@dataclass(frozen=True, slots=True)
class Tables:
    """Per-pair and per-bucket arrays of one search.

    ``cost`` is the pair's internal cost (minimised); ``fa``/``fp`` the flat queue-pass
    interval it occupies; ``bucket`` its time bucket. ``bucket_time_s`` is the first time of
    each bucket (s), ``bucket_slots`` its number of slots, ``bucket_first_slot`` its first
    slot. ``slot_bucket``, ``pair_bucket`` and ``cost_array`` are the same data as arrays.
    """

    n: int
    start: list[int]
    slot: list[int]
    bucket: list[int]
    cost: list[float]
    fa: list[int]
    fp: list[int]
    bucket_time_s: list[float]
    bucket_slots: list[int]
    bucket_first_slot: list[int]
    n_slots: int
    n_flat: int
    capacity: int
    is_max: bool
    slot_bucket: IntArray
    pair_bucket: IntArray
    cost_array: FloatArray

    @property
    def empty(self) -> float:
        """Cost of no receivers: the identity of :meth:`combine`."""
        return -INF if self.is_max else 0.0

    def combine(self, a: float, b: float) -> float:
        """Cost of two disjoint parts of a schedule (max or sum)."""
        return max(a, b) if self.is_max else a + b

    @property
    def subsets_tractable(self) -> bool:
        """True when no instant holds more than ``SUBSET_SLOTS_MOST`` slots: the DPs over
        subsets of an instant's slots then run in seconds."""
        return max(self.bucket_slots, default=0) <= SUBSET_SLOTS_MOST

    @property
    def crowded_instant(self) -> str:
        """Why the DPs over subsets of an instant's slots do not run (for a phase's record),
        where they do not (:attr:`subsets_tractable`)."""
        return (f"{max(self.bucket_slots)} slots at one instant, more than "
                f"{SUBSET_SLOTS_MOST}: the DP walks their subsets")


def _buckets(problem: Problem) -> tuple[IntArray, FloatArray, IntArray]:
    """Bucket of every slot (the DP's instants), bucket first times and slot counts."""
    bucket = slot_instants(problem)
    counts = np.bincount(bucket, minlength=int(bucket[-1]) + 1 if len(bucket) else 0)
    firsts = problem.slots.time_s[np.cumsum(counts) - counts]
    return bucket, firsts, counts.astype(np.int64)


def build_tables(problem: Problem, options: SolveOptions) -> Tables:
    """The tables of ``problem`` under ``options`` (objective, capacity on or off)."""
    pairs, slots = problem.pairs, problem.slots
    h = slots.horizon_passes
    slot_bucket, bucket_time, bucket_slots = _buckets(problem)
    queue = slots.queue[pairs.slot]
    passes = slots.passes[pairs.slot]
    # time of every pass of every queue, (Q, h), to find where a holder starts occupying
    queue_times = np.full((2 * problem.instance.n_tankers, h), np.inf)
    queue_times[slots.queue, slots.passes] = slots.time_s
    first = np.empty(len(pairs), dtype=np.int64)
    for q in np.unique(queue):
        on = queue == q
        first[on] = np.searchsorted(queue_times[q], pairs.latest_s[on] + TIME_TOL_S, side="right")
    holds = pairs.time_s > pairs.latest_s + TIME_TOL_S
    fp = queue * h + passes
    fa = np.where(holds, queue * h + np.minimum(first, passes), fp + 1)
    cost = pair_costs(problem, options.objective)
    if options.objective is Objective.MEAN_FUEL:
        cost = cost / problem.n_receivers
    pair_bucket = slot_bucket[pairs.slot]
    return Tables(
        n=problem.n_receivers, start=pairs.start.tolist(), slot=pairs.slot.tolist(),
        bucket=pair_bucket.tolist(), cost=cost.tolist(), fa=fa.tolist(), fp=fp.tolist(),
        bucket_time_s=bucket_time.tolist(), bucket_slots=bucket_slots.tolist(),
        bucket_first_slot=(np.cumsum(bucket_slots) - bucket_slots).tolist(),
        n_slots=len(slots), n_flat=2 * problem.instance.n_tankers * h,
        capacity=problem.instance.queue_points_per_side if options.capacity else NO_CAPACITY,
        is_max=options.objective in BOTTLENECK,
        slot_bucket=slot_bucket, pair_bucket=pair_bucket, cost_array=cost,
    )
