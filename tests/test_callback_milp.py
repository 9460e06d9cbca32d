"""The MILP front ends traced by their library's callbacks: ``scip`` and, where their optional
package is installed, ``gurobi``, ``xpress`` and ``cplex``.

Status maps (hand-written cases), the licence size limits (pure, on real models at the
limit's edge, and through each installed library's ``supports``), the trace of a solve
(non-empty, times in order within the limit, incumbents never worse, bounds never past the
incumbent, the last record the result's objective and bound), the relative gap and the time
limit honoured. The optimum itself is checked against brute force in
``tests/test_cross_solver.py`` and against ``highs`` in ``tests/test_milp_frontends.py``.
"""

from __future__ import annotations

import dataclasses
import math

import pytest

from aar_opt.model import build_model
from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.solvers.base import SolveResult, Status, library_limit_s
from aar_opt.solvers.callback_milp import CxTrace, finite_or_nan
from aar_opt.solvers.commercial import SizeLimit
from aar_opt.solvers.commercial.cplex import cplex_status
from aar_opt.solvers.commercial.gurobi import gurobi_status, one_sided_rows
from aar_opt.solvers.commercial.xpress import xpress_status
from aar_opt.solvers.registry import get_solver
from aar_opt.solvers.run import solve
from aar_opt.solvers.scip import scip_status
from tests.helpers import problem_of, slack, solver_param
from tests.limits import latest_end_s

COMMERCIAL = ("gurobi", "xpress", "cplex")
TRACED = ("scip", *COMMERCIAL)
SMALL = "generate:wave:6:2:1"
# A case every traced solver proves in well under a second, with several incumbents.
TRACE_CASES = {
    "total_time-fixed-cap": SolveOptions(time_limit_s=20.0),
    "mean_fuel-free-cap": SolveOptions(objective=Objective.MEAN_FUEL, order=Order.FREE,
                                       time_limit_s=20.0),
}
# With a 50 % gap every traced solver stops on this case at a schedule short of the proven
# optimum (764.52 kg at the default gap), with a gap left open (measured: SCIP 18 %, Gurobi
# 15 %, Xpress 6 %, CPLEX 10 %; each in a few hundredths of a second, single-threaded and
# deterministic): a solver that ignored the gap would prove the optimum and leave none.
GAP_SOURCE = "generate:tight:25:2:1"
GAP_OPTIONS = SolveOptions(objective=Objective.MIN_FUEL, order=Order.FREE, time_limit_s=20.0)
LOOSE_GAP = 0.5
GRACE_S = 1.0  # past its limit a solve may still be closing (soft limits, result reading)
# For each licence, a generated instance whose canonical model (default options) fits its
# size limit and the next size up that is just over it (sizes printed in the test).
LICENCE_EDGES = {  # (rows, columns) as each library receives the model
    "cplex": ("generate:wave:50:1:0", "generate:wave:55:1:0"),  # (946, 876), (1080, 1009): 1000
    "gurobi": ("generate:wave:54:2:0", "generate:wave:56:2:0"),  # 1986, 2043 columns: 2000
    "xpress": ("generate:wave:85:2:0", "generate:wave:86:2:0"),  # 4932, 5052 together: 5000
}


TRACED_PARAMS = [solver_param(name) for name in TRACED]
COMMERCIAL_PARAMS = [solver_param(name) for name in COMMERCIAL]


def test_scip_status_mapping() -> None:
    assert scip_status("optimal", True) is Status.OPTIMAL
    assert scip_status("gaplimit", True) is Status.OPTIMAL  # stopped at the requested gap
    assert scip_status("optimal", False) is Status.ERROR
    assert scip_status("infeasible", False) is Status.INFEASIBLE
    assert scip_status("inforunbd", False) is Status.INFEASIBLE
    assert scip_status("timelimit", True) is Status.FEASIBLE
    assert scip_status("timelimit", False) is Status.TIME_LIMIT_NO_SOLUTION
    assert scip_status("nodelimit", False) is Status.ERROR
    assert scip_status("userinterrupt", True) is Status.FEASIBLE
    assert scip_status("unknown", True) is Status.ERROR


def test_commercial_status_mappings() -> None:
    assert gurobi_status("OPTIMAL", True) is Status.OPTIMAL
    assert gurobi_status("INF_OR_UNBD", False) is Status.INFEASIBLE
    assert gurobi_status("TIME_LIMIT", True) is Status.FEASIBLE
    assert gurobi_status("TIME_LIMIT", False) is Status.TIME_LIMIT_NO_SOLUTION
    assert gurobi_status("NODE_LIMIT", False) is Status.ERROR
    assert gurobi_status("NUMERIC", True) is Status.ERROR
    assert xpress_status("COMPLETED", "OPTIMAL", "NONE") is Status.OPTIMAL
    assert xpress_status("STOPPED", "FEASIBLE", "MIPGAP") is Status.OPTIMAL
    assert xpress_status("COMPLETED", "INFEASIBLE", "NONE") is Status.INFEASIBLE
    assert xpress_status("STOPPED", "FEASIBLE", "TIMELIMIT") is Status.FEASIBLE
    assert xpress_status("STOPPED", "NOTFOUND", "TIMELIMIT") is Status.TIME_LIMIT_NO_SOLUTION
    assert xpress_status("STOPPED", "NOTFOUND", "NODELIMIT") is Status.ERROR
    assert xpress_status("FAILED", "NOTFOUND", "GENERICERROR") is Status.ERROR
    assert cplex_status("MIP_optimal", True) is Status.OPTIMAL
    assert cplex_status("optimal_tolerance", True) is Status.OPTIMAL
    assert cplex_status("MIP_infeasible_or_unbounded", False) is Status.INFEASIBLE
    assert cplex_status("MIP_time_limit_feasible", True) is Status.FEASIBLE
    assert cplex_status("MIP_time_limit_infeasible", False) is Status.TIME_LIMIT_NO_SOLUTION
    assert cplex_status("MIP_abort_infeasible", False) is Status.ERROR


