"""Sequencing C3: ``tau(a) <= tau(b)`` for the order mode, in the aggregated or time-indexed form.

``fixed`` links each receiver to its successor in ``problem.sequence``; ``classes`` links every
receiver of a priority class to a boundary shared by the class and the next one (one auxiliary
column per boundary, or per boundary and time in the time-indexed form), so the rows grow with
n rather than with the product of class sizes; ``free`` adds nothing.

Times are compared through slot time ranks (:func:`~aar_opt.model.blocks.time_ranks`): pairs
are sorted by receiver then slot, and slots by time, so each receiver's pairs are sorted by
rank and ``key = receiver * (R + 1) + rank`` is sorted over all pairs.

Time-indexed rows, with ``X_i(t) = sum_{s: tau_s >= t} x[i, s]`` (the pairs of i from the
first one at or after t to its last):

- fixed: ``X_a(t) <= X_b(t)`` for each distinct pair time t of a above b's first pair time
  (at or below it the row reads ``X_a(t) <= 1``);
- classes: ``y[c, t]`` in [0, 1] says "the boundary of class c is at t or later"; for t in
  T_c (the distinct pair times of class c above the first pair time of some receiver of
  class c + 1): ``X_a(t) <= y[c, t]`` at each pair time t of a in class c, ``y`` is
  non-increasing in t, and for each receiver b of class c + 1 and each gap between its
  consecutive distinct pair times ``(r_u, r_u+1]`` (the last one open), ``y[c, t'] <= X_b(t')``
  at the first t' of T_c in it. With y monotone this is the full time-indexed system at
  every t of T_c, with fewer rows.
"""

from __future__ import annotations

import numpy as np

from aar_opt.model.blocks import (
    ColumnBlock,
    IntArray,
    RowBlock,
    empty_columns,
    empty_rows,
    ranges,
    receiver_labels,
    time_ranks,
)
from aar_opt.options import Order, Sequencing
from aar_opt.slots import Problem


class _PairIndex:
    """Per-pair time ranks, receiver bounds and the sorted (receiver, rank) key."""

    def __init__(self, problem: Problem) -> None:
        p = problem.pairs
        n = problem.n_receivers
        self.rank = time_ranks(problem)[p.slot] if len(p) else np.empty(0, dtype=np.int64)
        self.width = int(self.rank.max(initial=0)) + 2  # ranks 0..R, plus one beyond
        self.start, self.stop = p.start[:-1], p.start[1:]
        has = self.stop > self.start
        self.first = np.full(n, self.width, dtype=np.int64)  # no pair: after every time
        self.first[has] = self.rank[self.start[has]]
        self.key = p.receiver * self.width + self.rank
        index = np.arange(len(p))
        self.group_first = (index == self.start[p.receiver]) | np.concatenate(
            ([True], self.rank[1:] != self.rank[:-1]))
        self.group_last = (index == self.stop[p.receiver] - 1) | np.concatenate(
            (self.rank[1:] != self.rank[:-1], [True]))

    def from_time(self, receiver: IntArray, rank: IntArray) -> IntArray:
        """Index of the first pair of each receiver at or after the time rank (its stop if none)."""
        return np.searchsorted(self.key, receiver * self.width + rank, side="left")


def sequencing_rows(
    problem: Problem, order: Order, form: Sequencing, first_column: int
) -> tuple[RowBlock, ColumnBlock]:
    """C3 rows for the order mode and form, and the auxiliary columns they use.

    Auxiliary columns are numbered from ``first_column`` on.
    """
    order, form = Order(order), Sequencing(form)
    if order is Order.FREE or problem.n_receivers < 2:
        return empty_rows(), empty_columns()
    index = _PairIndex(problem)
    if order is Order.FIXED:
        if form is Sequencing.AGGREGATED:
            return _fixed_aggregated(problem, index), empty_columns()
        return _fixed_time_indexed(problem, index), empty_columns()
    if int(problem.class_rank.max()) == 0:
        return empty_rows(), empty_columns()
    if form is Sequencing.AGGREGATED:
        return _classes_aggregated(problem, index, first_column)
    return _classes_time_indexed(problem, index, first_column)


