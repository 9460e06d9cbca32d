"""The exact class chain of ``classes`` without capacity.

Classes meet only in the bucket where one ends and the next begins: every member of class
c + 1 takes a bucket at or after the last bucket L of class c, and at L only a slot that the
earlier classes left free. So a DP over classes whose state is (class, floor bucket f, slots
S of f already taken) is exact: class c, on pairs at buckets >= f and off S at f, ends at a
bucket L using exactly the slots U of L (a min-cost assignment with U's columns forced), and
leaves (c + 1, L, U, plus S when L = f). Ends after the last bucket of the class's
unconstrained least-cost assignment are dominated (no cheaper, and later classes get fewer
slots), so L runs from the least reachable last bucket up to it.

With priced pair costs (:mod:`.priced`) the same DP is a Lagrangian bound of the classes
order with capacity, stronger than the LP since its subproblem keeps integrality; and its
argmin (:meth:`ClassSetChain.schedule`) is a schedule in the classes order, optimal whenever
it meets capacity.
"""

from __future__ import annotations

from bisect import bisect_left
from itertools import combinations

import numpy as np
from scipy.optimize import linear_sum_assignment

from aar_opt.solvers.bnb.kernels import FORBIDDEN
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.open_order import ClassLayout, OutOfTime, chain_over_classes
from aar_opt.solvers.bnb.tables import INF, FloatArray, IntArray, Tables
from aar_opt.solvers.matching import least_passing

Key = tuple[int, int, frozenset[int]]

Move = tuple[float, int, frozenset[int], tuple[int, ...]]  # cost, end, slots at end, pairs


class ClassSetChain:
    """A :class:`~aar_opt.solvers.bnb.open_order.NodeBound`: the current class's remaining
    members on pairs that fit, then the exact chain of the later classes."""

    def __init__(self, tables: Tables, state: Occupancy, layout: ClassLayout) -> None:
        self.tables, self.state, self.layout = tables, state, layout
        self.memo: dict[Key, float] = {}
        self.best_move: dict[Key, Move] = {}
        self.deadline = INF  # perf_counter s: past it the chain gives no bound (-inf)

    def lower_bound(self, depth: int, cost: float, path: list[int], level: float) -> float:
        """``cost`` plus the chain bound of positions ``depth``.. (-inf past the deadline)."""
        try:
            value, _ = self._from_node(depth, path)
        except OutOfTime:
            return -INF
        return self.tables.combine(cost, value)

    def schedule(self) -> list[int] | None:
        """The pairs of the root's least-cost chain (one per receiver); None without one or
        past the deadline."""
        try:
            value, move = self._from_node(0, [])
        except OutOfTime:
            return None
        if move is None or value == INF:
            return None
        pairs = list(move[3])
        key = self._next_key(0, move)
        while key[0] < len(self.layout.members):
            move = self.best_move[key]
            pairs += move[3]
            key = self._next_key(key[0], move, key)
        return pairs

    def _next_key(self, c: int, move: Move, key: Key | None = None) -> Key:
        """State after class c takes ``move`` (from ``key``, or from the root's state)."""
        _, end, slots, _ = move
        if key is not None and key[1] == end:
            slots = slots | key[2]
        return c + 1, end, slots

    def _from_node(self, depth: int, path: list[int]) -> tuple[float, Move | None]:
        tb, layout = self.tables, self.layout
        below, above, rest = layout.current(depth, path)
        later = layout.class_of[layout.order[depth]] + 1
        best, chosen = INF, None
        for move in self._ends(rest, below, frozenset(), True):
            term, last, slots, _ = move
            floor = max(above, last)
            first = tb.bucket_first_slot[floor]
            taken = frozenset(s for s in range(first, first + tb.bucket_slots[floor])
                              if self.state.used[s])
            if last == floor:
                taken |= slots
            value = tb.combine(term, self._chain(later, floor, taken))
            if value < best:
                best, chosen = value, move
        return best, chosen

    def _ends(self, receivers: list[int], floor: int, taken: frozenset[int],
              fixed_state: bool) -> list[Move]:
        """The non-dominated ends (cost, L, slots used at L, pairs) of ``receivers`` on pairs
        at buckets >= ``floor`` off the ``taken`` slots there; ``fixed_state``: only pairs
        that fit the fixed occupancy (else those not banned).

        An end is dominated by a no dearer one at an earlier bucket, or at the same bucket
        with fewer slots used: either leaves later classes every slot it leaves, and more."""
        tb, state = self.tables, self.state
        rows: list[list[int]] = []
        for i in receivers:
            hi = tb.start[i + 1]
            picked = [e for e in range(bisect_left(tb.bucket, floor, tb.start[i], hi), hi)
                      if (state.fits(e) if fixed_state else not state.banned[e])
                      and not (tb.bucket[e] == floor and tb.slot[e] in taken)]
            if not picked:
                return []
            rows.append(picked)
        cells = _Cells(tb, rows)
        total, pairs = cells.assign(INF, ())
        if total == INF:
            return []
        latest = max(tb.bucket[e] for e in pairs)
        earliest = max(min(tb.bucket[e] for e in row) for row in rows)
        moves: list[Move] = []
        cheapest_before = INF
        for end in sorted({b for b in cells.bucket.tolist() if earliest <= b <= latest}):
            at_end = sorted(set(cells.slot[cells.bucket == end].tolist()))
            here: list[Move] = []
            for size in range(1, min(len(at_end), len(rows)) + 1):
                for used in combinations(at_end, size):
                    cost, chosen = cells.assign(end, used)
                    slots = frozenset(used)
                    if cost < cheapest_before and not any(
                            c <= cost and u < slots for c, _, u, _ in here):
                        here.append((cost, end, slots, tuple(chosen)))
            moves += here
            cheapest_before = min([cheapest_before] + [m[0] for m in here])
        return moves

    def _chain(self, c0: int, f0: int, taken0: frozenset[int]) -> float:
        """Least cost of classes c0.. from floor bucket f0 with ``taken0`` slots of f0 held by
        earlier classes (see :func:`~aar_opt.solvers.bnb.open_order.chain_over_classes`)."""
        members = self.layout.members
        return chain_over_classes(
            (c0, f0, taken0), len(members), self.tables,
            lambda key: self._ends(members[key[0]], key[1], key[2], False),
            lambda key, move: self._next_key(key[0], move, key), self.memo, self.deadline,
            self.best_move)


