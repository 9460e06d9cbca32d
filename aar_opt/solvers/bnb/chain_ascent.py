"""Subgradient ascent of the capacity multipliers over the exact class chain: the Lagrangian
bound of the ``classes`` order with capacity and a sum objective, at the root or at a node
of the branching on class boundaries (:mod:`.class_branching`).

For multipliers ``lam >= 0`` on the capacity rows ``A x <= m``, the chain's least cost on the
pair costs ``c + A' lam``, less ``m * sum(lam)``, bounds every classes schedule on the chain's
pairs. The multipliers step along the passes the chain's schedule overfills (a Polyak step
towards the incumbent, :mod:`.subgradient`), the step halved after a few steps without a
better bound. It stops early, with ``futility``, once the restricted master
(:mod:`.restricted_master`) shows that no multipliers can prove the incumbent.

References:

- A. M. Geoffrion (1974), Lagrangean relaxation for integer programming, Math. Programming
  Study 2, 82-114: the dual's best bound is the LP over the convex hull of the chain's
  schedules with the priced rows, at least the plain LP's.
- M. L. Fisher (1981), Management Sci. 27(1), 1-18.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.sparse

from aar_opt.slots import Problem
from aar_opt.solvers.bnb.capacity_lp import PricedBound, overfill, polyak_goal, priced_tables
from aar_opt.solvers.bnb.exact_chain import ClassSetChain
from aar_opt.solvers.bnb.heuristics import take_guided
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.open_order import ClassLayout
from aar_opt.solvers.bnb.plan import PARAMS
from aar_opt.solvers.bnb.restricted_master import master_schedules, restricted_master
from aar_opt.solvers.bnb.subgradient import AscentRule, Best, Point, ascend
from aar_opt.solvers.bnb.tables import INF, BoolArray, FloatArray, Tables
from aar_opt.solvers.bnb.tree import Incumbent

Follow = Callable[[ClassSetChain], tuple[float, list[int] | None]]  # a chain's root, offered
Windows = Callable[[float, list[int] | None, float], None]  # a schedule's class windows


@dataclass
class Ascent:
    """An ascent's best bound ``value``, its chain (``chain``, as a node bound ``bound``) and
    multipliers ``lam``, and the schedule of every chain it solved (``schedules``)."""

    value: float
    bound: PricedBound
    chain: ClassSetChain
    lam: FloatArray
    schedules: list[list[int]]


def preferred_pairs(problem: Problem, x: FloatArray) -> list[int]:
    """Each receiver's pair of largest value in ``x``."""
    receiver = problem.pairs.receiver
    by_value = np.lexsort((-x, receiver))
    first = np.searchsorted(receiver[by_value], np.arange(problem.n_receivers))
    return by_value[first].tolist()


