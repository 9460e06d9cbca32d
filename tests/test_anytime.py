"""Anytime traces from every registered solver, and a sweep's traces through store and report.

Each solver, on a tiny instance where queue capacity binds, for a minimised and a maximised
objective: its trace is non-empty, on the solve's clock within the time limit plus grace, in
time order; incumbents never get worse; no bound lies past the incumbent of its record beyond
the gap option (and the agreement tolerance); the last record is the run's end state. The
report's ``anytime.csv`` holds the integrals of hand-made traces worked by hand, and, for a
sweep of ``highs``, ``cpsat`` and ``bnb`` (several records per exact run), those integrated
here, apart from :mod:`aar_opt.report`, from the store's ``traces`` table.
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
from aar_opt.report.analysis import analyse
from aar_opt.report.anytime import CSV_NAME, measure_all, write_csv
from aar_opt.report.build import write_report
from aar_opt.solvers.base import TRACE_SOURCES, SolveResult
from aar_opt.solvers.registry import SOLVERS, get_solver
from aar_opt.solvers.run import solve
from tests.helpers import GENERATED_PREFIX, problem_of, slack, stored_run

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


def _gap(a: float | None, b: float | None) -> float:
    """Berthold's gap of SPEC §11: 1 when a value is missing or the signs differ, else
    |a - b| / max(|a|, |b|) (0 when equal)."""
    if a is None or b is None or not (math.isfinite(a) and math.isfinite(b)) or a * b < 0:
        return 1.0
    return 0.0 if a == b else abs(a - b) / max(abs(a), abs(b))


def _step_integral(times_s: list[float], gaps: list[float], limit_s: float) -> float:
    """Integral over [0, limit_s] of the gaps of a trace's records, each held from its time
    until the next one's (gap 1 before the first; records past the limit cut at it)."""
    times = [min(t, limit_s) for t in times_s] + [limit_s]
    held = [1.0, *gaps]
    starts = [0.0, *times[:-1]]
    return sum(g * (end - start) for g, start, end in zip(held, starts, times, strict=True))


def _traced_integrals(store: Path) -> dict[str, tuple[float, float]]:
    """(primal, primal-dual) integral per run id, from the ``runs`` and ``traces`` tables
    alone: the best known value is the best objective of a valid run of the same problem."""
    with sqlite3.connect(store) as db:
        runs = db.execute("SELECT run_id, instance_sha, objective_kind, \"order\", capacity, "
                          "objective, valid, status, time_limit_s FROM runs").fetchall()
        rows = db.execute("SELECT run_id, t_s, incumbent, bound FROM traces "
                          "ORDER BY run_id, rowid").fetchall()
    traces: dict[str, list[tuple[float, float | None, float | None]]] = {}
    for run, t_s, incumbent, bound in rows:
        traces.setdefault(run, []).append((t_s, incumbent, bound))
    best: dict[tuple[object, ...], float] = {}
    for _, sha, kind, order, capacity, objective, valid, status, _ in runs:
        if valid and objective is not None and status not in ("error", "time_limit"):
            key = (sha, kind, order, capacity)
            better = max if Objective(kind).maximise else min
            best[key] = better(best.get(key, objective), objective)
    found = {}
    for run, sha, kind, order, capacity, _, _, _, limit in runs:
        known = best[(sha, kind, order, capacity)]
        trace = sorted(traces[run], key=lambda point: point[0])
        times = [t for t, _, _ in trace]
        found[run] = (
            _step_integral(times, [_gap(incumbent, known) for _, incumbent, _ in trace], limit),
            _step_integral(times, [_gap(incumbent, bound) for _, incumbent, bound in trace],
                           limit))
    return found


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


