"""CP-SAT specifics: integer scaling, conservative bounds, limits, infeasibility, the model."""

from __future__ import annotations

import math

import numpy as np
import pytest

from aar_opt.generate import generate
from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.slots import TIME_TOL_S, build_problem
from aar_opt.solvers import cpsat
from aar_opt.solvers.base import LEAST_LIBRARY_S, Status
from aar_opt.solvers.cpsat import (
    TICKS_PER_UNIT,
    CpSatSolver,
    build_cpsat_model,
    choose_scale,
    slot_ticks,
    unknown_bound,
)
from aar_opt.solvers.run import check_result
from tests.helpers import approx, brute_optima, fixture_path, problem_of
from tests.limits import latest_end_s

TWO_TANKERS = str(fixture_path("two_tankers"))


def test_slot_ticks_keep_strict_order_whatever_the_scale() -> None:
    # at one tick per second 0.0, 0.3, 0.6 round to 0, 0, 1: nudged to 0, 1, 2 to keep order;
    # 3.0 and 3.0 + 0.5e-6 s are simultaneous (within TIME_TOL_S) and share a tick
    times = np.array([0.6, 0.0, 0.3, 3.0, 3.0 + 0.5 * TIME_TOL_S, 5.0])
    assert slot_ticks(times, 1).tolist() == [2, 0, 1, 3, 3, 5]
    assert slot_ticks(times, 10**6).tolist() == [600000, 0, 300000, 3000000, 3000000, 5000000]


def test_scale_is_documented_default_and_coarsened_to_fit(monkeypatch: pytest.MonkeyPatch) -> None:
    problem = problem_of(TWO_TANKERS)
    assert TICKS_PER_UNIT == 10**6
    assert choose_scale(problem, Objective.TOTAL_TIME, TICKS_PER_UNIT) == 10**6
    # total time of two_tankers is at most 6 receivers x 2200 s: with room for 1e8 ticks the
    # scale drops to 10**3 (13.2e3 s x 1e3 <= 1e8 < 13.2e3 s x 1e4)
    monkeypatch.setattr(cpsat, "MAX_OBJECTIVE_TICKS", 10**8)
    assert choose_scale(problem, Objective.TOTAL_TIME, TICKS_PER_UNIT) == 10**3
    built = build_cpsat_model(problem, SolveOptions())
    assert built.ticks_per_unit == 10**3


@pytest.mark.parametrize("objective", list(Objective))
@pytest.mark.parametrize("order", [Order.FIXED, Order.FREE])
def test_default_scale_matches_brute_force(objective: Objective, order: Order) -> None:
    problem = problem_of(TWO_TANKERS)
    options = SolveOptions(objective=objective, order=order, capacity=True)
    result = CpSatSolver().solve(problem, options)
    optimum = brute_optima(TWO_TANKERS, order, True)[objective]
    assert result.status is Status.OPTIMAL
    assert result.objective == approx(optimum)
    assert result.gap <= options.gap
    assert result.build_s > 0 and result.solve_s > 0 and result.nodes >= 0
    assert result.extra["ticks_per_unit"] == 10**6


@pytest.mark.parametrize("objective", list(Objective))
@pytest.mark.parametrize("order", list(Order))
def test_coarse_scale_keeps_bound_valid(objective: Objective, order: Order) -> None:
    """At one tick per second and per kilogram rounding is large; the bound must still hold.

    The reported objective is the true one of the schedule (the validator agrees), the bound
    is on the right side of the true optimum, and ``optimal`` is claimed only within the gap.
    """
    problem = problem_of(TWO_TANKERS)
    options = SolveOptions(objective=objective, order=order, capacity=True)
    result = CpSatSolver(ticks_per_unit=1).solve(problem, options)
    assert result.extra["ticks_per_unit"] == 1
    checked = check_result(problem, result).result
    assert checked.status is result.status, checked.message
    assert result.status in (Status.OPTIMAL, Status.FEASIBLE)
    optimum = brute_optima(TWO_TANKERS, order, True)[objective]
    assert optimum is not None
    slack = 1e-9 * abs(optimum)
    if objective.maximise:
        assert result.bound >= optimum - slack
        assert result.objective <= optimum + slack
    else:
        assert result.bound <= optimum + slack
        assert result.objective >= optimum - slack
    if result.status is Status.OPTIMAL:
        assert result.gap <= options.gap + 1e-12
        assert result.objective == pytest.approx(optimum, rel=2 * options.gap)


