"""The two forms of queue capacity C4 (``interval`` and ``cumulative``) are one constraint.

- On tiny instances, every assignment with one allowed slot per receiver and distinct slots
  (the brute force's enumeration) meets the interval rows exactly when it meets the
  cumulative rows (their occupancy columns solved from the flow rows, then bounded by m), and
  exactly when the brute force's own capacity check (written from SPEC §5) accepts it.
- On tiny instances where the brute force finds that capacity binds (the optimum differs
  from the one without it) in the fixed, classes and free orders, HiGHS proves the brute
  force's optimum in both forms; on larger ones, the two forms' LP relaxations have the
  same optimum (by HiGHS here; by GLOP, and HiGHS's against GLOP's, in
  ``tests/test_lp_bound_reference.py``).
- Both forms have the same rows; the cumulative form has at most two nonzeros per pair.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse
import scipy.sparse.linalg

from aar_opt.cli import main
from aar_opt.model import MilpModel, build_model
from aar_opt.options import CapacityForm, Objective, Order, SolveOptions
from aar_opt.solvers.base import Status
from aar_opt.solvers.highs import solve_lp_relaxation
from aar_opt.solvers.run import solve
from tests.brute_force import BruteForce, fixed_order
from tests.helpers import (
    GENERATED_PREFIX,
    REPO,
    agree,
    approx,
    brute_force_of,
    brute_optima,
    fixture_path,
    problem_of,
)

# instances whose capacity rejects some assignments, within reach of the brute force
TINY = [str(fixture_path("single_queue_m1")), str(fixture_path("two_tankers")),
        str(REPO / "instances/stream/small/stream-n7-k1-s0.json"),
        str(REPO / "instances/tight/small/tight-n7-k1-s1.json"),
        str(REPO / "instances/tight/small/tight-n7-k2-s0.json"),
        f"{GENERATED_PREFIX}wave:4:1:0", f"{GENERATED_PREFIX}wave:4:1:2"]
# within reach of the brute force, where it finds that capacity changes the optimum:
# wave 5 x 1 s3 in every order and objective, the two-tanker fixture in the fixed order
# (time) and for mean fuel in every order
TINY_BINDING = [f"{GENERATED_PREFIX}wave:5:1:3", str(fixture_path("two_tankers"))]
# larger instances where capacity changes the HiGHS optimum in every order (their LP bounds)
BINDING = [str(REPO / f"instances/{name}.json") for name in (
    "wave/small/wave-n7-k1-s0", "wave/small/wave-n6-k1-s0", "wave/small/wave-n12-k1-s1")]
LP_RTOL = 1e-9  # the same LP optimum up to the simplex's round-off
Y_TOL = 1e-9  # occupancy solved from integer data is integral up to round-off


def _capacity(model: MilpModel) -> tuple[scipy.sparse.csr_array, np.ndarray]:
    """The capacity rows of the model and their upper bounds."""
    start, stop = next((a, b) for name, a, b in model.blocks if name == "capacity")
    return model.A[start:stop], model.row_upper[start:stop]


def _pair_vectors(brute: BruteForce) -> np.ndarray:
    """One 0/1 pair vector per brute-force assignment (rows of the returned matrix)."""
    pair = brute.pair_index(brute.rows)
    x = np.zeros((len(pair), len(brute.problem.pairs)))
    x[np.arange(len(pair))[:, None], pair] = 1.0
    return x


def _interval_ok(model: MilpModel, x: np.ndarray) -> np.ndarray:
    rows, upper = _capacity(model)
    assert rows.shape[1] == model.n_pairs  # no auxiliary column in this form
    return np.all((rows @ x.T) <= upper[:, None] + Y_TOL, axis=0)


def _cumulative_ok(model: MilpModel, x: np.ndarray) -> np.ndarray:
    block, upper = _capacity(model)
    assert np.all(upper == 0.0)
    n = block.shape[0]
    # the occupancy columns follow the pairs (no sequencing column in the free order)
    pairs, occupancy = block[:, : model.n_pairs], block[:, model.n_pairs: model.n_pairs + n]
    lower = scipy.sparse.tril(occupancy, format="csr")
    assert (lower != occupancy).nnz == 0 and np.all(occupancy.diagonal() == 1.0)
    if n == 0:
        return np.ones(len(x), dtype=bool)
    y = scipy.sparse.linalg.spsolve_triangular(lower, -(pairs @ x.T), lower=True)
    y = y.reshape(n, len(x))
    lo = model.col_lower[model.n_pairs: model.n_pairs + n]
    hi = model.col_upper[model.n_pairs: model.n_pairs + n]
    return np.all((y >= lo[:, None] - Y_TOL) & (y <= hi[:, None] + Y_TOL), axis=0)


@pytest.mark.parametrize("source", TINY)
def test_both_forms_admit_exactly_the_brute_force_schedules(source: str) -> None:
    problem, brute = problem_of(source), brute_force_of(source)
    x = _pair_vectors(brute)
    expected = brute.feasible(brute.rows, Order.FREE, capacity=True)
    assert not expected.all(), "capacity must reject some assignment of this instance"
    interval = build_model(problem, SolveOptions(order=Order.FREE,
                                                 capacity_form=CapacityForm.INTERVAL))
    cumulative = build_model(problem, SolveOptions(order=Order.FREE,
                                                   capacity_form=CapacityForm.CUMULATIVE))
    np.testing.assert_array_equal(_interval_ok(interval, x), expected)
    np.testing.assert_array_equal(_cumulative_ok(cumulative, x), expected)


@pytest.mark.parametrize("source", TINY + BINDING)
def test_same_rows_and_at_most_two_nonzeros_per_pair(source: str) -> None:
    problem = problem_of(source)
    interval = build_model(problem, SolveOptions(
        capacity_form=CapacityForm.INTERVAL)).summary()
    cumulative = build_model(problem, SolveOptions(
        capacity_form=CapacityForm.CUMULATIVE)).summary()
    rows = interval["rows_by_family"]["capacity"]
    assert cumulative["rows_by_family"]["capacity"] == rows > 0
    assert cumulative["cols"] == interval["cols"] + rows
    # each row: its occupancy column, the previous one, then arrivals and departures
    assert cumulative["nonzeros_by_family"]["capacity"] <= 2 * rows + 2 * len(problem.pairs)


@pytest.mark.parametrize("order", list(Order))
@pytest.mark.parametrize("objective", [Objective.TOTAL_TIME, Objective.MEAN_FUEL])
def test_both_forms_reach_the_brute_force_optimum_where_capacity_binds(
        order: Order, objective: Objective) -> None:
    binding = 0
    for source in TINY_BINDING:
        optimum = brute_optima(source, order, True)[objective]
        without = brute_optima(source, order, False)[objective]
        assert optimum is not None and without is not None
        binding += not agree(optimum, without)
        for form in CapacityForm:
            options = SolveOptions(objective=objective, order=order, capacity_form=form)
            result = solve(problem_of(source), "highs", options).result
            assert result.status is Status.OPTIMAL, (source, options, result.message)
            assert result.objective == approx(optimum), (source, options)
    assert binding >= 1, f"capacity binds on none of {TINY_BINDING}"


@pytest.mark.parametrize("order", list(Order))
@pytest.mark.parametrize("objective", [Objective.TOTAL_TIME, Objective.MEAN_FUEL])
@pytest.mark.parametrize("source", BINDING)
def test_same_lp_bound_where_capacity_binds(source: str, order: Order,
                                            objective: Objective) -> None:
    """Differential: HiGHS's LP optimum of one form is its optimum of the other (another LP
    solver's in ``tests/test_lp_bound_reference.py``)."""
    bounds = [solve_lp_relaxation(build_model(problem_of(source), SolveOptions(
        objective=objective, order=order, capacity_form=form))).objective
        for form in CapacityForm]
    assert bounds[1] == pytest.approx(bounds[0], rel=LP_RTOL)


def test_export_and_solve_take_the_capacity_form(tmp_path: Path,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    source = BINDING[0]
    written = {}
    for form in CapacityForm:
        path = tmp_path / f"{form}.lp"
        assert main(["export", source, "--format", "lp", "--capacity-form", str(form),
                     "-o", str(path)]) == 0
        written[form] = path.read_text()
    assert "capflow_" in written[CapacityForm.CUMULATIVE]
    assert "capflow_" not in written[CapacityForm.INTERVAL]
    assert "cap_" in written[CapacityForm.INTERVAL]
    capsys.readouterr()
    assert main(["solve", source, "--solver", "highs", "--capacity-form", "cumulative",
                 "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["options"]["capacity_form"] == "cumulative"
    assert summary["status"] == "optimal"
    # total_time, fixed order, capacity: the brute force's optimum (12,012 assignments meet
    # the order)
    expected = fixed_order(problem_of(source)).optimum(Objective.TOTAL_TIME, Order.FIXED, True)
    assert expected is not None and summary["objective"] == approx(expected)
