"""Exact linear-assignment solver for the free order without queue capacity.

Without an order (C3) and without capacity (C4) the model keeps only C1 (each receiver one
slot), C2 (each slot at most one receiver) and the allowed pairs: a bipartite matching of
receivers to slots that covers every receiver.

- Sum objectives (``total_time``, ``weighted_time``, ``mean_fuel``): a minimum-weight full
  matching of the receivers × slots matrix of allowed pairs
  (:func:`aar_opt.solvers.matching.min_cost_full_matching`).
- Bottleneck objectives (``min_fuel``: maximise the least fuel; ``makespan``: minimise the
  latest slot time): a binary search over the sorted distinct pair values for the best
  threshold at which the pairs within it still admit a matching covering every receiver
  (:func:`aar_opt.solvers.matching.covering_matching`).

No full matching over all allowed pairs proves the instance infeasible.
"""

from __future__ import annotations

import logging
import time

import numpy as np
from numpy.typing import NDArray

from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.pair_objective import BOTTLENECK, pair_costs, schedule_objective
from aar_opt.slots import Problem
from aar_opt.solvers.base import BuiltInSolver, Features, SolveResult, Status, no_schedule
from aar_opt.solvers.matching import covering_matching, least_passing, min_cost_full_matching

logger = logging.getLogger(__name__)

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


def bottleneck_assignment(problem: Problem, cost: FloatArray) -> tuple[IntArray | None, int]:
    """Full matching minimising the largest pair cost; (slots or None, matchings tried).

    The search starts at the largest of the receivers' least costs (no threshold below it
    serves every receiver), which often is the answer already.
    """
    pairs = problem.pairs
    if len(cost) == 0 or np.any(np.diff(pairs.start) == 0):
        return None, 0  # a receiver without pairs: no matching covers it
    values = np.unique(cost)
    shape = (problem.n_receivers, len(problem.slots))
    tried = 0

    def probe(index: int) -> IntArray | None:
        nonlocal tried
        tried += 1
        keep = cost <= values[index]
        return covering_matching(pairs.receiver[keep], pairs.slot[keep], shape)

    least = np.minimum.reduceat(cost, pairs.start[:-1]).max()
    found = least_passing(int(np.searchsorted(values, least)), len(values) - 1, probe)
    return (None if found is None else found[1]), tried


def sum_assignment(problem: Problem, cost: FloatArray) -> IntArray | None:
    """Minimum-cost full matching of receivers to slots; None when none covers every receiver."""
    pairs = problem.pairs
    return min_cost_full_matching(pairs.receiver, pairs.slot, cost,
                                  (problem.n_receivers, len(problem.slots)))


class LinearAssignment(BuiltInSolver):
    """Exact matching solver for the free order without capacity (all objectives)."""

    name = "lap"
    features = Features(exact=True, orders=frozenset({Order.FREE}),
                        capacity=frozenset({False}))

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        """Solve exactly; ``infeasible`` when no matching covers every receiver."""
        started = time.perf_counter()
        objective = Objective(options.objective)
        cost = pair_costs(problem, objective)
        nodes = 1
        if objective in BOTTLENECK:
            slot, nodes = bottleneck_assignment(problem, cost)
        else:
            slot = sum_assignment(problem, cost)
        elapsed = time.perf_counter() - started
        if slot is None:
            return no_schedule(
                self.name, self.version(), Status.INFEASIBLE, options,
                "no assignment gives every receiver its own allowed slot",
                bound=objective.worst, solve_s=elapsed, nodes=nodes)
        value = schedule_objective(problem, slot, objective)
        logger.debug("lap: objective %g in %.3f s", value, elapsed)
        return SolveResult(solver=self.name, solver_version=self.version(),
                           status=Status.OPTIMAL, options=options, objective=value,
                           bound=value, solve_s=elapsed, nodes=nodes, slot=slot)
