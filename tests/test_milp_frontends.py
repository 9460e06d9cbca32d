"""The MILP front ends (PuLP CBC/HiGHS, cvxpy HiGHS, OR-Tools SCIP/CBC, SCIP through PySCIPOpt,
and Gurobi, Xpress and CPLEX where the optional extra is installed) on the canonical model.

Each front end restates the same :class:`MilpModel` in its library's own terms; these tests
check that the restatement is faithful (sizes, row kinds), that every front end reaches the
brute force's optimum (:mod:`tests.brute_force`) on tiny instances under several option sets
(threads, seeds and gaps other than the defaults among them; every mode with the default
options is in ``tests/test_cross_solver.py``), through :func:`aar_opt.solvers.run.solve`
(so every schedule is validated and its objective compared with the validator's), and that
time limits and infeasibility come back as statuses.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from aar_opt.model import build_model
from aar_opt.options import Objective, Order, Sequencing, SolveOptions
from aar_opt.solvers.base import Status, library_limit_s
from aar_opt.solvers.cvxpy_milp import cvxpy_problem
from aar_opt.solvers.milp_result import (
    cbc_infeasible_at_limit,
    highs_status,
    reported_bound,
    unproven_message,
)
from aar_opt.solvers.ortools_mip import model_proto
from aar_opt.solvers.pulp_milp import pulp_problem
from aar_opt.solvers.registry import SOLVERS, get_solver
from aar_opt.solvers.run import solve
from tests.helpers import agree, brute_optima, fixture_path, problem_of, slack, solver_param
from tests.limits import latest_end_s

FRONT_ENDS = ("pulp-cbc", "pulp-highs", "cvxpy-highs", "ortools-scip", "ortools-cbc", "scip")
# the optional extra [commercial]: skipped, with the reason, where a package is missing
EVERY_FRONT_END = [*FRONT_ENDS, *(solver_param(name) for name in ("gurobi", "xpress", "cplex"))]
INSTANCES = ("generate:paper:6:1:0", "generate:wave:6:2:1", "generate:wave:5:1:2")
# within reach of the brute force: capacity binds on wave 5 x 1 s3 in every order and
# objective, and on the two-tanker fixture in the fixed order (time objectives)
BRUTE_INSTANCES = ("generate:wave:5:1:3", str(fixture_path("two_tankers")),
                   "generate:paper:4:1:0")
OPTION_SETS = {
    "total_time-fixed-cap-disagg": SolveOptions(),
    "min_fuel-free-cap-agg": SolveOptions(objective=Objective.MIN_FUEL, order=Order.FREE,
                                          sequencing=Sequencing.AGGREGATED),
    "mean_fuel-classes-nocap": SolveOptions(objective=Objective.MEAN_FUEL,
                                            order=Order.CLASSES, capacity=False),
    "makespan-fixed-nocap-agg-2threads": SolveOptions(
        objective=Objective.MAKESPAN, capacity=False, sequencing=Sequencing.AGGREGATED,
        threads=2, seed=3),
    "weighted_time-classes-cap-seed": SolveOptions(objective=Objective.WEIGHTED_TIME,
                                                   order=Order.CLASSES, seed=7, gap=1e-7),
}
# HiGHS needs about 16 s to prove this one optimal on this machine: a front end that ignored
# the limit would overrun it by far more than the solvers' own soft-limit slack.
LIMITED_INSTANCE = "generate:wave:100:2:0"
LIMIT_S = 0.3
LIMIT_EARLY_S = 0.02  # a solver's clock and ours start a little apart
# Stopped at 0.3 s, OR-Tools' CBC reported this feasible instance "infeasible" in about half
# of the runs on this machine (it depends on where in the search the clock runs out).
FALSE_INFEASIBLE_INSTANCE = "generate:wave:200:4:0"


def _reference(source: str, options: SolveOptions) -> float:
    """The brute force's optimum of the instance under the options (cached per session)."""
    optimum = brute_optima(source, options.order, options.capacity)[options.objective]
    assert optimum is not None, f"{source}: brute force finds no schedule under {options}"
    return optimum


