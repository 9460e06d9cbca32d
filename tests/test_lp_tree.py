"""The LP branch-and-bound of the free order with capacity (``bnb``'s search there)."""

from __future__ import annotations

import dataclasses
import math

import highspy
import numpy as np

from aar_opt.generate import generate
from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.slots import build_problem
from aar_opt.solvers.base import schedule_from_slots
from aar_opt.solvers.bnb.lp_tree import LpTree
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.prices import capacity_prices
from aar_opt.solvers.bnb.tables import build_tables
from aar_opt.solvers.bnb.tree import Incumbent
from aar_opt.solvers.highs import new_highs, pass_model
from aar_opt.validate import validate


def test_lp_tree_branches_to_the_milp_optimum_where_the_lp_is_fractional() -> None:
    """wave n10 k1 s0, free order with capacity, pair costs drawn at random (seed 3): the
    LP is fractional, so the tree branches; it ends at the optimum HiGHS's MILP finds for
    the same costs, on a schedule the validator passes (free order, capacity)."""
    problem = build_problem(generate("wave", 10, 1, 0).instance)
    cost = np.random.default_rng(3).integers(0, 20, len(problem.pairs)).astype(np.float64)
    prices = capacity_prices(problem, cost, np.zeros(len(cost), dtype=bool), Order.FREE)
    assert prices is not None
    assert np.any((prices.x > 1e-6) & (prices.x < 1 - 1e-6))
    options = SolveOptions(objective=Objective.TOTAL_TIME, order=Order.FREE)
    tables = dataclasses.replace(build_tables(problem, options), cost=cost.tolist(),
                                 cost_array=cost)
    best = Incumbent(gap=0.0)
    tree = LpTree(tables, Occupancy(problem, tables, True), best, prices.lp, prices.value)
    root = tree.run(math.inf)
    assert not tree.timed_out and tree.nodes > 1
    model = prices.lp.model
    h = new_highs(1)
    pass_model(h, dataclasses.replace(model, c=np.concatenate(
        (cost, np.zeros(model.n_cols - len(cost)))), offset=0.0, sense=1.0))
    h.run()
    assert h.getModelStatus() == highspy.HighsModelStatus.kOptimal
    optimum = h.getInfo().objective_function_value
    assert best.pairs is not None
    assert best.value == optimum
    assert prices.value <= root <= optimum + 1e-9
    assert optimum > prices.value + 1e-6  # the LP bound alone does not prove it
    slot = problem.pairs.slot[best.pairs]
    verdict = validate(problem.instance, schedule_from_slots(problem, slot), Order.FREE)
    assert verdict.valid, verdict.violations
    assert tree.open_bound() == best.value
