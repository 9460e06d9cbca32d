"""The project's own exact branch-and-bound over (receiver, slot) assignments.

Search. Depth-first over receivers, each node fixing one allowed pair (slot) for the next
receiver: in sequence order for ``fixed``; for ``classes`` class by class and, within a class
(and for ``free``), by earliest allowed slot time. Children are tried best bound first and
keep at least their parent's bound. The incumbent starts from a greedy (each receiver in
sequence order on its earliest pair that fits); ``classes`` and ``free`` also start from the
``fixed`` search's best schedule, which meets their weaker order constraints.

Times are grouped into *buckets*: slot times within ``TIME_TOL_S`` of a bucket's first time
(tankers passing at the same instant). The order constraints compare buckets, as the
validator compares times within that tolerance.

Bounds (the objective is minimised internally: fuel objectives as minus fuel).

- ``fixed``, the earliest sweep. From a node, every later receiver in turn takes the earliest
  bucket at or after the previous one where it and the receivers already in that bucket can
  still be given distinct slots (a small matching over the bucket's slots). Every completion
  of the node is feasible for this relaxation, and the sweep minimises every receiver's time
  at once in it (exchange argument: the receivers the sweep puts in a bucket before position
  j are a subset of those any completion puts there, and a subset of a matchable set is
  matchable), so each sweep time bounds that receiver's time from below: exact without
  capacity for the time objectives; for the fuel objectives the best fuel of a pair at or
  after that time is the bound. The first ``_LOOK_AHEAD`` receivers also respect the slots
  and the queue occupancy already fixed (capacity look-ahead: a pair whose holding would meet
  a queue pass already holding ``m`` is out; occupancy only grows down the tree); past them
  the sweep depends on (position, bucket, receivers in it) alone and is memoised. For the
  fuel objectives a Lagrangian dynamic program (:mod:`.bounds`) adds its bound.
- ``fixed``, ``mean_fuel``: the exact cost-to-go without capacity
  (:class:`aar_opt.solvers.instant_dp.CostToGo`, the DP run backwards over instants and the tankers
  used at them), in place of the sweep's tail, if it is built within a quarter of the time
  left. Its optimum bounds the root, and is the incumbent when it meets capacity.
- ``fixed`` with capacity, bans before the search: when the receiver at position j refuels
  at tau, every later receiver whose latest no-hold arrival is before tau is holding then,
  and no instant holds more than ``m`` per queue; pairs breaking this are removed, to a fixed
  point (:meth:`_Search._ban_by_capacity`).
- ``classes``: for the time objectives, the same sweep over *virtual* receivers, class by
  class, each allowed any pair of its class (they stand for the class's k-th earliest time);
  a chain over classes (each class's own least cost from a floor, the next floor its least
  last bucket, where the class holds the slots its members cannot leave for earlier buckets
  and the next class must leave out); and the matching bound below.
- ``classes`` / ``free``: the remaining receivers on distinct slots among their still-allowed
  pairs (slot free, not before their class floor, capacity against the fixed occupancy), a
  min-cost matching (a bottleneck matching for ``makespan`` / ``min_fuel``).

Dominance (``fixed``): two partial schedules at the same depth with the same last bucket, the
same slots taken in it and the same occupancy on every queue pass a later receiver could
hold through have the same completions; only the cheaper is expanded.

Capacity C4 is kept exactly as the validator reads it: a receiver holding at queue (k, X)
(``tau > ebar + TIME_TOL_S``) occupies the passes of that queue from the first with time
``> ebar + TIME_TOL_S`` up to its own; at most ``m`` occupy any pass.

The result is ``optimal`` only when the search finished within ``options.gap``; on the time
limit the best schedule (``feasible``) or ``time_limit_no_solution`` comes back with the
proven bound (the larger of the root's and the least over the unexplored nodes).
"""

from __future__ import annotations

import dataclasses
import math
import time
from bisect import bisect_left, bisect_right, insort
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import linear_sum_assignment

from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.pair_index import PairTable, pair_tanker_bits
from aar_opt.pair_objective import objective_of_pairs, pair_costs
from aar_opt.slots import TIME_TOL_S, Problem, slot_instants
from aar_opt.solvers.base import (
    BuiltInSolver,
    Features,
    SolveResult,
    Status,
    no_schedule,
    relative_gap,
)
from aar_opt.solvers.bnb.bounds import FixedOrderDP, Lagrangian, lagrangian
from aar_opt.solvers.instant_dp import CostToGo
from aar_opt.solvers.matching import covering_matching, least_passing, min_cost_full_matching

IntArray = NDArray[np.int64]
FloatArray = NDArray[np.float64]

INF = math.inf
_LOOK_AHEAD = 12
_CLOCK_EVERY = 64
_MEMO_LIMIT = 1_000_000  # entries per memo before it is cleared (memory)
_WARM_START_S = 10.0


@dataclass(frozen=True, slots=True)
class _Tables:
    """Per-pair and per-bucket arrays the search reads, as Python lists for the inner loop.

    ``cost`` is the pair's internal cost (minimised); ``fa``/``fp`` the flat queue-pass
    interval it occupies (``fa > fp`` when it does not hold); ``bucket`` its time bucket.
    ``bucket_time_s`` is the first time of each bucket, ``bucket_slots`` its number of slots.
    """

    n: int
    start: list[int]
    slot: list[int]
    bucket: list[int]
    cost: list[float]
    fa: list[int]
    fp: list[int]
    bucket_time_s: list[float]
    bucket_slots: list[int]
    n_slots: int
    n_flat: int
    capacity: int
    is_max: bool


def _buckets(problem: Problem) -> tuple[IntArray, FloatArray, IntArray]:
    """Bucket of every slot (the DP's instants), bucket first times and slot counts."""
    bucket = slot_instants(problem)
    counts = np.bincount(bucket, minlength=int(bucket[-1]) + 1 if len(bucket) else 0)
    firsts = problem.slots.time_s[np.cumsum(counts) - counts]
    return bucket, firsts, counts.astype(np.int64)