@pytest.mark.parametrize("name", EVERY_FRONT_END)
def test_registered_with_install_hint_and_version(name: str) -> None:
    solver = get_solver(name)
    assert SOLVERS[name].startswith("aar_opt.solvers.")
    assert solver.name == name
    assert solver.features.exact
    assert solver.install_hint.startswith("pip install ")
    assert solver.is_available(), f"{name} not installed: {solver.install_hint}"
    library = name.split("-")[0]
    assert solver.version().startswith(library + " ")


@pytest.mark.parametrize("options", OPTION_SETS.values(), ids=OPTION_SETS.keys())
@pytest.mark.parametrize("source", BRUTE_INSTANCES)
@pytest.mark.parametrize("name", EVERY_FRONT_END)
def test_same_optimum_as_brute_force(name: str, source: str, options: SolveOptions) -> None:
    checked = solve(problem_of(source), name, options)
    result = checked.result
    assert result.status is Status.OPTIMAL, result.message
    assert checked.validation is not None and checked.validation.valid
    expected = _reference(source, options)
    assert agree(result.objective, expected)
    # The bound is on the right side of the optimum (up to the relative gap).
    margin = slack(expected)
    if options.objective.maximise:
        assert result.bound >= expected - margin
    else:
        assert result.bound <= expected + margin
    # CBC's log clock has a 0.01 s resolution: a tiny solve may read 0.00
    assert result.solver == name and result.build_s > 0 and result.solve_s >= 0
    assert result.slot is not None and len(result.slot) == problem_of(source).n_receivers


@pytest.mark.parametrize("name", EVERY_FRONT_END)
def test_infeasible_instance(name: str) -> None:
    result = solve(problem_of(str(fixture_path("infeasible"))), name, SolveOptions()).result
    assert result.status is Status.INFEASIBLE, result.message
    assert result.slot is None and result.objective == math.inf
    assert "R3" in result.message  # the foundation's diagnosis is attached


# the commercial front ends would refuse this instance (over their licences' size limits);
# their limits are tested in tests/test_callback_milp.py
@pytest.mark.parametrize("name", FRONT_ENDS)
def test_time_limit_gives_a_proper_status(name: str) -> None:
    options = SolveOptions(time_limit_s=LIMIT_S)
    checked = solve(problem_of(LIMITED_INSTANCE), name, options)
    result = checked.result
    # the instance takes far longer than the limit: the solver must have been stopped by it
    assert result.status in (Status.FEASIBLE, Status.TIME_LIMIT_NO_SOLUTION), result.message
    # the limit covers the model build and the solve; CBC and HiGHS check their clocks
    # between nodes: the limit is soft, kept with slack
    assert LIMIT_S - LIMIT_EARLY_S <= result.build_s + result.solve_s <= latest_end_s(LIMIT_S)
    if result.status is Status.TIME_LIMIT_NO_SOLUTION:
        assert result.slot is None and result.objective == math.inf
    else:
        assert checked.validation is not None and checked.validation.valid
        if math.isfinite(result.bound):
            assert result.bound <= result.objective + slack(result.objective)


def test_cbc_stopped_by_its_limit_proves_nothing() -> None:
    options = SolveOptions(time_limit_s=LIMIT_S)
    result = solve(problem_of(FALSE_INFEASIBLE_INSTANCE), "ortools-cbc", options).result
    assert result.status in (Status.FEASIBLE, Status.TIME_LIMIT_NO_SOLUTION), result.message
    # no proof of infeasibility: no bound at the objective's worst value (what a proof of
    # "no schedule" reports); no proof of optimality: a gap left open
    assert result.bound != options.objective.worst, result.bound
    assert result.gap > options.gap, (result.objective, result.bound)
    if result.status is Status.TIME_LIMIT_NO_SOLUTION and "infeasible" in result.message:
        # CBC's verdict, cut short by its limit (what the build left), is named for what it is
        given_s = library_limit_s(options, result.build_s)
        assert given_s is not None and given_s <= LIMIT_S
        assert result.message == unproven_message("CBC", given_s, LIMIT_S)


