"""The exact class chain of ``classes`` without capacity, as a DP over buckets, for classes
of few receivers.

Between two buckets, a schedule of the classes order has placed every receiver of the
classes before some class c, a set S of class c's receivers, and none of the later classes:
the state (c, S). At bucket t a step places a set R of receivers on t's slots, by a
least-cost assignment onto them: some of class c's unplaced receivers, and, when R holds all
of them, the next classes' in turn, whole classes and then part of one. The DP keeps the
least cost of each state, bucket by bucket, and drops the states that one further ahead
dominates (:meth:`BucketChain._undominated`).

A state's placed receivers are a subset of class c's, so the states grow as 2^|c|: this DP
serves classes of at most ``SUBSET_CLASS_MOST`` receivers, where it visits a fraction of the
states of the chain over classes (:mod:`.exact_chain`) and needs no enumeration of a class's
assignments: 2-4x faster on the medium sets of small classes, 5.7x at 1,000 x 8.

References:

- M. Held, R. M. Karp (1962), A dynamic programming approach to sequencing problems, J. SIAM
  10(1), 196-210: a DP whose states are subsets.
- T. Ibaraki (1977), J. ACM 24(2), 264-279: dominance between states.
"""

from __future__ import annotations

import time

import numpy as np

from aar_opt.solvers.bnb.open_order import OutOfTime
from aar_opt.solvers.bnb.tables import INF, BoolArray, Tables

SUBSET_CLASS_MOST = 6  # most receivers per class for this DP, whose states grow as 2^|c|:
# with classes of at most 4 it is the faster on every medium set; of 8 at one slot an instant
# (stream-n100-k2 s0 and s1, three objectives) it takes 63 ms against 53 ms over classes, of
# 11 (the paper's scenario) 28 ms against 1.2 ms, of 16 (stream-n200-k4) 0.9 s against 31 ms

BEAM_SCALE = 4  # a beam here keeps this many times the states a class of the chain over
# classes keeps: a bucket holds part of a class, and 4 states a bucket lose every schedule on
# half the medium sets (16 lose none)

TABLE_CLOCK_EVERY = 256  # assignment-table entries between clock reads: an entry costs a loop
# over a receiver's slots of the bucket, a clock read about as much

Key = tuple[int, int]  # class c, mask of its placed receivers
Trail = tuple[tuple[int, ...], "Trail"] | None  # the pairs of each bucket, latest first
Layer = dict[Key, tuple[float, Trail]]
Assigned = dict[int, tuple[float, tuple[int, ...]]]  # slot mask used -> least cost, pairs