def _tables(problem: Problem, options: SolveOptions,
            ) -> tuple[_Tables, IntArray, IntArray, FloatArray]:
    """Tables of the search, plus the bucket of every slot and pair and the pair costs as
    arrays."""
    pairs, slots = problem.pairs, problem.slots
    h = slots.horizon_passes
    slot_bucket, bucket_time, bucket_slots = _buckets(problem)
    queue = slots.queue[pairs.slot]
    passes = slots.passes[pairs.slot]
    # time of every pass of every queue, (Q, h), to find where a holder starts occupying
    queue_times = np.full((2 * problem.instance.n_tankers, h), np.inf)
    queue_times[slots.queue, slots.passes] = slots.time_s
    first = np.empty(len(pairs), dtype=np.int64)
    for q in np.unique(queue):
        on = queue == q
        first[on] = np.searchsorted(queue_times[q], pairs.latest_s[on] + TIME_TOL_S, side="right")
    holds = pairs.time_s > pairs.latest_s + TIME_TOL_S
    fp = queue * h + passes
    fa = np.where(holds, queue * h + np.minimum(first, passes), fp + 1)
    cost = pair_costs(problem, options.objective)
    if options.objective is Objective.MEAN_FUEL:
        cost = cost / problem.n_receivers
    pair_bucket = slot_bucket[pairs.slot]
    tables = _Tables(
        n=problem.n_receivers, start=pairs.start.tolist(), slot=pairs.slot.tolist(),
        bucket=pair_bucket.tolist(), cost=cost.tolist(), fa=fa.tolist(), fp=fp.tolist(),
        bucket_time_s=bucket_time.tolist(), bucket_slots=bucket_slots.tolist(),
        n_slots=len(slots), n_flat=2 * problem.instance.n_tankers * h,
        capacity=problem.instance.queue_points_per_side if options.capacity else 1 << 30,
        is_max=options.objective in (Objective.MAKESPAN, Objective.MIN_FUEL),
    )
    return tables, slot_bucket, pair_bucket, cost


def _augment(masks: list[int], owner: dict[int, int], member: int) -> bool:
    """Give ``member`` a slot (bit of its mask), moving others along an augmenting path.

    ``owner`` maps each taken bit to its member and is changed only on success (Kuhn)."""

    def place(who: int, seen: int) -> tuple[bool, int]:
        while free := masks[who] & ~seen:
            low = free & -free
            seen |= low
            holder = owner.get(low)
            if holder is None:
                owner[low] = who
                return True, seen
            placed, seen = place(holder, seen)
            if placed:
                owner[low] = who
                return True, seen
        return False, seen

    return place(member, 0)[0]


def _slot_bits(problem: Problem, slot_bucket: IntArray) -> list[int]:
    """Each pair's slot as one bit among the slots of its bucket (Python ints: any width)."""
    local = np.arange(len(slot_bucket)) - np.searchsorted(slot_bucket, slot_bucket)
    return [1 << b for b in local[problem.pairs.slot].tolist()]


def _or_by_group(bits: list[int], group: list[int], size: int) -> list[int]:
    """Bitwise OR of ``bits`` per group index."""
    masks = [0] * size
    for g, b in zip(group, bits, strict=True):
        masks[g] |= b
    return masks


def _matched(candidates: list[list[int]]) -> int:
    """Most members that get distinct slots from their candidate lists (Kuhn)."""
    owner: dict[int, int] = {}

    def place(who: int, seen: set[int]) -> bool:
        for slot in candidates[who]:
            if slot in seen:
                continue
            seen.add(slot)
            holder = owner.get(slot)
            if holder is None or place(holder, seen):
                owner[slot] = who
                return True
        return False

    return sum(place(who, set()) for who in range(len(candidates)))


def _perfect(candidates: list[list[int]]) -> bool:
    """True when each member gets a distinct slot from its candidate list."""
    return _matched(candidates) == len(candidates)


def _least_threshold(members: list[tuple[list[int], list[float]]]) -> float:
    """Least value v such that every member has a distinct slot among its (slot, value)
    pairs with value <= v; inf when there is none (a bottleneck matching, by bisection)."""
    values = sorted({v for _, vs in members for v in vs})
    if not values:
        return INF
    lo = max(min(vs) if vs else INF for _, vs in members)
    if lo == INF:
        return INF

    def fits(index: int) -> bool | None:  # None: no matching within values[index]
        limit = values[index]
        return True if _perfect([[s for s, v in zip(slots, vs, strict=True) if v <= limit]
                                 for slots, vs in members]) else None

    found = least_passing(values.index(lo), len(values) - 1, fits)
    return INF if found is None else values[found[0]]


def _block_cost(members: list[tuple[list[int], list[float]]]) -> tuple[float, list[int]]:
    """Least total value of distinct slots for the members (min-cost assignment), and the
    slot of each member in it (inf and [] when there is none)."""
    columns = sorted({s for slots, _ in members for s in slots})
    if len(columns) < len(members):
        return INF, []
    where = {s: j for j, s in enumerate(columns)}
    big = 1e18
    matrix = np.full((len(members), len(columns)), big)
    for row, (slots, vs) in enumerate(members):
        for slot, v in zip(slots, vs, strict=True):
            j = where[slot]
            matrix[row, j] = min(matrix[row, j], v)
    rows, cols = linear_sum_assignment(matrix)
    total = matrix[rows, cols]
    if np.any(total >= big):
        return INF, []
    return float(total.sum()), [columns[j] for j in cols.tolist()]


_Rows = list[tuple[list[int], list[float], list[float]]]  # per member: slots, costs, buckets


def _within(rows: _Rows, ceiling: float) -> list[tuple[list[int], list[float]]]:
    """Each member's (slots, costs) in buckets up to ``ceiling``."""
    return [([s for s, b in zip(slots, bs, strict=True) if b <= ceiling],
             [v for v, b in zip(vs, bs, strict=True) if b <= ceiling]) for slots, vs, bs in rows]


def _held(rows: _Rows, last: float) -> int:
    """Members that cannot be placed before bucket ``last`` (placeholders sit before any)."""
    return len(rows) - _matched([[s for s, b in zip(slots, bs, strict=True) if b < last]
                                 for slots, _, bs in rows])


