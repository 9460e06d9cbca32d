"""Bounds of the fixed order: the earliest sweep with a capacity look-ahead, the memoised
tail, capacity bans, the priced sequence DP, the exact cost-to-go and the Lagrangian DP.

- The earliest sweep (:mod:`.earliest_sweep`) over the receivers in sequence order: exact without
  capacity for the time objectives; for the fuel objectives each receiver's term is the best
  fuel of a pair at or after its sweep time. The first ``LOOK_AHEAD`` receivers also respect
  the slots and the queue occupancy already fixed (capacity look-ahead); past them the
  memoised tail.
- ``mean_fuel`` with capacity: the capacity multipliers of the exact sequence DP
  (:mod:`.sequence_lagrangian`). Their bound is the root's, often equal to the optimum, which the
  ascent then finds too.
- ``mean_fuel``: the exact cost-to-go without capacity
  (:class:`aar_opt.solvers.instant_dp.CostToGo`, the DP run backwards over instants and the
  tankers used at them), on the priced pair costs where the multipliers were found, in place
  of the sweep's tail, if it is built within its budget. Its optimum is offered as an
  incumbent.
- The other fuel objective, and ``mean_fuel`` without a cost-to-go: the Lagrangian DP of the
  bucket relaxation (:mod:`.bucket_lagrangian`).

Each is a phase of the run's plan (:mod:`.plan`) that returns what it built; the brancher
takes them all from the run's :class:`~aar_opt.solvers.bnb.plan.Root` (:meth:`FixedOrder.use`).
"""

from __future__ import annotations

from bisect import bisect_left

import numpy as np

from aar_opt.options import Objective, SolveOptions
from aar_opt.pair_index import PairTable, pair_tanker_bits
from aar_opt.slots import Problem
from aar_opt.solvers.bnb.bucket_lagrangian import FixedOrderDP, lagrangian
from aar_opt.solvers.bnb.earliest_sweep import Sweep, join
from aar_opt.solvers.bnb.heuristics import offer
from aar_opt.solvers.bnb.matching_kernels import or_by_group, slot_bits
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.open_order import ClassLayout
from aar_opt.solvers.bnb.plan import PARAMS, Found, Params, Root, Skip
from aar_opt.solvers.bnb.remaining_matching import RemainingMatching
from aar_opt.solvers.bnb.sequence_lagrangian import price_sequence
from aar_opt.solvers.bnb.tables import INF, FloatArray, Tables
from aar_opt.solvers.bnb.tree import Incumbent
from aar_opt.solvers.instant_dp import CostToGo

LOOK_AHEAD = 12  # receivers swept against the fixed slots and occupancy: a cost per child


