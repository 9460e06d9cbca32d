"""Queue capacity C4: at most m receivers hold at a queue just before each of its slots.

Just before slot q of queue (k, X), a pair (i, s) of that queue holds when
``ebar(i, X) < tau_q <= tau_s`` (the validator's test, with the same tolerance). Row q sums
those pairs and is bounded by m. Occupancy only grows between departures, so rows at the slot
times are exact. A row is kept only if it can bind: more than m distinct receivers and more
than m distinct slots among its pairs (C1 and C2 cap the sum by each count).
"""

from __future__ import annotations

import numpy as np

from aar_opt.model.blocks import RowBlock, empty_rows, ranges, slot_labels
from aar_opt.slots import TIME_TOL_S, Problem


def capacity_rows(problem: Problem) -> RowBlock:
    """C4 rows (one per queue slot that can bind), ``sum x <= m``."""
    p, slots = problem.pairs, problem.slots
    m = problem.instance.queue_points_per_side
    if len(p) == 0:
        return empty_rows()
    # slots grouped by queue, each group in time order (slots are sorted by time)
    by_queue = np.argsort(slots.queue, kind="stable")
    position = np.empty(len(slots), dtype=np.int64)
    position[by_queue] = np.arange(len(slots))
    n_queues = 2 * len(problem.tracks.period_s)
    queue_start = np.searchsorted(slots.queue[by_queue], np.arange(n_queues + 1))
    queue_of_pair = slots.queue[p.slot]
    first = np.empty(len(p), dtype=np.int64)
    for q in range(len(queue_start) - 1):  # one vectorised search per queue
        lo, hi = queue_start[q], queue_start[q + 1]
        members = np.flatnonzero(queue_of_pair == q)
        times = slots.time_s[by_queue[lo:hi]]
        first[members] = lo + np.searchsorted(times, p.latest_s[members] + TIME_TOL_S,
                                              side="right")
    own = position[p.slot]
    holding = first <= own
    pair_index = np.flatnonzero(holding)
    row_position, group = ranges(first[pair_index], own[pair_index] + 1)
    col = pair_index[group]
    width = max(problem.n_receivers, len(slots))
    receivers = np.unique(row_position * width + p.receiver[col]) // width
    distinct_slots = np.unique(row_position * width + p.slot[col]) // width
    binding = (np.bincount(receivers, minlength=len(slots)) > m) & (
        np.bincount(distinct_slots, minlength=len(slots)) > m)
    row_of_position = np.full(len(slots), -1, dtype=np.int64)
    kept = np.flatnonzero(binding)
    row_of_position[kept] = np.arange(len(kept))
    keep = binding[row_position]
    rows, col = row_of_position[row_position[keep]], col[keep]
    n_rows = len(kept)

    def names() -> list[str]:
        labels = slot_labels(problem)
        return [f"cap_{labels[by_queue[j]]}" for j in kept.tolist()]

    return RowBlock(rows, col.astype(np.int64), np.ones(len(col)), np.full(n_rows, -np.inf),
                    np.full(n_rows, float(m)), names)
