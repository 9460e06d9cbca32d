"""Incumbents of the ``classes`` order with capacity (sum objectives) from the free order's
LP held to class windows.

A schedule of the classes order gives each class c the last bucket ``L_c`` of its members.
Every schedule whose class c keeps to the buckets ``L_{c-1}..L_c`` (``L_{-1} = 0``) meets
the classes order, so on the pairs within those windows the free order's problem with
capacity is one of the classes order; and the free order's LP with capacity is integral or
nearly so (:mod:`.lp_tree`). From a schedule that overfills a queue (the class chain's,
which leaves capacity out or prices it) the LP tree on its windows finds the best schedule
with capacity within them. At 1,000 x 8 wave s4 ``mean_fuel`` it lifts the incumbent of a
60 s search, 1227.2808 kg, to 1227.2902 kg in 0.4 s.
"""

from __future__ import annotations

import numpy as np

from aar_opt.options import Order
from aar_opt.slots import Problem
from aar_opt.solvers.bnb.capacity_lp import PairLP
from aar_opt.solvers.bnb.lp_tree import LpTree
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.open_order import ClassLayout
from aar_opt.solvers.bnb.tables import INF, Tables
from aar_opt.solvers.bnb.tree import Incumbent


class ClassWindows:
    """The free order's LP with capacity (built at the first use), re-solved on the class
    windows of each schedule offered (see the module docstring)."""

    def __init__(self, problem: Problem, tables: Tables, state: Occupancy, layout: ClassLayout,
                 best: Incumbent, threads: int) -> None:
        self.problem, self.tables, self.state, self.best = problem, tables, state, best
        self.threads = threads
        self.lp: PairLP | None = None
        self.bucket = np.asarray(tables.pair_bucket)
        self.pair_class = layout.pair_class
        self.n_classes = len(layout.members)
        self.searched: set[tuple[int, ...]] = set()  # the windows searched, by last buckets

    def offer(self, pairs: list[int], deadline: float) -> None:
        """Offer the best schedule with capacity within the class windows of ``pairs`` (a
        schedule of the classes order, capacity aside) when it beats the incumbent; the
        search stops by ``deadline`` (perf_counter s)."""
        ends = np.zeros(self.n_classes, dtype=np.int64)
        np.maximum.at(ends, self.pair_class[pairs], self.bucket[pairs])
        key = tuple(ends.tolist())
        if key in self.searched:
            return
        self.searched.add(key)
        starts = np.concatenate(([0], ends[:-1]))
        within = ((self.bucket >= starts[self.pair_class])
                  & (self.bucket <= ends[self.pair_class]))
        if self.lp is None:
            self.lp = PairLP(self.problem, self.tables.cost_array, ~self.state.alive(),
                             Order.FREE, self.threads)
        window = Incumbent(self.best.gap)  # its pruned bounds hold within the windows only
        if self.best.pairs is not None:
            window.offer(self.best.value, self.best.pairs)
        LpTree(self.tables, self.state, window, self.lp, -INF, within).run(deadline)
        if window.pairs is not None:
            self.best.offer(window.value, window.pairs)