def _row_kinds(source: str, options: SolveOptions) -> tuple[int, int, int]:
    """(equality rows, rows with a finite lower bound, with a finite upper bound), not equal."""
    model = build_model(problem_of(source), options)
    equal = model.row_lower == model.row_upper
    return (int(equal.sum()), int((~equal & np.isfinite(model.row_lower)).sum()),
            int((~equal & np.isfinite(model.row_upper)).sum()))


@pytest.mark.parametrize("options", [SolveOptions(), OPTION_SETS["min_fuel-free-cap-agg"]])
def test_restatements_keep_sizes(options: SolveOptions) -> None:
    source = INSTANCES[1]
    model = build_model(problem_of(source), options)
    equal, lower, upper = _row_kinds(source, options)
    assert equal > 0 and upper > 0

    lp, variables = pulp_problem(model)
    assert len(variables) == model.n_cols
    assert sum(v.cat == "Integer" for v in variables) == int(model.integer.sum())
    assert len(lp.constraints()) == equal + lower + upper
    # A ranged row becomes two constraints, each with all of the row's terms.
    per_row = np.where(model.row_lower == model.row_upper, 1,
                       np.isfinite(model.row_lower).astype(int)
                       + np.isfinite(model.row_upper).astype(int))
    terms = np.diff(model.A.tocsr().indptr)
    assert sum(len(c) for c in lp.constraints()) == int((terms * per_row).sum())

    program, x = cvxpy_problem(model)
    assert x.shape == (model.n_cols,)
    assert len(program.constraints) == sum(k > 0 for k in (equal, lower, upper))
    assert sum(c.shape[0] for c in program.constraints) == equal + lower + upper

    proto = model_proto(model)
    assert len(proto.variable) == model.n_cols and len(proto.constraint) == model.n_rows
    assert sum(len(c.var_index) for c in proto.constraint) == model.A.nnz
    assert sum(v.is_integer for v in proto.variable) == int(model.integer.sum())


def test_highs_status_mapping() -> None:
    assert highs_status("kOptimal", True) is Status.OPTIMAL
    assert highs_status("kOptimal", False) is Status.ERROR
    assert highs_status("kInfeasible", False) is Status.INFEASIBLE
    assert highs_status("kUnboundedOrInfeasible", False) is Status.INFEASIBLE
    assert highs_status("kTimeLimit", True) is Status.FEASIBLE
    assert highs_status("kTimeLimit", False) is Status.TIME_LIMIT_NO_SOLUTION
    assert highs_status("kIterationLimit", False) is Status.ERROR
    assert highs_status("kSolveError", True) is Status.ERROR


def test_reported_bound_in_own_sense() -> None:
    source = INSTANCES[0]
    fuel = build_model(problem_of(source), SolveOptions(objective=Objective.MEAN_FUEL))
    time = build_model(problem_of(source), SolveOptions())
    assert fuel.sense == -1.0 and time.sense == 1.0
    # A lower bound L on the minimised c @ x is an upper bound -(L + offset) on the fuel.
    assert reported_bound(fuel, -1000.0) == pytest.approx(1000.0 - fuel.offset)
    assert reported_bound(time, 50.0) == pytest.approx(50.0 + time.offset)
    assert math.isnan(reported_bound(time, math.inf))


def test_cbc_infeasible_past_its_limit_is_no_proof() -> None:
    assert cbc_infeasible_at_limit(Status.INFEASIBLE, 0.3, 0.52)  # cut short in preprocessing
    assert not cbc_infeasible_at_limit(Status.INFEASIBLE, 0.3, 0.1)  # proved before the limit
    assert not cbc_infeasible_at_limit(Status.INFEASIBLE, None, 9.0)
    assert not cbc_infeasible_at_limit(Status.FEASIBLE, 0.3, 0.52)