class _Search:
    """State and loop of one branch-and-bound run."""

    def __init__(self, problem: Problem, options: SolveOptions) -> None:
        self.problem, self.options = problem, options
        self.tables, self.slot_bucket, self.pair_bucket, self.cost_np = _tables(problem,
                                                                                options)
        tb = self.tables
        self.fixed = options.order is Order.FIXED
        self.monotone = options.objective in (
            Objective.TOTAL_TIME, Objective.WEIGHTED_TIME, Objective.MAKESPAN)
        # the cost of a partial schedule bounds its completions unless terms are negative sums
        self.partial_bounds = options.objective is not Objective.MEAN_FUEL
        self.order = self._branching_order()
        self.used = bytearray(tb.n_slots)
        self.occ = bytearray(tb.n_flat) if options.capacity else None
        self.capacity = tb.capacity
        self.incumbent = INF
        self.best_pairs: list[int] | None = None
        self.gap_floor = INF  # least bound among nodes pruned within the gap tolerance
        self.nodes = 0
        self.timed_out = False
        self.lag: Lagrangian | None = None
        self.lag_pair_cost: list[float] = []
        self.lag_offset = 0.0
        self.banned = bytearray(len(tb.slot))
        if options.capacity:
            self._ban_by_counting()
        if self.fixed:
            if options.capacity:
                self._ban_by_capacity()
            self._prepare_sweep()
        else:
            self._prepare_generic()

    # ----------------------------------------------------------------- set-up
    def _branching_order(self) -> list[int]:
        p = self.problem
        if self.fixed:
            return p.sequence.tolist()
        first_time = p.pairs.time_s[np.minimum(p.pairs.start[:-1], len(p.pairs) - 1)]
        classes = p.class_rank if self.options.order is Order.CLASSES else np.zeros_like(p.rank)
        return np.lexsort((p.rank, first_time, classes)).tolist()

    def _prepare_sweep(self) -> None:
        """Per position: distinct buckets of the receiver's pairs and their bound terms."""
        tb, p = self.tables, self.problem
        objective = self.options.objective
        r = p.instance.receivers
        self.sweep_buckets: list[list[int]] = []
        self.sweep_terms: list[list[float]] = []
        self.pair_term: list[float] = [0.0] * len(tb.slot)
        fuel = p.pairs.fuel_kg
        bucket_time = np.asarray(tb.bucket_time_s)
        # each pair's slot as a bit among the slots of its bucket; per position and bucket,
        # the slots the receiver could take there
        self.pair_bit: list[int] = _slot_bits(p, self.slot_bucket)
        self.sweep_masks: list[list[int]] = []
        alive_all = np.frombuffer(self.banned, dtype=np.uint8) == 0
        for i in self.order:
            lo, hi = tb.start[i], tb.start[i + 1]
            alive = alive_all[lo:hi]
            buckets = self.pair_bucket[lo:hi][alive]
            distinct, index = np.unique(buckets, return_inverse=True)
            t = bucket_time[distinct]
            if objective is Objective.TOTAL_TIME:
                terms = t - r.release_s[i]
            elif objective is Objective.WEIGHTED_TIME:
                terms = r.weight[i] * (t - r.release_s[i])
            elif objective is Objective.MAKESPAN:
                terms = t
            else:
                best = np.maximum.accumulate(fuel[lo:hi][alive][::-1])[::-1]  # at or after
                first_of = np.searchsorted(buckets, distinct)
                terms = -best[first_of]
                if objective is Objective.MEAN_FUEL:
                    terms = terms / tb.n
            self.sweep_buckets.append(distinct.tolist())
            self.sweep_terms.append(terms.tolist())
            alive_bits = [b for b, ok in zip(self.pair_bit[lo:hi], alive.tolist(), strict=True)
                          if ok]
            self.sweep_masks.append(_or_by_group(alive_bits, index.tolist(), len(distinct)))
            if len(distinct):
                where = np.minimum(np.searchsorted(distinct, self.pair_bucket[lo:hi]),
                                   len(distinct) - 1)
                self.pair_term[lo:hi] = terms[where].tolist()
        self.memo: dict[int, float] = {}
        self.memo_stride = max(tb.bucket_slots) + 1
        self.n_buckets = len(tb.bucket_slots)
        self.tanker_bit = pair_tanker_bits(p)
        self.to_go: CostToGo | None = None
        # earliest queue pass any receiver at position >= d could hold through, per queue
        h = self.problem.slots.horizon_passes
        n_queues = tb.n_flat // h if h else 0
        first = np.full((tb.n + 1, n_queues), h, dtype=np.int64)
        fa, fp = np.asarray(tb.fa), np.asarray(tb.fp)
        for d in range(tb.n - 1, -1, -1):
            i = self.order[d]
            lo, hi = tb.start[i], tb.start[i + 1]
            holding = fa[lo:hi] <= fp[lo:hi]
            row = first[d + 1].copy()
            if holding.any():
                q, a = np.divmod(fa[lo:hi][holding], h)
                np.minimum.at(row, q, a)
            first[d] = row
        self.relevant_from = first
        self.horizon = h
        self.dominance: dict[tuple[int, int, bytes], float] = {}

    def _ban_by_counting(self) -> None:
        """Rule out pairs no schedule (any order) can use because of capacity.

        At a pair's time tau, the receivers whose latest no-hold arrival over their pairs is
        before tau and that no earlier slot serves are holding; at most as many as there are
        usable slots before tau can be served earlier, and no instant holds more than ``m``
        per queue. Pairs breaking this are banned, to a fixed point.
        """
        tb, p = self.tables, self.problem
        limit = tb.capacity * 2 * p.instance.n_tankers
        latest, tau, who = p.pairs.latest_s, p.pairs.time_s, p.pairs.receiver
        holds = (np.asarray(tb.fa) <= np.asarray(tb.fp)).astype(np.int64)
        before = np.searchsorted(p.slots.time_s, tau - TIME_TOL_S)  # slots before tau
        alive = np.frombuffer(self.banned, dtype=np.uint8) == 0
        starts = p.pairs.start[:-1]
        for _ in range(20):
            usable = np.zeros(len(p.slots) + 1, dtype=np.int64)  # slots some pair may take
            usable[1:][p.pairs.slot[alive]] = 1
            earlier = np.cumsum(usable)[before]
            arrival = np.maximum.reduceat(np.where(alive, latest, -INF), starts)
            ordered = np.sort(arrival)
            threshold = tau - 2 * TIME_TOL_S
            arrived = np.searchsorted(ordered, threshold) - (arrival[who] < threshold)
            over = alive & (arrived - earlier + holds > limit)
            if not over.any():
                break
            alive = alive & ~over
        for e in np.flatnonzero(~alive).tolist():
            self.banned[e] = 1

    def _ban_by_capacity(self) -> None:
        """Rule out pairs no fixed-order schedule can use because of capacity.

        When the receiver at position j refuels at tau, every later receiver refuels at
        tau or after; one whose latest no-hold arrival over its pairs is before tau is
        holding at tau somewhere, and no instant sees more than m holders per queue. A pair
        that would leave more than ``m`` times the number of queues holding is banned, which
        lowers latest arrivals, so the rule runs to a fixed point.
        """
        tb, p = self.tables, self.problem
        limit = tb.capacity * 2 * p.instance.n_tankers
        latest, tau = p.pairs.latest_s, p.pairs.time_s
        holds = (np.asarray(tb.fa) <= np.asarray(tb.fp)).astype(np.int64)
        alive = np.ones(len(tau), dtype=bool)
        for _ in range(20):
            arrival = np.full(tb.n, -INF)
            for d, i in enumerate(self.order):
                lo, hi = tb.start[i], tb.start[i + 1]
                if alive[lo:hi].any():
                    arrival[d] = latest[lo:hi][alive[lo:hi]].max()
            banned_now = 0
            later: list[float] = []
            for d in range(tb.n - 1, -1, -1):
                i = self.order[d]
                lo, hi = tb.start[i], tb.start[i + 1]
                waiting = np.searchsorted(np.asarray(later), tau[lo:hi] - 2 * TIME_TOL_S)
                over = alive[lo:hi] & (waiting + holds[lo:hi] > limit)
                if over.any():
                    alive[lo:hi] &= ~over
                    banned_now += int(over.sum())
                insort(later, arrival[d])
            if not banned_now:
                break
        for e in np.flatnonzero(~alive).tolist():
            self.banned[e] = 1

    def _prepare_generic(self) -> None:
        tb, p = self.tables, self.problem
        self.np_slot = p.pairs.slot
        self.np_fa = np.asarray(tb.fa)
        self.np_fp = np.asarray(tb.fp)
        self.np_holds = self.np_fa <= self.np_fp
        self.np_receiver = p.pairs.receiver
        self.np_starts = p.pairs.start[:-1]
        self.classes = (p.class_rank if self.options.order is Order.CLASSES
                        else np.zeros(tb.n, dtype=np.int64))
        self.class_of = self.classes.tolist()
        self.used_view = np.frombuffer(self.used, dtype=np.uint8)
        self.banned_view = np.frombuffer(self.banned, dtype=np.uint8)
        self.occ_view = None if self.occ is None else np.frombuffer(self.occ, dtype=np.uint8)
        self.remaining = np.zeros(tb.n, dtype=bool)
        self.row_of = np.empty(tb.n, dtype=np.int64)
        # matching rows: receivers numbered by branching position (remaining ones are a suffix)
        self.row_of[np.asarray(self.order)] = np.arange(tb.n)
        # classes: members of each class, and the memoised chain bound of later classes
        self.class_members: list[list[int]] = [
            np.flatnonzero(self.classes == c).tolist() for c in range(int(self.classes.max()) + 1)]
        self.chain_memo: dict[tuple[int, int, int], float] = {}
        self.bucket_first_slot = (np.cumsum(tb.bucket_slots) - tb.bucket_slots).tolist()
        self.virtual = (self.options.order is Order.CLASSES and self.options.objective in (
            Objective.TOTAL_TIME, Objective.MAKESPAN))
        if self.virtual:
            self._prepare_virtual()

    def _prepare_virtual(self) -> None:
        """Sweep tables of the classes order: class by class, one virtual receiver per member
        that may take any member's pairs (the k-th earliest time of the class)."""
        tb, p = self.tables, self.problem
        self.pair_bit = _slot_bits(p, self.slot_bucket)
        bucket_time = np.asarray(tb.bucket_time_s)
        release = p.instance.receivers.release_s
        self.sweep_buckets, self.sweep_masks, self.sweep_terms = [], [], []
        self.class_start: list[int] = []
        for members in self.class_members:
            self.class_start.append(len(self.sweep_buckets))
            pairs = np.concatenate([np.arange(tb.start[i], tb.start[i + 1]) for i in members])
            distinct, index = np.unique(self.pair_bucket[pairs], return_inverse=True)
            masks = _or_by_group([self.pair_bit[e] for e in pairs.tolist()], index.tolist(),
                                 len(distinct))
            terms = bucket_time[distinct]
            if self.options.objective is Objective.TOTAL_TIME:
                terms = terms - release[members].mean()
            for _ in members:
                self.sweep_buckets.append(distinct.tolist())
                self.sweep_masks.append(masks)
                self.sweep_terms.append(terms.tolist())
        self.class_start.append(tb.n)
        self.memo = {}
        self.memo_stride = max(tb.bucket_slots) + 1
        self.n_buckets = len(tb.bucket_slots)

    def _current_class(self, d: int, path: list[int]) -> tuple[int, int, list[int]]:
        """For the class of position d: the latest bucket fixed in earlier classes, the latest
        fixed in this class or later, and this class's receivers not yet fixed."""
        current = self.class_of[self.order[d]]
        below = above = 0
        for k, e in enumerate(path):
            if self.class_of[self.order[k]] < current:
                below = max(below, self.tables.bucket[e])
            else:
                above = max(above, self.tables.bucket[e])
        return below, above, [i for i in self.order[d:] if self.class_of[i] == current]

    def _virtual_bound(self, d: int, path: list[int]) -> float:
        """Bound of positions d.. for the classes order and the time objectives: the current
        class's remaining members as virtual receivers on slots still free, then the
        memoised sweep of the later classes (see :meth:`_prepare_virtual`)."""
        tb = self.tables
        below, above, rest = self._current_class(d, path)
        union: dict[int, int] = {}
        for i in rest:
            hi = tb.start[i + 1]
            for e in range(bisect_left(tb.bucket, below, tb.start[i], hi), hi):
                if self._fits(e):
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
                joined = _augment(members, owner, len(members) - 1)
                if not joined:
                    members.pop()
            if not joined:
                after = bisect_right(buckets, t)
                if after == len(buckets):
                    return INF
                t, c = buckets[after], 0
                members, owner = [union[t]], {}
                _augment(members, owner, 0)
            c += 1
            value = max(value, times[t]) if tb.is_max else value + times[t]
        if not tb.is_max:
            value -= float(self.problem.instance.receivers.release_s[rest].sum())
        if above > t:
            t, c = above, 0
        tail = self._tail(self.class_start[self.class_of[self.order[d]] + 1], t, c)
        return (tail if tail > value else value) if tb.is_max else value + tail

    # ----------------------------------------------------------------- helpers
    def _fits(self, e: int) -> bool:
        """True when pair ``e``'s slot is free and its holding fits the queue occupancy."""
        tb = self.tables
        if self.used[tb.slot[e]] or self.banned[e]:
            return False
        fa, fp = tb.fa[e], tb.fp[e]
        return self.occ is None or fa > fp or max(self.occ[fa:fp + 1]) < self.capacity

    def _apply(self, e: int) -> None:
        tb = self.tables
        self.used[tb.slot[e]] = 1
        if self.occ is not None:
            occ = self.occ
            for x in range(tb.fa[e], tb.fp[e] + 1):
                occ[x] += 1

    def _undo(self, e: int) -> None:
        tb = self.tables
        self.used[tb.slot[e]] = 0
        if self.occ is not None:
            occ = self.occ
            for x in range(tb.fa[e], tb.fp[e] + 1):
                occ[x] -= 1

    def _combine(self, a: float, b: float) -> float:
        return max(a, b) if self.tables.is_max else a + b

    def _prune_level(self) -> float:
        """Bounds at or above this value cannot improve the incumbent beyond the gap."""
        inc = self.incumbent
        if inc == INF:
            return INF
        return inc - self.options.gap * max(abs(inc), 1e-9) - 1e-12 * max(abs(inc), 1.0)

    # ----------------------------------------------------------------- fixed order
    def _mask_at(self, k: int, t: int) -> int:
        """Slots of bucket t that the receiver at position k could take (as bits)."""
        buckets = self.sweep_buckets[k]
        idx = bisect_left(buckets, t)
        return self.sweep_masks[k][idx] if idx < len(buckets) and buckets[idx] == t else 0

    def _tail(self, k: int, t: int, c: int) -> float:
        """Memoised earliest sweep of positions k.. ; bucket t holds positions k-c..k-1.

        A receiver joins the current bucket when it and the bucket's other members can still
        be given distinct slots there (a matching), otherwise it takes its next bucket.
        """
        n = self.tables.n
        memo, stride, nb = self.memo, self.memo_stride, self.n_buckets
        is_max = self.tables.is_max
        caps = self.tables.bucket_slots
        trail: list[tuple[int, float]] = []
        value = -INF if is_max else 0.0
        members: list[int] | None = None  # masks of positions k-c..k-1 at t, once needed
        owner: dict[int, int] = {}
        while k < n:
            key = (k * nb + t) * stride + c
            found = memo.get(key)
            if found is not None:
                value = found
                break
            buckets = self.sweep_buckets[k]
            idx = bisect_left(buckets, t)
            if idx < len(buckets) and buckets[idx] == t:
                if c >= caps[t]:
                    idx += 1
                else:
                    if members is None:
                        members = [self._mask_at(j, t) for j in range(k - c, k)]
                        owner = {}
                        for j in range(c):
                            _augment(members, owner, j)
                    members.append(self.sweep_masks[k][idx])
                    if not _augment(members, owner, c):
                        members.pop()
                        idx += 1
            if idx == len(buckets):
                memo[key] = INF
                value = INF
                break
            trail.append((key, self.sweep_terms[k][idx]))
            u = buckets[idx]
            if u != t:
                members, owner = [self.sweep_masks[k][idx]], {}
                _augment(members, owner, 0)
            c = c + 1 if u == t else 1
            t = u
            k += 1
        for key, term in reversed(trail):
            value = (term if term > value else value) if is_max else term + value
            memo[key] = value
        if len(memo) > _MEMO_LIMIT:
            memo.clear()
        return value

    def _sweep_bound(self, d: int, t: int, c: int) -> float:
        """Bound on positions d.. : the sweep with the fixed slots and occupancy for the next
        ``_LOOK_AHEAD`` receivers, then the memoised tail.

        Bucket t holds the ``c`` last fixed receivers (their slots are marked used)."""
        tb = self.tables
        n = tb.n
        start, bucket, slot, fa, fp, bit = tb.start, tb.bucket, tb.slot, tb.fa, tb.fp, \
            self.pair_bit
        used, occ, m, banned = self.used, self.occ, self.capacity, self.banned
        is_max = tb.is_max
        value = -INF if is_max else 0.0
        members: list[int] = []  # slots each look-ahead member of bucket t could take
        owner: dict[int, int] = {}  # their matching to slots
        stop = min(n, d + _LOOK_AHEAD)
        while d < stop:
            i = self.order[d]
            hi = start[i + 1]
            e = bisect_left(bucket, t, start[i], hi)
            joined = False
            while e < hi:
                b = bucket[e]
                mask, first = 0, e
                while e < hi and bucket[e] == b:
                    if not (used[slot[e]] or banned[e]) and (occ is None or fa[e] > fp[e]
                                              or max(occ[fa[e]:fp[e] + 1]) < m):
                        mask |= bit[e]
                    e += 1
                if not mask:
                    continue
                if b == t:
                    members.append(mask)
                    if _augment(members, owner, len(members) - 1):
                        joined = True
                        break
                    members.pop()
                    continue
                members, owner = [mask], {mask & -mask: 0}
                joined = True
                break
            if not joined:
                return INF
            term = self.pair_term[first]
            value = (term if term > value else value) if is_max else value + term
            c = c + 1 if b == t else 1
            t = b
            d += 1
        rest = self._tail(d, t, c)
        return (rest if rest > value else value) if is_max else value + rest

    def _dominated(self, d: int, t: int, cost: float, path: list[int]) -> bool:
        """Record the state reached at depth d; True when an equal state was cheaper."""
        tb = self.tables
        taken = tuple(sorted(tb.slot[e] for e in path[-tb.bucket_slots[t]:]
                             if tb.bucket[e] == t))
        parts = [repr(taken).encode()]
        if self.occ is not None:
            h, rel = self.horizon, self.relevant_from[d]
            for q in range(len(rel)):
                a = int(rel[q])
                if a < h:
                    parts.append(bytes(self.occ[q * h + a:(q + 1) * h]))
                parts.append(b"|")
        key = (d, t, b"".join(parts))
        seen = self.dominance.get(key)
        if seen is not None and seen <= cost:
            return True
        if len(self.dominance) > _MEMO_LIMIT:
            self.dominance.clear()
        self.dominance[key] = cost
        return False

    def _children_fixed(self, d: int, cost: float, path: list[int], lsum: float,
                        inherited: float) -> list[tuple[float, int]]:
        """Bounded children of the node at depth d (receiver ``order[d]``), best first.

        ``lsum`` is the Lagrangian (penalised) cost of the fixed pairs; ``inherited`` the
        node's own bound, which every child keeps at least."""
        tb = self.tables
        i = self.order[d]
        t, c, mask = 0, 0, 0  # the last fixed bucket, its receivers and their tankers
        if d > 0:
            t = tb.bucket[path[-1]]
            block = [e for e in path[-tb.bucket_slots[t]:] if tb.bucket[e] == t]
            c = len(block)
            for e in block:
                mask |= self.tanker_bit[e]
        to_go = self.to_go
        level = self._prune_level()
        lag = self.lag
        go = lag.cost_to_go[d] if lag is not None else None
        pc, offset = self.lag_pair_cost, self.lag_offset
        children: list[tuple[float, int]] = []
        lo, hi = tb.start[i], tb.start[i + 1]
        for e in range(bisect_left(tb.bucket, t, lo, hi), hi):
            if not self._fits(e):
                continue
            b = tb.bucket[e]
            here = self._combine(cost, tb.cost[e])
            if self.partial_bounds and here >= level:
                self._note_pruned(here)
                if self.monotone:
                    break  # a receiver's later pairs cost no less for the time objectives
                continue
            c2 = c + 1 if b == t else 1
            bound = inherited
            if go is not None:
                rest = float(go[b, c2])
                lagrange = max(here, rest) if tb.is_max else lsum + pc[e] + rest - offset
                bound = max(bound, lagrange)
                if bound >= level:
                    self._note_pruned(bound)
                    continue
            if to_go is not None:  # exact without capacity: no weaker than the tail
                rest = to_go.value(d + 1, b, mask | self.tanker_bit[e] if b == t
                                   else self.tanker_bit[e])
            else:
                rest = self._tail(d + 1, b, c2)  # the tail alone is a weaker, cheaper bound
            bound = max(bound, self._combine(here, rest))
            if bound >= level:
                self._note_pruned(bound)
                continue
            self._apply(e)
            sweep = self._combine(here, self._sweep_bound(d + 1, b, c2))
            self._undo(e)
            bound = max(bound, sweep)
            if bound >= level:
                self._note_pruned(bound)
                continue
            children.append((bound, e))
        children.sort()
        return children

    def _take(self, choose: Callable[[int, int, int], int]) -> None:
        """Incumbent from one pair per receiver in sequence order: ``choose(position,
        receiver, bucket of the previous pair)`` gives a pair that fits, or -1. Kept when
        every receiver gets one and it is cheaper. The sequence order meets every order
        mode's constraint."""
        tb = self.tables
        path: list[int] = []
        t, cost = 0, (-INF if tb.is_max else 0.0)
        for d, i in enumerate(self.problem.sequence.tolist()):
            e = choose(d, i, t)
            if e < 0:
                break
            self._apply(e)
            path.append(e)
            t = tb.bucket[e]
            cost = self._combine(cost, tb.cost[e])
        if len(path) == tb.n and cost < self.incumbent:
            self.incumbent, self.best_pairs = cost, list(path)
        for e in reversed(path):
            self._undo(e)

    def _greedy(self) -> None:
        """Incumbent: each receiver in sequence order takes its earliest pair that fits (slot,
        capacity)."""
        tb = self.tables

        def earliest(_: int, i: int, t: int) -> int:
            hi = tb.start[i + 1]
            return next((e for e in range(bisect_left(tb.bucket, t, tb.start[i], hi), hi)
                         if self._fits(e)), -1)

        self._take(earliest)

    def _prepare_cost_to_go(self, deadline: float) -> None:
        """The exact cost-to-go without capacity (:class:`~aar_opt.solvers.instant_dp.CostToGo`)
        if it is built within a quarter of the time left, and its optimum as incumbent when
        that meets capacity. For ``mean_fuel``, where the sweep's bound is weakest (each
        receiver's best fuel after its sweep time, whichever slot it takes)."""
        tb = self.tables
        now = time.perf_counter()
        cost = [INF if ban else c for c, ban in zip(tb.cost, self.banned, strict=True)]
        table = PairTable(start=tb.start, cost=cost, instant=tb.bucket, bit=self.tanker_bit,
                          bottleneck=tb.is_max)
        self.to_go = CostToGo.build(table, self.order, now + 0.25 * max(0.0, deadline - now))
        if self.to_go is not None:
            self._try_path(self.to_go.path())

    def _try_path(self, chosen: list[int] | None) -> None:
        """Take the pairs ``chosen`` (one per position of the fixed order) as incumbent if
        they fit and are cheaper: the optimum without capacity, optimal whenever it meets
        capacity."""
        if chosen is not None:
            self._take(lambda d, _, __: chosen[d] if self._fits(chosen[d]) else -1)

    def _warm_start(self, deadline: float) -> None:
        """Incumbent from the fixed order (a schedule in sequence order meets every order
        mode), searched for at most a quarter of the time left (and 10 s)."""
        now = time.perf_counter()
        fixed = _Search(self.problem, dataclasses.replace(self.options, order=Order.FIXED))
        fixed.run(now + min(0.25 * (deadline - now), _WARM_START_S))
        self.nodes += fixed.nodes
        if fixed.best_pairs is not None and fixed.incumbent < self.incumbent:
            self.incumbent, self.best_pairs = fixed.incumbent, fixed.best_pairs

    def _prepare_lagrangian(self, budget_s: float) -> None:
        """Multipliers and cost-to-go of the fixed-order relaxation (see :mod:`.bounds`)."""
        tb, p = self.tables, self.problem
        position = np.empty(tb.n, dtype=np.int64)
        position[np.asarray(self.order)] = np.arange(tb.n)
        dp = FixedOrderDP(position[p.pairs.receiver], self.pair_bucket, np.asarray(tb.fa),
                          np.asarray(tb.fp), np.asarray(tb.bucket_slots), tb.n, tb.n_flat,
                          tb.is_max)
        capacity = self.capacity if self.occ is not None else None
        cost = np.where(np.frombuffer(self.banned, dtype=np.uint8) > 0, INF, self.cost_np)
        self.lag = lagrangian(dp, cost, p.pairs.slot, tb.n_slots, capacity,
                              self.incumbent, budget_s)
        self.lag_pair_cost = self.lag.pair_cost.tolist()
        self.lag_offset = self.lag.offset

    # ----------------------------------------------------------------- classes / free
    def _remaining_bound(self, d: int, path: list[int]) -> float:
        """Bound on the receivers at positions d.. : each one a distinct free slot among its
        still-allowed pairs (slot free, not before its class floor, holding within the fixed
        occupancy), a min-cost matching (bottleneck matching for max objectives)."""
        tb = self.tables
        floor = self._floors(path)
        allowed = self.remaining[self.np_receiver] & (self.used_view[self.np_slot] == 0)
        allowed &= self.banned_view == 0
        allowed &= self.pair_bucket >= floor[self.np_receiver]
        if self.occ_view is not None:
            full = self.occ_view >= self.capacity
            prefix = np.concatenate(([0], np.cumsum(full)))
            blocked = self.np_holds & (prefix[np.minimum(self.np_fp + 1, tb.n_flat)]
                                       > prefix[np.minimum(self.np_fa, tb.n_flat)])
            allowed &= ~blocked
        if self.options.order is Order.CLASSES and d < tb.n:
            # later classes wait for every member of the current one, each no earlier than
            # its earliest allowed bucket
            current = self.class_of[self.order[d]]
            members = np.asarray(self.order[d:], dtype=np.int64)
            members = members[self.classes[members] == current]
            earliest = np.minimum.reduceat(np.where(allowed, self.pair_bucket, 1 << 40),
                                           self.np_starts)[members]
            if earliest.max() >= 1 << 40:
                return INF
            later = self.classes[self.np_receiver] > current
            allowed &= ~later | (self.pair_bucket >= int(earliest.max()))
        pick = np.flatnonzero(allowed)
        rows = tb.n - d
        who = self.np_receiver[pick]
        if np.unique(who).size < rows:
            return INF
        row = self.row_of[who] - d
        col_slots, col = np.unique(self.np_slot[pick], return_inverse=True)
        if col_slots.size < rows:
            return INF
        cost = self.cost_np[pick]
        if tb.is_max:
            return self._bottleneck(rows, row, col, col_slots.size, cost)
        cols = col_slots.size
        matched = min_cost_full_matching(row, col, cost, (rows, cols))
        if matched is None:
            return INF
        key = row * cols + col
        order = np.argsort(key)
        chosen = order[np.searchsorted(key[order], np.arange(rows) * cols + matched)]
        return float(cost[chosen].sum())

    def _bottleneck(self, rows: int, row: IntArray, col: IntArray, cols: int,
                    cost: FloatArray) -> float:
        """Least threshold at which every row has a distinct column among pairs within it
        (binary search from the largest row minimum; stops early above the prune level)."""
        order = np.argsort(row, kind="stable")
        row, col, cost = row[order], col[order], cost[order]
        values = np.unique(cost)
        per_row = np.full(rows, INF)
        np.minimum.at(per_row, row, cost)
        lo = int(np.searchsorted(values, per_row.max()))
        if values[lo] >= self._prune_level():
            return float(values[lo])

        def matches(index: int) -> IntArray | None:
            keep = cost <= values[index]
            return covering_matching(row[keep], col[keep], (rows, cols))

        found = least_passing(lo, len(values) - 1, matches)
        return INF if found is None else float(values[found[0]])

    def _floors(self, path: list[int]) -> IntArray:
        """Least bucket each receiver may take given the class order and what is fixed."""
        tb = self.tables
        floor = np.zeros(tb.n, dtype=np.int64)
        if self.options.order is Order.FREE or not path:
            return floor
        current = self.class_of[self.order[len(path)]] if len(path) < tb.n else 0
        below = above = 0
        for d, e in enumerate(path):
            c = self.class_of[self.order[d]]
            if c < current:
                below = max(below, tb.bucket[e])
            else:
                above = max(above, tb.bucket[e])
        floor[self.classes == current] = below
        floor[self.classes > current] = max(below, above)
        return floor

    def _class_rows(self, receivers: list[int], floor: int, fixed_state: bool,
                    blocked: int) -> _Rows | None:
        """The receivers' pairs at bucket >= floor (slots, costs, buckets), None when one
        has none; then ``blocked`` placeholder members on the slots of bucket ``floor``
        (slots earlier classes hold there, which ones left open).

        ``fixed_state``: leave out slots already taken and pairs the fixed occupancy blocks.
        """
        tb = self.tables
        rows: _Rows = []
        for i in receivers:
            hi = tb.start[i + 1]
            picked = [e for e in range(bisect_left(tb.bucket, floor, tb.start[i], hi), hi)
                      if (self._fits(e) if fixed_state else not self.banned[e])]
            if not picked:
                return None
            rows.append(([tb.slot[e] for e in picked], [tb.cost[e] for e in picked],
                         [float(tb.bucket[e]) for e in picked]))
        first = self.bucket_first_slot[floor]
        held = list(range(first, first + tb.bucket_slots[floor]))
        for _ in range(min(blocked, len(held))):
            rows.append((held, [-INF if tb.is_max else 0.0] * len(held), [-1.0] * len(held)))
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
        last = INF if rows is None else _least_threshold([(s, b) for s, _, b in rows])
        if rows is None or last == INF:
            return []

        def held(end: float) -> int:
            return max(1, _held(rows, end)) + (blocked if end == floor else 0)

        members = _within(rows, INF)
        if self.tables.is_max:
            return [(_least_threshold(members), int(last), held(last))]
        total, chosen = _block_cost(members)
        end = int(self.slot_bucket[chosen].max())
        moves = []
        for ceiling in sorted({b for _, _, bs in rows for b in bs if last <= b <= end}):
            term = total if ceiling == end else _block_cost(_within(rows, ceiling))[0]
            if term < INF:
                moves.append((term, int(ceiling), held(ceiling)))
        return moves

    def _chain(self, c0: int, f0: int, blocked0: int) -> float:
        """Bound of classes c0.. when class c0 starts no earlier than bucket f0, where
        earlier classes hold ``blocked0`` slots: a DP over classes, each ending at one of
        its :meth:`_ends` (memoised; an explicit stack, as deep as the classes)."""
        tb = self.tables
        memo, n_classes = self.chain_memo, len(self.class_members)
        pending: dict[tuple[int, int, int], list[tuple[float, int, int]]] = {}
        stack = [(c0, f0, blocked0)]
        while stack:
            key = stack[-1]
            if key in memo:
                stack.pop()
                continue
            c, f, blocked = key
            if c == n_classes:
                memo[key] = -INF if tb.is_max else 0.0
                stack.pop()
                continue
            moves = pending.get(key)
            if moves is None:
                moves = pending[key] = self._ends(self.class_members[c], f, False, blocked)
            waiting = [(c + 1, last, held) for _, last, held in moves
                       if (c + 1, last, held) not in memo]
            if waiting:
                stack.extend(waiting)
                continue
            memo[key] = min((self._combine(term, memo[(c + 1, last, held)])
                             for term, last, held in moves), default=INF)
            del pending[key]
            stack.pop()
        return memo[(c0, f0, blocked0)]

    def _class_bound(self, d: int, path: list[int]) -> float:
        """Bound of positions d.. for the classes order: the current class's remaining
        members on free slots from its floor, ending at one of their :meth:`_ends`, then
        the chain of later classes."""
        tb = self.tables
        below, above, rest = self._current_class(d, path)
        later_class = self.class_of[self.order[d]] + 1
        best = INF
        for term, last, held in self._ends(rest, below, True, 0):
            floor = max(below, above, last)
            first = self.bucket_first_slot[floor]
            blocked = sum(self.used[first:first + tb.bucket_slots[floor]])
            if last == floor:
                blocked += held
            best = min(best, self._combine(term, self._chain(later_class, floor, blocked)))
        return best

    def _children_generic(self, d: int, cost: float, path: list[int], lsum: float,
                          inherited: float) -> list[tuple[float, int]]:
        """Children of the node at depth d; each carries the node's bound (at least the
        ``inherited`` one)."""
        tb = self.tables
        i = self.order[d]
        level = self._prune_level()
        node = inherited
        if self.virtual:
            node = max(node, self._combine(cost, self._virtual_bound(d, path)))
            if node >= level:
                self._note_pruned(node)
                return []
        if self.options.order is Order.CLASSES:
            node = max(node, self._combine(cost, self._class_bound(d, path)))
            if node >= level:
                self._note_pruned(node)
                return []
        self.remaining[:] = False
        self.remaining[self.order[d:]] = True
        node = max(node, self._combine(cost, self._remaining_bound(d, path)))
        if node >= level:
            self._note_pruned(node)
            return []
        floor = int(self._floors(path)[i]) if path else 0
        children: list[tuple[float, int]] = []
        lo, hi = tb.start[i], tb.start[i + 1]
        for e in range(bisect_left(tb.bucket, floor, lo, hi), hi):
            if self._fits(e):
                children.append((node, e))
        children.sort(key=lambda child: tb.cost[child[1]])
        return children

    # ----------------------------------------------------------------- loop
    def _note_pruned(self, bound: float) -> None:
        if bound < self.incumbent and bound < self.gap_floor:
            self.gap_floor = bound

    def run(self, deadline: float) -> float:
        """Search until done or past ``deadline`` (perf_counter s); returns the root bound."""
        tb = self.tables
        n = tb.n
        self._greedy()
        if not self.fixed:
            self._warm_start(deadline)
        if self.fixed and self.options.objective is Objective.MEAN_FUEL:
            self._prepare_cost_to_go(deadline)
        if self.fixed:
            # for the time objectives the sweep is the exact relaxation; nothing to price
            # either when the optimum without capacity meets capacity
            exact = self.to_go is not None and self.to_go.root() >= self._prune_level()
            if not self.monotone and not exact:
                self._prepare_lagrangian(0.2 * max(0.0, deadline - time.perf_counter()))
            children = self._children_fixed
        else:
            children = self._children_generic
        pc = self.lag_pair_cost
        path: list[int] = []
        costs = [-INF if tb.is_max else 0.0]
        lsums = [0.0]
        stack = [children(0, costs[0], path, 0.0, -INF)]
        pointer = [0]
        root_bound = min(stack[0][0][0] if stack[0] else INF, self.gap_floor, self.incumbent)
        if self.lag is not None:
            root_bound = max(root_bound, min(self.lag.value, self.incumbent))
        self.nodes += 1
        steps = 0
        self._stack, self._pointer = stack, pointer
        while stack:
            steps += 1
            if steps % _CLOCK_EVERY == 0 and time.perf_counter() > deadline:
                self.timed_out = True
                return root_bound
            level = self._prune_level()
            top, k = stack[-1], pointer[-1]
            if k == len(top) or top[k][0] >= level:
                if k < len(top):
                    self._note_pruned(top[k][0])
                stack.pop()
                pointer.pop()
                if path:
                    self._undo(path.pop())
                    costs.pop()
                    lsums.pop()
                continue
            pointer[-1] = k + 1
            inherited, e = top[k]
            d = len(path)
            cost = self._combine(costs[-1], tb.cost[e])
            self.nodes += 1
            if d + 1 == n:
                if cost < self.incumbent:
                    self.incumbent = cost
                    self.best_pairs = [*path, e]
                continue
            lsum = lsums[-1] + pc[e] if pc else 0.0
            self._apply(e)
            path.append(e)
            costs.append(cost)
            lsums.append(lsum)
            if self.fixed and self._dominated(d + 1, tb.bucket[e], cost, path):
                kids: list[tuple[float, int]] = []
            else:
                kids = children(d + 1, cost, path, lsum, inherited)
            stack.append(kids)
            pointer.append(0)
        return root_bound

    def open_bound(self) -> float:
        """Least bound over unexplored nodes, pruned-within-gap nodes and the incumbent."""
        bound = min(self.incumbent, self.gap_floor)
        for top, k in zip(self._stack, self._pointer, strict=True):  # unexplored siblings
            if k < len(top):
                bound = min(bound, top[k][0])
        return bound


