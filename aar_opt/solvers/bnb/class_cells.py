"""The dense cells of one class of the class chain (:mod:`.exact_chain`): a min-cost assignment
of its receivers (rows) to distinct slots (columns) under conditions on the slots of the end
bucket, and the least cost for every set of the end bucket's slots told apart, by
enumerating the rows' options at once.

The enumeration (:meth:`ClassCells.least_by_told`) takes each row's cells at the end bucket
and its r cheapest cells before it (r rows); up to ``SEARCHED_MOST`` combinations a
depth-first search in plain Python lists does it (the combinations of a node of the search
are mostly a handful, where numpy's calls cost more than the work), up to
``ENUMERATED_MOST`` numpy arrays over the whole grid; past that, or past
``COMBINATIONS_PER_ASSIGNMENT`` combinations per set to tell apart, one assignment per set. Of
the sets found, only those that no strict subset of no greater cost dominates are kept
(:func:`_dominated`).
"""

from __future__ import annotations

from itertools import combinations, islice
from math import comb

import numpy as np
from scipy.optimize import linear_sum_assignment

from aar_opt.solvers.bnb.matching_kernels import FORBIDDEN, least_value
from aar_opt.solvers.bnb.tables import INF, BoolArray, FloatArray, IntArray, Tables

ENUMERATED_MOST = 30_000  # most combinations of a class's options enumerated at once (arrays of
# this size take a fraction of a millisecond; 4 rows of 4 + 8 options make 20,736); past it,
# one assignment per set of slots
SEARCHED_MOST = 1024  # most combinations searched in plain Python: 15-60 us against numpy's
# 75-190 us on the nodes of wave-n100-k2-s0 (classes, mean_fuel); past ~1,000 numpy is faster
COMBINATIONS_PER_ASSIGNMENT = 1000  # combinations enumerated for the price of one assignment
# per set of slots (an assignment ~70 us, a combination 0.03-0.05 us): on large classes with
# few slots to tell apart (stream-n100-k2, classes) the assignments are twice as fast
COMPARED_MOST = 16  # most sets whose dominance is tested in plain Python; past it numpy's
# pairwise arrays are faster (163 sets, common at 1,000 x 8: 1.2 ms against 40 us)

Cell = tuple[float, int, int]  # cost, column, pair
Best = dict[int, tuple[float, tuple[int, ...]]]  # told mask -> least cost and its pairs


