"""Anytime traces from every registered solver, and a sweep's traces through store and report.

Each solver, on a tiny instance where queue capacity binds, for a minimised and a maximised
objective: its trace is non-empty, on the solve's clock within the time limit plus grace, in
time order; incumbents never get worse; no bound lies past the incumbent of its record beyond
the gap option (and the agreement tolerance); the last record is the run's end state. Then a
sweep of ``highs``, ``cpsat`` and ``bnb`` gives several records per exact run, and the
report's ``anytime.csv`` holds the integrals recomputed here from the ``traces`` table.
"""

from __future__ import annotations

import csv
import math
import sqlite3
from pathlib import Path

import pytest

from aar_opt.bench.harness import run_sweep
from aar_opt.bench.plan import plan_sweep
from aar_opt.bench.store import Store
from aar_opt.bench.sweep import sweep_from_dict
from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.report.build import write_report
from aar_opt.report.integrals import primal_dual_integral, primal_integral
from aar_opt.solvers.base import TRACE_SOURCES, SolveResult
from aar_opt.solvers.registry import SOLVERS, get_solver
from aar_opt.solvers.run import solve
from aar_opt.solvers.trace import TracePoint
from tests.helpers import GENERATED_PREFIX, problem_of, slack

TIME_LIMIT_S = 10.0
GRACE_S = 5.0  # soft limits: HiGHS and CBC check theirs between nodes
# queue capacity changes the optimum here (tests/test_cross_solver.py, brute force)
CAPACITY_BINDS = f"{GENERATED_PREFIX}tight:7:1:7"
OBJECTIVES = (Objective.TOTAL_TIME, Objective.MIN_FUEL)  # minimised, maximised
SETTINGS = ((Order.FIXED, True), (Order.FIXED, False), (Order.FREE, True), (Order.FREE, False))


def _options(name: str, objective: Objective) -> SolveOptions | None:
    """The first setting of :data:`SETTINGS` the solver takes for ``objective``."""
    solver = get_solver(name)
    for order, capacity in SETTINGS:
        options = SolveOptions(objective=objective, order=order, capacity=capacity,
                               time_limit_s=TIME_LIMIT_S)
        problem = problem_of(CAPACITY_BINDS)
        if solver.features.refusal(options) is None and solver.supports(problem,
                                                                          options) is None:
            return options
    return None


def _same(a: float, b: float) -> bool:
    """Equal values, or both missing (NaN or infinite: no value)."""
    if not (math.isfinite(a) and math.isfinite(b)):
        return math.isfinite(a) == math.isfinite(b)
    return math.isclose(a, b, rel_tol=1e-12, abs_tol=1e-12)


def _check_trace(result: SolveResult, maximise: bool) -> None:
    trace = result.trace
    assert trace, "empty trace"
    times = [p.t_s for p in trace]
    assert all(0.0 <= t <= TIME_LIMIT_S + GRACE_S for t in times), times
    assert times == sorted(times)
    sign = -1.0 if maximise else 1.0  # compare as a minimisation
    seen = [sign * p.incumbent for p in trace if math.isfinite(p.incumbent)]
    for earlier, later in zip(seen, seen[1:], strict=False):
        assert later <= earlier + slack(earlier), f"incumbent got worse: {seen}"
    gap = result.options.gap
    for p in trace:
        if math.isfinite(p.incumbent) and math.isfinite(p.bound):
            inc, bound = sign * p.incumbent, sign * p.bound
            assert bound <= inc + gap * abs(inc) + slack(inc), f"bound past incumbent: {p}"
    last = trace[-1]
    assert _same(last.incumbent, result.objective) and _same(last.bound, result.bound)
    assert last.t_s == pytest.approx(result.solve_s)


