"""The chain of slot counts of the ``classes`` order, a weaker bound than the exact chain
(:mod:`.exact_chain`) that is cheap at every node: each class's own least cost from a floor,
the next floor its least last bucket, where the class holds the slots its members cannot
leave for earlier buckets and the next class must leave out; a DP over classes, memoised.
A :class:`~aar_opt.solvers.bnb.open_order.NodeBound`.

References:

- N. Christofides, A. Mingozzi, P. Toth (1981), Networks 11(2), 145-164: a state-space
  relaxation of the exact chain (only the number of slots held is kept).
"""

from __future__ import annotations

from bisect import bisect_left

from aar_opt.solvers.bnb.matching_kernels import (
    Rows,
    block_cost,
    least_threshold,
    unplaced_before,
    within,
)
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.open_order import ClassLayout, OutOfTime, chain_over_classes
from aar_opt.solvers.bnb.tables import INF, Tables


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