class ClassCells:
    """A class's rows as a dense (row, slot column) matrix of pair costs and pairs, with each
    row's cells by cost and by bucket, for its assignments (:meth:`assign`) and enumerations
    (:meth:`_enumerated`)."""

    def __init__(self, tables: Tables, rows: list[IntArray], pair_slot: IntArray) -> None:
        self.n_rows = len(rows)
        row = np.repeat(np.arange(len(rows)), [len(r) for r in rows])
        pair = np.concatenate(rows)
        cost = tables.cost_array[pair]
        self.columns, column = np.unique(pair_slot[pair], return_inverse=True)
        self.column_bucket = tables.slot_bucket[self.columns]
        # the cost and the pair of each (row, column) cell, FORBIDDEN and -1 where none
        self.matrix = np.full((self.n_rows, len(self.columns)), FORBIDDEN)
        self.matrix[row, column] = cost
        self.pairs = np.full(self.matrix.shape, -1, dtype=np.int64)
        self.pairs[row, column] = pair
        self.bottleneck = tables.is_max
        # a forced column is worth more than any difference of real costs: all of them are
        # taken whenever they can be
        self.force = 2.0 * len(rows) * float(np.abs(cost).max(initial=0.0)) + 1.0
        # each row's cells, cheapest first, and the bucket of each column, for enumerations
        self.row_cells: list[list[Cell]] = [[] for _ in rows]
        for r, c, j, e in zip(row.tolist(), cost.tolist(), column.tolist(), pair.tolist(),
                              strict=True):
            self.row_cells[r].append((c, j, e))
        self.bucket_of: list[int] = self.column_bucket.tolist()
        self.cells_at: list[dict[int, list[Cell]]] = []  # each row's cells by bucket
        for cells in self.row_cells:
            cells.sort()
            at: dict[int, list[Cell]] = {}
            for cell in cells:
                at.setdefault(self.bucket_of[cell[1]], []).append(cell)
            self.cells_at.append(at)
        self.slots_at: dict[int, list[int]] = {}  # the slots of the columns, by bucket
        for slot, b in zip(self.columns.tolist(), self.bucket_of, strict=True):
            self.slots_at.setdefault(b, []).append(slot)
        # the enumerations made (see :meth:`_enumerated`), and the sets of told slots by mask
        self.enumerated: dict[tuple[tuple[int, ...], tuple[tuple[int, ...], ...]], Best] = {}
        self.slot_sets: dict[tuple[int, ...], dict[int, frozenset[int]]] = {}

    def earliest(self, closed: frozenset[int]) -> int:
        """The latest of the rows' earliest buckets off the ``closed`` columns (no schedule
        of the rows ends before it)."""
        return max(min(b for b, cells in at.items() if any(c[1] not in closed for c in cells))
                   for at in self.cells_at)

    def closing(self, slots: frozenset[int]) -> frozenset[int]:
        """The columns of ``slots`` (those of them that some row has), to close."""
        ordered = sorted(slots)
        at = np.searchsorted(self.columns, ordered)
        return frozenset(int(j) for j, s in zip(at.tolist(), ordered, strict=True)
                         if j < len(self.columns) and self.columns[j] == s)

    def cheapest(self, closed: frozenset[int] = frozenset()) -> tuple[float, list[int]]:
        """The least cost of one pair per row on distinct slots off the ``closed`` columns,
        and its pairs (inf and [] when there is none)."""
        found = self._enumerated(int(self.column_bucket.max()) + 1, [], INF, closed)
        if found is None:
            return self.assign(INF, (), (), closed)
        return (found[0][0], list(found[0][1])) if found else (INF, [])

    def least_by_told(self, end: int, told: list[int], free: tuple[int, ...], below: float,
                      closed: frozenset[int] = frozenset()
                      ) -> list[tuple[float, frozenset[int], tuple[int, ...]]]:
        """For each set U of the ``told`` slots at bucket ``end``: the least cost of one pair
        per row on distinct slots at buckets <= ``end`` using exactly U of them (any of the
        ``free`` ones besides) and none of the ``closed`` columns, with its pairs, where it is
        less than ``below`` and no strict subset of U costs as little (see
        :func:`_dominated`); cheapest first, then fewest.

        Small classes enumerate every combination of the rows' options at once
        (:meth:`_enumerated`); larger ones take one assignment per set."""
        best = self._enumerated(end, told, below, closed)
        if best is None:
            best = {}
            for size in range(0 if free else 1, min(len(told), self.n_rows) + 1):
                for used in combinations(range(len(told)), size):
                    cost, chosen = self.assign(end, tuple(told[j] for j in used), free,
                                               closed)
                    if cost < below:
                        best[sum(1 << j for j in used)] = (cost, tuple(chosen))
            best = _undominated(best)
        sets = self.slot_sets.setdefault(tuple(told), {})
        out = []
        for mask, (cost, pairs) in sorted(best.items(),
                                          key=lambda it: (it[1][0], it[0].bit_count())):
            if mask not in sets:
                sets[mask] = frozenset(s for j, s in enumerate(told) if mask >> j & 1)
            out.append((cost, sets[mask], pairs))
        return out

    def _enumerated(self, end: int, told: list[int], below: float,
                    closed: frozenset[int]) -> Best | None:
        """:meth:`least_by_told` by enumeration, by mask of the ``told`` slots: each row's
        options are its cells at ``end`` and its ``n_rows`` cheapest cells before it (an
        assignment of least cost needs no other: a row on a dearer one finds one of those
        free, the other rows using fewer); None past ``ENUMERATED_MOST`` combinations, or
        ``COMBINATIONS_PER_ASSIGNMENT`` per set of told slots. Remembered by options and told
        slots: the sets of slots taken at the floor that leave the rows the same options
        (most of them, past the floor) share it."""
        r, bucket_of = self.n_rows, self.bucket_of
        options: list[list[Cell]] = []
        size = 1
        for cells, at in zip(self.row_cells, self.cells_at, strict=True):
            picked = list(islice((cell for cell in cells
                                  if bucket_of[cell[1]] < end and cell[1] not in closed), r))
            picked += [cell for cell in at.get(end, []) if cell[1] not in closed]
            if not picked:
                return {}
            size *= len(picked)
            if size > ENUMERATED_MOST:
                return None
            options.append(picked)
        sets = sum(comb(len(told), k) for k in range(min(len(told), r) + 1))
        if size > COMBINATIONS_PER_ASSIGNMENT * sets:
            return None
        key = (tuple(told), tuple(tuple(cell[2] for cell in picked) for picked in options))
        best = self.enumerated.get(key)
        if best is None:
            told_at = np.searchsorted(self.columns, told).tolist()
            bit = {column: 1 << j for j, column in enumerate(told_at)}
            best = self.enumerated[key] = (
                self._gridded(options, bit) if size > SEARCHED_MOST
                else _undominated(self._searched(options, bit)))
        return {mask: item for mask, item in best.items() if item[0] < below}

    def _searched(self, options: list[list[Cell]], bit: dict[int, int]) -> Best:
        """Least cost and its pairs per mask of told columns, by depth-first search over the
        rows' ``options`` on distinct columns."""
        best: Best = {}
        last = len(options) - 1
        bottleneck = self.bottleneck

        def extend(row: int, used: frozenset[int], cost: float, mask: int,
                   pairs: tuple[int, ...]) -> None:
            for c, column, pair in options[row]:
                if column in used:
                    continue
                total = max(cost, c) if bottleneck and row else cost + c
                here = mask | bit.get(column, 0)
                if row < last:
                    extend(row + 1, used | {column}, total, here, (*pairs, pair))
                elif here not in best or total < best[here][0]:
                    best[here] = (total, (*pairs, pair))

        extend(0, frozenset(), 0.0, 0, ())
        return best

    def _gridded(self, options: list[list[Cell]], bit: dict[int, int]) -> Best:
        """:meth:`_searched` on numpy arrays over the whole grid of options, keeping the masks
        that no other dominates."""
        r = self.n_rows
        columns_of = [np.array([cell[1] for cell in cells]) for cells in options]
        bits = np.zeros(len(self.columns), dtype=np.int64)
        for column, b in bit.items():
            bits[column] = b
        grids = np.ix_(*columns_of)
        total = np.zeros([len(o) for o in options])
        mask = np.zeros(total.shape, dtype=np.int64)
        ok = np.ones(total.shape, dtype=bool)
        for row, columns in enumerate(grids):
            part = self.matrix[row][columns]
            total = np.maximum(total, part) if self.bottleneck and row else total + part
            mask = mask | bits[columns]
            for other in grids[:row]:
                ok = ok & (columns != other)
        flat = np.flatnonzero(ok.ravel())
        cost, masks = total.ravel()[flat], mask.ravel()[flat]
        least = np.full(1 << len(bit), INF)
        np.minimum.at(least, masks, cost)
        # the first combination of least cost of each mask
        hits = np.flatnonzero(cost == least[masks])
        found, first = np.unique(masks[hits], return_index=True)
        lowest = least[found]
        kept = ~_dominated(lowest, found)
        picks = np.unravel_index(flat[hits[first[kept]]], total.shape)
        chosen = np.stack([self.pairs[row, columns_of[row][picks[row]]] for row in range(r)],
                          axis=1).tolist()
        return {m: (c, tuple(pairs)) for c, m, pairs in zip(
            lowest[kept].tolist(), found[kept].tolist(), chosen, strict=True)}

    def assign(self, end: float, used: tuple[int, ...], free: tuple[int, ...] = (),
               closed: frozenset[int] = frozenset()) -> tuple[float, list[int]]:
        """Least cost (total, or largest pair cost for the bottleneck objectives) of one pair
        per row on distinct slots, every pair at a bucket <= ``end`` and, at ``end``,
        exactly the slots ``used`` (each taken once) besides any of the slots ``free``, off
        the ``closed`` columns; the cost and the pairs (inf and [] when there is none)."""
        keep = self.column_bucket < end
        if used or free:  # the slots used are all at ``end``
            keep[np.searchsorted(self.columns, used + free)] = True
        keep[list(closed)] = False
        kept = self.columns[keep]
        matrix, pair = self.matrix[:, keep], self.pairs[:, keep]
        forced = np.searchsorted(kept, used)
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

        def within(limit: float) -> tuple[IntArray, IntArray] | None:
            return self._covering(np.where(matrix <= limit, 0.0, FORBIDDEN), forced, 1.0)

        found = least_value(values, lowest, within)
        if found is None:
            return INF, []
        value, (r, j) = found
        return value, pair[r, j].tolist()


def _dominated(cost: FloatArray, mask: IntArray) -> BoolArray:
    """Whether each of the distinct ``mask`` (sets of slots as bits) has a strict subset
    among the others of no greater ``cost``: it then leaves later classes fewer slots at no
    saving."""
    within = (mask[:, None] & mask[None, :]) == mask[None, :]  # [i, j]: j a subset of i
    np.fill_diagonal(within, False)
    return (within & (cost[None, :] <= cost[:, None])).any(axis=1)


def _undominated(best: Best) -> Best:
    """The masks of ``best`` that no strict subset of no greater cost dominates (see
    :func:`_dominated`; plain Python up to ``COMPARED_MOST`` masks)."""
    if len(best) > COMPARED_MOST:
        masks = np.fromiter(best, dtype=np.int64, count=len(best))
        cost = np.array([item[0] for item in best.values()])
        return {m: best[m] for m in masks[~_dominated(cost, masks)].tolist()}
    kept: Best = {}
    for mask, item in sorted(best.items(), key=lambda it: (it[1][0], it[0].bit_count())):
        if not any(k & mask == k for k in kept):
            kept[mask] = item
    return kept
