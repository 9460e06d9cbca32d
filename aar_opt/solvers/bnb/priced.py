"""The root step of the ``classes`` and ``free`` orders, and queue capacity in their bounds.

Before the search (:class:`OpenRoot`), in two steps; the fixed order's warm start
(:mod:`.search`) runs between them for the bottleneck objectives of the ``classes`` order
with capacity, else after them (and the LP's bans are then made once more), but not before
the free order's LP tree (:mod:`.lp_tree`), which finds its own incumbents:

:meth:`OpenRoot.without_capacity`: the optimum of the order without capacity bounds the
root and is offered as an incumbent (optimal whenever it meets capacity). For ``classes``
the exact class chain (:mod:`.class_sets`), at the root (its beam's schedule where it runs
out of time) and the nodes; with capacity and more than ``SET_CHAIN_SLOTS`` slots at one instant,
or where the root's chain ran out of time, the nodes get the chain of slot counts
(:mod:`.classes`, a bound only); for ``free`` the assignment (least-cost, or bottleneck) of
the matching bound.

:meth:`OpenRoot.with_capacity`, with capacity on:

- sum objectives: the LP relaxation of the order with capacity (:mod:`.prices`; the
  ``classes`` order's own within ``CLASSES_LP_SHARE`` of the time left, else the free
  order's) prices every queue pass. Its optimum bounds the root; its solution guides an
  incumbent; pairs whose reduced cost lifts the LP past the prune level are banned; and the
  matching and class-chain bounds run a second time on the priced pair costs
  (:class:`~aar_opt.solvers.bnb.prices.PricedBound`), so every node sees the capacity of
  every pass, not only of the passes its fixed receivers hold.
- bottleneck objectives (``min_fuel``, ``makespan``): the least cost threshold whose LP of
  the order with capacity is feasible bounds every node (a threshold at the incumbent's
  level is tested first, one LP that often proves it); its LP solution guides an incumbent
  and orders the children, the pairs within the threshold that the LP uses first. In the
  ``classes`` order a Lagrangian dual of the capacity rows over the exact class chain then
  tries to prove the incumbent (:meth:`OpenRoot._prove_level`), stronger than the LP, whose
  class boundaries are fractional.
- sum objectives of the ``classes`` order where the exact chain is too slow for the nodes:
  before the LP, a subgradient ascent of the capacity multipliers over the exact chain at the
  root alone (:mod:`.ascent`, from zero, each chain reusing the work of the last one where
  the step left the pair costs alone, and stopped once its restricted master shows it cannot
  prove the incumbent); where it leaves the incumbent unproven, branching on class
  boundaries, each node bounded by a short ascent (:mod:`.class_branching`).
- sum objectives of the ``classes`` order: each class chain's schedule that leaves the
  incumbent unproven hands its class windows to the free order's LP (:mod:`.class_windows`).
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from aar_opt.options import Order, SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.bnb.ascent import ChainAscent, preferred_pairs
from aar_opt.solvers.bnb.class_branching import ClassBranching
from aar_opt.solvers.bnb.class_sets import ClassSetChain
from aar_opt.solvers.bnb.class_windows import ClassWindows
from aar_opt.solvers.bnb.classes import ClassChain
from aar_opt.solvers.bnb.incumbent import offer, offer_assignment, repair, take_guided
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.open_order import ClassLayout, NodeBound, OpenOrder, OutOfTime
from aar_opt.solvers.bnb.prices import (
    CapacityPrices,
    PricedBound,
    capacity_matrix,
    capacity_prices,
    capacity_threshold,
    overfill,
    priced_tables,
)
from aar_opt.solvers.bnb.remaining import RemainingMatching
from aar_opt.solvers.bnb.tables import INF, FloatArray, Tables
from aar_opt.solvers.bnb.tree import Incumbent

CLASSES_LP_SHARE = 0.3  # of the time left, for the classes LP: past it, the free LP's prices
FREE_LP_SHARE = 0.5  # of the time left, for the free LP: the search needs the rest
THRESHOLD_SHARE = 0.5  # of the time left, for the bisection of the bottleneck threshold
PROOF_SHARE = 0.5  # of the time left, for the Lagrangian proof of the bottleneck incumbent
PROOF_ROUNDS = 50  # most multiplier steps per level: a proof comes within a few, or not soon
PROOF_TOL = 1e-7  # least positive dual value that proves (the multipliers are of order 1)
CHAIN_SHARE = 0.5  # of the time left, for the exact class chain at the root: its optimum
# is often the optimum with capacity too, and its bound the best the search has
CHAIN_ALONE_SHARE = 0.75  # the same without capacity, where the chain is the exact optimum
BEAM_STATES = 4  # states per class of the chain's heuristic pass where the exact one runs out
# of time: within 0.6 % of its optimum at 1,000 x 8 mean_fuel, in a third of its time
SET_CHAIN_SLOTS = 4  # most slots per instant for the exact chain as a node bound with
# capacity: its states are subsets of an instant's slots, too many to meet at every node
ASCENT_SHARE = 0.25  # of the time left, for the subgradient ascent of the class chain
ROOT_ASCENT_SHARE = 0.95  # the same where the exact chain is too slow for the nodes: the
# search after it has only the chain of slot counts, weak at that size (1,000 x 8: the first
# chain takes 7-10 s, each step after it 2-6 s, and the proof comes after 5 to 8 steps)
ROOT_PATIENCE = 6  # steps of that ascent with next to no gain before the branching starts:
# at 1,000 x 8 s4 the bound gains 3e-8 of itself at step 21, under 1e-8 at each step after
BRANCH_SHARE = 0.9  # of the time left after the root's ascent, for the branching on class
# boundaries: the search after it has only the chain of slot counts, weak at that size


class OpenRoot:
    """The root step of ``classes`` / ``free`` (see the module docstring)."""

    def __init__(self, problem: Problem, options: SolveOptions, tables: Tables,
                 state: Occupancy, best: Incumbent, layout: ClassLayout) -> None:
        self.problem, self.options = problem, options
        self.tables, self.state, self.best, self.layout = tables, state, best, layout
        self.prices: CapacityPrices | None = None  # the LP's, once solved
        # the root's exact chain, its value and schedule, where it is too slow for the nodes
        self.root_chain: tuple[ClassSetChain, float, list[int]] | None = None
        self.windows = (ClassWindows(problem, tables, state, layout, best, options.threads)
                        if options.capacity and options.order is Order.CLASSES
                        and not tables.is_max else None)
        self.ascent = ChainAscent(problem, tables, layout, best, self._follow, self._windows)

    def without_capacity(self, brancher: OpenOrder, deadline: float) -> None:
        """The optimum of the order without capacity as the root's bound and an incumbent:
        for ``classes`` the exact class chain (the chain of slot counts, a weaker bound,
        where that is too slow); for ``free`` the least-cost (or bottleneck) assignment."""
        if self.options.order is Order.FREE:
            tb = self.tables
            matching = next(b for b in brancher.bounds if isinstance(b, RemainingMatching))
            value = matching.lower_bound(0, tb.empty, [], INF)
            brancher.floor = max(brancher.floor, value)
            if value < INF:
                offer_assignment(self.problem, tb, self.state, self.layout, self.best,
                                 _threshold_rank(tb.cost_array, value) if tb.is_max
                                 else tb.cost_array)
            return
        chain = next((b for b in brancher.bounds if isinstance(b, ClassSetChain)), None)
        if chain is not None:
            crowded = self.options.capacity and max(self.tables.bucket_slots) > SET_CHAIN_SLOTS
            share = CHAIN_SHARE if self.options.capacity else CHAIN_ALONE_SHARE
            chain.deadline = time.perf_counter() + share * _left(deadline)
            value, pairs = self._follow(chain)
            if pairs is None:  # out of time: the beam's schedule, in the same share of the rest
                chain.deadline = time.perf_counter() + share * _left(deadline)
                self._follow(chain, BEAM_STATES)
            chain.deadline = deadline
            self._windows(value, pairs, deadline)
            if crowded and pairs is not None:
                self.root_chain = (chain, value, pairs)
            if crowded or pairs is None:  # too slow at the nodes: the chain of slot counts
                counts = ClassChain(self.tables, self.state, self.layout)
                counts.deadline = deadline
                brancher.bounds[brancher.bounds.index(chain)] = counts
            brancher.floor = max(brancher.floor, value)

    def with_capacity(self, brancher: OpenOrder, deadline: float) -> None:
        """With capacity, price the root (or bound the threshold) and hand the results to
        ``brancher``: its root floor, its child ranking and its priced bounds."""
        if not self.options.capacity or brancher.floor >= self.best.prune_level():
            return
        chain = next((b for b in brancher.bounds if isinstance(b, ClassSetChain)), None)
        if self.tables.is_max:
            brancher.floor = max(brancher.floor, self._threshold(deadline, brancher))
            if self.options.order is Order.CLASSES:
                self._prove_level(brancher, deadline)
            return
        if self.root_chain is not None:  # the exact chain, at the root alone
            rows, m = capacity_matrix(self.problem)
            stop = time.perf_counter() + ROOT_ASCENT_SHARE * _left(deadline)
            found = self.ascent.run(rows, m, np.zeros(rows.shape[0]), self.state, stop,
                                    deadline, first=self.root_chain, patience=ROOT_PATIENCE,
                                    futility=True)
            if found is not None:
                brancher.floor = max(brancher.floor, found.value)
                if brancher.floor < self.best.prune_level():
                    branching = ClassBranching(self.problem, self.tables, self.state,
                                               self.layout, self.best, self.ascent, rows, m)
                    brancher.floor = max(brancher.floor, branching.run(
                        found, time.perf_counter() + BRANCH_SHARE * _left(deadline)))
            if brancher.floor >= self.best.prune_level():
                return
        prices = self.prices = self._prices(deadline)
        if prices is None:
            return
        if self.options.order is Order.FREE:
            offer_assignment(self.problem, self.tables, self.state, self.layout, self.best,
                             prices.pair_cost)
        take_guided(self.tables, self.state, self.layout, self.best,
                    preferred_pairs(self.problem, prices.x), prices.pair_cost.tolist())
        self._ban(prices)
        brancher.floor = max(brancher.floor, prices.value)
        brancher.rank = prices.pair_cost.tolist()
        priced: list[NodeBound] = []
        stop = time.perf_counter() + ASCENT_SHARE * _left(deadline)
        ascent = (self.ascent.run(prices.rows, prices.capacity, prices.lam, self.state, stop,
                                  deadline) if chain is not None else None)
        if ascent is not None:
            brancher.floor = max(brancher.floor, ascent.value)
            priced.append(ascent.bound)
        tables = priced_tables(self.tables, prices.pair_cost)
        priced.append(PricedBound(RemainingMatching(self.problem, tables, self.state,
                                                    self.layout), prices.pair_cost,
                                  prices.offset))
        # the priced matching is at least the LP at the root: the plain one is left out
        brancher.bounds = [b for b in brancher.bounds if not isinstance(b, RemainingMatching)]
        brancher.bounds += priced

    def _follow(self, chain: ClassSetChain, beam: int | None = None
                ) -> tuple[float, list[int] | None]:
        """Offer the chain's least-cost schedule (it meets the classes order; optimal if it
        meets capacity too) with capacity mended (:func:`.repair`), and, with capacity, its
        guided repair too: each receiver keeps its pair if it fits, else takes its cheapest
        fitting one. The chain's root bound (-inf with a ``beam``, see
        :meth:`ClassSetChain.root`) and its schedule."""
        try:
            value, pairs = chain.root(beam)
        except OutOfTime:
            return -INF, None
        if beam is not None:
            value = -INF
        if pairs is not None:
            repair(self.tables, self.state, self.layout, self.best, pairs)
            if self.options.capacity:
                preferred = [0] * self.problem.n_receivers
                for e, i in zip(pairs, self.problem.pairs.receiver[pairs].tolist(),
                                strict=True):
                    preferred[i] = e
                take_guided(self.tables, self.state, self.layout, self.best, preferred,
                            self.tables.cost)
        return value, pairs

    def _windows(self, value: float, pairs: list[int] | None, deadline: float) -> None:
        """Offer the best schedule within the class windows of a chain's schedule ``pairs``
        (:mod:`.class_windows`) while the chain's bound ``value`` leaves the incumbent
        unproven."""
        if self.windows is not None and pairs is not None and value < self.best.prune_level():
            self.windows.offer(pairs, deadline)

    def _prove_level(self, brancher: OpenOrder, deadline: float) -> None:
        """Bottleneck objectives of the ``classes`` order: prove that no schedule beats the
        incumbent, by a Lagrangian dual of the capacity rows over the exact class chain,
        within ``PROOF_SHARE`` of the time left.

        Every pair at or above the prune level is banned (no better schedule takes one). For
        multipliers ``lam >= 0`` on the rows ``A x <= m``, if the chain's least cost of
        ``lam' A x`` less ``m * sum(lam)`` is positive, every classes schedule on the pairs
        left overfills a pass: the incumbent is optimal, and the level is every node's
        floor. The multipliers step along the passes the chain's schedule overfills; a
        schedule that overfills none beats the incumbent, and the proof starts again at its
        level."""
        stop = time.perf_counter() + PROOF_SHARE * _left(deadline)
        tb, state = self.tables, self.state
        rows, m = capacity_matrix(self.problem)
        while brancher.floor < self.best.prune_level() and time.perf_counter() < stop:
            level = self.best.prune_level()
            above = state.alive() & (tb.cost_array >= level)
            if above.any():
                self.best.note_pruned(float(tb.cost_array[above].min()))
                state.ban(~above)
            lam = np.zeros(rows.shape[0])
            for _ in range(PROOF_ROUNDS):
                pair_cost = rows.T @ lam
                chain = ClassSetChain(dataclasses.replace(
                    tb, cost=pair_cost.tolist(), cost_array=pair_cost, is_max=False),
                    state, self.layout)
                chain.deadline = stop
                try:
                    value, pairs = chain.root()
                except OutOfTime:
                    return
                if pairs is None or value - m * lam.sum() > PROOF_TOL:
                    brancher.floor = max(brancher.floor, level)
                    return
                over = overfill(rows, m, pairs, lam)
                if (over <= 0).all():  # it meets capacity: a better schedule
                    offer(tb, state, self.best, pairs)
                    break
                lam = np.maximum(0.0, lam + over / float(np.linalg.norm(over)))
            else:
                return

    def _prices(self, deadline: float) -> CapacityPrices | None:
        banned = ~self.state.alive()
        cost, threads = self.tables.cost_array, self.options.threads
        prices = None
        if self.options.order is Order.CLASSES:
            prices = capacity_prices(self.problem, cost, banned, Order.CLASSES, threads,
                                     CLASSES_LP_SHARE * _left(deadline))
        return prices or capacity_prices(self.problem, cost, banned, Order.FREE, threads,
                                         FREE_LP_SHARE * _left(deadline))

    def ban_again(self) -> None:
        """Ban by the LP's reduced costs once more, against a better incumbent."""
        if self.prices is not None:
            self._ban(self.prices)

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

    def _threshold(self, deadline: float, brancher: OpenOrder) -> float:
        """The capacity threshold (see :func:`.capacity_threshold`) from the ``brancher``'s
        floor up, its LP solution offered as a guide and made its child ranking; -inf when
        not found in time."""
        tb, p = self.tables, self.problem
        alive = self.state.alive()
        least = np.minimum.reduceat(np.where(alive, tb.cost_array, INF), p.pairs.start[:-1])
        found = capacity_threshold(p, tb.cost_array, ~alive,
                                   max(float(least.max()), brancher.floor),
                                   self.best.prune_level(), self.options.order,
                                   self.options.threads,
                                   time.perf_counter() + THRESHOLD_SHARE * _left(deadline))
        if found is None:
            return -INF
        if found.x is not None:
            rank = _threshold_rank(tb.cost_array, found.value, found.x)
            if self.options.order is Order.FREE:
                offer_assignment(p, tb, self.state, self.layout, self.best, rank)
            take_guided(tb, self.state, self.layout, self.best, preferred_pairs(p, found.x),
                        tb.cost)
            brancher.rank = rank.tolist()
        return found.value


def _threshold_rank(cost: FloatArray, threshold: float, x: FloatArray | None = None
                    ) -> FloatArray:
    """An order of the pairs below a bottleneck ``threshold``: those within it first (most
    used by an LP solution ``x`` first, if given), then the others, cheapest first. Taking
    the cheapest pair first spends the slots and queue places a bottleneck schedule needs
    elsewhere."""
    spread = max(float(np.ptp(cost[np.isfinite(cost)])), 1.0)
    within = -x if x is not None else np.zeros_like(cost)
    return np.where(cost <= threshold, within, 1.0 + (cost - cost.min()) / spread)


def _left(deadline: float) -> float:
    """Seconds from now to ``deadline`` (perf_counter s), at least 0."""
    return max(0.0, deadline - time.perf_counter())