def test_size_limit_at_its_edge() -> None:
    model = build_model(problem_of(SMALL), SolveOptions())
    rows, cols = model.n_rows, model.n_cols
    assert SizeLimit("L", max_cols=cols, max_rows=rows).refusal(rows, cols) is None
    over = SizeLimit("licence L", max_cols=cols - 1, max_rows=rows).refusal(rows, cols)
    assert over == (f"the model ({cols} columns, {rows} rows) is over the size limit of "
                    f"licence L: at most {cols - 1} columns and at most {rows} rows")
    assert SizeLimit("L", max_cols=cols, max_rows=rows - 1).refusal(rows, cols) is not None
    together = SizeLimit("X", max_rows_plus_cols=rows + cols)
    assert together.refusal(rows, cols) is None
    assert together.refusal(rows, cols + 1) is not None
    assert together.just_over() == rows + cols + 1


def test_a_ranged_row_becomes_two_one_sided_rows() -> None:
    model = build_model(problem_of(SMALL), SolveOptions())
    assert model.row_lower[0] == model.row_upper[0] == 1.0  # C1 of the first receiver
    lower = model.row_lower.copy()
    lower[0] = 0.0  # now 0 <= row 0 <= 1
    ranged = dataclasses.replace(model, row_lower=lower)
    matrix, senses, rhs = one_sided_rows(ranged)
    equal = int((model.row_lower == model.row_upper).sum())
    assert matrix.shape == (model.n_rows + 1, model.n_cols)
    assert list(senses).count("=") == equal - 1
    first = model.A.tocsr()[[0]].toarray()
    halves = [k for k in range(matrix.shape[0])
              if (matrix[[k]].toarray() == first).all() and senses[k] in "<>"]
    assert sorted((str(senses[k]), float(rhs[k])) for k in halves) == [("<", 1.0), (">", 0.0)]


def test_trace_converts_to_the_objective_sense() -> None:
    model = build_model(problem_of(SMALL), SolveOptions(objective=Objective.MEAN_FUEL))
    trace = CxTrace(model, maximise=True)
    trace.incumbent(-1000.0, -1200.0)  # c @ x minimised: the fuel is -(c @ x + offset)
    trace.incumbent(-900.0)  # worse in the objective's sense: ignored
    trace.bound(1e20)  # a library's infinity: no bound
    (point,) = trace.recorder.finish(math.nan, math.nan)[:1]
    assert point.incumbent == pytest.approx(1000.0 - model.offset)
    assert point.bound == pytest.approx(1200.0 - model.offset)
    assert len(trace.recorder.finish(math.nan, math.nan)) == 2
    assert math.isnan(finite_or_nan(-1e100)) and finite_or_nan(3.0) == 3.0


def _check_trace(result: SolveResult) -> None:
    trace = result.trace
    assert trace, "empty trace"
    times = [p.t_s for p in trace]
    assert times == sorted(times) and times[0] >= 0
    assert times[-1] <= result.solve_s + GRACE_S
    objective = result.options.objective
    incumbents = [p.incumbent for p in trace if not math.isnan(p.incumbent)]
    for earlier, later in zip(incumbents, incumbents[1:], strict=False):
        assert not objective.better(earlier, later + (slack(later) if objective.maximise
                                                      else -slack(later))), incumbents
    for point in trace:
        if not (math.isnan(point.incumbent) or math.isnan(point.bound)):
            margin = slack(point.incumbent)
            assert (point.bound >= point.incumbent - margin if objective.maximise
                    else point.bound <= point.incumbent + margin), point
    last = trace[-1]
    if result.status.has_schedule:
        assert last.incumbent == result.objective
    else:
        assert math.isnan(last.incumbent)
    assert last.bound == result.bound or (math.isnan(last.bound) and math.isnan(result.bound))