def test_coarse_scale_can_only_claim_feasible() -> None:
    """With mean fuel rounded to whole kilograms the proof of the scaled model is not one of the
    true model: the converted bound is looser than the gap, so the status is ``feasible``."""
    problem = problem_of(TWO_TANKERS)
    options = SolveOptions(objective=Objective.MEAN_FUEL, order=Order.FREE, capacity=False)
    result = CpSatSolver(ticks_per_unit=1).solve(problem, options)
    assert result.extra["cpsat_status"] == "OPTIMAL"
    assert result.status is Status.FEASIBLE
    assert "rounding" in result.message
    assert result.gap > options.gap
    # worst rounding of each receiver's fuel is 0.5 kg: the bound is within 0.5 kg of the mean
    assert result.bound - result.objective <= 0.5 + 1e-9


@pytest.mark.parametrize("capacity", [True, False])
@pytest.mark.parametrize("order", list(Order))
def test_infeasible_fixture(order: Order, capacity: bool) -> None:
    problem = problem_of(str(fixture_path("infeasible")))
    result = CpSatSolver().solve(problem, SolveOptions(order=order, capacity=capacity))
    assert result.status is Status.INFEASIBLE
    assert result.slot is None and math.isinf(result.objective)


def test_capacity_alone_makes_single_queue_infeasible() -> None:
    problem = problem_of(str(fixture_path("single_queue_m1")))
    on = CpSatSolver().solve(problem, SolveOptions(order=Order.FREE, capacity=True))
    off = CpSatSolver().solve(problem, SolveOptions(order=Order.FREE, capacity=False))
    assert on.status is Status.INFEASIBLE
    assert off.status is Status.OPTIMAL


def test_time_limit_stops_without_proof() -> None:
    problem = build_problem(generate("wave", 80, 2, seed=1).instance)
    options = SolveOptions(time_limit_s=0.05)
    result = CpSatSolver().solve(problem, options)
    assert result.status in (Status.FEASIBLE, Status.TIME_LIMIT_NO_SOLUTION)
    # stopped by the limit, and it kept it: CP-SAT checks its clock between steps and may
    # stop a few milliseconds before the limit (0.048 s of 0.05 s measured here); the limit
    # covers the model build, and CP-SAT is given what is left, at least LEAST_LIBRARY_S
    assert 0.9 * options.time_limit_s <= result.build_s + result.solve_s
    assert result.solve_s >= 0.9 * LEAST_LIBRARY_S
    assert result.build_s + result.solve_s <= latest_end_s(options.time_limit_s)
    if result.status is Status.FEASIBLE:
        assert check_result(problem, result).result.status is Status.FEASIBLE


def test_same_seed_same_schedule_and_threads() -> None:
    problem = problem_of(TWO_TANKERS)
    options = SolveOptions(objective=Objective.MIN_FUEL, order=Order.FREE, seed=7)
    first = CpSatSolver().solve(problem, options)
    second = CpSatSolver().solve(problem, options)
    assert first.slot is not None and second.slot is not None
    assert np.array_equal(first.slot, second.slot)
    two = CpSatSolver().solve(problem, SolveOptions(objective=Objective.MIN_FUEL,
                                                   order=Order.FREE, threads=2))
    assert two.status is Status.OPTIMAL
    assert two.objective == approx(first.objective)


def test_model_exports_as_protobuf(tmp_path) -> None:
    problem = problem_of(TWO_TANKERS)
    built = build_cpsat_model(problem, SolveOptions(order=Order.CLASSES))
    assert built.model.validate() == ""
    proto = built.model.proto
    # one Boolean per allowed pair, one time per receiver, one boundary per class boundary
    assert len(proto.variables) == len(problem.pairs) + problem.n_receivers + 1
    path = tmp_path / "model.pb"
    assert built.model.export_to_file(str(path))
    assert path.stat().st_size > 0


def test_a_solve_stopped_before_any_bound_reports_none() -> None:
    # CP-SAT stopped without a solution reports its unset bound, 0: for mean fuel that would
    # claim no schedule reaches 0 kg (seen on wave 1,000 x 16 at 40 s, where one has 1155 kg)
    built = build_cpsat_model(problem_of("generate:wave:12:2:0"),
                              SolveOptions(objective=Objective.MEAN_FUEL))
    assert math.isnan(unknown_bound(built, 0.0))
    assert math.isnan(unknown_bound(built, math.inf))
    scaled = 1200.0 * built.bound_divisor
    assert unknown_bound(built, scaled) == built.true_bound(scaled)
    assert unknown_bound(built, scaled) >= 1200.0 - 1e-6  # a maximisation's upper bound