class FixedOrder:
    """The :class:`~aar_opt.solvers.bnb.tree.Brancher` of the fixed order: depth d is the
    receiver at sequence position d."""

    def __init__(self, problem: Problem, options: SolveOptions, tables: Tables,
                 state: Occupancy, best: Incumbent, params: Params = PARAMS) -> None:
        self.problem, self.options, self.params = problem, options, params
        self.tables, self.state, self.best = tables, state, best
        self.order: list[int] = problem.sequence.tolist()
        objective = options.objective
        self.monotone = objective in (
            Objective.TOTAL_TIME, Objective.WEIGHTED_TIME, Objective.MAKESPAN)
        # the cost of a partial schedule bounds its completions unless terms are negative sums
        self.partial_bounds = objective is not Objective.MEAN_FUEL
        self.pair_bit: list[int] = slot_bits(problem, tables.slot_bucket)
        self.pair_term: list[float] = [0.0] * len(tables.slot)
        self.sweep = self._sweep_rows()
        self.tanker_bit = pair_tanker_bits(problem)
        self.to_go: CostToGo | None = None
        self.to_go_offset = 0.0  # m * sum(lam) of the pair costs the cost-to-go is built on
        self.go: FloatArray | None = None  # the cost-to-go of the bucket relaxation
        self.pair_penalty: list[float] = []  # the costs of the cost-to-go, or of ``go``
        self.lag_offset = 0.0
        self.root_bound = -INF  # the root's bound from the phases (-inf before or without)

    def use(self, root: Root) -> None:
        """Take the phases' results from ``root`` (bound, cost-to-go, multipliers): the
        search starts."""
        self.root_bound = root.floor
        if root.found.to_go is not None:
            self.to_go, self.pair_penalty, self.to_go_offset = root.found.to_go
        elif root.found.lag is not None:
            self.go = root.found.lag.cost_to_go
            self.pair_penalty = root.found.lag.pair_cost.tolist()
            self.lag_offset = root.found.lag.offset

    def _sweep_rows(self) -> Sweep:
        """Per position: distinct buckets of the receiver's pairs, the slots it could take in
        each, and their bound terms (also kept per pair in ``pair_term``)."""
        tb, p = self.tables, self.problem
        objective = self.options.objective
        r = p.instance.receivers
        buckets: list[list[int]] = []
        terms_of: list[list[float]] = []
        masks: list[list[int]] = []
        fuel = p.pairs.fuel_kg
        bucket_time = np.asarray(tb.bucket_time_s)
        alive_all = self.state.alive()
        for i in self.order:
            lo, hi = tb.start[i], tb.start[i + 1]
            alive = alive_all[lo:hi]
            pair_buckets = tb.pair_bucket[lo:hi][alive]
            distinct, index = np.unique(pair_buckets, return_inverse=True)
            t = bucket_time[distinct]
            if objective is Objective.TOTAL_TIME:
                terms = t - r.release_s[i]
            elif objective is Objective.WEIGHTED_TIME:
                terms = r.weight[i] * (t - r.release_s[i])
            elif objective is Objective.MAKESPAN:
                terms = t
            else:
                best = np.maximum.accumulate(fuel[lo:hi][alive][::-1])[::-1]  # at or after
                first_of = np.searchsorted(pair_buckets, distinct)
                terms = -best[first_of]
                if objective is Objective.MEAN_FUEL:
                    terms = terms / tb.n
            buckets.append(distinct.tolist())
            terms_of.append(terms.tolist())
            alive_bits = [b for b, ok in zip(self.pair_bit[lo:hi], alive.tolist(), strict=True)
                          if ok]
            masks.append(or_by_group(alive_bits, index.tolist(), len(distinct)))
            if len(distinct):
                where = np.minimum(np.searchsorted(distinct, tb.pair_bucket[lo:hi]),
                                   len(distinct) - 1)
                self.pair_term[lo:hi] = terms[where].tolist()
        return Sweep(tb, buckets, masks, terms_of)

    def assignment(self, root: Root, stop: float) -> Found:
        """Phase (fuel objectives, capacity): the least-cost (or bottleneck) assignment of
        the receivers to distinct slots on the pairs left, a bound of the free order and so
        of the fixed one (see :mod:`.plan`), known in a second where the later phases may
        give none within the limit."""
        layout = ClassLayout(self.problem, self.options, self.tables)  # fixed: no classes
        matching = RemainingMatching(self.problem, self.tables, self.state, layout)
        return Found(bound=matching.lower_bound(0, self.tables.empty, [], INF))

    def priced_sequence(self, root: Root, stop: float) -> Found | Skip:
        """Phase: the capacity multipliers of the priced sequence DP (``mean_fuel`` with
        capacity, :mod:`.sequence_lagrangian`) until ``stop`` (perf_counter s), every schedule it
        meets within capacity offered; its bound. Skipped where an instant holds too many slots
        for the DP (see :attr:`.Tables.subsets_tractable`)."""
        if not self.tables.subsets_tractable:
            return Skip(self.tables.crowded_instant)
        priced = price_sequence(self.problem, self.tables, self.state, self.best, self.order,
                                self.tanker_bit, stop, self.params.sequence_ascent)
        return Found(bound=priced.value if priced is not None else -INF, priced=priced)

    def cost_to_go(self, root: Root, stop: float) -> Found | Skip:
        """Phase: the exact cost-to-go without capacity, on the pair costs of the priced
        sequence DP where it ran (a bound less its offset), if it is built by ``stop``
        (perf_counter s); its optimum is offered as an incumbent. For ``mean_fuel``, where
        the sweep's bound is weakest (each receiver's best fuel after its sweep time,
        whichever slot it takes). Skipped where an instant holds too many slots for the DP
        (see :attr:`.Tables.subsets_tractable`): the bucket relaxation's then serves."""
        tb = self.tables
        if not tb.subsets_tractable:
            return Skip(tb.crowded_instant)
        offset = 0.0
        if root.found.priced is not None:
            pair_cost, offset = root.found.priced.pair_cost.tolist(), root.found.priced.offset
        else:
            pair_cost = self.state.open_costs().tolist()
        table = PairTable(start=tb.start, cost=pair_cost, instant=tb.bucket,
                          bit=self.tanker_bit, bottleneck=tb.is_max)
        to_go = CostToGo.build(table, self.order, stop)
        if to_go is None:
            return Found()
        path = to_go.path()  # optimal when it meets capacity, unless priced
        if path is not None:
            offer(tb, self.state, self.best, path)
        return Found(to_go=(to_go, pair_cost, offset))

    def bucket_lagrangian(self, root: Root, stop: float) -> Found | Skip:
        """Phase: multipliers and cost-to-go of the bucket relaxation (see
        :mod:`.bucket_lagrangian`) until ``stop`` (perf_counter s), for the fuel objectives
        left without a cost-to-go (skipped where one was built)."""
        if root.found.to_go is not None:
            return Skip("the cost-to-go bounds the nodes")
        tb, p, state = self.tables, self.problem, self.state
        position = np.empty(tb.n, dtype=np.int64)
        position[np.asarray(self.order)] = np.arange(tb.n)
        dp = FixedOrderDP(position[p.pairs.receiver], tb.pair_bucket, np.asarray(tb.fa),
                          np.asarray(tb.fp), np.asarray(tb.bucket_slots), tb.n, tb.n_flat,
                          tb.is_max)
        capacity = state.capacity if state.occ is not None else None
        lag = lagrangian(dp, state.open_costs(), p.pairs.slot, tb.n_slots, capacity,
                         self.best.value, stop, self.params.bucket_ascent)
        return Found(bound=lag.value, lag=lag)

    def _sweep_bound(self, d: int, t: int, c: int) -> float:
        """Bound on positions d.. : the sweep with the fixed slots and occupancy for the next
        ``LOOK_AHEAD`` receivers, then the memoised tail.

        Bucket t holds the ``c`` last fixed receivers (their slots are marked used)."""
        tb, state = self.tables, self.state
        n = tb.n
        start, bucket, slot, fa, fp, bit = tb.start, tb.bucket, tb.slot, tb.fa, tb.fp, \
            self.pair_bit
        used, occ, m, banned = state.used, state.occ, state.capacity, state.banned
        is_max = tb.is_max
        value = -INF if is_max else 0.0
        members: list[int] = []  # slots each look-ahead member of bucket t could take
        owner: dict[int, int] = {}  # their matching to slots
        stop = min(n, d + LOOK_AHEAD)
        while d < stop:
            i = self.order[d]
            hi = start[i + 1]
            e = bisect_left(bucket, t, start[i], hi)
            joined = None
            while e < hi:
                b = bucket[e]
                mask, first = 0, e
                while e < hi and bucket[e] == b:
                    if not (used[slot[e]] or banned[e]) and (occ is None or fa[e] > fp[e]
                                              or max(occ[fa[e]:fp[e] + 1]) < m):
                        mask |= bit[e]
                    e += 1
                if mask and (joined := join(b, mask, t, members, owner)) is not None:
                    break
            if joined is None:
                return INF
            members, owner = joined
            term = self.pair_term[first]
            value = (term if term > value else value) if is_max else value + term
            c = c + 1 if b == t else 1
            t = b
            d += 1
        rest = self.sweep.tail(d, t, c)
        return (rest if rest > value else value) if is_max else value + rest

    def children(self, depth: int, cost: float, path: list[int], penalty: float,
                 inherited: float) -> list[tuple[float, int]]:
        """Bounded children of the node at ``depth`` (receiver ``order[depth]``), best first.

        ``penalty`` is the Lagrangian (penalised) cost of the fixed pairs."""
        tb, state, best = self.tables, self.state, self.best
        d, lsum = depth, penalty
        i = self.order[d]
        t, c, mask = 0, 0, 0  # the last fixed bucket, its receivers and their tankers
        if d > 0:
            t = tb.bucket[path[-1]]
            block = [e for e in path[-tb.bucket_slots[t]:] if tb.bucket[e] == t]
            c = len(block)
            for e in block:
                mask |= self.tanker_bit[e]
        to_go = self.to_go
        level = best.prune_level()
        go = self.go[d] if self.go is not None else None
        pc, offset = self.pair_penalty, self.lag_offset
        inherited = max(inherited, self.root_bound)  # every node's completions are the root's
        if inherited >= level:  # at the root: the priced sequence DP proved the incumbent
            best.note_pruned(inherited)
            return []
        children: list[tuple[float, int]] = []
        lo, hi = tb.start[i], tb.start[i + 1]
        for e in range(bisect_left(tb.bucket, t, lo, hi), hi):
            if not state.fits(e):
                continue
            b = tb.bucket[e]
            here = tb.combine(cost, tb.cost[e])
            if self.partial_bounds and here >= level:
                best.note_pruned(here)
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
                    best.note_pruned(bound)
                    continue
            if to_go is not None:  # the exact cost-to-go (priced, less its offset) for the tail
                rest = to_go.value(d + 1, b, mask | self.tanker_bit[e] if b == t
                                   else self.tanker_bit[e])
                bound = max(bound, lsum + pc[e] + rest - self.to_go_offset)
            else:
                rest = self.sweep.tail(d + 1, b, c2)  # the tail alone: weaker, cheaper
                bound = max(bound, tb.combine(here, rest))
            if bound >= level:
                best.note_pruned(bound)
                continue
            state.apply(e)
            sweep = tb.combine(here, self._sweep_bound(d + 1, b, c2))
            state.undo(e)
            bound = max(bound, sweep)
            if bound >= level:
                best.note_pruned(bound)
                continue
            children.append((bound, e))
        children.sort()
        return children