def _fixed_aggregated(problem: Problem, index: _PairIndex) -> RowBlock:
    """Row j: ``sum tau x[a] - sum tau x[b] <= 0`` for a, b = sequence[j], sequence[j + 1]."""
    p, n = problem.pairs, problem.n_receivers
    seq = problem.sequence
    last = np.full(n, -1, dtype=np.int64)
    has = index.stop > index.start
    last[has] = index.rank[index.stop[has] - 1]
    a, b = seq[:-1], seq[1:]
    binding = last[a] > index.first[b]  # otherwise tau(a) <= tau(b) whatever is chosen
    row_of_link = np.full(n - 1, -1, dtype=np.int64)
    row_of_link[binding] = np.arange(int(binding.sum()))
    position = problem.rank[p.receiver]
    cols = np.arange(len(p), dtype=np.int64)
    as_a = position < n - 1
    as_a &= row_of_link[np.minimum(position, n - 2)] >= 0
    as_b = position > 0
    as_b &= row_of_link[np.maximum(position - 1, 0)] >= 0
    rows = np.concatenate((row_of_link[position[as_a]], row_of_link[position[as_b] - 1]))
    col = np.concatenate((cols[as_a], cols[as_b]))
    val = np.concatenate((p.time_s[as_a], -p.time_s[as_b]))
    m = int(binding.sum())
    links = np.flatnonzero(binding)

    def names() -> list[str]:
        labels = receiver_labels(problem)
        return [f"seq_{labels[seq[j]]}_{labels[seq[j + 1]]}" for j in links.tolist()]

    return RowBlock(rows, col, val, np.full(m, -np.inf), np.zeros(m), names)


def _fixed_time_indexed(problem: Problem, index: _PairIndex) -> RowBlock:
    """``X_a(t) - X_b(t) <= 0`` at each distinct pair time t of a above b's first pair time."""
    p, n = problem.pairs, problem.n_receivers
    successor = np.full(n, -1, dtype=np.int64)
    successor[problem.sequence[:-1]] = problem.sequence[1:]
    b_of_pair = successor[p.receiver]
    heads = np.flatnonzero(
        index.group_first & (b_of_pair >= 0)
        & (index.rank > index.first[np.maximum(b_of_pair, 0)]))
    a, b, t = p.receiver[heads], b_of_pair[heads], index.rank[heads]
    a_cols, a_rows = ranges(heads, index.stop[a])
    b_cols, b_rows = ranges(index.from_time(b, t), index.stop[b])
    rows = np.concatenate((a_rows, b_rows))
    col = np.concatenate((a_cols, b_cols))
    val = np.concatenate((np.ones(len(a_cols)), -np.ones(len(b_cols))))
    m = len(heads)

    def names() -> list[str]:
        labels = receiver_labels(problem)
        return [f"seq_{labels[i]}_{labels[j]}_t{r}"
                for i, j, r in zip(a.tolist(), b.tolist(), t.tolist(), strict=True)]

    return RowBlock(rows, col, val, np.full(m, -np.inf), np.zeros(m), names)


def _classes_aggregated(
    problem: Problem, index: _PairIndex, first_column: int
) -> tuple[RowBlock, ColumnBlock]:
    """Boundary B_c per class boundary: ``tau(a) <= B_c`` for a in class c, ``B_c <= tau(b)``
    for b in class c + 1."""
    p, n = problem.pairs, problem.n_receivers
    cls = problem.class_rank
    boundaries = int(cls.max())
    tau = problem.slots.time_s
    before = np.flatnonzero(cls < boundaries)  # receivers with a boundary after them
    after = np.flatnonzero(cls > 0)  # receivers with a boundary before them
    row_before = np.full(n, -1, dtype=np.int64)
    row_before[before] = np.arange(len(before))
    row_after = np.full(n, -1, dtype=np.int64)
    row_after[after] = len(before) + np.arange(len(after))
    cols = np.arange(len(p), dtype=np.int64)
    r = p.receiver
    in_before, in_after = row_before[r] >= 0, row_after[r] >= 0
    boundary_col = first_column + np.arange(boundaries, dtype=np.int64)
    rows = np.concatenate((row_before[r[in_before]], row_after[r[in_after]],
                           row_before[before], row_after[after]))
    col = np.concatenate((cols[in_before], cols[in_after], boundary_col[cls[before]],
                          boundary_col[cls[after] - 1]))
    val = np.concatenate((p.time_s[in_before], -p.time_s[in_after],
                          -np.ones(len(before)), np.ones(len(after))))
    m = len(before) + len(after)

    def row_names() -> list[str]:
        labels = receiver_labels(problem)
        return ([f"cls_{labels[i]}_before_b{cls[i]}" for i in before.tolist()]
                + [f"cls_b{cls[i] - 1}_before_{labels[i]}" for i in after.tolist()])

    def col_names() -> list[str]:
        return [f"boundary_{c}" for c in range(boundaries)]

    low = float(tau.min()) if len(tau) else 0.0
    high = float(tau.max()) if len(tau) else 0.0
    columns = ColumnBlock(np.full(boundaries, low), np.full(boundaries, high),
                          np.zeros(boundaries, dtype=bool), col_names)
    return RowBlock(rows, col, val, np.full(m, -np.inf), np.zeros(m), row_names), columns