@pytest.mark.parametrize("objective", OBJECTIVES, ids=str)
@pytest.mark.parametrize("name", list(SOLVERS))
def test_every_solver_traces_its_solve(name: str, objective: Objective) -> None:
    solver = get_solver(name)
    assert solver.trace_source in TRACE_SOURCES
    if not solver.is_available():  # a core solver missing fails test_cross_solver.py
        pytest.skip(f"{name} not installed: {solver.install_hint}")
    options = _options(name, objective)
    if options is None:  # the solver's features refuse this objective in every setting
        assert solver.features.refusal(SolveOptions(objective=objective)) is not None
        return
    result = solve(problem_of(CAPACITY_BINDS), name, options).result
    assert result.status.has_schedule or result.status.value in ("bound", "infeasible"), \
        result.message
    _check_trace(result, objective.maximise)
    chosen = result.extra.get("chosen")  # auto: the trace is that of the method it chose
    source = get_solver(chosen).trace_source if chosen else solver.trace_source
    if source == "end":
        assert len(result.trace) == 1
    if source == "callbacks":
        assert 0.0 <= result.extra["trace_callback_s"] <= result.solve_s
        assert result.extra["trace_callback_errors"] == 0


def _traced_integrals(store: Path) -> dict[str, tuple[float, float]]:
    """(primal, primal-dual) integral per run id, from the ``runs`` and ``traces`` tables
    alone: the best known value is the best objective of a valid run of the same problem."""
    with sqlite3.connect(store) as db:
        runs = db.execute("SELECT run_id, instance_sha, objective_kind, \"order\", capacity, "
                          "objective, valid, status, time_limit_s FROM runs").fetchall()
        rows = db.execute("SELECT run_id, t_s, incumbent, bound FROM traces "
                          "ORDER BY run_id, rowid").fetchall()
    traces: dict[str, list[TracePoint]] = {}
    for run, t_s, incumbent, bound in rows:
        traces.setdefault(run, []).append(TracePoint(
            t_s, math.nan if incumbent is None else incumbent,
            math.nan if bound is None else bound))
    best: dict[tuple[object, ...], float] = {}
    for _, sha, kind, order, capacity, objective, valid, status, _ in runs:
        if valid and objective is not None and status not in ("error", "time_limit"):
            key = (sha, kind, order, capacity)
            better = max if Objective(kind).maximise else min
            best[key] = better(best.get(key, objective), objective)
    return {run: (primal_integral(traces[run], best[(sha, kind, order, capacity)], limit),
                  primal_dual_integral(traces[run], limit))
            for run, sha, kind, order, capacity, _, _, _, limit in runs}


def test_a_sweep_stores_traces_and_the_report_integrates_them(tmp_path: Path) -> None:
    sweep = sweep_from_dict({
        "generate": [{"family": "wave", "receivers": [20], "tankers": [1], "set": "anytime"}],
        "solvers": ["highs", "cpsat", "bnb"], "objectives": ["total_time", "min_fuel"],
        "orders": ["fixed"], "capacity": [True], "time_limit_s": 3, "grace_s": 5,
    })
    store = tmp_path / "runs.sqlite"
    with Store(store) as s:
        summary = run_sweep(plan_sweep(sweep), s, jobs=2)
        records = s.records()
    assert summary.done == 6 and summary.failed == 0
    for record in records:  # wave n20 k1 with capacity: every solver proves it within 3 s
        assert record.status == "optimal" and len(record.trace) >= 2, record
    write_report(store, tmp_path / "report")
    with open(tmp_path / "report" / "anytime.csv", newline="") as handle:
        lines = list(csv.DictReader(handle))
    expected = _traced_integrals(store)
    assert sorted(line["run_id"] for line in lines) == sorted(expected)
    for line in lines:
        primal, primal_dual = expected[line["run_id"]]
        assert float(line["primal_integral"]) == pytest.approx(primal, rel=1e-12, abs=1e-15)
        assert float(line["primal_dual_integral"]) == pytest.approx(primal_dual, rel=1e-12,
                                                                     abs=1e-15)
        assert 0.0 <= float(line["time_to_first_s"]) <= float(line["time_to_1pct_s"]) <= 3.0
        assert int(line["records"]) >= 2