class _Cells:
    """The pairs of a class's rows as arrays (row, pair, slot, bucket, cost, column), for the
    assignments of :meth:`assign`."""

    def __init__(self, tables: Tables, rows: list[list[int]]) -> None:
        pairs = [e for row in rows for e in row]
        self.n_rows = len(rows)
        self.row = np.repeat(np.arange(len(rows)), [len(row) for row in rows])
        self.pair = np.asarray(pairs, dtype=np.int64)
        self.slot = np.asarray([tables.slot[e] for e in pairs], dtype=np.int64)
        self.bucket = np.asarray([tables.bucket[e] for e in pairs], dtype=np.int64)
        self.cost = np.asarray([tables.cost[e] for e in pairs], dtype=np.float64)
        self.columns, self.column = np.unique(self.slot, return_inverse=True)
        self.bottleneck = tables.is_max
        # a forced column is worth more than any difference of real costs: all of them are
        # taken whenever they can be
        self.force = 2.0 * len(rows) * float(np.abs(self.cost).max(initial=0.0)) + 1.0

    def assign(self, end: float, used: tuple[int, ...]) -> tuple[float, list[int]]:
        """Least cost (total, or largest pair cost for the bottleneck objectives) of one pair
        per row on distinct slots, every pair at a bucket <= ``end`` and, at ``end``,
        exactly the slots ``used`` (each taken once); the cost and the pairs (inf and []
        when there is none)."""
        keep = self.bucket < end
        for slot in used:
            keep |= self.slot == slot  # the slots used are all at ``end``
        matrix = np.full((self.n_rows, len(self.columns)), FORBIDDEN)
        pair = np.full(matrix.shape, -1, dtype=np.int64)
        rows, columns = self.row[keep], self.column[keep]
        matrix[rows, columns] = self.cost[keep]
        pair[rows, columns] = self.pair[keep]
        forced = np.searchsorted(self.columns, used)
        if self.bottleneck:
            return self._least_largest(matrix, pair, forced)
        found = self._covering(matrix, forced, self.force)
        if found is None:
            return INF, []
        r, j = found
        return float(matrix[r, j].sum()), pair[r, j].tolist()

    def _covering(self, matrix: FloatArray, forced: IntArray, force: float
                  ) -> tuple[IntArray, IntArray] | None:
        """A least-cost assignment of every row that takes every ``forced`` column (each
        worth ``force`` more than any difference of costs), or None."""
        priced = matrix.copy()
        priced[:, forced] -= force
        r, j = linear_sum_assignment(priced)
        if len(r) < self.n_rows or matrix[r, j].max() >= FORBIDDEN or not set(
                forced.tolist()) <= set(j.tolist()):
            return None
        return r, j

    def _least_largest(self, matrix: FloatArray, pair: IntArray, forced: IntArray
                       ) -> tuple[float, list[int]]:
        """The bottleneck form of :meth:`assign`: the least threshold at which such an
        assignment exists on the cells within it (bisection over the cell costs)."""
        values = np.unique(matrix[matrix < FORBIDDEN])
        if not len(values):
            return INF, []
        lowest = matrix.min(axis=1).max()
        if lowest >= FORBIDDEN:  # a row with no cell
            return INF, []

        def within(index: int) -> tuple[IntArray, IntArray] | None:
            return self._covering(np.where(matrix <= values[index], 0.0, FORBIDDEN), forced,
                                  1.0)

        found = least_passing(int(np.searchsorted(values, lowest)), len(values) - 1, within)
        if found is None:
            return INF, []
        index, (r, j) = found
        return float(values[index]), pair[r, j].tolist()
