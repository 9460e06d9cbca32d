"""Queue capacity priced into the exact sequence DP of the fixed order (sum objectives).

For multipliers ``lam >= 0`` on the capacity rows ``A x <= m`` (C4), the least cost of
``cost + A.T @ lam`` over the fixed-order schedules without capacity, less ``m * sum(lam)``,
bounds the optimum with capacity from below. That inner problem is the forward walk of
:mod:`aar_opt.solvers.instant_dp`, exact and fast (a quarter of a second at 1,000 receivers x
8 tankers), so unlike the bucket relaxation of :mod:`.bucket_lagrangian` it keeps C2 and the
tankers of an instant exactly and only capacity is priced.

:func:`price_sequence` raises the bound by projected subgradient ascent (Polyak steps
towards the incumbent). Each walk's schedule that meets capacity is offered as an incumbent.
When the walk's schedule meets capacity and fills every priced pass (complementary
slackness), its cost equals the bound: it is optimal, and the ascent stops.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from aar_opt.pair_index import PairTable
from aar_opt.slots import Problem
from aar_opt.solvers.bnb.capacity_lp import capacity_matrix, overfill, polyak_goal
from aar_opt.solvers.bnb.heuristics import offer
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.tables import FloatArray, Tables
from aar_opt.solvers.bnb.tree import Incumbent
from aar_opt.solvers.instant_dp import trace_back, walk

ROUNDS = 100  # most subgradient steps: at 1,000 x 8 mean_fuel the bound meets the
# incumbent within 12 to 18
STALL = 5  # steps without a better bound before the step length is halved
THETA_MIN = 1e-3  # step factor at which the ascent has stopped moving the bound


@dataclass(frozen=True, slots=True)
class PricedSequence:
    """The best multipliers found: the root's bound ``value``, the priced ``pair_cost``
    (``cost + A.T @ lam``, inf on banned pairs) and ``offset`` (``m * sum(lam)``)."""

    value: float
    pair_cost: FloatArray
    offset: float


def price_sequence(problem: Problem, tables: Tables, state: Occupancy, best: Incumbent,
                   order: list[int], tanker_bit: list[int], stop: float
                   ) -> PricedSequence | None:
    """Subgradient ascent of the capacity multipliers over the fixed order's sequence DP
    until ``stop`` (perf_counter s), offering every schedule that meets capacity to ``best``;
    None when not even the first walk finishes by then."""
    tb = tables
    rows, m = capacity_matrix(problem)
    cost = state.open_costs()
    lam = np.zeros(rows.shape[0])
    result: PricedSequence | None = None
    theta, stall = 1.0, 0
    for _ in range(ROUNDS):
        pair_cost = cost + rows.T @ lam
        offset = float(m * lam.sum())
        table = PairTable(start=tb.start, cost=pair_cost.tolist(), instant=tb.bucket,
                          bit=tanker_bit, bottleneck=False)
        layers = walk(table, order, deadline=stop)
        if len(layers) < len(order) + 1 or not layers[-1].value:
            break  # out of time, or no schedule keeps the order
        value = min(layers[-1].value) - offset
        pairs = trace_back(layers)[::-1]  # walked first receiver first
        if result is None or value > result.value:
            result, stall = PricedSequence(value, pair_cost, offset), 0
        else:
            stall += 1
            if stall == STALL:
                theta, stall = theta / 2, 0
        over = overfill(rows, m, pairs, lam)
        if not (over > 0).any():
            offer(tb, state, best, pairs)
        norm = float(over @ over)
        if (norm == 0.0 or result.value >= best.prune_level() or theta < THETA_MIN
                or time.perf_counter() > stop):
            break
        goal = polyak_goal(best.value, result.value)
        lam = np.maximum(0.0, lam + theta * max(goal - value, 0.0) / norm * over)
    return result
