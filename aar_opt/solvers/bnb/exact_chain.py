"""The exact class chain of ``classes`` without capacity.

Classes meet only in the bucket where one ends and the next begins: every member of class
c + 1 takes a bucket at or after the last bucket L of class c, and at L only a slot that the
earlier classes left free. So a DP over classes whose state is (class, floor bucket f, slots
S of f already taken) is exact: class c, on pairs at buckets >= f and off S at f, ends at a
bucket L using exactly the slots U of L (a min-cost assignment with U's columns forced), and
leaves (c + 1, L, U, plus S when L = f). Ends after the last bucket of the class's
unconstrained least-cost assignment are dominated (no cheaper, and later classes get fewer
slots), so L runs from the least reachable last bucket up to it. Only the slots that a
later class can take are told apart in S and U.

At the root the DP runs forward, class by class, keeping only the states no other dominates
(an earlier floor, or the same floor with fewer slots taken, at no greater cost); at a node
of the search it runs backward from the node's state, memoised across nodes.

With priced pair costs (:mod:`.open_root`) the same DP is a Lagrangian bound of the classes
order with capacity, stronger than the LP since its subproblem keeps integrality; and its
argmin (:meth:`ClassSetChain.root`) is a schedule in the classes order, optimal whenever
it meets capacity.

References:

- R. Bellman (1957), Dynamic Programming, Princeton University Press.
- T. Ibaraki (1977), The power of dominance relations in branch-and-bound algorithms, J. ACM
  24(2), 264-279: the states dropped as dominated.
"""

from __future__ import annotations

import time
from bisect import bisect_left

import numpy as np

from aar_opt.solvers.bnb.bucket_chain import BEAM_SCALE, SUBSET_CLASS_MOST, BucketChain
from aar_opt.solvers.bnb.class_cells import ClassCells
from aar_opt.solvers.bnb.count_chain import ClassChain
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.open_order import ClassLayout, OutOfTime, chain_over_classes
from aar_opt.solvers.bnb.tables import INF, BoolArray, IntArray, Tables

Key = tuple[int, int, frozenset[int]]

Move = tuple[float, int, frozenset[int], tuple[int, ...]]  # cost, end, slots at end, pairs
Trail = tuple[tuple[int, ...], "Trail"] | None  # the pairs of a state's classes, latest first