NAN = math.nan
# Two problems, 10 s limits. p1 (total_time, minimised), best known 100 (A's; B's 110 is worse):
# A: 120 at 1 s, 100 with bound 80 at 3 s, proved at 6 s; B: 130 with bound 50 at 2 s, 110
# with bound 90 at 5 s. p2 (min_fuel, maximised), best known 950 (D's): C: 800 with bound 1000
# at 0.5 s, 900 with bound 950 at 4 s; D: 950 proved at 2 s.
HAND_TRACES = {
    "A": ("p1", Objective.TOTAL_TIME, "optimal", 100.0, 100.0,
          [[1.0, 120.0, NAN], [3.0, 100.0, 80.0], [6.0, 100.0, 100.0]]),
    "B": ("p1", Objective.TOTAL_TIME, "feasible", 110.0, 90.0,
          [[2.0, 130.0, 50.0], [5.0, 110.0, 90.0]]),
    "C": ("p2", Objective.MIN_FUEL, "feasible", 900.0, 950.0,
          [[0.5, 800.0, 1000.0], [4.0, 900.0, 950.0]]),
    "D": ("p2", Objective.MIN_FUEL, "optimal", 950.0, 950.0, [[2.0, 950.0, 950.0]]),
}
# (primal, primal-dual, time to the first incumbent, time to a 1 % gap) in s, by hand:
# A primal: gap 1 on [0, 1), 20/120 on [1, 3), 0 after: 1 + 2/6 = 4/3; primal-dual: 1 on
#   [0, 3) (no bound before 3 s), 20/100 on [3, 6), 0 after: 3 + 0.6 = 3.6
# B primal: 1 on [0, 2), 30/130 on [2, 5), 10/110 on [5, 10]: 2 + 9/13 + 5/11 = 450/143;
#   primal-dual: 1 on [0, 2), 80/130 on [2, 5), 20/110 on [5, 10]: 2 + 24/13 + 10/11
#   = 680/143; never within 1 %
# C primal: 1 on [0, 0.5), 150/950 on [0.5, 4), 50/950 on [4, 10]: 0.5 + 10.5/19 + 6/19
#   = 26/19; primal-dual: 1 on [0, 0.5), 200/1000 on [0.5, 4), 50/950 on [4, 10]:
#   0.5 + 0.7 + 6/19 = 28.8/19; never within 1 %
# D: 1 on [0, 2), 0 after: 2 and 2, first and proved at 2 s
HAND_INTEGRALS = {"A": (4 / 3, 3.6, 1.0, 6.0), "B": (450 / 143, 680 / 143, 2.0, None),
                  "C": (26 / 19, 28.8 / 19, 0.5, None), "D": (2.0, 2.0, 2.0, 2.0)}


def test_the_report_integrates_hand_made_traces(tmp_path: Path) -> None:
    """The report's ``anytime.csv`` (its section alone, without the figures) of the hand-made
    runs, through a store: the integrals worked by hand above."""
    with Store(tmp_path / "runs.sqlite") as s:
        for solver, (instance, kind, status, objective, bound, trace) in HAND_TRACES.items():
            s.insert(stored_run(instance, solver, kind=kind, status=status, objective=objective,
                                bound=bound, time_s=trace[-1][0], time_limit_s=10.0,
                                trace=trace))
        records = s.records()
    path = write_csv(measure_all(analyse(records)), tmp_path / CSV_NAME)
    with open(path, newline="") as handle:
        lines = {line["solver"]: line for line in csv.DictReader(handle)}
    assert sorted(lines) == sorted(HAND_INTEGRALS)
    for solver, (primal, primal_dual, first, within) in HAND_INTEGRALS.items():
        line = lines[solver]
        assert float(line["primal_integral"]) == pytest.approx(primal, rel=1e-12), solver
        assert float(line["primal_dual_integral"]) == pytest.approx(primal_dual, rel=1e-12), \
            solver
        assert float(line["time_to_first_s"]) == first, solver
        assert line["time_to_1pct_s"] == ("" if within is None else str(within)), solver
        assert int(line["records"]) == len(HAND_TRACES[solver][-1])
