"""The root phases of the ``classes`` and ``free`` orders, and queue capacity in their
bounds; the plan (:mod:`.plan`) says which run for each mode, in which order, for how long.
Each returns what it found (:class:`~aar_opt.solvers.bnb.plan.Found`) and offers its
schedules to the incumbent.

Without capacity, the optimum of the order bounds the root and is offered as an incumbent
(optimal whenever it meets capacity): for ``classes`` the exact class chain
(:mod:`.exact_chain`, :meth:`OpenRoot.root_chain`; its beam's schedule where it runs out of
time, :meth:`OpenRoot.beam_chain`), at the root and the nodes; with capacity and more than
``SET_CHAIN_SLOTS`` slots at one instant, or where the root's chain ran out of time, the
nodes get the chain of slot counts (:mod:`.count_chain`, a bound only); for ``free`` the
assignment (least-cost, or bottleneck) of the matching bound (:meth:`OpenRoot.assignment`).

With capacity on:

- sum objectives: the LP relaxation of the order with capacity (:mod:`.capacity_lp`; the
  ``classes`` order's own, else the free order's) prices every queue pass. Its optimum
  bounds the root; its solution guides an incumbent; pairs whose reduced cost lifts the LP
  past the prune level are banned; and the matching and class-chain bounds run a second
  time on the priced pair costs (:class:`~aar_opt.solvers.bnb.capacity_lp.PricedBound`), so
  every node sees the capacity of every pass, not only of the passes its fixed receivers
  hold.
- bottleneck objectives (``min_fuel``, ``makespan``): the least cost threshold whose LP of
  the order with capacity is feasible bounds every node (a threshold at the incumbent's
  level is tested first, one LP that often proves it); its LP solution guides an incumbent
  and orders the children, the pairs within the threshold that the LP uses first. In the
  ``classes`` order a Lagrangian dual of the capacity rows over the exact class chain then
  tries to prove the incumbent (:meth:`OpenRoot.level_proof`), stronger than the LP, whose
  class boundaries are fractional.
- sum objectives of the ``classes`` order where the exact chain is too slow for the nodes:
  before the LP, a subgradient ascent of the capacity multipliers over the exact chain at the
  root alone (:mod:`.chain_ascent`, from zero, each chain reusing the work of the last one where
  the step left the pair costs alone, and stopped once its restricted master shows it cannot
  prove the incumbent); where it leaves the incumbent unproven, branching on class
  boundaries, each node bounded by a short ascent (:mod:`.class_branching`).
- sum objectives of the ``classes`` order: each class chain's schedule that leaves the
  incumbent unproven hands its class windows to the free order's LP (:mod:`.class_windows`).
"""

from __future__ import annotations

import dataclasses
import functools
import time

import numpy as np
import scipy.sparse

from aar_opt.options import Order, SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.bnb.capacity_lp import (
    CapacityPrices,
    PricedBound,
    capacity_matrix,
    capacity_prices,
    capacity_threshold,
    overfill,
    priced_tables,
)
from aar_opt.solvers.bnb.chain_ascent import ChainAscent, preferred_pairs
from aar_opt.solvers.bnb.class_branching import ClassBranching
from aar_opt.solvers.bnb.class_windows import ClassWindows
from aar_opt.solvers.bnb.count_chain import ClassChain
from aar_opt.solvers.bnb.exact_chain import ClassSetChain
from aar_opt.solvers.bnb.heuristics import offer, offer_assignment, repair, take_guided
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.open_order import ClassLayout, NodeBound, OutOfTime
from aar_opt.solvers.bnb.plan import PARAMS, Found, Params, Root, Skip
from aar_opt.solvers.bnb.remaining_matching import RemainingMatching
from aar_opt.solvers.bnb.subgradient import Point, ascend
from aar_opt.solvers.bnb.tables import INF, BoolArray, FloatArray, Tables
from aar_opt.solvers.bnb.tree import Incumbent