class BucketChain:
    """The DP over buckets on the pairs that ``banned`` leaves, for the receivers of
    ``members`` (class by class, each a list of receivers)."""

    def __init__(self, tables: Tables, banned: bytearray, members: list[list[int]],
                 deadline: float) -> None:
        self.tables, self.members, self.deadline = tables, members, deadline
        tb = tables
        n_buckets = len(tb.bucket_slots)
        self.full = [(1 << len(m)) - 1 for m in members] + [0]  # and the class past the last
        alive = np.flatnonzero(np.frombuffer(banned, dtype=np.uint8) == 0)
        self.pair_receiver = np.repeat(np.arange(tb.n), np.diff(tb.start))
        receiver = self.pair_receiver[alive]
        bucket = tb.pair_bucket[alive]
        slot = np.asarray(tb.slot)[alive] - np.asarray(tb.bucket_first_slot)[bucket]
        # each receiver's pairs at each bucket (slot within the bucket, cost, pair)
        self.cells: dict[tuple[int, int], list[tuple[int, float, int]]] = {}
        cells = self.cells
        for i, b, s, c, e in zip(receiver.tolist(), bucket.tolist(), slot.tolist(),
                                 tb.cost_array[alive].tolist(), alive.tolist(), strict=True):
            cells.setdefault((i, b), []).append((s, c, e))
        # per class and bucket, the mask of its receivers with a pair there
        self.present: list[dict[int, int]] = [{} for _ in members]
        position = {i: (c, j) for c, receivers in enumerate(members)
                    for j, i in enumerate(receivers)}
        for i, b in cells:
            c, j = position[i]
            self.present[c][b] = self.present[c].get(b, 0) | 1 << j
        last = np.full(tb.n, -1, dtype=np.int64)
        np.maximum.at(last, receiver, bucket)
        cheapest = np.full((tb.n, n_buckets + 1), INF)  # cheapest pair at each bucket
        np.minimum.at(cheapest, (receiver, bucket), tb.cost_array[alive])
        # the cheapest pair of each receiver after each bucket, a lower bound on its cost
        # to come (its row at t: buckets > t)
        after = np.minimum.accumulate(cheapest[:, ::-1], axis=1)[:, ::-1][:, 1:]
        self.after: list[list[float]] = after.tolist()
        # over the classes after c, their receivers' cheapest pairs after each bucket summed
        # (sum objectives) and the largest (bottleneck), and the least of their last buckets
        later_sum = np.zeros((len(members) + 1, n_buckets))
        later_most = np.full((len(members) + 1, n_buckets), -INF)
        later_last = np.full(len(members) + 1, n_buckets, dtype=np.int64)
        for c in range(len(members) - 1, -1, -1):
            receivers = members[c]
            later_sum[c] = later_sum[c + 1] + after[receivers].sum(axis=0)
            later_most[c] = np.maximum(later_most[c + 1], after[receivers].max(
                axis=0, initial=-INF))
            later_last[c] = min(later_last[c + 1], last[receivers].min(initial=n_buckets))
        self.later_sum: list[list[float]] = later_sum[1:].tolist() + [[0.0] * n_buckets]
        self.later_most: list[list[float]] = later_most[1:].tolist() + [[-INF] * n_buckets]
        self.later_last: list[int] = later_last[1:].tolist() + [n_buckets]
        self.last: list[int] = last.tolist()
        self.assigned: dict[tuple[int, tuple[int, ...]], Assigned] = {}
        self.least: dict[tuple[int, tuple[int, ...]], tuple[float, tuple[int, ...]]] = {}
        self.closes: dict[Key, int] = {}

    def reuse(self, earlier: BucketChain, changed: BoolArray) -> None:
        """Take the assignments of ``earlier``, a DP whose pairs differ (in cost or bans) from
        this one's only in the pairs ``changed``: an assignment at a bucket depends on its
        receivers' pairs there alone."""
        touched = set(zip(self.pair_receiver[changed].tolist(),
                          self.tables.pair_bucket[changed].tolist(), strict=True))

        def kept(key: tuple[int, tuple[int, ...]]) -> bool:
            t, receivers = key
            return not any((i, t) in touched for i in receivers)

        self.assigned = {k: v for k, v in earlier.assigned.items() if kept(k)}
        self.least = {k: v for k, v in earlier.least.items() if kept(k)}

    def solve(self, beam: int | None = None) -> tuple[float, list[int] | None]:
        """The least cost and its pairs (one per receiver; None when there is no schedule).
        With ``beam``, only that many states go on after each bucket, those of least cost so
        far combined with the cheapest pairs of the receivers left (summed, or the largest):
        a schedule, but no bound.
        :class:`OutOfTime` past the deadline."""
        tb = self.tables
        n_classes = len(self.members)
        done = (n_classes, 0)
        layer: Layer = {(0, 0): (tb.empty, None)}
        for t in range(len(tb.bucket_slots)):
            if time.perf_counter() > self.deadline:
                raise OutOfTime
            following: Layer = {}
            for (c, placed), (so_far, trail) in layer.items():
                if c == n_classes:
                    _keep(following, done, so_far, trail)
                    continue
                for key, receivers in self._steps(c, placed, t):
                    if receivers:
                        cost, pairs = self._assign(t, receivers)
                        if cost == INF:
                            continue
                        _keep(following, key, tb.combine(so_far, cost), (pairs, trail))
                    else:
                        _keep(following, key, so_far, trail)
            layer = self._undominated(following, t, beam)
        if done not in layer:
            return INF, None
        value, trail = layer[done]
        schedule: list[int] = []
        while trail is not None:
            schedule += trail[0]
            trail = trail[1]
        return value, schedule

    def _steps(self, c: int, placed: int, t: int) -> list[tuple[Key, tuple[int, ...]]]:
        """The steps of state (c, ``placed``) at bucket t: the state after each, and the
        receivers it places there (none: the state waits), for the states that can still
        place every receiver left after t."""
        n_classes, members, full = len(self.members), self.members, self.full
        room0 = self.tables.bucket_slots[t]
        steps: list[tuple[Key, tuple[int, ...]]] = []
        stack: list[tuple[int, int, tuple[int, ...]]] = [(c, placed, ())]
        while stack:
            c2, placed2, receivers = stack.pop()
            choice = full[c2] & ~placed2 & self.present[c2].get(t, 0)
            room = room0 - len(receivers)
            sub = choice
            while True:
                if sub.bit_count() <= room and (sub or c2 == c):
                    now = placed2 | sub
                    added = receivers + tuple(i for j, i in enumerate(members[c2])
                                              if sub >> j & 1)
                    if now == full[c2]:
                        key = (c2 + 1, 0)
                        if c2 + 1 < n_classes and len(added) < room0:
                            stack.append((c2 + 1, 0, added))
                    else:
                        key = (c2, now)
                    if key[0] == n_classes or self._closes(key) > t:
                        steps.append((key, added))
                if not sub:
                    break
                sub = (sub - 1) & choice
        return steps

    def _closes(self, key: Key) -> int:
        """The last bucket by which state ``key`` must place its next receiver: the least of
        the last buckets of the receivers it has left."""
        found = self.closes.get(key)
        if found is None:
            c, placed = key
            found = self.closes[key] = min(
                [self.last[i] for j, i in enumerate(self.members[c]) if not placed >> j & 1]
                + [self.later_last[c]])
        return found

    def _assign(self, t: int, receivers: tuple[int, ...]) -> tuple[float, tuple[int, ...]]:
        """Least cost of ``receivers`` on distinct slots of bucket t, and its pairs."""
        key = (t, receivers)
        found = self.least.get(key)
        if found is None:
            table = self._table(t, receivers)
            found = self.least[key] = (min(table.values(), key=lambda item: item[0])
                                       if table else (INF, ()))
        return found

    def _table(self, t: int, receivers: tuple[int, ...]) -> Assigned:
        """Per set of bucket t's slots (a mask), the least cost of ``receivers`` on exactly
        those, one each, and its pairs: the table of all but the last receiver, extended."""
        key = (t, receivers)
        table = self.assigned.get(key)
        if table is not None:
            return table
        if len(receivers) == 1:
            earlier: Assigned = {0: (self.tables.empty, ())}
        else:
            earlier = self._table(t, receivers[:-1])
        cells = self.cells[receivers[-1], t]
        bottleneck = self.tables.is_max
        table = {}
        entries = list(earlier.items())
        for lo in range(0, len(entries), TABLE_CLOCK_EVERY):
            # a bucket of many slots has as many entries as sets of them
            if time.perf_counter() > self.deadline:
                raise OutOfTime
            for used, (cost, pairs) in entries[lo:lo + TABLE_CLOCK_EVERY]:
                for slot, c, e in cells:
                    bit = 1 << slot
                    if used & bit:
                        continue
                    value = (c if c > cost else cost) if bottleneck else cost + c
                    old = table.get(used | bit)
                    if old is None or value < old[0]:
                        table[used | bit] = (value, (*pairs, e))
        self.assigned[key] = table
        return table

    def _undominated(self, layer: Layer, t: int, beam: int | None) -> Layer:
        """The states of ``layer`` (after bucket t) that no state ahead of them dominates; with
        ``beam``, the ``beam`` of them of least estimate (their cost combined with the
        cheapest pairs after t of the receivers they have left).

        State P is ahead of Q when it has placed every receiver Q has and more, X: a later
        class, or the same class and a strict superset. Every completion of Q, less X,
        completes P, and X costs Q at least its receivers' cheapest pairs after t. So P
        dominates Q when its cost is no greater than Q's with those of X added (sum
        objectives: when its cost plus the cheapest pairs of the receivers it has left is no
        greater than Q's), or than the largest of Q's cost and those of X (bottleneck; X
        holds Q's receivers left in its class when P is of a later class)."""
        bottleneck = self.tables.is_max
        by_class: dict[int, list[tuple[int, float, Trail]]] = {}
        for (c, placed), (cost, trail) in layer.items():
            by_class.setdefault(c, []).append((placed, cost, trail))
        kept: list[tuple[float, Key, float, Trail]] = []
        least_ahead = INF
        for c in sorted(by_class, reverse=True):
            here: list[tuple[int, float]] = []  # kept sets of class c and their measure
            for placed, cost, trail in sorted(by_class[c], key=lambda it: -it[0].bit_count()):
                if bottleneck:
                    reach = max([cost] + self._after(c, self.full[c] & ~placed, t))
                    if least_ahead <= reach or any(
                            other & placed == placed
                            and value <= max([cost] + self._after(c, other & ~placed, t))
                            for other, value in here):
                        continue
                    measure = cost
                    estimate = max(reach, self.later_most[c][t])
                else:
                    measure = estimate = cost + self.later_sum[c][t] + sum(
                        self._after(c, self.full[c] & ~placed, t))
                    if least_ahead <= measure or any(
                            other & placed == placed and value <= measure
                            for other, value in here):
                        continue
                here.append((placed, measure))
                kept.append((estimate, (c, placed), cost, trail))
            least_ahead = min([least_ahead] + [value for _, value in here])
        if beam is not None and len(kept) > beam:
            kept = sorted(kept, key=lambda it: it[0])[:beam]
        return {key: (cost, trail) for _, key, cost, trail in kept}

    def _after(self, c: int, mask: int, t: int) -> list[float]:
        """The cheapest pairs after bucket t of the receivers of class c in ``mask``."""
        if not mask:  # the class past the last among them
            return []
        after = self.after
        return [after[i][t] for j, i in enumerate(self.members[c]) if mask >> j & 1]


def _keep(layer: Layer, key: Key, cost: float, trail: Trail) -> None:
    """Put state ``key`` at ``cost`` into ``layer`` unless it holds it no dearer."""
    old = layer.get(key)
    if old is None or cost < old[0]:
        layer[key] = (cost, trail)