def _classes_time_indexed(
    problem: Problem, index: _PairIndex, first_column: int
) -> tuple[RowBlock, ColumnBlock]:
    """Time-indexed class boundaries y[c, t] (see the module docstring)."""
    p = problem.pairs
    cls = problem.class_rank
    boundaries = int(cls.max())
    width = index.width
    # earliest first pair time among the receivers of class c + 1, per boundary c
    next_first = np.full(boundaries + 1, width, dtype=np.int64)
    np.minimum.at(next_first, cls - 1, np.where(cls > 0, index.first, width))
    next_first = next_first[:boundaries]
    pair_cls = cls[p.receiver]
    candidate = pair_cls < boundaries
    candidate[candidate] &= index.rank[candidate] > next_first[pair_cls[candidate]]
    grid = np.unique(pair_cls[candidate] * width + index.rank[candidate])  # (c, t) of each y
    grid_cls, grid_t = np.divmod(grid, width)
    y_col = first_column + np.arange(len(grid), dtype=np.int64)

    # a rows: X_a(t) - y[c, t] <= 0 at each distinct pair time t of a in T_c
    heads = np.flatnonzero(candidate & index.group_first)
    a = p.receiver[heads]
    a_y = np.searchsorted(grid, pair_cls[heads] * width + index.rank[heads])
    a_cols, a_rows = ranges(heads, index.stop[a])
    n_a = len(heads)

    # monotone y: y[c, t_next] - y[c, t] <= 0
    chain = np.flatnonzero(grid_cls[1:] == grid_cls[:-1])
    n_chain = len(chain)

    # b rows: y[c, t'] - X_b(t') <= 0, t' the first of T_c in each gap after a pair time of b
    tails = np.flatnonzero((pair_cls > 0) & index.group_last)
    b = p.receiver[tails]
    c_b = pair_cls[tails] - 1
    look = np.searchsorted(grid, c_b * width + index.rank[tails], side="right")
    inside = look < len(grid)
    look_c = np.minimum(look, max(len(grid) - 1, 0))
    if len(grid):
        inside &= grid_cls[look_c] == c_b
        is_last = tails == index.stop[b] - 1
        next_rank = index.rank[np.minimum(tails + 1, len(p) - 1)]
        inside &= is_last | (grid_t[look_c] <= next_rank)
    tails, b, c_b, look = tails[inside], b[inside], c_b[inside], look[inside]
    b_cols, b_rows = ranges(tails + 1, index.stop[b])
    n_b = len(tails)

    rows = np.concatenate((
        a_rows, np.arange(n_a),
        n_a + np.arange(n_chain), n_a + np.arange(n_chain),
        n_a + n_chain + b_rows, n_a + n_chain + np.arange(n_b),
    ))
    col = np.concatenate((a_cols, y_col[a_y], y_col[chain + 1], y_col[chain], b_cols,
                          y_col[look]))
    val = np.concatenate((
        np.ones(len(a_cols)), -np.ones(n_a), np.ones(n_chain), -np.ones(n_chain),
        -np.ones(len(b_cols)), np.ones(n_b),
    ))
    m = n_a + n_chain + n_b

    def row_names() -> list[str]:
        labels = receiver_labels(problem)
        return ([f"cls_{labels[i]}_before_b{c}_t{t}" for i, c, t in zip(
                    a.tolist(), pair_cls[heads].tolist(), index.rank[heads].tolist(),
                    strict=True)]
                + [f"cls_mono_b{grid_cls[j]}_t{grid_t[j + 1]}" for j in chain.tolist()]
                + [f"cls_b{c}_t{grid_t[j]}_before_{labels[i]}" for i, c, j in zip(
                    b.tolist(), c_b.tolist(), look.tolist(), strict=True)])

    def col_names() -> list[str]:
        return [f"boundary_{c}_t{t}" for c, t in zip(grid_cls.tolist(), grid_t.tolist(),
                                                     strict=True)]

    k = len(grid)
    columns = ColumnBlock(np.zeros(k), np.ones(k), np.zeros(k, dtype=bool), col_names)
    return RowBlock(rows.astype(np.int64), col, val, np.full(m, -np.inf), np.zeros(m),
                    row_names), columns
