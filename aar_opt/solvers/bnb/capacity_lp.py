"""LP relaxations with queue capacity, solved by HiGHS inside ``bnb`` for the ``classes`` and
``free`` orders: the prices of the capacity rows, and the capacity threshold of the
bottleneck objectives.

Relaxing C4 with multipliers ``lam >= 0`` leaves a problem whose pair costs are
``cost + A_cap.T @ lam`` and whose value minus ``m * sum(lam)`` bounds the optimum from
below, for any ``lam >= 0``, any set of fixed pairs and any order constraint kept on top.
The row duals of an LP relaxation give such multipliers; for the free order they are the
best ones (its assignment polytope is integral, Geoffrion 1974), and its LP solution is
integral on every medium instance measured. The LP's reduced costs bound what forcing a pair
costs: a schedule with pair e costs at least ``value + reduced[e]``. A node bound run on
the priced costs, less ``m * sum(lam)``, is one with capacity (:class:`PricedBound`).

References:

- A. M. Geoffrion (1974), Lagrangean relaxation for integer programming, Math. Programming
  Study 2, 82-114.
- G. L. Nemhauser, L. A. Wolsey (1988), Integer and Combinatorial Optimization, Wiley:
  reduced-cost fixing.
- J. Edmonds, D. R. Fulkerson (1970), Bottleneck extrema, J. Combin. Theory 8, 299-306: a
  bottleneck optimum as the least feasible threshold.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.sparse
from numpy.typing import NDArray

from aar_opt.model import MilpModel, build_model
from aar_opt.model.capacity import capacity_rows
from aar_opt.options import CapacityForm, Objective, Order, Sequencing, SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.bnb.matching_kernels import least_value
from aar_opt.solvers.bnb.open_order import NodeBound
from aar_opt.solvers.bnb.tables import Tables

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

GOAL_RAISE = 1e-3  # a Polyak goal at most this share above the best bound: a far incumbent
# (the greedy's, 2 % off at 1,000 x 8) makes steps that overshoot for dozens of rounds


@dataclass(frozen=True, slots=True)
class CapacityPrices:
    """An LP relaxation's verdict on the pairs (costs minimised, in the search's units).

    ``pair_cost``: ``cost + A_cap.T @ lam``; ``offset``: ``m * sum(lam)``; ``value``: the LP
    optimum; ``x``: its solution on the pairs; ``reduced``: each pair's reduced cost (>= 0);
    ``rows``: ``A_cap`` on the pair columns; ``lam``: the multipliers; ``capacity``: ``m``;
    ``lp``: the LP itself, at that optimum, to re-solve with pairs fixed.
    """

    pair_cost: FloatArray
    offset: float
    value: float
    x: FloatArray
    reduced: FloatArray
    rows: scipy.sparse.csr_array
    lam: FloatArray
    capacity: int
    lp: PairLP


@dataclass(frozen=True, slots=True)
class CapacityThreshold:
    """The least pair cost ``value`` at which the LP with capacity over the pairs costing at
    most ``value`` is feasible (a bound of the bottleneck objectives), and the LP's solution
    ``x`` there (least sum of costs; None when only a bound at the incumbent is known)."""

    value: float
    x: FloatArray | None


def _relaxation(problem: Problem, order: Order, sequencing: Sequencing) -> MilpModel:
    """The canonical model with capacity of ``order`` (its pair columns first), capacity in
    the interval form: one ``sum x <= m`` row per pass, whose duals are the multipliers."""
    return build_model(problem, SolveOptions(objective=Objective.TOTAL_TIME, order=order,
                                             sequencing=sequencing,
                                             capacity_form=CapacityForm.INTERVAL))


class PairLP:
    """The LP relaxation of ``order`` with capacity (time-indexed sequencing) for pair costs
    ``cost``, kept in HiGHS and re-solved from its last basis when the pair columns' bounds
    change (the ``banned`` pairs stay at zero in every solve; :meth:`drop` takes pairs out
    for good). It keeps none of the model but where its capacity rows start
    (``capacity_start``; they are :func:`capacity_matrix`'s): at 5,000 x 32 the model is
    about 460 MiB beside HiGHS's own copy."""

    def __init__(self, problem: Problem, cost: FloatArray, banned: BoolArray, order: Order,
                 threads: int) -> None:
        from aar_opt.solvers.highs import new_highs, pass_model

        model = _relaxation(problem, order, Sequencing.DISAGGREGATED)
        n = self.n = len(cost)
        self.capacity_start = next(a for name, a, _ in model.blocks if name == "capacity")
        self.pair_upper = np.where(banned, 0.0, model.col_upper[:n])
        self.kept = np.arange(n)  # the pairs whose columns the LP still has, in order
        self.basis: Any = None  # the last optimal solve's
        lp = dataclasses.replace(model, c=np.concatenate((cost, np.zeros(model.n_cols - n))),
                                 offset=0.0, sense=1.0, col_upper=np.concatenate(
                                     (self.pair_upper, model.col_upper[n:])))
        self.h = new_highs(threads)
        # its presolve costs more than it saves on these LPs: off, the first solve takes
        # 8.6 ms against 11.8 (tight-n200-k4, free), 1.05 s against 1.31 s (1,000 x 8)
        self.h.setOptionValue("presolve", "off")
        pass_model(self.h, lp, relax=True)

    def drop(self, out: BoolArray) -> None:
        """Take the pairs ``out`` out of the LP for good: a node of 1,000 x 8 re-solves in
        12 ms on the 27,000 pairs left by the reduced costs, 60 ms on all 145,000. Each
        should be nonbasic in the last solution (a positive reduced cost), so that HiGHS
        keeps its basis."""
        gone = out[self.kept]
        if gone.any():
            self.h.deleteCols(int(gone.sum()), np.flatnonzero(gone).astype(np.int32))
            self.kept = self.kept[~gone]
            self.basis = None  # of the columns before

    def solve(self, lower: FloatArray, upper: FloatArray, seconds: float) -> bool:
        """Solve with the pair columns within ``lower``..``upper`` (and off the banned
        pairs): True when optimal, False when infeasible. :class:`TimeoutError` when not
        solved within ``seconds``."""
        import highspy

        kept = self.kept
        self.h.changeColsBounds(len(kept), np.arange(len(kept), dtype=np.int32), lower[kept],
                                np.minimum(upper, self.pair_upper)[kept])
        # HiGHS's time limit counts the run time of every solve of the instance so far
        self.h.setOptionValue("time_limit", self.h.getRunTime() + float(max(seconds, 1e-3)))
        self.h.run()
        status = self.h.getModelStatus()
        if status == highspy.HighsModelStatus.kOptimal:
            self.basis = self.h.getBasis()
            return True
        if self.basis is not None:  # a failed solve leaves no basis: the next one starts
            self.h.setBasis(self.basis)  # from the last optimal one, not from scratch
        if status == highspy.HighsModelStatus.kInfeasible:
            return False
        raise TimeoutError

    @property
    def value(self) -> float:
        """The last solve's optimum."""
        return float(self.h.getInfo().objective_function_value)

    @property
    def x(self) -> FloatArray:
        """The last solve's values of the pair columns (zero for those dropped)."""
        x = np.zeros(self.n)
        x[self.kept] = np.asarray(self.h.getSolution().col_value,
                                  dtype=np.float64)[:len(self.kept)]
        return x


def capacity_matrix(problem: Problem) -> tuple[scipy.sparse.csr_array, int]:
    """The capacity rows C4 on the pair columns, in the interval form that
    :func:`_relaxation` uses (one ``sum x <= m`` row per pass that can bind), and m."""
    n = len(problem.pairs)
    block, _ = capacity_rows(problem, CapacityForm.INTERVAL, n)
    rows = scipy.sparse.csr_array((block.val, (block.row, block.col)), shape=(len(block), n))
    return rows, problem.instance.queue_points_per_side


def polyak_goal(incumbent: float, bound: float) -> float:
    """The target of a Polyak step of a capacity ascent: the ``incumbent``, at most
    ``GOAL_RAISE`` above the best ``bound`` (costs minimised)."""
    return min(incumbent, bound + GOAL_RAISE * max(abs(bound), 1.0))


def overfill(rows: scipy.sparse.csr_array, capacity: int, pairs: list[int],
             lam: FloatArray) -> FloatArray:
    """The subgradient of the capacity rows at the schedule ``pairs``: ``A x - m``, positive
    where it overfills a pass, and 0 where a multiplier at 0 could only fall."""
    x = np.zeros(rows.shape[1])
    x[pairs] = 1.0
    over = rows @ x - capacity
    over[(lam <= 0) & (over < 0)] = 0.0
    return np.asarray(over, dtype=np.float64)


def capacity_prices(problem: Problem, cost: FloatArray, banned: BoolArray, order: Order,
                    threads: int = 1, seconds: float = math.inf) -> CapacityPrices | None:
    """The LP relaxation of ``order`` with capacity (time-indexed sequencing) for pair costs
    ``cost`` without the ``banned`` pairs; None when not built and solved within ``seconds``
    (at once when there are none: building the LP takes most of a second at 1,000 x 8)."""
    if seconds <= 0:
        return None
    cost = np.asarray(cost, dtype=np.float64)
    started = time.perf_counter()
    lp = PairLP(problem, cost, banned, order, threads)
    left = seconds - (time.perf_counter() - started)  # the build counts against the time
    if left <= 0:
        return None
    n = len(cost)
    try:
        solved = lp.solve(np.zeros(n), np.ones(n), left)
    except TimeoutError:
        return None
    if not solved:
        return None
    solution = lp.h.getSolution()
    row_dual = np.asarray(solution.row_dual, dtype=np.float64)
    rows, m = capacity_matrix(problem)
    start = lp.capacity_start  # a <= row of a minimisation has a dual <= 0
    lam = np.maximum(0.0, -row_dual[start:start + rows.shape[0]])
    return CapacityPrices(
        pair_cost=cost + rows.T @ lam, offset=float(m * lam.sum()), value=lp.value,
        x=lp.x,
        reduced=np.maximum(0.0, np.asarray(solution.col_dual, dtype=np.float64)[:n]),
        rows=rows, lam=lam, capacity=m, lp=lp)


class ThresholdLP:
    """One LP of ``order`` with capacity, re-solved from its last basis for each threshold:
    only the pair columns' upper bounds change between thresholds."""

    def __init__(self, problem: Problem, cost: FloatArray, banned: BoolArray, order: Order,
                 threads: int) -> None:
        self.cost = cost
        self.lp = PairLP(problem, cost - cost.min(), banned, order, threads)

    def solution(self, threshold: float, seconds: float) -> FloatArray | None:
        """The LP's solution on the pairs costing at most ``threshold`` (least sum of
        costs); None when infeasible. :class:`TimeoutError` when not solved in ``seconds``."""
        within = np.where(self.cost > threshold, 0.0, 1.0)
        return self.lp.x if self.lp.solve(np.zeros(len(self.cost)), within, seconds) else None


def capacity_threshold(problem: Problem, cost: FloatArray, banned: BoolArray, lowest: float,
                       level: float, order: Order, threads: int = 1,
                       deadline: float = math.inf) -> CapacityThreshold | None:
    """The least threshold from ``lowest`` (a known bound) over the distinct pair costs whose
    LP of ``order`` with capacity (time-indexed sequencing) is feasible; None when
    ``deadline`` (perf_counter s) passes first.

    Thresholds at or above ``level`` (the incumbent's prune level) prove the same: the
    largest value below it is tried first, and when its LP is infeasible the next value (inf
    past the last) comes back with no solution, else the bisection runs below it."""
    cost = np.asarray(cost, dtype=np.float64)
    values = np.unique(cost[~banned])
    values = values[values >= lowest]
    top = int(np.searchsorted(values, level)) - 1  # the largest value below the level
    if top < 0:
        return CapacityThreshold(value=float(values[0]) if len(values) else math.inf,
                                 x=None)
    lp = ThresholdLP(problem, cost, banned, order, threads)

    def feasible(threshold: float) -> FloatArray | None:
        return lp.solution(threshold, deadline - time.perf_counter())

    try:
        at_top = feasible(float(values[top]))
        if at_top is None:
            return CapacityThreshold(value=float(values[top + 1]) if top + 1 < len(values)
                                     else math.inf, x=None)
        found = least_value(values[:top], -math.inf, feasible)
    except TimeoutError:
        return None
    value, x = found if found is not None else (float(values[top]), at_top)
    return CapacityThreshold(value=value, x=x)


class PricedBound:
    """A :class:`~aar_opt.solvers.bnb.open_order.NodeBound` on priced pair costs: ``inner``
    built on tables whose costs are ``pair_cost``, less ``offset`` (``m * sum(lam)``)."""

    def __init__(self, inner: NodeBound, pair_cost: FloatArray, offset: float) -> None:
        self.inner = inner
        self.pair_cost: list[float] = pair_cost.tolist()
        self.offset = offset

    @property
    def deadline(self) -> float:
        """The inner bound's deadline (perf_counter s)."""
        return self.inner.deadline

    @deadline.setter
    def deadline(self, deadline: float) -> None:
        self.inner.deadline = deadline

    def lower_bound(self, depth: int, cost: float, path: list[int], level: float) -> float:
        """The inner bound of ``path`` at its priced cost, less the offset."""
        priced = sum(self.pair_cost[e] for e in path)
        return self.inner.lower_bound(depth, priced, path, level + self.offset) - self.offset


def priced_tables(tables: Tables, pair_cost: FloatArray) -> Tables:
    """``tables`` with the pair costs ``pair_cost``."""
    return dataclasses.replace(tables, cost=pair_cost.tolist(), cost_array=pair_cost)
