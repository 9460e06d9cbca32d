"""The remaining-receivers matching bound of ``classes`` and ``free``.

The receivers not yet fixed each take a distinct slot among their still-allowed pairs (slot
free, not before their class floor, holding within the fixed occupancy): a min-cost
matching, or a bottleneck matching for ``makespan`` / ``min_fuel``. For ``classes`` the
later classes also wait for every member of the current one.

References:

- H. W. Kuhn (1955), The Hungarian method for the assignment problem, Naval Res. Logist. Quart.
  2, 83-97.
- D. F. Crouse (2016), On implementing 2D rectangular assignment algorithms, IEEE Trans.
  Aerosp. Electron. Syst. 52(4), 1679-1696: SciPy's least-cost assignment.
- R. Burkard, M. Dell'Amico, S. Martello (2009), Assignment Problems, SIAM, ch. 6: the
  bottleneck assignment.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from aar_opt.slots import Problem
from aar_opt.solvers.bnb.matching_kernels import least_value
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.open_order import ClassLayout
from aar_opt.solvers.bnb.tables import INF, Tables
from aar_opt.solvers.matching import (
    covering_matching,
    matched_edges,
    min_cost_full_matching,
)

IntArray = NDArray[np.int64]
FloatArray = NDArray[np.float64]

NO_BUCKET = 1 << 40  # a bucket past every real one: marks a receiver with no allowed pair


class RemainingMatching:
    """A :class:`~aar_opt.solvers.bnb.open_order.NodeBound`: the remaining receivers on
    distinct slots."""

    def __init__(self, problem: Problem, tables: Tables, state: Occupancy,
                 layout: ClassLayout) -> None:
        tb, p = tables, problem
        self.tables, self.state, self.layout = tables, state, layout
        self.np_slot = p.pairs.slot
        self.np_fa = np.asarray(tb.fa)
        self.np_fp = np.asarray(tb.fp)
        self.np_holds = self.np_fa <= self.np_fp
        self.np_receiver = p.pairs.receiver
        self.np_starts = p.pairs.start[:-1]
        self.used_view = np.frombuffer(state.used, dtype=np.uint8)
        self.banned_view = np.frombuffer(state.banned, dtype=np.uint8)
        self.occ_view = None if state.occ is None else np.frombuffer(state.occ, dtype=np.uint8)
        self.remaining = np.zeros(tb.n, dtype=bool)
        # matching rows: receivers numbered by branching position (remaining ones are a suffix)
        self.row_of = np.empty(tb.n, dtype=np.int64)
        self.row_of[np.asarray(layout.order)] = np.arange(tb.n)

    deadline = INF  # one matching is quick at every node (see :class:`.open_order.NodeBound`)

    def lower_bound(self, depth: int, cost: float, path: list[int], level: float) -> float:
        """``cost`` combined with the matching bound of positions ``depth``.."""
        self.remaining[:] = False
        self.remaining[self.layout.order[depth:]] = True
        return self.tables.combine(cost, self._rest(depth, path, level))

    def _rest(self, d: int, path: list[int], level: float) -> float:
        """Least cost of the receivers at positions d.. on distinct allowed slots."""
        tb, layout = self.tables, self.layout
        floor = layout.floors(path)
        allowed = self.remaining[self.np_receiver] & (self.used_view[self.np_slot] == 0)
        allowed &= self.banned_view == 0
        allowed &= tb.pair_bucket >= floor[self.np_receiver]
        if self.occ_view is not None:
            full = self.occ_view >= self.state.capacity
            prefix = np.concatenate(([0], np.cumsum(full)))
            blocked = self.np_holds & (prefix[np.minimum(self.np_fp + 1, tb.n_flat)]
                                       > prefix[np.minimum(self.np_fa, tb.n_flat)])
            allowed &= ~blocked
        if layout.ordered and d < tb.n:
            # later classes wait for every member of the current one, each no earlier than
            # its earliest allowed bucket
            current = layout.class_of[layout.order[d]]
            members = np.asarray(layout.order[d:], dtype=np.int64)
            members = members[layout.classes[members] == current]
            earliest = np.minimum.reduceat(np.where(allowed, tb.pair_bucket, NO_BUCKET),
                                           self.np_starts)[members]
            if earliest.max() >= NO_BUCKET:
                return INF
            later = layout.classes[self.np_receiver] > current
            allowed &= ~later | (tb.pair_bucket >= int(earliest.max()))
        pick = np.flatnonzero(allowed)
        rows = tb.n - d
        who = self.np_receiver[pick]
        if np.unique(who).size < rows:
            return INF
        row = self.row_of[who] - d
        col_slots, col = np.unique(self.np_slot[pick], return_inverse=True)
        if col_slots.size < rows:
            return INF
        cost = tb.cost_array[pick]
        if tb.is_max:
            return _bottleneck(rows, row, col, col_slots.size, cost, level)
        cols = col_slots.size
        matched = min_cost_full_matching(row, col, cost, (rows, cols))
        if matched is None:
            return INF
        return float(cost[matched_edges(row, col, matched, cols)].sum())


def _bottleneck(rows: int, row: IntArray, col: IntArray, cols: int, cost: FloatArray,
                level: float) -> float:
    """Least threshold at which every row has a distinct column among pairs within it
    (binary search from the largest row minimum; stops early at or above ``level``)."""
    order = np.argsort(row, kind="stable")
    row, col, cost = row[order], col[order], cost[order]
    values = np.unique(cost)
    per_row = np.full(rows, INF)
    np.minimum.at(per_row, row, cost)
    lowest = float(per_row.max())
    first = float(values[int(np.searchsorted(values, lowest))])
    if first >= level:
        return first

    def matches(limit: float) -> IntArray | None:
        keep = cost <= limit
        return covering_matching(row[keep], col[keep], (rows, cols))

    found = least_value(values, lowest, matches)
    return INF if found is None else found[0]
