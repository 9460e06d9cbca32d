"""Why an instance has no schedule: receivers without an allowed slot, unreachable deadlines.

The sequence check sweeps the refuelling order taking, for each receiver, its earliest
allowed slot at or after its predecessor's time (capacity ignored). A receiver left without
a slot there has a fuel deadline the order makes unreachable — for ties between tankers at
one instant the sweep takes the slot listed first, so its verdict is a strong hint, and the
exact solvers' ``infeasible`` is the proof.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from aar_opt.options import Order
from aar_opt.slots import TIME_TOL_S, Problem

IntArray = NDArray[np.int64]


def earliest_slots_in_sequence(problem: Problem) -> IntArray:
    """For each receiver, its earliest allowed free slot not before its predecessor's (-1: none).

    Receivers are taken in ``problem.sequence``; capacity is not considered.
    """
    pairs, slot_time = problem.pairs, problem.slots.time_s
    chosen = np.full(problem.n_receivers, -1, dtype=np.int64)
    used = np.zeros(len(slot_time), dtype=bool)
    previous = -np.inf
    for i in problem.sequence:
        lo, hi = pairs.start[i], pairs.start[i + 1]
        times = pairs.time_s[lo:hi]
        k = lo + int(np.searchsorted(times, previous - TIME_TOL_S))
        while k < hi and used[pairs.slot[k]]:
            k += 1
        if k < hi:
            chosen[i] = pairs.slot[k]
            used[pairs.slot[k]] = True
            previous = pairs.time_s[k]
    return chosen


def _no_slot_reason(problem: Problem, i: int) -> str:
    instance = problem.instance
    r = instance.receivers
    rid = r.ids[i]
    spare = r.fuel_kg[i] - r.reserve_kg[i]
    cruise = problem.distance_m[i] / r.range_m_per_kg[i]
    if np.all(cruise > spare):
        return (f"receiver {rid}: the nearest rendezvous point costs {cruise.min():.1f} kg of "
                f"cruise fuel, above its {spare:.1f} kg over reserve")
    last = problem.slots.time_s.max()
    if np.all(problem.earliest_s[i] > last):
        return (f"receiver {rid}: reaches a rendezvous point at the earliest at "
                f"{problem.earliest_s[i].min():.1f} s, after the last slot of the horizon "
                f"({last:.1f} s)")
    return (f"receiver {rid}: no tanker pass between its earliest arrival and its fuel deadline "
            "at any rendezvous point")


def diagnose(problem: Problem, order: Order | str = Order.FIXED) -> list[str]:
    """Reasons the instance cannot be scheduled; empty when no reason was found.

    With capacity on an instance can be infeasible although this finds nothing; the reasons
    cover windows, fuel deadlines and the order.
    """
    order = Order(order)
    counts = np.diff(problem.pairs.start)
    reasons = [_no_slot_reason(problem, int(i)) for i in np.flatnonzero(counts == 0)]
    if reasons or order is Order.FREE:
        return reasons
    ids = problem.instance.receivers.ids
    if order is Order.FIXED:
        chosen = earliest_slots_in_sequence(problem)
        for position, i in enumerate(problem.sequence):
            if chosen[i] < 0:
                before = problem.sequence[:position]
                served = chosen[before][chosen[before] >= 0]
                after = problem.slots.time_s[served].max() if served.size else 0.0
                last = problem.pairs.time_s[problem.pairs.start[i + 1] - 1]
                reasons.append(
                    f"receiver {ids[i]}: its fuel deadline (last allowed slot at {last:.1f} s) "
                    f"comes before its predecessors in the sequence are served ({after:.1f} s)")
        return reasons
    first_time = np.full(problem.n_receivers, np.inf)
    has = counts > 0
    first_time[has] = problem.pairs.time_s[problem.pairs.start[:-1][has]]
    last_time = problem.pairs.time_s[problem.pairs.start[1:] - 1]
    for c in range(1, int(problem.class_rank.max()) + 1):
        earlier = problem.class_rank == c - 1
        floor = first_time[earlier].max()
        for i in np.flatnonzero((problem.class_rank == c) & (last_time < floor - TIME_TOL_S)):
            reasons.append(
                f"receiver {ids[i]}: its fuel deadline ({last_time[i]:.1f} s) comes before "
                f"the earlier class can be served ({floor:.1f} s)")
    return reasons
