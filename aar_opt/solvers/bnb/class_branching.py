"""Branching on class boundaries at the root of the ``classes`` order with capacity and a sum
objective, where the ascent's Lagrangian bound (:mod:`.chain_ascent`) leaves the incumbent
unproven.

The Lagrangian dual is the LP over the convex hull of the chain's schedules with the
capacity rows (Dantzig-Wolfe, :mod:`.restricted_master`). Its restricted master, over the
schedules the ascent met and the incumbent, mixes schedules whose classes end (or start) at
different buckets; a node splits at a class c and a bucket b between them: either class c ends by b
(its pairs after b banned), or the later classes start after b (theirs at or before b
banned); or by the first bucket, class c starts after b, or the earlier classes end by b.
Every schedule is in one of the two; the split taken cuts off most of the mix in both. A
node's bound is a short ascent from its parent's best multipliers over the chain on its
pairs; nodes go best bound first until all are pruned (the incumbent is optimal) or the
time is up (the least open bound holds).

References:

- J. M. van den Akker, J. A. Hoogeveen, S. L. van de Velde (1999), Parallel machine scheduling
  by column generation, Oper. Res. 47(6), 862-872: branching on the interval a job's completion
  falls in, where the master's mix disagrees.
- F. Vanderbeck (2000), On Dantzig-Wolfe decomposition in integer programming and ways to
  perform branching in a branch-and-price algorithm, Oper. Res. 48(1), 111-128.
"""

from __future__ import annotations

import heapq
import itertools
import time
from dataclasses import dataclass

import numpy as np
import scipy.sparse

from aar_opt.slots import Problem
from aar_opt.solvers.bnb.chain_ascent import Ascent, ChainAscent
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.open_order import ClassLayout
from aar_opt.solvers.bnb.plan import PARAMS
from aar_opt.solvers.bnb.restricted_master import master_schedules, restricted_master
from aar_opt.solvers.bnb.tables import BoolArray, IntArray, Tables
from aar_opt.solvers.bnb.tree import Incumbent

SPREAD_LEAST = 1e-6  # least weight a split must cut off the mix in each child
MIX_LEAST = 1e-9  # least weight of a schedule in the master's mix


@dataclass
class BranchNode:
    """A node's bans (besides the root's), its state and its ascent."""

    out: BoolArray
    state: Occupancy
    ascent: Ascent


