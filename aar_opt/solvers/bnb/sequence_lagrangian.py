"""Queue capacity priced into the exact sequence DP of the fixed order (sum objectives).

For multipliers ``lam >= 0`` on the capacity rows ``A x <= m`` (C4), the least cost of
``cost + A.T @ lam`` over the fixed-order schedules without capacity, less ``m * sum(lam)``,
bounds the optimum with capacity from below. That inner problem is the forward walk of
:mod:`aar_opt.solvers.instant_dp`, exact and fast (a quarter of a second at 1,000 receivers x
8 tankers), so unlike the bucket relaxation of :mod:`.bucket_lagrangian` it keeps C2 and the
tankers of an instant exactly and only capacity is priced.

:func:`price_sequence` raises the bound by projected subgradient ascent
(:mod:`.subgradient`, Polyak steps towards the incumbent). Each walk's schedule that meets
capacity is offered as an incumbent.
When the walk's schedule meets capacity and fills every priced pass (complementary
slackness), its cost equals the bound: it is optimal, and the ascent stops.

References:

- G. Y. Handler, I. Zang (1980), A dual algorithm for the constrained shortest path problem,
  Networks 10(4), 293-309: side constraints of a shortest path (here the exact DP) priced by
  Lagrange multipliers.
- J. E. Beasley, N. Christofides (1989), An algorithm for the resource constrained shortest
  path problem, Networks 19(4), 379-394.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from aar_opt.pair_index import PairTable
from aar_opt.slots import Problem
from aar_opt.solvers.bnb.capacity_lp import capacity_matrix, overfill, polyak_goal
from aar_opt.solvers.bnb.heuristics import offer
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.plan import PARAMS
from aar_opt.solvers.bnb.subgradient import AscentRule, Point, ascend
from aar_opt.solvers.bnb.tables import FloatArray, Tables
from aar_opt.solvers.bnb.tree import Incumbent
from aar_opt.solvers.instant_dp import trace_back, walk


@dataclass(frozen=True, slots=True)
class PricedSequence:
    """The best multipliers found: the root's bound ``value``, the priced ``pair_cost``
    (``cost + A.T @ lam``, inf on banned pairs) and ``offset`` (``m * sum(lam)``)."""

    value: float
    pair_cost: FloatArray
    offset: float


def price_sequence(problem: Problem, tables: Tables, state: Occupancy, best: Incumbent,
                   order: list[int], tanker_bit: list[int], stop: float,
                   rule: AscentRule = PARAMS.sequence_ascent) -> PricedSequence | None:
    """Subgradient ascent (:func:`.ascend` under ``rule``) of the capacity multipliers over
    the fixed order's sequence DP until ``stop`` (perf_counter s), offering every schedule
    that meets capacity to ``best``; None when not even the first walk finishes by then."""
    tb = tables
    rows, m = capacity_matrix(problem)
    cost = state.open_costs()

    def evaluate(lam: FloatArray) -> Point[PricedSequence] | None:
        pair_cost = cost + rows.T @ lam
        offset = float(m * lam.sum())
        table = PairTable(start=tb.start, cost=pair_cost.tolist(), instant=tb.bucket,
                          bit=tanker_bit, bottleneck=False)
        layers = walk(table, order, deadline=stop)
        if len(layers) < len(order) + 1 or not layers[-1].value:
            return None  # out of time, or no schedule keeps the order
        value = min(layers[-1].value) - offset
        pairs = trace_back(layers)[::-1]  # walked first receiver first
        over = overfill(rows, m, pairs, lam)
        if not (over > 0).any():
            offer(tb, state, best, pairs)
        return value, over, PricedSequence(value, pair_cost, offset)

    found = ascend(np.zeros(rows.shape[0]), evaluate, rule, stop,
                   goal=lambda bound, _: polyak_goal(best.value, bound),
                   done=lambda top: top.value >= best.prune_level())
    return None if found is None else found.kept
