"""The LP branch-and-bound of the free order with capacity (``bnb``'s search there)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from aar_opt.generate import generate
from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.slots import build_problem
from aar_opt.solvers.base import schedule_from_slots
from aar_opt.solvers.bnb import capacity_lp as prices_module
from aar_opt.solvers.bnb.capacity_lp import PairLP, capacity_prices
from aar_opt.solvers.bnb.lp_tree import LpTree
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.tables import build_tables
from aar_opt.solvers.bnb.tree import Incumbent
from aar_opt.validate import validate
from tests.helpers import brute_force_of, fixture_path, problem_of

SOLVE_S = 60.0  # the seconds given to each solve: far more than any takes


def test_lp_tree_branches_to_the_brute_force_optimum_where_the_lp_is_fractional() -> None:
    """The two-tanker fixture, free order with capacity, pair costs drawn at random (integers
    0-19, seed 107): the LP is fractional (15.5), so the tree branches; it ends at the least
    cost over every assignment the brute force finds meeting capacity (16; 12 without it),
    on a schedule the validator passes (free order, capacity)."""
    source = str(fixture_path("two_tankers"))
    problem, brute = problem_of(source), brute_force_of(source)
    cost = np.random.default_rng(107).integers(0, 20, len(problem.pairs)).astype(np.float64)
    prices = capacity_prices(problem, cost, np.zeros(len(cost), dtype=bool), Order.FREE)
    assert prices is not None
    assert np.any((prices.x > 1e-6) & (prices.x < 1 - 1e-6))
    options = SolveOptions(objective=Objective.TOTAL_TIME, order=Order.FREE)
    tables = dataclasses.replace(build_tables(problem, options), cost=cost.tolist(),
                                 cost_array=cost)
    best = Incumbent(gap=0.0)
    tree = LpTree(tables, Occupancy(tables, True), best, prices.lp, prices.value)
    root = tree.run(math.inf)
    assert not tree.timed_out and tree.nodes > 1
    rows = brute.rows[brute.feasible(brute.rows, Order.FREE, capacity=True)]
    optimum = cost[brute.pair_index(rows)].sum(axis=1).min()
    without_capacity = cost[brute.pair_index(brute.rows)].sum(axis=1).min()
    assert (prices.value, optimum, without_capacity) == (15.5, 16.0, 12.0)
    assert best.pairs is not None
    assert best.value == optimum
    assert prices.value <= root <= optimum
    slot = problem.pairs.slot[best.pairs]
    verdict = validate(problem.instance, schedule_from_slots(problem, slot), Order.FREE)
    assert verdict.valid, verdict.violations
    assert tree.open_bound() == best.value


def test_each_lp_solve_gets_its_own_time_limit() -> None:
    """HiGHS's time limit counts the run time of every solve of an instance: each re-solve
    of the pairs' LP must get the seconds it is given from its own start: the limit set lies
    between the run time before the solve and after it, plus those seconds (the seconds
    alone would be spent once enough solves had run), whatever the machine's speed."""
    problem = build_problem(generate("wave", 40, 2, 0).instance)
    cost = -problem.pairs.fuel_kg
    n = len(cost)
    lp = PairLP(problem, cost, np.zeros(n, dtype=bool), Order.FREE, 1)
    assert lp.solve(np.zeros(n), np.ones(n), SOLVE_S)
    first = lp.h.getRunTime()
    assert first > 0.0
    optimum, used = lp.value, np.flatnonzero(lp.x > 0.5)
    for e in used[:5].tolist():  # each ban moves the optimum: a real re-solve
        upper = np.ones(n)
        upper[e] = 0.0
        before = lp.h.getRunTime()
        assert lp.solve(np.zeros(n), upper, SOLVE_S)
        limit = lp.h.getOptionValue("time_limit")[1]
        assert before + SOLVE_S <= limit <= lp.h.getRunTime() + SOLVE_S
        assert lp.value >= optimum - 1e-9
    assert lp.h.getRunTime() > first


def test_a_solve_after_an_infeasible_one_starts_from_the_last_optimal_basis() -> None:
    """HiGHS keeps no basis after an infeasible LP: the pairs' LP puts the last optimal one
    back, so the LP solved again as it was takes no simplex iteration."""
    problem = build_problem(generate("wave", 40, 2, 0).instance)
    cost = -problem.pairs.fuel_kg
    n = len(cost)
    lp = PairLP(problem, cost, np.zeros(n, dtype=bool), Order.FREE, 1)
    assert lp.solve(np.zeros(n), np.ones(n), math.inf)
    optimum = lp.value
    both = np.zeros(n)
    both[problem.pairs.start[0]:problem.pairs.start[0] + 2] = 1.0  # two pairs of receiver 0
    assert not lp.solve(both, np.ones(n), math.inf)
    assert lp.solve(np.zeros(n), np.ones(n), math.inf)
    assert lp.value == optimum
    assert lp.h.getInfo().simplex_iteration_count == 0


def test_no_time_left_gives_no_prices_and_builds_no_lp(monkeypatch: pytest.MonkeyPatch) -> None:
    """With no seconds left, the capacity prices are None at once: the LP is not built."""
    problem = build_problem(generate("wave", 10, 1, 0).instance)
    cost = np.ones(len(problem.pairs))
    banned = np.zeros(len(cost), dtype=bool)
    assert capacity_prices(problem, cost, banned, Order.FREE, seconds=5.0) is not None

    def refuse(*args: object) -> None:
        raise AssertionError("the LP was built")

    monkeypatch.setattr(prices_module, "PairLP", refuse)
    assert capacity_prices(problem, cost, banned, Order.FREE, seconds=0.0) is None


@pytest.mark.parametrize(("n", "k", "seed", "objective"), [
    (30, 2, 1, Objective.TOTAL_TIME), (30, 3, 0, Objective.MEAN_FUEL),
    (20, 2, 1, Objective.MEAN_FUEL)])
def test_the_free_lp_s_capacity_prices_give_back_its_value_as_an_assignment(
        n: int, k: int, seed: int, objective: Objective) -> None:
    """Wave instances where capacity binds (some price is positive): the least-cost
    assignment of the receivers to distinct slots on the priced pair costs, less m times the
    prices, is the free LP's value (Lagrangian duality, the assignment polytope being
    integral). Prices read from the wrong rows would price the wrong passes."""
    from scipy.optimize import linear_sum_assignment

    problem = build_problem(generate("wave", n, k, seed).instance)
    tables = build_tables(problem, SolveOptions(objective=objective, order=Order.FREE))
    banned = np.zeros(len(problem.pairs), dtype=bool)
    prices = capacity_prices(problem, tables.cost_array, banned, Order.FREE)
    assert prices is not None and np.count_nonzero(prices.lam > 1e-6) >= 3
    pairs = problem.pairs
    big = 1e12
    matrix = np.full((problem.n_receivers, int(pairs.slot.max()) + 1), big)
    np.minimum.at(matrix, (pairs.receiver, pairs.slot), prices.pair_cost)
    rows, cols = linear_sum_assignment(matrix)
    assert matrix[rows, cols].max() < big
    assert matrix[rows, cols].sum() - prices.offset == pytest.approx(prices.value, rel=1e-9)