class ClassSetChain:
    """A :class:`~aar_opt.solvers.bnb.open_order.NodeBound`: the current class's remaining
    members on pairs that fit, then the exact chain of the later classes."""

    def __init__(self, tables: Tables, state: Occupancy, layout: ClassLayout) -> None:
        self.tables, self.state, self.layout = tables, state, layout
        self.memo: dict[Key, float] = {}
        self.root_moves: dict[Key, list[Move]] = {}  # the root's class moves, by state
        self.cells: dict[tuple[int, int], ClassCells | None] = {}  # by class and floor
        self.deadline = INF  # perf_counter s: past it the chain gives no bound (-inf)
        # the root's DP over buckets where every class is small (see :meth:`root`), and the
        # one of an earlier chain whose assignments it may take (see :meth:`reuse_moves`)
        self.small_classes = max(map(len, layout.members), default=0) <= SUBSET_CLASS_MOST
        self.buckets: BucketChain | None = None
        self.earlier: tuple[BucketChain, BoolArray] | None = None
        # the last class with a pair on each slot: a slot taken by an earlier class matters
        # to a state of class c only when it is at least c
        last_class = np.full(tables.n_slots, -1, dtype=np.int64)
        self.pair_slot = np.asarray(tables.slot, dtype=np.int64)
        np.maximum.at(last_class, self.pair_slot, layout.pair_class)
        self.last_class: list[int] = last_class.tolist()

    def lower_bound(self, depth: int, cost: float, path: list[int], level: float) -> float:
        """``cost`` plus the chain bound of positions ``depth``.. (-inf past the deadline)."""
        try:
            value = self._from_node(depth, path)
        except OutOfTime:
            return -INF
        return self.tables.combine(cost, value)

    def root(self, beam: int | None = None) -> tuple[float, list[int] | None]:
        """The root's least cost over every class and its pairs (one per receiver; None
        when there is no schedule). Where no class has more than ``SUBSET_CLASS_MOST``
        receivers, by the DP over buckets (:mod:`.bucket_chain`); else by a forward DP over
        the classes that keeps only the undominated states of each (see
        :func:`_undominated`): both visit far fewer states than the memoised chain of
        :meth:`lower_bound`. With ``beam``, only that many states of each class
        (``BEAM_SCALE`` times as many of each bucket) go on, those of least cost so far plus
        an estimate of the rest: a schedule and its cost, in a fraction of the time, but no
        bound. :class:`OutOfTime` past the deadline."""
        if self.small_classes:
            self.buckets = BucketChain(self.tables, self.state.banned, self.layout.members,
                                       self.deadline)
            if self.earlier is not None:
                self.buckets.reuse(*self.earlier)
                self.earlier = None
            return self.buckets.solve(None if beam is None else BEAM_SCALE * beam)
        tb, members = self.tables, self.layout.members
        counts = ClassChain(tb, self.state, self.layout)  # ranks a beam's states
        counts.deadline = self.deadline
        # state (floor bucket, slots taken there) -> (cost so far, pairs as a linked list)
        layer: dict[tuple[int, frozenset[int]], tuple[float, Trail]] = {
            (0, frozenset()): (tb.empty, None)}
        for c, receivers in enumerate(members):
            following: dict[tuple[int, frozenset[int]], tuple[float, Trail]] = {}
            states = _undominated(layer)
            if beam is not None and len(states) > beam:
                states = sorted(states, key=lambda it: tb.combine(
                    it[1][0], counts.rest(c, it[0][0], len(it[0][1]))))[:beam]
            for (floor, taken), (so_far, trail) in states:
                if time.perf_counter() > self.deadline:
                    raise OutOfTime
                moves = self.root_moves.get((c, floor, taken))
                if moves is None:
                    moves = self.root_moves[c, floor, taken] = self._ends(
                        receivers, floor, taken, False)
                for move in moves:
                    _, end, slots_after = self._next_key((c, floor, taken), move)
                    value = tb.combine(so_far, move[0])
                    if value < following.get((end, slots_after), (INF,))[0]:
                        following[end, slots_after] = (value, (move[3], trail))
            if not following:
                return INF, None
            layer = following
        value, trail = min(layer.values(), key=lambda item: item[0])
        schedule: list[int] = []
        while trail is not None:
            schedule += trail[0]
            trail = trail[1]
        return value, schedule

    def reuse_moves(self, earlier: ClassSetChain, changed: BoolArray) -> None:
        """Take the root's class moves (or the DP over buckets' assignments) of ``earlier``,
        a chain whose pairs differ (in cost or bans) from this one's only in the pairs
        ``changed``: a class's moves depend on its own pairs alone."""
        moved = set(self.layout.pair_class[changed].tolist())
        self.root_moves = {key: moves for key, moves in earlier.root_moves.items()
                           if key[0] not in moved}
        if earlier.buckets is not None:
            self.earlier = (earlier.buckets, changed)

    def _next_key(self, key: Key, move: Move) -> Key:
        """State after the class of ``key`` takes ``move``."""
        c, floor, taken = key
        _, end, slots, _ = move
        if floor == end:
            slots = slots | taken
        return c + 1, end, self._relevant(slots, c + 1)

    def _relevant(self, slots: frozenset[int], c: int) -> frozenset[int]:
        """The ``slots`` that some receiver of class c or later can take: the others make no
        difference to a state of class c, which is then shared by more schedules."""
        last = self.last_class
        return frozenset(s for s in slots if last[s] >= c)

    def _from_node(self, depth: int, path: list[int]) -> float:
        tb, layout = self.tables, self.layout
        below, above, rest = layout.current(depth, path)
        later = layout.class_of[layout.order[depth]] + 1
        best = INF
        for move in self._ends(rest, below, frozenset(), True):
            term, last, slots, _ = move
            floor = max(above, last)
            first = tb.bucket_first_slot[floor]
            taken = frozenset(s for s in range(first, first + tb.bucket_slots[floor])
                              if self.state.used[s])
            if last == floor:
                taken |= slots
            value = tb.combine(term, self._chain(later, floor, self._relevant(taken, later)))
            best = min(best, value)
        return best

    def _ends(self, receivers: list[int], floor: int, taken: frozenset[int],
              fixed_state: bool) -> list[Move]:
        """The non-dominated ends (cost, L, slots used at L, pairs) of ``receivers`` on pairs
        at buckets >= ``floor`` off the ``taken`` slots there; ``fixed_state``: only pairs
        that fit the fixed occupancy (else those not banned).

        An end is dominated by a no dearer one at an earlier bucket, or at the same bucket
        with fewer slots used: either leaves later classes every slot it leaves, and more.
        Only the slots at L that a later class can take are told apart (see
        :meth:`_relevant`); the others are free to use. The last class has one move, its
        least-cost assignment: nothing after it cares where it ends."""
        tb = self.tables
        c = self.layout.class_of[receivers[0]]
        if fixed_state:
            cells = self._cells(receivers, floor, True)
        else:  # one class's cells from one floor serve every set of slots taken there
            key = (c, floor)
            if key not in self.cells:
                self.cells[key] = self._cells(receivers, floor, False)
            cells = self.cells[key]
        if cells is None:
            return []
        closed = cells.closing(taken)
        total, pairs = cells.cheapest(closed)
        if total == INF:
            return []
        latest = max(tb.bucket[e] for e in pairs)
        if c + 1 == len(self.layout.members):  # no class after it cares where it ends
            return [(total, latest, frozenset(), tuple(pairs))]
        earliest = cells.earliest(closed)
        moves: list[Move] = []
        cheapest_before = INF
        later = c + 1
        for end in sorted(b for b in cells.slots_at if earliest <= b <= latest):
            at_end = [s for s in cells.slots_at[end] if end != floor or s not in taken]
            told = [s for s in at_end if self.last_class[s] >= later]
            free = tuple(s for s in at_end if self.last_class[s] < later)
            here = [(cost, end, slots, chosen) for cost, slots, chosen in
                    cells.least_by_told(end, told, free, cheapest_before, closed)]
            moves += here
            cheapest_before = min([cheapest_before] + [m[0] for m in here])
        return moves

    def _cells(self, receivers: list[int], floor: int, fixed_state: bool
               ) -> ClassCells | None:
        """The cells of ``receivers`` on their pairs at buckets >= ``floor`` (see
        :meth:`_ends`) up to the last bucket any set of slots taken at ``floor`` lets them
        need: a least-cost assignment of r rows takes each row's pair among its r cheapest
        still open, each at ``floor`` or among its r cheapest after it, so no end comes
        later than the latest of those. None when a receiver has no pair."""
        tb, state, r = self.tables, self.state, len(receivers)
        banned = np.frombuffer(state.banned, dtype=np.uint8)
        rows: list[IntArray] = []
        for i in receivers:
            lo, hi = bisect_left(tb.bucket, floor, tb.start[i], tb.start[i + 1]), tb.start[i + 1]
            row = lo + np.flatnonzero(banned[lo:hi] == 0)
            if fixed_state:
                row = row[[state.fits(e) for e in row.tolist()]]
            if not len(row):
                return None
            rows.append(row)
        later = [row[tb.pair_bucket[row] > floor] for row in rows]
        cheapest = [row if len(row) <= r else row[np.argpartition(tb.cost_array[row], r - 1)[:r]]
                    for row in later]
        horizon = max([floor] + [int(tb.pair_bucket[row].max()) for row in cheapest if len(row)])
        return ClassCells(tb, [row[tb.pair_bucket[row] <= horizon] for row in rows],
                          self.pair_slot)

    def _chain(self, c0: int, f0: int, taken0: frozenset[int]) -> float:
        """Least cost of classes c0.. from floor bucket f0 with ``taken0`` slots of f0 held by
        earlier classes (see :func:`~aar_opt.solvers.bnb.open_order.chain_over_classes`)."""
        members = self.layout.members
        return chain_over_classes(
            (c0, f0, taken0), len(members), self.tables,
            lambda key: self._ends(members[key[0]], key[1], key[2], False),
            self._next_key, self.memo, self.deadline)


def _undominated(layer: dict[tuple[int, frozenset[int]], tuple[float, Trail]]
                 ) -> list[tuple[tuple[int, frozenset[int]], tuple[float, Trail]]]:
    """The states of ``layer`` that no other dominates. A state (floor f, slots S taken
    there) at cost g dominates one (f', S') at g' >= g when f < f', or f = f' and S is a
    subset of S': every schedule of the later classes from (f', S') is one from (f, S)."""
    kept: list[tuple[tuple[int, frozenset[int]], tuple[float, Trail]]] = []
    for item in sorted(layer.items(), key=lambda it: (it[1][0], it[0][0], len(it[0][1]))):
        (floor, taken), _ = item
        if not any(f < floor or (f == floor and s <= taken) for (f, s), _ in kept):
            kept.append(item)
    return kept