class ClassBranching:
    """The branching on class boundaries of one root (see the module docstring), each node's
    ascent at most ``rounds`` steps."""

    def __init__(self, problem: Problem, tables: Tables, state: Occupancy,
                 layout: ClassLayout, best: Incumbent, ascent: ChainAscent,
                 rows: scipy.sparse.csr_array, m: int, rounds: int = PARAMS.node_rounds
                 ) -> None:
        self.problem, self.tables, self.state, self.layout = problem, tables, state, layout
        self.best, self.ascent, self.rows, self.m = best, ascent, rows, m
        self.rounds = rounds  # ascent steps at a node
        self.pair_class = layout.pair_class
        self.nodes = 0  # nodes bounded

    def run(self, root: Ascent, deadline: float) -> float:
        """Branch from the root's ``root`` ascent until every node is pruned or past
        ``deadline`` (perf_counter s); the least bound over the nodes left open (the prune
        level once none is)."""
        tie = itertools.count()
        start = BranchNode(np.zeros(len(self.tables.cost), dtype=bool), self.state, root)
        heap = [(root.value, next(tie), start)]
        unsplit: list[float] = []  # bounds of open nodes whose master mixes no class ends
        while heap and time.perf_counter() < deadline:
            bound, _, node = heapq.heappop(heap)
            if bound >= self.best.prune_level():
                continue
            split = self._split(node)
            if split is None:
                unsplit.append(bound)
                continue
            for out in split:
                child = self._child(node, out, deadline)
                if child is None:  # out of time: the parent's bound holds for it
                    heapq.heappush(heap, (bound, next(tie), node))
                    break
                if child.ascent.value < self.best.prune_level():
                    heapq.heappush(heap, (child.ascent.value, next(tie), child))
        left = [b for b, _, _ in heap] + unsplit
        return min(left) if left else self.best.prune_level()

    def _child(self, parent: BranchNode, out: BoolArray, deadline: float) -> BranchNode | None:
        """The node of ``parent`` with the pairs ``out`` banned too, bounded by an ascent from
        the parent's best multipliers (None when its first chain is not done in time)."""
        self.nodes += 1
        new = out & ~parent.out
        state = parent.state.with_bans(new)
        found = self.ascent.run(self.rows, self.m, parent.ascent.lam, state, deadline,
                                deadline, rounds=self.rounds,
                                earlier=(parent.ascent.chain, new))
        return None if found is None else BranchNode(parent.out | out, state, found)

    def _split(self, node: BranchNode) -> tuple[BoolArray, BoolArray] | None:
        """The bans of the two children of ``node`` that cut the master's mix most evenly
        (None when no split cuts it from both).

        Splits at class c and bucket b: by its last bucket (c ends by b: its pairs after b
        banned; or the later classes start after b: theirs at or before b banned), or by its
        first (c starts after b; or the earlier classes end by b). A split's worth is the
        least of the weights its two children cut off the mix."""
        schedules = master_schedules(node.ascent.schedules, self.best.pairs,
                                     node.state.banned)
        weights = restricted_master(self.tables, self.rows, self.m, schedules).weights
        if (weights > MIX_LEAST).sum() < 2:  # too few schedules to mix: the ascent's mean,
            weights = np.full(len(schedules), 1.0 / len(schedules))  # an estimate of it
        mixed = weights > MIX_LEAST
        weights = weights[mixed]
        n_classes = len(self.layout.members)
        first = np.full((len(schedules), n_classes), np.iinfo(np.int64).max, dtype=np.int64)
        last = np.full((len(schedules), n_classes), -1, dtype=np.int64)
        for k, pairs in enumerate(schedules):
            np.minimum.at(first[k], self.pair_class[pairs], self.tables.pair_bucket[pairs])
            np.maximum.at(last[k], self.pair_class[pairs], self.tables.pair_bucket[pairs])
        first, last = first[mixed], last[mixed]
        later_first = np.minimum.accumulate(first[:, ::-1], axis=1)[:, ::-1]  # classes >= c
        earlier_last = np.maximum.accumulate(last, axis=1)  # classes <= c
        best: tuple[float, int, int, bool] | None = None
        for c in range(n_classes):
            after = later_first[:, c + 1] if c + 1 < n_classes else None
            before = earlier_last[:, c - 1] if c else None
            for b in np.unique(last[:, c])[:-1].tolist():
                if after is not None:
                    worth = min(weights[last[:, c] > b].sum(), weights[after <= b].sum())
                    if worth > SPREAD_LEAST and (best is None or worth > best[0]):
                        best = (worth, c, b, True)
            for b in np.unique(first[:, c])[:-1].tolist():
                if before is not None:
                    worth = min(weights[first[:, c] <= b].sum(), weights[before > b].sum())
                    if worth > SPREAD_LEAST and (best is None or worth > best[0]):
                        best = (worth, c, b, False)
        if best is None:
            return None
        _, c, b, by_end = best
        return split_bans(self.pair_class, self.tables.pair_bucket, c, b, by_end)


def split_bans(pair_class: IntArray, pair_bucket: IntArray, c: int, b: int, by_end: bool
               ) -> tuple[BoolArray, BoolArray]:
    """The pairs each child of a split at class c and bucket b bans (see
    :meth:`ClassBranching._split`), from each pair's class and bucket: ``by_end``, class c
    ends by b, or the later classes start after b; else class c starts after b, or the earlier
    classes end by b. A schedule of the classes order keeps clear of one or the other."""
    if by_end:
        return (pair_class == c) & (pair_bucket > b), (pair_class > c) & (pair_bucket <= b)
    return (pair_class == c) & (pair_bucket <= b), (pair_class < c) & (pair_bucket > b)
