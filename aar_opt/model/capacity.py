"""Queue capacity C4: at most m receivers hold at a queue just before each of its slots.

Just before slot q of queue (k, X), a pair (i, s) of that queue holds when
``ebar(i, X) < tau_q <= tau_s`` (the validator's test, with the same tolerance): in the
queue's passes in time order, pair (i, s) holds from its *first holding pass* (the first
pass after ``ebar(i, X)``) to its own pass. Occupancy only grows between departures, so
bounds at the slot times are exact. A pass *can bind* only if more than m distinct receivers
and more than m distinct slots hold at it (C1 and C2 cap the occupancy by each count). Two
linear forms of the same constraints:

- ``interval`` (the default): one row per pass that can bind, summing every pair holding
  at it, ``<= m``; a pair has one nonzero per pass of its holding interval.
- ``cumulative``: a running occupancy column ``y[b]`` in [0, m] per pass b that can bind,
  with the row ``y[b] - y[b'] - (pairs whose first holding pass is in (b', b] and that
  still hold at b) + (pairs holding at b' served before b) = 0``, where b' is the previous
  pass of the queue that can bind; the ``y[b']`` terms are dropped when no holding pair
  carries over from b' to b (no pair holds at every pass between them). Induction over b
  gives ``y[b]`` = the interval sum of pass b, so both forms have the same rows, integer
  points and LP relaxation (the passes both leave out are capped at m by C1 and C2 in the
  LP too); a pair has at most two nonzeros, and pairs holding at no pass that can bind none.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from aar_opt.model.blocks import (
    ColumnBlock,
    IntArray,
    RowBlock,
    empty_columns,
    empty_rows,
    ranges,
    slot_labels,
)
from aar_opt.options import CapacityForm
from aar_opt.slots import TIME_TOL_S, Problem


@dataclass(frozen=True, slots=True)
class _Holding:
    """The queue passes in queue order (position j is slot ``by_queue[j]``), each holding
    pair (``pair``) with its first holding position and own position, and the positions that
    can bind."""

    by_queue: IntArray
    pair: IntArray
    first: IntArray
    own: IntArray
    binding: NDArray[np.bool_]


def _holding(problem: Problem) -> _Holding:
    p, slots = problem.pairs, problem.slots
    m = problem.instance.queue_points_per_side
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
    pair = np.flatnonzero(first <= own)
    row_position, group = ranges(first[pair], own[pair] + 1)
    col = pair[group]
    width = max(problem.n_receivers, len(slots))
    receivers = np.unique(row_position * width + p.receiver[col]) // width
    distinct_slots = np.unique(row_position * width + p.slot[col]) // width
    binding = (np.bincount(receivers, minlength=len(slots)) > m) & (
        np.bincount(distinct_slots, minlength=len(slots)) > m)
    return _Holding(by_queue, pair, first[pair], own[pair], binding)


def capacity_rows(problem: Problem, form: CapacityForm,
                  first_column: int) -> tuple[RowBlock, ColumnBlock]:
    """C4 in ``form``, and its auxiliary columns (numbered from ``first_column`` on)."""
    form = CapacityForm(form)
    if len(problem.pairs) == 0:
        return empty_rows(), empty_columns()
    held = _holding(problem)
    if form is CapacityForm.INTERVAL:
        return _interval(problem, held), empty_columns()
    return _cumulative(problem, held, first_column)


def _interval(problem: Problem, held: _Holding) -> RowBlock:
    m = problem.instance.queue_points_per_side
    row_position, group = ranges(held.first, held.own + 1)
    col = held.pair[group]
    row_of_position = np.full(len(held.binding), -1, dtype=np.int64)
    kept = np.flatnonzero(held.binding)
    row_of_position[kept] = np.arange(len(kept))
    keep = held.binding[row_position]
    rows, col = row_of_position[row_position[keep]], col[keep]

    def names() -> list[str]:
        labels = slot_labels(problem)
        return [f"cap_{labels[held.by_queue[j]]}" for j in kept.tolist()]

    return RowBlock(rows, col.astype(np.int64), np.ones(len(col)), np.full(len(kept), -np.inf),
                    np.full(len(kept), float(m)), names)


def _cumulative(problem: Problem, held: _Holding,
                first_column: int) -> tuple[RowBlock, ColumnBlock]:
    m = problem.instance.queue_points_per_side
    n_positions = len(held.binding)
    bound_at = np.flatnonzero(held.binding)
    n_rows = len(bound_at)
    # a pass carries over from the previous one when a holding pair holds at both; two passes
    # that can bind are chained when every pass from one to the other carries over
    carried = np.zeros(n_positions + 1, dtype=np.int64)
    np.add.at(carried, held.first + 1, 1)
    np.add.at(carried, held.own + 1, -1)
    segment = np.cumsum(np.cumsum(carried)[:n_positions] == 0)
    chained = np.flatnonzero(segment[bound_at[1:]] == segment[bound_at[:-1]]) + 1
    is_chained = np.zeros(n_rows + 1, dtype=bool)
    is_chained[chained] = True
    # a pair arrives in the row of the first pass that can bind from its first holding pass
    # on, if it still holds there, and leaves in the row of the first such pass after its own
    arrive = np.searchsorted(bound_at, held.first, side="left")
    holds = arrive < n_rows
    holds[holds] = bound_at[arrive[holds]] <= held.own[holds]
    leave = np.searchsorted(bound_at, held.own, side="right")
    leaves = holds & is_chained[leave]
    y = first_column + np.arange(n_rows, dtype=np.int64)
    rows = np.concatenate((np.arange(n_rows), chained, arrive[holds], leave[leaves]))
    cols = np.concatenate((y, y[chained] - 1, held.pair[holds], held.pair[leaves]))
    vals = np.concatenate((np.ones(n_rows), -np.ones(len(chained)), -np.ones(int(holds.sum())),
                           np.ones(int(leaves.sum()))))

    def labels() -> list[str]:
        slot_label = slot_labels(problem)
        return [slot_label[held.by_queue[j]] for j in bound_at.tolist()]

    block = RowBlock(rows.astype(np.int64), cols.astype(np.int64), vals, np.zeros(n_rows),
                     np.zeros(n_rows), lambda: [f"capflow_{label}" for label in labels()])
    columns = ColumnBlock(np.zeros(n_rows), np.full(n_rows, float(m)),
                          np.zeros(n_rows, dtype=bool),
                          lambda: [f"occupancy_{label}" for label in labels()])
    return block, columns
