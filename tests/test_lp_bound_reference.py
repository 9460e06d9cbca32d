"""The LP relaxation bounds of :func:`aar_opt.solvers.highs.solve_lp_relaxation` against
another LP solver and values worked by hand.

The same model's arrays (``row_lower <= A x <= row_upper``, the column bounds, ``c`` and the
offset; integrality dropped) are handed, here, to OR-Tools' GLOP (a simplex of its own, not
HiGHS): on the paper scenario in both sequencing forms and on instances where capacity binds
in both capacity forms, HiGHS's bound is GLOP's, and the two capacity forms have one LP
optimum by GLOP too. On the hand instance of ``tests/test_highs.py`` every schedule uses its
three slots once each, and so does every LP solution (C1 makes three receivers' columns sum
to 3, C2 caps each of the three slots at 1): the LP optimum of ``total_time`` is then the
sum of the slot times, 3F + 3T, and that of ``mean_fuel`` 1500 - 0.5 T, in every order.
``bnb``'s own LP of the free order with capacity is GLOP's of the canonical model too.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from ortools.linear_solver import pywraplp

from aar_opt.generate import generate
from aar_opt.model import MilpModel, build_model
from aar_opt.options import CapacityForm, Objective, Order, Sequencing, SolveOptions
from aar_opt.slots import Problem, build_problem
from aar_opt.solvers.bnb.capacity_lp import capacity_prices
from aar_opt.solvers.highs import solve_lp_relaxation
from tests.helpers import AT_A_PHASE_S, PERIOD_S, REPO, approx, at_a, fixture_path, problem_of

LP_RTOL = 1e-7  # two simplex codes agree on an LP optimum up to their tolerances
# capacity changes the optimum here in every order (tests/test_capacity_form.py)
BINDING = [str(REPO / f"instances/{name}.json") for name in (
    "wave/small/wave-n7-k1-s0", "wave/small/wave-n6-k1-s0", "wave/small/wave-n12-k1-s1")]
T, F = PERIOD_S, AT_A_PHASE_S


def glop_bound(model: MilpModel) -> float:
    """The LP optimum of ``model`` with integrality dropped, by GLOP, in the objective's own
    units and sense (``sense * (c @ x + offset)``)."""
    solver = pywraplp.Solver.CreateSolver("GLOP")
    assert solver is not None
    big = solver.infinity()

    def finite(value: float) -> float:
        return value if math.isfinite(value) else math.copysign(big, value)

    x = [solver.NumVar(finite(lo), finite(hi), f"x{j}")
         for j, (lo, hi) in enumerate(zip(model.col_lower.tolist(), model.col_upper.tolist(),
                                          strict=True))]
    a = model.A.tocsr()
    for i in range(model.n_rows):
        row = solver.RowConstraint(finite(model.row_lower[i]), finite(model.row_upper[i]), "")
        for k in range(a.indptr[i], a.indptr[i + 1]):
            row.SetCoefficient(x[a.indices[k]], float(a.data[k]))
    objective = solver.Objective()
    for j, cost in enumerate(model.c.tolist()):
        objective.SetCoefficient(x[j], cost)
    objective.SetOffset(float(model.offset))
    objective.SetMinimization()
    assert solver.Solve() == pywraplp.Solver.OPTIMAL
    return model.sense * objective.Value()


@pytest.fixture(scope="module")
def paper() -> Problem:
    return build_problem(generate("paper", 11, seed=0).instance)


@pytest.mark.parametrize("sequencing", list(Sequencing), ids=str)
def test_paper_lp_bounds_are_glops(paper: Problem, sequencing: Sequencing) -> None:
    """The paper scenario, total_time, fixed order, capacity: GLOP's LP optimum of each
    sequencing form, 39,645.25 s time-indexed and 37,004.90 s aggregated (the optimum is
    40,005.30 s)."""
    model = build_model(paper, SolveOptions(sequencing=sequencing))
    bound = glop_bound(model)
    expected = {Sequencing.DISAGGREGATED: 39_645.25, Sequencing.AGGREGATED: 37_004.90}
    assert bound == pytest.approx(expected[sequencing], abs=0.005)
    assert solve_lp_relaxation(model).objective == pytest.approx(bound, rel=LP_RTOL)


@pytest.mark.parametrize("order", list(Order), ids=str)
@pytest.mark.parametrize("objective", [Objective.TOTAL_TIME, Objective.MEAN_FUEL], ids=str)
@pytest.mark.parametrize("source", BINDING)
def test_capacity_forms_lp_bounds_are_glops(source: str, objective: Objective,
                                            order: Order) -> None:
    """Both capacity forms: HiGHS's LP optimum is GLOP's, and GLOP's is the same in both."""
    bounds = []
    for form in CapacityForm:
        model = build_model(problem_of(source), SolveOptions(objective=objective, order=order,
                                                             capacity_form=form))
        bound = glop_bound(model)
        assert solve_lp_relaxation(model).objective == pytest.approx(bound, rel=LP_RTOL), form
        bounds.append(bound)
    assert bounds[1] == pytest.approx(bounds[0], rel=LP_RTOL)


HAND_LP = {Objective.TOTAL_TIME: 3 * T + 3 * F, Objective.MEAN_FUEL: 1500 - 0.5 * T}


@pytest.mark.parametrize("sequencing", list(Sequencing), ids=str)
@pytest.mark.parametrize("order", list(Order), ids=str)
@pytest.mark.parametrize("objective", list(HAND_LP), ids=str)
def test_hand_instance_lp_bound_by_hand(objective: Objective, order: Order,
                                        sequencing: Sequencing) -> None:
    """The hand instance (two queue points a side, classes R2 = 0, R1 = R3 = 1): the LP
    optimum worked by hand, by HiGHS and by GLOP."""
    problem = at_a(points_per_side=2, classes=(1, 0, 1), weights=(1.0, 2.0, 3.0))
    model = build_model(problem, SolveOptions(objective=objective, order=order,
                                              sequencing=sequencing))
    assert solve_lp_relaxation(model).objective == approx(HAND_LP[objective])
    assert glop_bound(model) == approx(HAND_LP[objective])


def test_the_pair_lp_of_bnb_is_glops_on_the_canonical_model() -> None:
    """bnb's own LP of the free order with capacity (:class:`~aar_opt.solvers.bnb.capacity_lp.
    PairLP`, behind its capacity prices and LP tree) on the two-tanker fixture with the pair
    costs of ``tests/test_lp_tree.py`` (integers 0-19, seed 107): GLOP's optimum of the
    canonical free-order model with those costs, 15.5 (12 without the capacity rows)."""
    problem = problem_of(str(fixture_path("two_tankers")))
    cost = np.random.default_rng(107).integers(0, 20, len(problem.pairs)).astype(np.float64)
    bounds = []
    for capacity in (True, False):
        model = build_model(problem, SolveOptions(order=Order.FREE, capacity=capacity))
        assert model.n_cols == model.n_pairs == len(cost)  # the free order: pair columns only
        bounds.append(glop_bound(dataclasses.replace(model, c=cost)))
    assert bounds == pytest.approx([15.5, 12.0], abs=1e-9)
    prices = capacity_prices(problem, cost, np.zeros(len(cost), dtype=bool), Order.FREE)
    assert prices is not None and prices.value == pytest.approx(bounds[0], abs=1e-9)
