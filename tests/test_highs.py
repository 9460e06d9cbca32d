"""The HiGHS solver on the canonical model: hand-derived optima, statuses, bounds, MPS round trip.

The hand instance is :func:`tests.helpers.at_a` (three receivers that reach point A without
holding when the tanker first passes it, at F = :data:`tests.helpers.AT_A_PHASE_S`; slots at
F, F + T and F + 2T only; T = :data:`tests.helpers.PERIOD_S`). Every feasible schedule uses
those three slots once each, so (holds 0, T, 2T as if the receivers sat on A):

- total_time = F + (F + T) + (F + 2T) = 3T + 3F and makespan = 2T + F in every order mode;
- mean_fuel = (1300 + 1500 + 1700) / 3 - 0.5 (0 + T + 2T) / 3 = 1500 - 0.5 T;
- min_fuel = 1700 - T (R3, the fullest, served last at 2T; R1 must take 0 or T, and if R2
  took 2T it would have 1500 - T < 1700 - T);
- weighted_time with weights (1, 2, 3) and classes R2 = 0, R1 = R3 = 1: the fixed sequence
  is R2, R1, R3 (class, then fuel) at holds 0, T, 2T: T + 3 * 2T = 7T, plus F for each
  unit of weight (6F); ``classes`` puts R2 first, and R1 (deadline 1400 s of holding) must
  then take T: R3 at 2T, 7T + 6F again; free order serves R3 first: R3 at 0, R1 at T, R2 at
  2T: T + 2 * 2T = 5T, and 5T + 6F;
- with one queue point (m = 1) no schedule exists: just before slot T the receivers served at
  T and 2T both hold (ebar = 0 at A).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from aar_opt.generate import generate
from aar_opt.instance_format import instance_from_dict, load_instance
from aar_opt.model import build_model
from aar_opt.model.export import write_milp
from aar_opt.options import Objective, Order, Sequencing, SolveOptions
from aar_opt.slots import build_problem
from aar_opt.solvers.base import Status
from aar_opt.solvers.highs import HighsSolver, new_highs, solve_lp_relaxation
from aar_opt.solvers.registry import get_solver
from aar_opt.solvers.run import solve
from tests.brute_force import fixed_order
from tests.helpers import (
    AT_A_PHASE_S,
    PERIOD_S,
    approx,
    at_a,
    brute_optima,
    fixture_path,
    instance_dict,
    problem_of,
    receiver,
    slack,
)

T = PERIOD_S
F = AT_A_PHASE_S

HAND_OPTIMA = {
    Objective.TOTAL_TIME: {o: 3 * T + 3 * F for o in Order},
    Objective.MAKESPAN: {o: 2 * T + F for o in Order},
    Objective.MEAN_FUEL: {o: 1500 - 0.5 * T for o in Order},
    Objective.MIN_FUEL: {o: 1700 - T for o in Order},
    Objective.WEIGHTED_TIME: {Order.FIXED: 7 * T + 6 * F, Order.CLASSES: 7 * T + 6 * F,
                              Order.FREE: 5 * T + 6 * F},
}


@pytest.fixture(scope="module")
def hand() -> object:
    return at_a(points_per_side=2, classes=(1, 0, 1), weights=(1.0, 2.0, 3.0))


def test_registered() -> None:
    solver = get_solver("highs")
    assert isinstance(solver, HighsSolver) and solver.is_available()
    assert solver.version().count(".") == 2


@pytest.mark.parametrize("objective", list(Objective))
@pytest.mark.parametrize("order", list(Order))
@pytest.mark.parametrize("sequencing", list(Sequencing))
def test_hand_optima(hand: object, objective: Objective, order: Order,
                     sequencing: Sequencing) -> None:
    options = SolveOptions(objective=objective, order=order, sequencing=sequencing)
    run = solve(hand, "highs", options)
    result = run.result
    assert result.status is Status.OPTIMAL, result.message
    assert result.objective == approx(HAND_OPTIMA[objective][order])
    assert run.validation is not None and run.validation.valid
    # the bound sits on the right side of the optimum (within the gap)
    worse = result.bound - result.objective if objective.maximise else \
        result.objective - result.bound
    assert worse >= -slack(result.objective)
    assert result.build_s > 0 and result.solve_s > 0 and result.nodes >= 0


def test_capacity_makes_hand_instance_infeasible() -> None:
    problem = at_a(points_per_side=1)
    for order in Order:
        run = solve(problem, "highs", SolveOptions(order=order))
        assert run.result.status is Status.INFEASIBLE
        assert run.result.slot is None and run.result.objective == math.inf
    relaxed = solve(problem, "highs", SolveOptions(capacity=False)).result
    assert relaxed.status is Status.OPTIMAL
    assert relaxed.objective == approx(3 * T + 3 * F)


def test_infeasible_fixture_carries_the_diagnosis() -> None:
    run = solve(problem_of(str(fixture_path("infeasible"))), "highs", SolveOptions())
    assert run.result.status is Status.INFEASIBLE
    assert "receiver R3: its fuel deadline" in run.result.message


def test_time_limit_without_incumbent_returns_no_schedule() -> None:
    problem = build_problem(generate("paper", 11, seed=0).instance)
    result = solve(problem, "highs", SolveOptions(time_limit_s=1e-9)).result
    assert result.status is Status.TIME_LIMIT_NO_SOLUTION
    assert result.slot is None and result.objective == math.inf


@pytest.fixture(scope="module")
def paper() -> object:
    return build_problem(generate("paper", 11, seed=0).instance)


@pytest.fixture(scope="module")
def paper_fixed() -> dict[tuple[Objective, bool], float | None]:
    """The brute force's fixed-order optima of the paper scenario (every objective, with and
    without capacity; see tests/test_paper_reference.py)."""
    brute = fixed_order(build_problem(generate("paper", 11, seed=0).instance))
    return {(objective, capacity): value for capacity in (True, False)
            for objective, value in brute.optima(Order.FIXED, capacity).items()}


def test_sequencing_forms_same_optimum_and_lp_bounds(
        paper: object, paper_fixed: dict[tuple[Objective, bool], float | None]) -> None:
    # both forms are exact: the brute force's optimum (40,005.3 s); the time-indexed LP is at
    # least as tight (here its bound is within 1 % of the optimum, the aggregated one more
    # than 5 % below: 39,645 and 37,005; both LPs solved by GLOP too in
    # tests/test_lp_bound_reference.py)
    values, bounds = {}, {}
    for form in Sequencing:
        options = SolveOptions(sequencing=form)
        result = solve(paper, "highs", options).result
        assert result.status is Status.OPTIMAL
        values[form] = result.objective
        bounds[form] = solve_lp_relaxation(build_model(paper, options)).objective
    optimum = paper_fixed[Objective.TOTAL_TIME, True]
    assert optimum is not None
    assert values[Sequencing.AGGREGATED] == approx(optimum)
    assert values[Sequencing.DISAGGREGATED] == approx(optimum)
    assert bounds[Sequencing.AGGREGATED] <= bounds[Sequencing.DISAGGREGATED] + slack(optimum)
    assert bounds[Sequencing.DISAGGREGATED] <= optimum + slack(optimum)
    assert bounds[Sequencing.DISAGGREGATED] > 0.99 * optimum
    assert bounds[Sequencing.AGGREGATED] < 0.95 * optimum


# within reach of the brute force: capacity changes the fixed order's mean fuel on wave
# 4 x 1 s3; tight 5 x 1 s1 has the tight family's binding fuel deadlines
TINY_GENERATED = ("generate:tight:5:1:1", "generate:wave:4:1:3")


@pytest.mark.parametrize("source", TINY_GENERATED)
def test_every_order_capacity_objective_against_brute_force(source: str) -> None:
    # each case in both sequencing forms: optimal, valid and at the brute force's optimum
    problem = problem_of(source)
    for order in Order:
        for capacity in (True, False):
            optima = brute_optima(source, order, capacity)
            for objective in Objective:
                optimum = optima[objective]
                assert optimum is not None, (source, order, capacity)
                for form in Sequencing:
                    options = SolveOptions(objective=objective, order=order,
                                           capacity=capacity, sequencing=form)
                    run = solve(problem, "highs", options)
                    assert run.result.status is Status.OPTIMAL, (source, options,
                                                                 run.result.message)
                    assert run.validation is not None and run.validation.valid
                    assert run.result.objective == approx(optimum), (source, options)


@pytest.mark.parametrize("file_format", ["mps", "lp"])
@pytest.mark.parametrize("objective", [Objective.TOTAL_TIME, Objective.MIN_FUEL,
                                       Objective.MEAN_FUEL])
@pytest.mark.parametrize("order", [Order.FIXED, Order.CLASSES])
def test_exported_model_read_back_gives_the_same_optimum(
    paper: object, paper_fixed: dict[tuple[Objective, bool], float | None], tmp_path: Path,
    file_format: str, objective: Objective, order: Order,
) -> None:
    # the fixed order's optimum is the brute force's; the classes order's (every receiver
    # unclassed: the free order, out of the brute force's reach) only HiGHS's own
    options = SolveOptions(objective=objective, order=order)
    expected = solve(paper, "highs", options).result
    if order is Order.FIXED:
        optimum = paper_fixed[objective, True]
        assert optimum is not None and expected.objective == approx(optimum)
    path = write_milp(build_model(paper, options), tmp_path / f"model.{file_format}",
                      file_format)
    h = new_highs()
    h.readModel(str(path))
    h.setOptionValue("mip_rel_gap", 1e-6)
    h.run()
    assert h.modelStatusToString(h.getModelStatus()) == "Optimal"
    # the file states the objective in its own sense: the optimum is the objective itself
    assert h.getInfo().objective_function_value == approx(expected.objective)
    assert np.isfinite(expected.bound)


@pytest.mark.parametrize("suffix", [".mps", ".lp"])
def test_stored_reference_model_matches_its_instance(suffix: str) -> None:
    root = Path(__file__).resolve().parent.parent
    name = "paper/paper-n11-k1-s0"
    listed = {row["files"]: row for row in json.loads((root / "models/models.json").read_text())}
    h = new_highs()
    h.readModel(str(root / "models" / f"{name}{suffix}"))
    h.setOptionValue("mip_rel_gap", 1e-6)
    h.run()
    # total_time, fixed order, capacity: the brute force's optimum
    optimum = fixed_order(build_problem(load_instance(root / "instances" / f"{name}.json"))
                          ).optimum(Objective.TOTAL_TIME, Order.FIXED, True)
    assert optimum is not None
    assert h.getInfo().objective_function_value == approx(optimum)
    assert listed[name]["optimum"] == approx(optimum)


def test_thread_count_can_change_between_solves(hand: object) -> None:
    # HiGHS keeps one scheduler per process; a new thread count must not fail the next run
    for threads in (2, 1, 2):
        result = solve(hand, "highs", SolveOptions(threads=threads)).result
        assert result.status is Status.OPTIMAL, result.message
        assert result.objective == approx(3 * T + 3 * F)


def test_receiver_without_an_allowed_pair_is_infeasible() -> None:
    # R2 has 50 kg over its reserve and the nearest point costs more: its C1 row has no
    # column, and HiGHS itself must find that (``run.solve`` answers before any solver)
    data = instance_dict([receiver("R1"), receiver("R2", fuel_kg=700.0, reserve_kg=650.0)])
    problem = build_problem(instance_from_dict(data))
    assert np.diff(problem.pairs.start).tolist() == [len(problem.pairs), 0]
    for order in (Order.FIXED, Order.FREE):
        result = HighsSolver().solve(problem, SolveOptions(order=order))
        assert result.status is Status.INFEASIBLE, result.message
        assert result.slot is None and math.isinf(result.objective)


def test_run_answers_a_problem_without_any_pair_before_the_solver(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    # both reserves 1 kg below the fuel: no rendezvous point is reachable, C1 alone proves
    # infeasibility, and ``run.solve`` says so with the diagnosis before building a model
    # (HiGHS would call the column-less model "empty")
    data = instance_dict([receiver("R1", reserve_kg=1499.0),
                          receiver("R2", reserve_kg=1499.0, position_m=[-50000.0, -30000.0])])
    problem = build_problem(instance_from_dict(data))
    assert len(problem.pairs) == 0

    def reached(self: HighsSolver, *args: object) -> None:
        raise AssertionError("the solver was called")

    monkeypatch.setattr(HighsSolver, "solve", reached)
    for order in (Order.FIXED, Order.FREE):
        run = solve(problem, "highs", SolveOptions(order=order))
        assert run.result.status is Status.INFEASIBLE, run.result.message
        assert "receiver R1: the nearest rendezvous point costs" in run.result.message
        assert "receiver R2: the nearest rendezvous point costs" in run.result.message
