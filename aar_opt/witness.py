"""Witness schedules of the generator: a schedule the validator accepts with the fixed order
and queue capacity on, and whether capacity binds at all (SPEC §9)."""

from __future__ import annotations

import bisect
import math

import numpy as np
from numpy.typing import NDArray

from aar_opt.diagnose import earliest_slots_in_sequence
from aar_opt.options import Order
from aar_opt.schedule import make_schedule
from aar_opt.slots import TIME_TOL_S, Problem
from aar_opt.validate import validate

IntArray = NDArray[np.int64]


def capacity_witness(problem: Problem) -> IntArray | None:
    """Earliest free slot per receiver in sequence order that keeps every queue within capacity.

    Receivers are taken in ``problem.sequence``; each takes its earliest allowed slot not
    before its predecessor's that is free and whose queue, with this receiver added, holds at
    most ``m`` receivers just before every slot of that queue (C4). Returns the slot index per
    receiver, or ``None`` when some receiver finds no such slot.
    """
    instance, slots, pairs = problem.instance, problem.slots, problem.pairs
    m, h = instance.queue_points_per_side, slots.horizon_passes
    tracks = problem.tracks
    first = (np.repeat(tracks.phase_s, 2) + np.tile([0.0, 0.5], instance.n_tankers)
             * np.repeat(tracks.period_s, 2)).tolist()
    period = np.repeat(tracks.period_s, 2).tolist()
    count = [[0] * h for _ in range(2 * instance.n_tankers)]
    used = bytearray(len(slots))
    slot_queue, slot_pass = slots.queue.tolist(), slots.passes.tolist()
    pair_slot, pair_time = pairs.slot.tolist(), pairs.time_s.tolist()
    pair_latest, start = pairs.latest_s.tolist(), pairs.start.tolist()
    chosen = np.full(problem.n_receivers, -1, dtype=np.int64)
    previous = -math.inf
    for i in problem.sequence.tolist():
        hi = start[i + 1]
        j = bisect.bisect_left(pair_time, previous - TIME_TOL_S, start[i], hi)
        while j < hi:
            s = pair_slot[j]
            if not used[s]:
                q, p, arrive = slot_queue[s], slot_pass[s], pair_latest[j]
                if pair_time[j] <= arrive + TIME_TOL_S:
                    break
                lo = max(0, math.floor((arrive + TIME_TOL_S - first[q]) / period[q]) + 1)
                row = count[q]
                if max(row[lo:p + 1]) < m:
                    for pp in range(lo, p + 1):
                        row[pp] += 1
                    break
            j += 1
        if j == hi:
            return None
        chosen[i] = pair_slot[j]
        used[pair_slot[j]] = 1
        previous = pair_time[j]
    return chosen


def queues_overflow(problem: Problem) -> bool:
    """True when the earliest free slots in sequence order break queue capacity (C4 binds).

    Those slots are optimal for the time objectives with the fixed order and no capacity, so
    an overflow means capacity changes the answer.
    """
    chosen = earliest_slots_in_sequence(problem)
    if np.any(chosen < 0):
        return False
    s = problem.slots
    plain = make_schedule(np.arange(problem.n_receivers), s.tanker[chosen], s.side[chosen],
                          s.passes[chosen], s.time_s[chosen])
    verdict = validate(problem.instance, plain, Order.FIXED, capacity=True)
    return any(v.kind == "capacity" for v in verdict.violations)