class ChainAscent:
    """The ascent over the class chain of ``layout`` (:func:`.ascend` under ``rule``);
    ``follow`` solves a chain's root and offers its schedule as an incumbent, ``windows``
    offers the best schedule in its class windows; the futility test's master LPs take at
    most ``master_share`` of an ascent's time."""

    def __init__(self, problem: Problem, tables: Tables, layout: ClassLayout,
                 best: Incumbent, follow: Follow, windows: Windows,
                 rule: AscentRule = PARAMS.chain_ascent,
                 master_share: float = PARAMS.master_share) -> None:
        self.problem, self.tables, self.layout, self.best = problem, tables, layout, best
        self.follow, self.windows = follow, windows
        self.rule, self.master_share = rule, master_share

    def run(self, rows: scipy.sparse.csr_array, m: int, lam: FloatArray, state: Occupancy,
            stop: float, deadline: float, rounds: int | None = None,
            first: tuple[ClassSetChain, float, list[int]] | None = None,
            earlier: tuple[ClassSetChain, BoolArray] | None = None,
            patience: int | None = None, futility: bool = False) -> Ascent | None:
        """Ascend from ``lam`` on the rows ``rows`` (at most ``m``) over the chain on the pairs
        ``state`` leaves, for at most ``rounds`` steps (the rule's by default), until ``stop``
        (perf_counter s), and, with ``patience``, until that many steps have raised the bound
        by no more than the rule's ``patience_rtol`` of it, and, with ``futility``, until the
        schedules so far and the incumbent mix, within capacity, below the prune level (no
        multipliers can then prove the incumbent; the test's LPs take at most
        ``master_share`` of the ascent's time); None when not even the first chain is done in
        time, an infinite bound when the pairs ``state`` leaves hold no schedule.

        Each chain's schedule is offered as an incumbent, mended, and so is the schedule
        guided by the pairs the chains so far took most often (their mean, an estimate of the
        primal optimum). Each chain takes the class moves of the one before for the classes
        (the DP over buckets: the receivers at each bucket) whose pair costs the step left
        alone; its node bound is kept till ``deadline``. ``first``: the chain at ``lam``, its
        value and schedule, when known; ``earlier``: a chain at ``lam`` on other bans, and the
        pairs those bans differ in, for the first chain to take moves from."""
        tb = self.tables
        schedules: list[list[int]] = []
        uses = np.zeros(len(tb.cost))  # how many chains took each pair
        before = lam
        started, master_s = time.perf_counter(), 0.0

        def evaluate(lam: FloatArray) -> Point[Ascent] | None:
            nonlocal first, earlier, before
            pair_cost = tb.cost_array + rows.T @ lam
            offset = float(m * lam.sum())
            if first is not None:
                (chain, value, pairs), first = first, None
            else:
                chain = ClassSetChain(priced_tables(tb, pair_cost), state, self.layout)
                if earlier is not None:
                    chain.reuse_moves(earlier[0], earlier[1] | (rows.T @ (lam - before) != 0))
                chain.deadline = stop
                value, solved = self.follow(chain)
                chain.deadline = deadline
                if solved is None:
                    if value == INF:  # no schedule on these pairs at all: an infinite bound
                        return INF, np.zeros(rows.shape[0]), Ascent(
                            INF, PricedBound(chain, pair_cost, offset), chain, lam, schedules)
                    return None
                pairs = solved
            schedules.append(pairs)
            uses[pairs] += 1.0
            if len(schedules) > 1:
                take_guided(tb, state, self.layout, self.best,
                            preferred_pairs(self.problem, uses), pair_cost.tolist())
            value -= offset
            self.windows(value, pairs, stop)
            earlier, before = (chain, np.zeros(len(tb.cost), dtype=bool)), lam
            return value, overfill(rows, m, pairs, lam), Ascent(
                value, PricedBound(chain, pair_cost, offset), chain, lam, schedules)

        def done(top: Best[Ascent]) -> bool:
            nonlocal master_s
            if top.value >= self.best.prune_level():
                return True
            if futility and master_s <= self.master_share * (time.perf_counter() - started):
                tested = time.perf_counter()
                futile = self._futile(rows, m, state, schedules)
                master_s += time.perf_counter() - tested
                if futile:
                    return True
            return not math.isfinite(self.best.value)

        rule = dataclasses.replace(self.rule, rounds=rounds or self.rule.rounds,
                                   patience=patience)
        found = ascend(lam, evaluate, rule, stop,
                       goal=lambda bound, _: polyak_goal(self.best.value, bound), done=done)
        return None if found is None else found.kept

    def _futile(self, rows: scipy.sparse.csr_array, m: int, state: Occupancy,
                schedules: list[list[int]]) -> bool:
        """Whether a mix of ``schedules`` and the incumbent (when ``state`` allows its pairs)
        meets capacity and costs less than the prune level."""
        mixed = master_schedules(schedules, self.best.pairs, state.banned)
        if not mixed:
            return False
        mix = restricted_master(self.tables, rows, m, mixed)
        return mix.within and mix.cost < self.best.prune_level()
