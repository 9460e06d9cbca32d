"""Exact dynamic program for the fixed order without queue capacity, every objective.

With the order fixed and no capacity (C4 off) the only coupling between receivers is C3
(slot times non-decreasing along the sequence) and C2 (a slot serves one receiver): the
forward walk of :mod:`aar_opt.solvers.instant_dp` along the sequence is exact, and an empty
layer proves the instance infeasible for the fixed order.

For the time objectives with a single tanker this coincides with the earliest-slot rule
(each receiver takes its earliest allowed slot after its predecessor's), which minimises
every slot time at once; the DP does not rely on that.
"""

from __future__ import annotations

import logging
import time

import numpy as np
from numpy.typing import NDArray

from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.pair_index import PairTable
from aar_opt.pair_objective import BOTTLENECK, pair_costs, schedule_objective
from aar_opt.slots import Problem
from aar_opt.solvers.base import BuiltInSolver, Features, SolveResult, Status, no_schedule
from aar_opt.solvers.instant_dp import trace_back, walk

logger = logging.getLogger(__name__)

IntArray = NDArray[np.int64]


def solve_fixed(problem: Problem, objective: Objective) -> tuple[IntArray | None, int, str]:
    """Optimal slot per receiver for the fixed order without capacity.

    Returns (slots or ``None`` when infeasible, number of states, reason when infeasible).
    """
    table = PairTable.of(problem, pair_costs(problem, objective), objective in BOTTLENECK)
    sequence = problem.sequence.tolist()
    layers = walk(table, sequence)
    states = sum(len(layer.value) for layer in layers) - 1
    if not layers[-1].value:
        position = len(layers) - 2
        ids, i = problem.instance.receivers.ids, sequence[position]
        if table.start[i] == table.start[i + 1]:
            return None, states, f"receiver {ids[i]} has no allowed slot"
        return None, states, (
            f"receiver {ids[i]}: no allowed slot at or after any slot its predecessor "
            f"{ids[sequence[position - 1]]} can take in the sequence")
    chosen = np.empty(problem.n_receivers, dtype=np.int64)
    if sequence:
        chosen[sequence] = problem.pairs.slot[trace_back(layers)[::-1]]
    return chosen, states, ""


class DynamicProgram(BuiltInSolver):
    """Exact DP over (receiver, slot, tankers used at the instant) for fixed order, no capacity."""

    name = "dp"
    features = Features(exact=True, orders=frozenset({Order.FIXED}),
                        capacity=frozenset({False}))

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        """Solve exactly; ``infeasible`` with the receiver that cannot follow when none exists."""
        started = time.perf_counter()
        slot, states, reason = solve_fixed(problem, options.objective)
        elapsed = time.perf_counter() - started
        version = self.version()
        if slot is None:
            return no_schedule(self.name, version, Status.INFEASIBLE, options, reason,
                               bound=options.objective.worst, solve_s=elapsed, nodes=states)
        value = schedule_objective(problem, slot, options.objective)
        logger.debug("dp: %d states, objective %g in %.3f s", states, value, elapsed)
        return SolveResult(solver=self.name, solver_version=version, status=Status.OPTIMAL,
                           options=options, objective=value, bound=value, solve_s=elapsed,
                           nodes=states, slot=slot)
