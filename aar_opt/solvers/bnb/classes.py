"""Bounds of the ``classes`` order: the virtual sweep and the chain over classes.

- Virtual sweep (time objectives): the same sweep as the fixed order's (:mod:`.sweep`) over
  *virtual* receivers, class by class, each allowed any pair of its class (they stand for
  the class's k-th earliest time).
- Class chain: each class's own least cost from a floor, the next floor its least last
  bucket, where the class holds the slots its members cannot leave for earlier buckets and
  the next class must leave out; a DP over classes, memoised.

Both are :class:`~aar_opt.solvers.bnb.open_order.NodeBound` objects.
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right

import numpy as np

from aar_opt.options import Objective, SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.bnb.kernels import (
    Rows,
    augment,
    block_cost,
    least_threshold,
    or_by_group,
    slot_bits,
    unplaced_before,
    within,
)
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.open_order import ClassLayout, OutOfTime, chain_over_classes
from aar_opt.solvers.bnb.sweep import Sweep
from aar_opt.solvers.bnb.tables import INF, Tables


class VirtualSweep:
    """The virtual sweep bound: the current class's remaining members as virtual receivers
    on slots still free, then the memoised sweep of the later classes."""

    def __init__(self, problem: Problem, options: SolveOptions, tables: Tables,
                 state: Occupancy, layout: ClassLayout) -> None:
        self.problem, self.tables, self.state, self.layout = problem, tables, state, layout
        self.objective = options.objective
        self.sweep: Sweep | None = None  # built at the first node it bounds (see _prepare)
        self.pair_bit: list[int] = []
        self.class_start: list[int] = []  # first position of each class, and n

    def _prepare(self) -> Sweep:
        """The memoised sweep over the virtual receivers, class by class: built once, at the
        first node, as most runs of the classes order end at the root."""
        tb, p, layout = self.tables, self.problem, self.layout
        self.pair_bit = slot_bits(p, tb.slot_bucket)
        bucket_time = np.asarray(tb.bucket_time_s)
        release = p.instance.receivers.release_s
        buckets: list[list[int]] = []
        masks_of: list[list[int]] = []
        terms_of: list[list[float]] = []
        for members in layout.members:
            self.class_start.append(len(buckets))
            pairs = np.concatenate([np.arange(tb.start[i], tb.start[i + 1]) for i in members])
            distinct, index = np.unique(tb.pair_bucket[pairs], return_inverse=True)
            masks = or_by_group([self.pair_bit[e] for e in pairs.tolist()], index.tolist(),
                                len(distinct))
            terms = bucket_time[distinct]
            if self.objective is Objective.TOTAL_TIME:
                terms = terms - release[members].mean()
            for _ in members:
                buckets.append(distinct.tolist())
                masks_of.append(masks)
                terms_of.append(terms.tolist())
        self.class_start.append(tb.n)
        self.sweep = Sweep(tb, buckets, masks_of, terms_of)
        return self.sweep

    def lower_bound(self, depth: int, cost: float, path: list[int], level: float) -> float:
        """``cost`` combined with the virtual sweep of positions ``depth``.."""
        return self.tables.combine(cost, self._rest(depth, path))

    def _rest(self, d: int, path: list[int]) -> float:
        sweep = self.sweep or self._prepare()
        tb, fits = self.tables, self.state.fits
        below, above, rest = self.layout.current(d, path)
        union: dict[int, int] = {}
        for i in rest:
            hi = tb.start[i + 1]
            for e in range(bisect_left(tb.bucket, below, tb.start[i], hi), hi):
                if fits(e):
                    b = tb.bucket[e]
                    union[b] = union.get(b, 0) | self.pair_bit[e]
        buckets = sorted(union)
        times = tb.bucket_time_s
        t, c = below, 0
        members: list[int] = []  # slots each virtual receiver in bucket t could take
        owner: dict[int, int] = {}
        value = -INF if tb.is_max else 0.0
        for _ in rest:
            joined = False
            if t in union:
                members.append(union[t])
                joined = augment(members, owner, len(members) - 1)
                if not joined:
                    members.pop()
            if not joined:
                after = bisect_right(buckets, t)
                if after == len(buckets):
                    return INF
                t, c = buckets[after], 0
                members, owner = [union[t]], {}
                augment(members, owner, 0)
            c += 1
            value = max(value, times[t]) if tb.is_max else value + times[t]
        if not tb.is_max:
            value -= float(self.problem.instance.receivers.release_s[rest].sum())
        if above > t:
            t, c = above, 0
        layout = self.layout
        tail = sweep.tail(self.class_start[layout.class_of[layout.order[d]] + 1], t, c)
        return (tail if tail > value else value) if tb.is_max else value + tail


class ClassChain:
    """The chain bound: the current class's remaining members on free slots from its floor,
    ending at one of their :meth:`_ends`, then the chain of later classes."""

    def __init__(self, tables: Tables, state: Occupancy, layout: ClassLayout) -> None:
        self.tables, self.state, self.layout = tables, state, layout
        self.memo: dict[tuple[int, int, int], float] = {}
        self.deadline = INF  # perf_counter s: past it the chain gives no bound (-inf)

    def lower_bound(self, depth: int, cost: float, path: list[int], level: float) -> float:
        """``cost`` combined with the chain bound of positions ``depth``.. (-inf past the
        deadline)."""
        try:
            return self._bound(depth, cost, path)
        except OutOfTime:
            return -INF

    def _bound(self, depth: int, cost: float, path: list[int]) -> float:
        tb, layout = self.tables, self.layout
        below, above, rest = layout.current(depth, path)
        later_class = layout.class_of[layout.order[depth]] + 1
        best = INF
        for term, last, held in self._ends(rest, below, True, 0):
            floor = max(below, above, last)
            first = tb.bucket_first_slot[floor]
            blocked = sum(self.state.used[first:first + tb.bucket_slots[floor]])
            if last == floor:
                blocked += held
            best = min(best, tb.combine(term, self.rest(later_class, floor, blocked)))
        return tb.combine(cost, best)

    def _class_rows(self, receivers: list[int], floor: int, fixed_state: bool,
                    blocked: int) -> Rows | None:
        """The receivers' pairs at bucket >= floor (slots, costs, buckets), None when one
        has none; then ``blocked`` placeholder members on the slots of bucket ``floor``
        (slots earlier classes hold there, which ones left open).

        ``fixed_state``: leave out slots already taken and pairs the fixed occupancy blocks.
        """
        tb, state = self.tables, self.state
        rows: Rows = []
        for i in receivers:
            hi = tb.start[i + 1]
            picked = [e for e in range(bisect_left(tb.bucket, floor, tb.start[i], hi), hi)
                      if (state.fits(e) if fixed_state else not state.banned[e])]
            if not picked:
                return None
            rows.append(([tb.slot[e] for e in picked], [tb.cost[e] for e in picked],
                         [float(tb.bucket[e]) for e in picked]))
        first = tb.bucket_first_slot[floor]
        held = list(range(first, first + tb.bucket_slots[floor]))
        for _ in range(min(blocked, len(held))):
            rows.append((held, [tb.empty] * len(held), [-1.0] * len(held)))
        return rows

    def _ends(self, receivers: list[int], floor: int, fixed_state: bool,
              blocked: int) -> list[tuple[float, int, int]]:
        """Where a class's ``receivers`` may end when they start at bucket ``floor`` with
        ``blocked`` slots held there (see :meth:`_class_rows`): (their least cost ending no
        later than L, L, the slots of L held once they end there).

        A schedule ending at L holds at least one slot of L, and as many as its members
        cannot place before L, besides the ``blocked`` ones when L is the floor. L runs from
        the least last bucket to the last bucket of a least-cost assignment: a schedule
        ending later costs no less, and leaves later classes no more room, since they then
        use nothing of that bucket. For max objectives only the least last bucket, with the
        least cost of any ending."""
        rows = self._class_rows(receivers, floor, fixed_state, blocked)
        last = INF if rows is None else least_threshold([(s, b) for s, _, b in rows])
        if rows is None or last == INF:
            return []

        def held(end: float) -> int:
            return max(1, unplaced_before(rows, end)) + (blocked if end == floor else 0)

        members = within(rows, INF)
        if self.tables.is_max:
            return [(least_threshold(members), int(last), held(last))]
        total, chosen = block_cost(members)
        end = int(self.tables.slot_bucket[chosen].max())
        moves = []
        for ceiling in sorted({b for _, _, bs in rows for b in bs if last <= b <= end}):
            term = total if ceiling == end else block_cost(within(rows, ceiling))[0]
            if term < INF:
                moves.append((term, int(ceiling), held(ceiling)))
        return moves

    def rest(self, c0: int, f0: int, blocked0: int) -> float:
        """Bound of classes c0.. when class c0 starts no earlier than bucket f0, where
        earlier classes hold ``blocked0`` slots: a DP over classes, each ending at one of its
        :meth:`_ends` (see :func:`~aar_opt.solvers.bnb.open_order.chain_over_classes`)."""
        members = self.layout.members
        return chain_over_classes(
            (c0, f0, blocked0), len(members), self.tables,
            lambda key: self._ends(members[key[0]], key[1], False, key[2]),
            lambda key, move: (key[0] + 1, move[1], move[2]), self.memo, self.deadline)