class BranchAndBound(BuiltInSolver):
    """Exact depth-first branch-and-bound (see the module docstring)."""

    name = "bnb"
    features = Features(exact=True)

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        """Branch and bound within ``options.time_limit_s`` (wall seconds)."""
        started = time.perf_counter()
        objective = options.objective
        sign = -1.0 if objective.maximise else 1.0
        counts = np.diff(problem.pairs.start)
        if problem.n_receivers == 0 or np.any(counts == 0):
            ids = problem.instance.receivers.ids
            lacking = ", ".join(ids[int(i)] for i in np.flatnonzero(counts == 0))
            return no_schedule(self.name, self.version(), Status.INFEASIBLE, options,
                               f"receivers without an allowed slot: {lacking}" if lacking
                               else "no receivers", build_s=time.perf_counter() - started,
                               nodes=0)
        search = _Search(problem, options)
        built = time.perf_counter()
        root = search.run(built + options.time_limit_s)
        finished = time.perf_counter()
        if search.timed_out:  # both are valid: the root's and the open nodes' least bound
            bound = max(root, search.open_bound())
        else:
            bound = min(search.incumbent, search.gap_floor)
        extra = {"root_bound": sign * root, "timed_out": search.timed_out}
        if search.best_pairs is None:
            status = Status.TIME_LIMIT_NO_SOLUTION if search.timed_out else Status.INFEASIBLE
            return no_schedule(
                self.name, self.version(), status, options,
                "time limit before a schedule" if search.timed_out else
                "search exhausted: no schedule meets every constraint",
                bound=sign * bound if search.timed_out else math.nan,
                build_s=built - started, solve_s=finished - built, nodes=search.nodes,
                extra=extra)
        slot = np.empty(problem.n_receivers, dtype=np.int64)
        chosen = np.asarray(search.best_pairs, dtype=np.int64)
        slot[problem.pairs.receiver[chosen]] = problem.pairs.slot[chosen]
        value = objective_of_pairs(problem, objective, chosen)
        proven = sign * bound
        optimal = (not search.timed_out
                   and relative_gap(value, proven) <= options.gap * (1 + 1e-9) + 1e-12)
        return SolveResult(
            solver=self.name, solver_version=self.version(),
            status=Status.OPTIMAL if optimal else Status.FEASIBLE, options=options,
            objective=value, bound=proven, build_s=built - started,
            solve_s=finished - built, nodes=search.nodes, slot=slot,
            message="" if optimal else "time limit", extra=extra,
        )