PROOF_TOL = 1e-7  # least positive dual value that proves (the multipliers are of order 1)
BEAM_STATES = 4  # states per class of the chain's heuristic pass where the exact one runs out
# of time: within 0.6 % of its optimum at 1,000 x 8 mean_fuel, in a third of its time
CLASSES_LP_PAIRS_MOST = 400_000  # most pairs for the classes order's LP (its own phase and
# the bottleneck threshold; past it the free order's LP serves): its time-indexed order rows
# grow with pairs x instants, and its build cannot be stopped. At 564,000 pairs (2,000 x 16)
# it has 14.2 million nonzeros, builds in 2.8 s of CPU, took the run to 2.4 GB, and was not
# solved within its 36 s in any of five runs; at 2.6 million (5,000 x 32) the run reached
# 5 GB and overran a 60 s limit by minutes in that build. 1,000 x 8 has 146,000 pairs
SET_CHAIN_SLOTS = 4  # most slots per instant for the exact chain as a node bound with
# capacity: its states are subsets of an instant's slots, too many to meet at every node


class OpenRoot:
    """The root phases of ``classes`` / ``free`` (see the module docstring), each
    ``(root, stop) -> Found`` (:data:`~aar_opt.solvers.bnb.plan.Phase`). ``deadline``: the
    run's end (perf_counter s), for the node bounds the phases hand the search; ``limit_s``:
    the run's seconds, of which the class windows take shares."""

    def __init__(self, problem: Problem, options: SolveOptions, tables: Tables,
                 state: Occupancy, best: Incumbent, layout: ClassLayout,
                 params: Params = PARAMS) -> None:
        self.problem, self.options, self.params = problem, options, params
        self.tables, self.state, self.best, self.layout = tables, state, best, layout
        self.deadline, self.limit_s = INF, INF
        self.windows = (ClassWindows(problem, tables, state, layout, best, options.threads)
                        if options.capacity and options.order is Order.CLASSES
                        and not tables.is_max else None)
        self.ascent = ChainAscent(problem, tables, layout, best, self._follow, self._windows,
                                  params.chain_ascent, params.master_share)

    def assignment(self, root: Root, stop: float) -> Found:
        """Phase: the least-cost (or bottleneck) assignment of the matching bound, without
        capacity, as the root's bound (for ``classes`` its matching, in which later classes
        wait for the first)."""
        tb = self.tables
        matching = next(b for b in root.bounds if isinstance(b, RemainingMatching))
        return Found(bound=matching.lower_bound(0, tb.empty, [], INF))

    def mended_assignment(self, root: Root, stop: float) -> Found | Skip:
        """Phase (``free``, after the assignment): that assignment (for the bottleneck
        objectives one within the root's bound) with capacity mended by ``stop``, an
        incumbent; skipped without a bound."""
        tb = self.tables
        if root.floor == -INF or root.floor == INF:
            return Skip("no finite bound from the assignment")
        offer_assignment(self.problem, tb, self.state, self.layout, self.best,
                         _threshold_rank(tb.cost_array, root.floor) if tb.is_max
                         else tb.cost_array, stop)
        return Found()

    def root_chain(self, root: Root, stop: float) -> Found | Skip:
        """Phase (``classes``): the exact class chain at the root until ``stop``, its
        optimum (the order's without capacity) the root's bound and, mended, an incumbent;
        where it is too slow for the nodes (capacity and more than ``SET_CHAIN_SLOTS`` slots
        at an instant, or out of time here), the nodes get the chain of slot counts. Where
        an instant holds too many slots even for the root's chain
        (:attr:`.Tables.subsets_tractable`), only that, and its root bound by ``stop`` (the
        search would find it at its root, after every later phase)."""
        chain = _set_chain(root.bounds)
        if chain is None:
            return Skip("no exact class chain among the node bounds")
        counts = ClassChain(self.tables, self.state, self.layout)
        counts.deadline = self.deadline
        by_counts = [counts if b is chain else b for b in root.bounds]
        if not self.tables.subsets_tractable:
            counts.deadline = stop
            value = counts.lower_bound(0, self.tables.empty, [], INF)  # -inf past the stop
            counts.deadline = self.deadline
            return Found(bound=value, bounds=by_counts,
                         note=f"the chain of slot counts alone ({self.tables.crowded_instant})")
        crowded = self.options.capacity and max(self.tables.bucket_slots) > SET_CHAIN_SLOTS
        chain.deadline = stop
        value, pairs = self._follow(chain)
        chain.deadline = self.deadline
        self._windows(value, pairs, stop)
        too_slow = crowded or pairs is None  # at the nodes
        return Found(bound=value, bounds=by_counts if too_slow else root.bounds,
                     timed_out_chain=chain if pairs is None else None,
                     root_chain=(chain, value, pairs) if crowded and pairs is not None
                     else None)

    def beam_chain(self, root: Root, stop: float) -> Found | Skip:
        """Phase (``classes``), where the exact chain ran out of time: its beam's schedule
        (``BEAM_STATES`` states per class) until ``stop``, offered as an incumbent."""
        chain = root.found.timed_out_chain
        if chain is None:
            return Skip("no exact chain ran out of time")
        chain.deadline = stop
        self._follow(chain, BEAM_STATES)
        chain.deadline = self.deadline
        return Found()

    def root_ascent(self, root: Root, stop: float) -> Found | Skip:
        """Phase (``classes``, capacity, sum objectives), where the exact chain is too slow
        for the nodes: the ascent of the capacity multipliers over it at the root, from zero
        (:mod:`.chain_ascent`), until ``stop``, or ``root_patience`` steps of next to no gain, or
        its master shows no multipliers can prove the incumbent."""
        if root.found.root_chain is None:
            return Skip("no exact chain at the root too slow for the nodes")
        rows, m = self.capacity
        found = self.ascent.run(rows, m, np.zeros(rows.shape[0]), self.state, stop,
                                self.deadline, first=root.found.root_chain,
                                patience=self.params.root_patience,
                                futility=True)
        return Found() if found is None else Found(bound=found.value, root_ascent=found)

    def class_branching(self, root: Root, stop: float) -> Found | Skip:
        """Phase (after the root's ascent): branching on class boundaries
        (:mod:`.class_branching`) until ``stop``; the least bound of its open nodes."""
        if root.found.root_ascent is None:
            return Skip("no root ascent")
        rows, m = self.capacity
        branching = ClassBranching(self.problem, self.tables, self.state, self.layout,
                                   self.best, self.ascent, rows, m, self.params.node_rounds)
        return Found(bound=branching.run(root.found.root_ascent, stop))

    def classes_lp(self, root: Root, stop: float) -> Found | Skip:
        """Phase (``classes``, capacity, sum objectives): the classes order's LP with
        capacity, solved by ``stop`` (see :meth:`_priced`); skipped past
        ``CLASSES_LP_PAIRS_MOST`` pairs (the free LP then prices the passes)."""
        if self._lp_order() is not Order.CLASSES:
            return Skip(self._too_many_pairs())
        return self._priced(root, Order.CLASSES, stop)

    @functools.cached_property
    def capacity(self) -> tuple[scipy.sparse.csr_array, int]:
        """The capacity rows C4 on the pair columns, and m (:func:`.capacity_matrix`), built
        once for the phases that price them with their own multipliers (4 s at 5,000 x 32)."""
        return capacity_matrix(self.problem)

    def _lp_order(self) -> Order:
        """The order whose LP with capacity the phases solve: this run's, but the free
        order's in place of the classes order's past ``CLASSES_LP_PAIRS_MOST`` pairs (a
        relaxation of it, so its bounds hold)."""
        order = self.options.order
        if order is Order.CLASSES and len(self.tables.cost) > CLASSES_LP_PAIRS_MOST:
            return Order.FREE
        return order

    def _too_many_pairs(self) -> str:
        return (f"{len(self.tables.cost):,} pairs, more than {CLASSES_LP_PAIRS_MOST:,}: "
                "the classes LP's build cannot be stopped")

    def free_lp(self, root: Root, stop: float) -> Found | Skip:
        """Phase (capacity, sum objectives, where no LP was solved): the free order's LP
        with capacity, solved by ``stop`` (see :meth:`_priced`)."""
        if root.found.prices is not None:
            return Skip("the classes LP priced the passes")
        return self._priced(root, Order.FREE, stop)

    def _priced(self, root: Root, order: Order, stop: float) -> Found:
        """The LP with capacity of ``order``: its optimum the root's bound, its solution a
        guide to an incumbent (in the free order, the assignment on its priced costs too),
        its reduced costs bans, its priced costs the children's ranking and, as a matching
        on them, a node bound in place of the plain one (the priced matching is at least the
        LP at the root). Nothing when not solved in time."""
        prices = capacity_prices(self.problem, self.tables.cost_array, ~self.state.alive(),
                                 order, self.options.threads, stop - time.perf_counter())
        if prices is None:
            return Found()
        if self.options.order is Order.FREE:
            offer_assignment(self.problem, self.tables, self.state, self.layout, self.best,
                             prices.pair_cost)
        take_guided(self.tables, self.state, self.layout, self.best,
                    preferred_pairs(self.problem, prices.x), prices.pair_cost.tolist())
        tables = priced_tables(self.tables, prices.pair_cost)
        priced = PricedBound(RemainingMatching(self.problem, tables, self.state, self.layout),
                             prices.pair_cost, prices.offset)
        bounds = [b for b in root.bounds if not isinstance(b, RemainingMatching)]
        return Found(bound=prices.value, bans=self._bans(prices),
                     rank=prices.pair_cost.tolist(), bounds=[*bounds, priced], prices=prices)

    def chain_ascent(self, root: Root, stop: float) -> Found | Skip:
        """Phase (after the LP, where the exact chain bounds the nodes): the ascent of the
        capacity multipliers over the chain from the LP's until ``stop``; its bound, and
        its chain on the priced costs as a node bound before the priced matching."""
        if root.found.prices is None:
            return Skip("no LP prices")
        if _set_chain(root.bounds) is None:
            return Skip("no exact class chain at the nodes")
        prices = root.found.prices
        found = self.ascent.run(prices.rows, prices.capacity, prices.lam, self.state, stop,
                                self.deadline)
        if found is None:
            return Found()
        bounds = [*root.bounds[:-1], found.bound, root.bounds[-1]]
        return Found(bound=found.value, bounds=bounds)

    def lp_bans(self, root: Root, stop: float) -> Found | Skip:
        """Phase (``classes``, after the warm start): the LP's reduced-cost bans once more,
        against a better incumbent (skipped without an LP)."""
        if root.found.prices is None:
            return Skip("no LP")
        return Found(bans=self._bans(root.found.prices))

    def _bans(self, prices: CapacityPrices) -> BoolArray | None:
        """The pairs that cannot improve the incumbent beyond the gap by the LP's reduced
        costs (None before an incumbent)."""
        level = self.best.prune_level()
        if level == INF:
            return None
        lifted = prices.value + prices.reduced
        out = (lifted >= level) & self.state.alive()
        if out.any():
            self.best.note_pruned(float(lifted[out].min()))
        return out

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

    def _windows(self, value: float, pairs: list[int] | None, stop: float) -> None:
        """Offer the best schedule within the class windows of a chain's schedule ``pairs``
        (:mod:`.class_windows`), searched until ``stop`` or for ``window_share`` of the
        limit, while the chain's bound ``value`` leaves the incumbent unproven."""
        if self.windows is not None and pairs is not None and value < self.best.prune_level():
            now = time.perf_counter()
            self.windows.offer(pairs,
                               min(stop, now + self.params.window_share * self.limit_s))

    def level_proof(self, root: Root, stop: float) -> Found | Skip:
        """Phase (bottleneck objectives of ``classes``, capacity): prove that no schedule
        beats the incumbent, by a Lagrangian dual of the capacity rows over the exact class
        chain, until ``stop``; the level proven (-inf: none) and the pairs banned.

        Every pair at or above the prune level is banned (no better schedule takes one). For
        multipliers ``lam >= 0`` on the rows ``A x <= m``, if the chain's least cost of
        ``lam' A x`` less ``m * sum(lam)`` is positive, every classes schedule on the pairs
        left overfills a pass: the incumbent is optimal, and the level is every node's
        floor. The multipliers step along the passes the chain's schedule overfills; a
        schedule that overfills none beats the incumbent, and the proof starts again at its
        level. Skipped where an instant holds too many slots for the exact chain
        (:attr:`.Tables.subsets_tractable`), as the root chain is.

        At 2,000 x 16 (``makespan``) it ran out of its 60 s without a proof, and the run
        peaked at 2.5 GB with it, 0.5 GB without."""
        tb = self.tables
        if not tb.subsets_tractable:
            return Skip(tb.crowded_instant)
        rows, m = self.capacity
        out = np.zeros(len(tb.cost), dtype=bool)
        state = self.state
        while root.floor < self.best.prune_level() and time.perf_counter() < stop:
            level = self.best.prune_level()
            above = state.alive() & (tb.cost_array >= level)
            if above.any():
                self.best.note_pruned(float(tb.cost_array[above].min()))
                out |= above
                state = self.state.with_bans(out)
            verdict = self._prove(rows, m, state, stop)
            if verdict is None:
                return Found(bans=out)
            if verdict:
                return Found(bound=level, bans=out)
        return Found(bans=out)

    def _prove(self, rows: scipy.sparse.csr_array, m: int, state: Occupancy, stop: float
               ) -> bool | None:
        """The dual ascent of :meth:`level_proof` at one level (:func:`.ascend` under the
        proof's rule, unit steps) on the pairs ``state`` leaves: True when it proves that
        every schedule overfills a pass, False when it meets one that does not (offered as an
        incumbent), None when it runs out of steps or time."""
        tb = self.tables
        verdict: bool | None = None

        def evaluate(lam: FloatArray) -> Point[None] | None:
            nonlocal verdict
            pair_cost = rows.T @ lam
            chain = ClassSetChain(dataclasses.replace(
                tb, cost=pair_cost.tolist(), cost_array=pair_cost, is_max=False),
                state, self.layout)
            chain.deadline = stop
            try:
                value, pairs = chain.root()
            except OutOfTime:
                return None
            dual = value - m * lam.sum()
            if pairs is None or dual > PROOF_TOL:
                verdict = True
                return INF, np.zeros(len(lam)), None
            over = overfill(rows, m, pairs, lam)
            if (over <= 0).all():  # it meets capacity: a better schedule
                offer(tb, state, self.best, pairs)
                verdict = False
            return dual, over, None

        ascend(np.zeros(rows.shape[0]), evaluate, self.params.proof_ascent, stop,
               done=lambda _: verdict is not None)
        return verdict

    def threshold(self, root: Root, stop: float) -> Found:
        """Phase (bottleneck objectives, capacity): the capacity threshold (see
        :func:`.capacity_threshold`) from the root's floor up, bisected until ``stop``, its
        LP solution offered as a guide and made the children's ranking; -inf when not found
        in time."""
        tb, p = self.tables, self.problem
        alive = self.state.alive()
        least = np.minimum.reduceat(np.where(alive, tb.cost_array, INF), p.pairs.start[:-1])
        order = self._lp_order()
        note = "" if order is self.options.order else (
            f"the free order's LP ({self._too_many_pairs()})")
        found = capacity_threshold(p, tb.cost_array, ~alive,
                                   max(float(least.max()), root.floor),
                                   self.best.prune_level(), order, self.options.threads, stop)
        if found is None:
            return Found(note=note)
        rank = None
        if found.x is not None:
            ranked = _threshold_rank(tb.cost_array, found.value, found.x)
            if self.options.order is Order.FREE:
                offer_assignment(p, tb, self.state, self.layout, self.best, ranked)
            take_guided(tb, self.state, self.layout, self.best, preferred_pairs(p, found.x),
                        tb.cost)
            rank = ranked.tolist()
        return Found(bound=found.value, rank=rank, note=note)


def _set_chain(bounds: list[NodeBound]) -> ClassSetChain | None:
    """The exact class chain among the node ``bounds`` (None: none)."""
    return next((b for b in bounds if isinstance(b, ClassSetChain)), None)


def _threshold_rank(cost: FloatArray, threshold: float, x: FloatArray | None = None
                    ) -> FloatArray:
    """An order of the pairs below a bottleneck ``threshold``: those within it first (most
    used by an LP solution ``x`` first, if given), then the others, cheapest first. Taking
    the cheapest pair first spends the slots and queue places a bottleneck schedule needs
    elsewhere."""
    spread = max(float(np.ptp(cost[np.isfinite(cost)])), 1.0)
    within = -x if x is not None else np.zeros_like(cost)
    return np.where(cost <= threshold, within, 1.0 + (cost - cost.min()) / spread)