@pytest.mark.parametrize("options", TRACE_CASES.values(), ids=TRACE_CASES.keys())
@pytest.mark.parametrize("name", TRACED_PARAMS)
def test_trace_follows_the_solve(name: str, options: SolveOptions) -> None:
    checked = solve(problem_of(SMALL), name, options)
    result = checked.result
    assert result.status is Status.OPTIMAL, result.message
    assert checked.validation is not None and checked.validation.valid
    _check_trace(result)
    # a proven optimum: the trace saw at least one incumbent before the end record
    assert len(result.trace) >= 2 and not math.isnan(result.trace[-2].incumbent)
    assert result.extra["trace_callback_s"] >= 0 and result.extra["trace_callback_errors"] == 0
    assert get_solver(name).trace_source == "callbacks"  # type: ignore[attr-defined]


@pytest.mark.parametrize("name", TRACED_PARAMS)
def test_relative_gap_is_honoured(name: str) -> None:
    problem = problem_of(GAP_SOURCE)
    exact = solve(problem, name, GAP_OPTIONS).result
    assert exact.status is Status.OPTIMAL, exact.message
    assert exact.gap <= GAP_OPTIONS.gap + 1e-12
    loose = solve(problem, name, dataclasses.replace(GAP_OPTIONS, gap=LOOSE_GAP)).result
    assert loose.status is Status.OPTIMAL, loose.message  # optimal in the gap's sense
    # stopped within the gap, and before it proved the optimum: a gap is left open
    assert GAP_OPTIONS.gap < loose.gap <= LOOSE_GAP + 1e-9, (loose.objective, loose.bound)
    # maximised: gap = (bound - objective) / objective <= 0.5 and bound >= optimum
    assert loose.objective <= exact.objective + slack(exact.objective)
    assert (1 + LOOSE_GAP) * loose.objective >= exact.objective - slack(exact.objective)


def test_scip_stops_at_its_time_limit() -> None:
    # SCIP needs about 9 s to prove this instance (presolve alone takes most of it)
    limit = 0.3
    result = solve(problem_of("generate:wave:100:2:0"), "scip",
                   SolveOptions(time_limit_s=limit)).result
    assert result.status in (Status.FEASIBLE, Status.TIME_LIMIT_NO_SOLUTION), result.message
    assert result.extra["scip_status"] == "timelimit"
    # the limit covers the whole solve: the model build, then SCIP with what is left
    assert limit - 0.02 <= result.build_s + result.solve_s <= latest_end_s(limit)
    _check_trace(result)
    assert result.extra["threads_used"] == 1


@pytest.mark.parametrize("name", COMMERCIAL_PARAMS)
def test_commercial_time_limit_is_honoured(name: str) -> None:
    # the largest CPLEX-size case: it may finish or stop, but never run past its limit
    limit = 0.05
    result = solve(problem_of(LICENCE_EDGES["cplex"][0]), name,
                   SolveOptions(time_limit_s=limit)).result
    assert result.status in (Status.OPTIMAL, Status.FEASIBLE,
                             Status.TIME_LIMIT_NO_SOLUTION), result.message
    assert result.solve_s <= latest_end_s(limit)
    _check_trace(result)


@pytest.mark.parametrize("name", COMMERCIAL_PARAMS)
def test_model_over_the_licence_is_refused(name: str) -> None:
    solver = get_solver(name)
    licence = solver.licence()  # type: ignore[attr-defined]
    if not licence.limited:
        pytest.skip(f"{name}: the licence here is not size-limited")
    fits, over = (problem_of(source) for source in LICENCE_EDGES[name])
    options = SolveOptions()
    assert solver.supports(fits, options) is None
    reason = solver.supports(over, options)
    limit = solver.size_limit  # type: ignore[attr-defined]
    assert reason is not None and limit.licence in reason and limit.describe() in reason
    checked = solve(over, name, options)
    assert not checked.applies and checked.result.status is Status.ERROR
    assert limit.describe() in checked.result.message


# what each library holds after the options are set: (time limit s, gap, seed, threads);
# SCIP's branch and bound has no thread count to set (one thread)
_SETTINGS = {
    "scip": lambda h: (h[0].getParam("limits/time"), h[0].getParam("limits/gap"),
                       h[0].getParam("randomization/randomseedshift"), 1),
    "gurobi": lambda h: (h.model.Params.TimeLimit, h.model.Params.MIPGap, h.model.Params.Seed,
                         h.model.Params.Threads),
    "xpress": lambda h: (h.controls.timelimit, h.controls.miprelstop, h.controls.randomseed,
                         h.controls.threads),
    "cplex": lambda h: (h.parameters.timelimit.get(), h.parameters.mip.tolerances.mipgap.get(),
                        h.parameters.randomseed.get(), h.parameters.threads.get()),
}


@pytest.mark.parametrize("name", TRACED_PARAMS)
def test_options_reach_the_library(name: str) -> None:
    solver = get_solver(name)
    options = SolveOptions(time_limit_s=7.5, gap=0.02, seed=11,
                           threads=1 if name == "scip" else 2)
    handle = solver._load(build_model(problem_of(SMALL), options))  # type: ignore[attr-defined]
    # the library gets the limit less the model build's time (here as if it took 1.25 s)
    solver._configure(handle, options, library_limit_s(options, 1.25))  # type: ignore[attr-defined]
    assert _SETTINGS[name](handle) == pytest.approx((6.25, 0.02, 11, options.threads))
