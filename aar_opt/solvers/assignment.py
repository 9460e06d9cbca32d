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
  (:func:`scipy.sparse.csgraph.maximum_bipartite_matching`).

No full matching over all allowed pairs proves the instance infeasible.
"""

from __future__ import annotations

import logging
import time

import numpy as np
from numpy.typing import NDArray
from scipy.sparse import csr_array
from scipy.sparse.csgraph import maximum_bipartite_matching

from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.pair_objective import pair_costs
from aar_opt.slots import Problem
from aar_opt.solvers.base import BuiltInSolver, Features, SolveResult, Status, no_schedule
from aar_opt.solvers.dp import BOTTLENECK, schedule_objective
from aar_opt.solvers.matching import min_cost_full_matching

logger = logging.getLogger(__name__)

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


def _full_matching(problem: Problem, keep: NDArray[np.bool_]) -> IntArray | None:
    """Slot per receiver of a matching covering every receiver using pairs ``keep``; or None."""
    pairs = problem.pairs  # sorted by receiver: the kept pairs are the CSR rows as they are
    indptr = np.zeros(problem.n_receivers + 1, dtype=np.int64)
    np.cumsum(np.bincount(pairs.receiver[keep], minlength=problem.n_receivers),
              out=indptr[1:])
    graph = csr_array((np.ones(int(indptr[-1]), dtype=np.int8), pairs.slot[keep], indptr),
                      shape=(problem.n_receivers, len(problem.slots)))
    match = maximum_bipartite_matching(graph, perm_type="column")
    return match.astype(np.int64) if np.all(match >= 0) else None


def bottleneck_assignment(problem: Problem, cost: FloatArray) -> tuple[IntArray | None, int]:
    """Full matching minimising the largest pair cost; (slots or None, matchings tried).

    The search starts at the largest of the receivers' least costs (no threshold below it
    serves every receiver), which often is the answer already.
    """
    values = np.unique(cost)
    best = _full_matching(problem, np.ones(len(cost), dtype=bool))
    tried = 1
    if best is None:
        return None, tried
    least = np.minimum.reduceat(cost, problem.pairs.start[:-1]).max()
    lo, hi = int(np.searchsorted(values, least)), len(values) - 1  # the answer lies in [lo, hi]
    found = _full_matching(problem, cost <= values[lo])
    tried += 1
    if found is not None:
        return found, tried
    lo += 1
    while lo < hi:
        mid = (lo + hi) // 2
        found = _full_matching(problem, cost <= values[mid])
        tried += 1
        if found is None:
            lo = mid + 1
        else:
            best, hi = found, mid
    return best, tried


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
