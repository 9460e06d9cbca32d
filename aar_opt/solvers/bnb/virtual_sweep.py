"""The virtual sweep bound of the ``classes`` order (time objectives): the same earliest sweep
as the fixed order's (:mod:`.earliest_sweep`) over *virtual* receivers, class by class, each
allowed any pair of its class (they stand for the class's k-th earliest time). A
:class:`~aar_opt.solvers.bnb.open_order.NodeBound`.

References:

- P. Hall (1935), J. London Math. Soc. 10, 26-30 (as :mod:`.earliest_sweep`).
"""

from __future__ import annotations

from bisect import bisect_left

import numpy as np

from aar_opt.options import Objective, SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.bnb.earliest_sweep import Sweep, join
from aar_opt.solvers.bnb.matching_kernels import or_by_group, slot_bits
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.open_order import ClassLayout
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

    deadline = INF  # a sweep is quick at every node (see :class:`.open_order.NodeBound`)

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
        t = below
        members: list[int] = []  # slots each virtual receiver in bucket t could take
        owner: dict[int, int] = {}
        value = -INF if tb.is_max else 0.0
        for _ in rest:
            idx = bisect_left(buckets, t)
            joined = None
            while idx < len(buckets) and (joined := join(buckets[idx], union[buckets[idx]], t,
                                                         members, owner)) is None:
                idx += 1
            if joined is None:
                return INF
            members, owner = joined
            t = buckets[idx]
            value = max(value, times[t]) if tb.is_max else value + times[t]
        c = len(members)
        if not tb.is_max:
            value -= float(self.problem.instance.receivers.release_s[rest].sum())
        if above > t:
            t, c = above, 0
        layout = self.layout
        tail = sweep.tail(self.class_start[layout.class_of[layout.order[d]] + 1], t, c)
        return (tail if tail > value else value) if tb.is_max else value + tail
