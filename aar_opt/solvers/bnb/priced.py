"""The root step of the ``classes`` and ``free`` orders, and queue capacity in their bounds.

Before the search (:class:`OpenRoot`): for ``classes`` and the sum objectives, the exact
class chain without capacity (:mod:`.class_sets`) bounds the root and offers its schedule
(optimal whenever it meets capacity). Then, with capacity on:

- sum objectives: the LP relaxation of the order with capacity (:mod:`.prices`; the
  ``classes`` order's own within ``CLASSES_LP_SHARE`` of the time left, else the free
  order's) prices every queue pass. Its optimum bounds the root; its solution guides an
  incumbent; pairs whose reduced cost lifts the LP past the prune level are banned; and the
  matching and class-chain bounds run a second time on the priced pair costs
  (:class:`PricedBound`), so every node sees the capacity of every pass, not only of the
  passes its fixed receivers hold.
- bottleneck objectives (``min_fuel``, ``makespan``): the least cost threshold whose free-order
  LP with capacity is feasible bounds every node; its LP solution guides an incumbent.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from aar_opt.options import Order, SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.bnb.class_sets import ClassSetChain
from aar_opt.solvers.bnb.incumbent import offer, take_guided
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.open_order import ClassLayout, NodeBound, OpenOrder
from aar_opt.solvers.bnb.prices import CapacityPrices, capacity_prices, capacity_threshold
from aar_opt.solvers.bnb.remaining import RemainingMatching
from aar_opt.solvers.bnb.tables import INF, Tables
from aar_opt.solvers.bnb.tree import Incumbent

CLASSES_LP_SHARE = 0.3  # of the time left, for the classes LP: past it, the free LP's prices
FREE_LP_SHARE = 0.5  # of the time left, for the free LP: the search needs the rest
THRESHOLD_SHARE = 0.5  # of the time left, for the bisection of the bottleneck threshold


class PricedBound:
    """A :class:`~aar_opt.solvers.bnb.open_order.NodeBound` on priced pair costs: ``inner``
    built on tables whose costs are ``prices.pair_cost``, less the prices' offset."""

    def __init__(self, inner: NodeBound, prices: CapacityPrices) -> None:
        self.inner = inner
        self.pair_cost: list[float] = prices.pair_cost.tolist()
        self.offset = prices.offset

    def lower_bound(self, depth: int, cost: float, path: list[int], level: float) -> float:
        """The inner bound of ``path`` at its priced cost, less the offset."""
        priced = sum(self.pair_cost[e] for e in path)
        return self.inner.lower_bound(depth, priced, path, level + self.offset) - self.offset


def priced_tables(tables: Tables, prices: CapacityPrices) -> Tables:
    """``tables`` with the priced pair costs."""
    return dataclasses.replace(tables, cost=prices.pair_cost.tolist(),
                               cost_array=prices.pair_cost)


def _preferred(problem: Problem, x: np.ndarray) -> list[int]:
    """Each receiver's pair of largest LP value."""
    receiver = problem.pairs.receiver
    by_value = np.lexsort((-x, receiver))
    first = np.searchsorted(receiver[by_value], np.arange(problem.n_receivers))
    return by_value[first].tolist()


class OpenRoot:
    """The root step of ``classes`` / ``free`` (see the module docstring)."""

    def __init__(self, problem: Problem, options: SolveOptions, tables: Tables,
                 state: Occupancy, best: Incumbent, layout: ClassLayout) -> None:
        self.problem, self.options = problem, options
        self.tables, self.state, self.best, self.layout = tables, state, best, layout

    def prepare(self, brancher: OpenOrder, deadline: float) -> None:
        """Bound the root and offer incumbents; with capacity, price it (or bound the
        threshold) and hand the results to ``brancher``: its root floor, its child ranking
        and its priced bounds."""
        chain = next((b for b in brancher.bounds if isinstance(b, ClassSetChain)), None)
        if chain is not None:
            brancher.floor = max(brancher.floor, self._follow(chain))
        if not self.options.capacity or brancher.floor >= self.best.prune_level():
            return
        if self.tables.is_max:
            brancher.floor = max(brancher.floor, self._threshold(deadline))
            return
        prices = self._prices(deadline)
        if prices is None:
            return
        take_guided(self.tables, self.state, self.layout, self.best,
                    _preferred(self.problem, prices.x), prices.pair_cost.tolist())
        self._ban(prices)
        brancher.floor = max(brancher.floor, prices.value)
        brancher.rank = prices.pair_cost.tolist()
        tables = priced_tables(self.tables, prices)
        priced: list[NodeBound] = []
        if chain is not None:
            priced_chain = ClassSetChain(tables, self.state, self.layout)
            brancher.floor = max(brancher.floor, self._follow(priced_chain) - prices.offset)
            priced.append(PricedBound(priced_chain, prices))
        priced.append(PricedBound(RemainingMatching(self.problem, tables, self.state,
                                                    self.layout), prices))
        # the priced matching is at least the LP at the root: the plain one is left out
        brancher.bounds = [b for b in brancher.bounds if not isinstance(b, RemainingMatching)]
        brancher.bounds += priced

    def _follow(self, chain: ClassSetChain) -> float:
        """Offer the chain's least-cost schedule (it meets the classes order; optimal if it
        meets capacity too) and return the chain's root bound."""
        pairs = chain.schedule()
        if pairs is not None:
            offer(self.tables, self.state, self.best, pairs)
        return chain.lower_bound(0, 0.0, [], INF)

    def _prices(self, deadline: float) -> CapacityPrices | None:
        banned = ~self.state.alive()
        cost, threads = self.tables.cost_array, self.options.threads
        prices = None
        if self.options.order is Order.CLASSES:
            prices = capacity_prices(self.problem, cost, banned, Order.CLASSES, threads,
                                     CLASSES_LP_SHARE * _left(deadline))
        return prices or capacity_prices(self.problem, cost, banned, Order.FREE, threads,
                                         FREE_LP_SHARE * _left(deadline))

    def _ban(self, prices: CapacityPrices) -> None:
        """Ban the pairs that cannot improve the incumbent beyond the gap."""
        level = self.best.prune_level()
        if level == INF:
            return
        lifted = prices.value + prices.reduced
        out = (lifted >= level) & self.state.alive()
        if out.any():
            self.best.note_pruned(float(lifted[out].min()))
            self.state.ban(~out)

    def _threshold(self, deadline: float) -> float:
        tb, p = self.tables, self.problem
        alive = self.state.alive()
        least = np.minimum.reduceat(np.where(alive, tb.cost_array, INF), p.pairs.start[:-1])
        found = capacity_threshold(p, tb.cost_array, ~alive, float(least.max()),
                                   self.options.threads,
                                   time.perf_counter() + THRESHOLD_SHARE * _left(deadline))
        if found is None:
            return -INF
        take_guided(tb, self.state, self.layout, self.best, _preferred(p, found.x), tb.cost)
        return found.value


def _left(deadline: float) -> float:
    """Seconds from now to ``deadline`` (perf_counter s), at least 0."""
    return max(0.0, deadline - time.perf_counter())
