"""Report sections of the studies: speed-up against a reference set, the capacity-off join,
heuristic gaps, repeated runs; and the study sweep files parse and plan."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from aar_opt.bench.harness import run_sweep
from aar_opt.bench.plan import plan_sweep
from aar_opt.bench.record import RunRecord, RunSpec, make_record, run_id
from aar_opt.bench.store import Store
from aar_opt.bench.sweep import load_sweep, sweep_text, sweeps_from_dict
from aar_opt.options import Objective, Order, Sequencing, SolveOptions
from aar_opt.report.analysis import analyse
from aar_opt.report.build import write_report
from aar_opt.report.capacity import capacity_join_section
from aar_opt.report.forms import relaxation_section
from aar_opt.report.heuristics import heuristic_gap_section
from aar_opt.report.spec import ReportSpec, stored_report_specs
from aar_opt.report.speedup import family_ratio, speedup_section, speedups
from tests.helpers import REPO, three_receivers

LIMIT_S = 20.0


def _record(sha: str, solver: str, status: str, objective: float | None, time_s: float, *,
            family: str = "wave", capacity: bool = True, exact: bool = True, seed: int = 0,
            bound: float | None = None, kind: Objective = Objective.TOTAL_TIME,
            build_s: float = 0.0, repeats: int = 1,
            sequencing: Sequencing = Sequencing.DISAGGREGATED) -> RunRecord:
    options = SolveOptions(objective=kind, capacity=capacity, time_limit_s=LIMIT_S, seed=seed,
                           sequencing=sequencing)
    relaxation = solver == "highs-lp"
    spec = RunSpec(run_id=f"{sha}-{solver}-{capacity}-{seed}-{kind}-{sequencing}",
                   instance_sha=sha, instance_name=f"{family}-{sha}", source="", family=family,
                   instance_set="medium", n_receivers=50, n_tankers=2, solver=solver,
                   exact=exact and not relaxation, options=options, kill_after_s=30.0,
                   repeats=repeats, relaxation=relaxation)
    has_schedule = objective is not None
    result = {
        "solver_version": "1", "objective": objective, "bound": bound, "nodes": 1,
        "build_s": build_s, "solve_s": time_s - build_s,
        "valid": True if has_schedule else None,
        "objectives": {"total_time_s": objective, "mean_fuel_kg": objective,
                       "min_fuel_kg": objective, "makespan_s": 1.0} if has_schedule else None,
    }
    return make_record(spec, status=status, wall_s=time_s + 1.0, started_at="2026-12-17T15:00",
                       host="h", machine="{}", packages="{}", message="", result=result)


def _speedup_example() -> list[RunRecord]:
    return [
        # a: all three proved; best reference cpsat 2 s over bnb 1 s: 2x
        _record("a", "bnb", "optimal", 100.0, 1.0, build_s=0.5),
        _record("a", "highs", "optimal", 100.0, 4.0, build_s=0.25),
        _record("a", "cpsat", "optimal", 100.0, 2.0, build_s=1.0),
        # b: only bnb proved, the references count the 20 s limit: >40x (a lower bound)
        _record("b", "bnb", "optimal", 100.0, 0.5),
        _record("b", "highs", "feasible", 101.0, 20.3),
        _record("b", "cpsat", "time_limit_no_solution", None, 20.1),
        # c: bnb did not prove it (counts 20 s), highs did in 5 s: <0.25x (an upper bound)
        _record("c", "bnb", "feasible", 100.0, 20.0),
        _record("c", "highs", "optimal", 100.0, 5.0),
        # d (family tight): nobody proved it: no ratio
        _record("d", "bnb", "feasible", 100.0, 20.0, family="tight"),
        _record("d", "highs", "feasible", 100.0, 20.0, family="tight"),
        # e: bnb alone (no reference ran it): not a case
        _record("e", "bnb", "optimal", 100.0, 0.1),
    ]


def test_speedup_per_case_with_lower_and_upper_bounds() -> None:
    runs = analyse(_speedup_example())
    cases = {c.record.instance_sha: c for c in speedups(runs, "bnb", ["highs", "cpsat"], 1.25)}
    assert sorted(cases) == ["a", "b", "c", "d"]
    assert cases["a"].reference.method == "cpsat" and cases["a"].ratio == pytest.approx(2.0)
    assert cases["a"].text == "2x" and not cases["a"].noisy
    assert cases["b"].kind == ">" and cases["b"].ratio == pytest.approx(40.0)
    assert cases["b"].text == ">40x"
    assert cases["c"].kind == "<" and cases["c"].ratio == pytest.approx(0.25)
    assert cases["c"].text == "<0.25x"
    assert cases["d"].ratio is None and cases["d"].text == "-"
    # a noise ratio of 2.5 puts case a's 2x within the noise
    noisy = {c.record.instance_sha: c for c in speedups(runs, "bnb", ["highs", "cpsat"], 2.5)}
    assert noisy["a"].noisy and noisy["a"].text == "2x (within noise)"
    assert not noisy["b"].noisy  # a bound is never within the noise


def test_speedup_takes_each_problem_once_at_its_median_over_seeds() -> None:
    records = [
        # bnb: seeds 0-2 at 1, 3 and 2 s (median 2 s); highs: 6, 10, 4 s (median 6 s): 3x
        *(_record("a", "bnb", "optimal", 100.0, t, seed=k) for k, t in enumerate([1, 3, 2])),
        *(_record("a", "highs", "optimal", 100.0, t, seed=k) for k, t in enumerate([6, 10, 4])),
        # b: bnb proved seed 0 in 1 s and ran out of time on seed 1 (20 s counted): not
        # proved, its median 10.5 s at least; highs proved in 5 s: an upper bound 5 / 10.5
        _record("b", "bnb", "optimal", 100.0, 1.0),
        _record("b", "bnb", "feasible", 100.0, 20.0, seed=1),
        _record("b", "highs", "optimal", 100.0, 5.0),
    ]
    found = speedups(analyse(records), "bnb", ["highs"], 1.25)
    assert [(c.record.instance_sha, len(c.case.runs)) for c in found] == [("a", 3), ("b", 2)]
    a, b = found
    assert a.ratio == pytest.approx(3.0) and a.kind == "" and not a.noisy
    assert b.kind == "<" and b.ratio == pytest.approx(5 / 10.5)
    # the interquartile ranges, bnb 1.5-2.5 s and highs 5-8 s, do not overlap; with highs
    # at 2.2, 2.4 and 2.6 s they do (1.5-2.5 against 2.3-2.5): within the noise
    close = [*records[:3], *(_record("a", "highs", "optimal", 100.0, t, seed=k)
                             for k, t in enumerate([2.2, 2.4, 2.6]))]
    (case,) = speedups(analyse(close), "bnb", ["highs"], 1.0)
    assert case.ratio == pytest.approx(1.2) and case.noisy


def test_family_speedup_is_the_ratio_of_shifted_geometric_means() -> None:
    runs = analyse(_speedup_example())
    found = speedups(runs, "bnb", ["highs", "cpsat"], 1.25)
    wave = [c for c in found if c.record.family == "wave"]
    # shift 0: reference times 2, 20, 5 and bnb's 1, 0.5, 20; (200 / 10) ** (1/3) = 2.714,
    # neither bound since the cases hold both a > and a <
    ratio, kind = family_ratio(wave, 0.0)
    assert ratio == pytest.approx(20.0 ** (1 / 3)) and kind == "~"
    # shift 1 s: (3 * 21 * 6) ** (1/3) - 1 over (2 * 1.5 * 21) ** (1/3) - 1
    ratio, _ = family_ratio(wave, 1.0)
    assert ratio == pytest.approx((378 ** (1 / 3) - 1) / (63 ** (1 / 3) - 1))
    only_lower, kind = family_ratio([c for c in wave if c.kind != "<"], 0.0)
    assert kind == ">" and only_lower == pytest.approx(math.sqrt(2 * 20 / 0.5))
    assert family_ratio([c for c in found if c.record.family == "tight"], 0.0) == (None, "")
    text = "\n".join(speedup_section(runs, ReportSpec(("bnb",), ("highs", "cpsat"), 0.0), 1.25))
    # wave: 3 cases, bnb proved 2, a reference 2; build ratio on case a only: 1.0 / 0.5 = 2
    # least plain: case a's 2x, the only case both proved; none within the noise
    assert "| bnb | on | wave | 3 | 2 | 2 | ~2.71x | 2 | 1 / 1 / 1 | 2x | 0 |" in text
    assert "| bnb | on | tight | 1 | 0 | 0 | - | - | 0 / 0 / 0 | - | 0 |" in text
    assert "| bnb | on | all | 4 |" in text and "| all | all |" not in text
    assert "| wave-b | total_time | fixed | on | 1 | 0.5 | highs | 1 | >20 | >40x |" in text
    assert "| wave-c | total_time | fixed | on | 1 | >20 | highs | 1 | 5 | <0.25x |" in text
    assert speedup_section(runs, ReportSpec(("greedy",), ("highs",)), 1.25) == []


def _capacity_example() -> list[RunRecord]:
    return [
        # a: with capacity 100 proved, without 100: capacity does not bind
        _record("a", "bnb", "optimal", 100.0, 1.0),
        _record("a", "dp", "optimal", 100.0, 0.01, capacity=False),
        # b: with capacity 110 proved, without 100: binds
        _record("b", "bnb", "optimal", 110.0, 1.0),
        _record("b", "dp", "optimal", 100.0, 0.01, capacity=False),
        # c: with capacity only an incumbent 120 and a bound 95 below 100: unknown
        _record("c", "highs", "feasible", 120.0, 20.0, bound=95.0),
        _record("c", "dp", "optimal", 100.0, 0.01, capacity=False),
        # d: unproved incumbent 120, but a bound of 105 above the 100 without capacity: binds
        _record("d", "highs", "feasible", 120.0, 20.0, bound=105.0),
        _record("d", "dp", "optimal", 100.0, 0.01, capacity=False),
        # f: mean fuel (maximised) 1190 proved with capacity, 1200 without: binds
        _record("f", "bnb", "optimal", 1190.0, 1.0, kind=Objective.MEAN_FUEL),
        _record("f", "dp", "optimal", 1200.0, 0.01, capacity=False, kind=Objective.MEAN_FUEL),
        # g: no proved optimum without capacity: not joined
        _record("g", "bnb", "optimal", 100.0, 1.0),
        _record("g", "highs", "feasible", 100.0, 20.0, capacity=False),
    ]


def test_capacity_join_says_whether_capacity_binds() -> None:
    text = "\n".join(capacity_join_section(analyse(_capacity_example())))
    assert "| wave-a | total_time | fixed | 50 | 2 | 100 | 100 | no |" in text
    assert "| wave-b | total_time | fixed | 50 | 2 | 110 | 100 | yes |" in text
    assert "| wave-c | total_time | fixed | 50 | 2 | 120 (not proved) | 100 | ? |" in text
    assert "| wave-d | total_time | fixed | 50 | 2 | 120 (not proved) | 100 | yes |" in text
    assert "| wave-f | mean_fuel | fixed | 50 | 2 | 1190 | 1200 | yes |" in text
    assert "wave-g" not in text
    assert "| wave | 5 | 3 | 1 | 1 |" in text
    assert capacity_join_section(analyse(_capacity_example()[:1])) == []


def test_heuristic_gaps_per_family_with_the_best_seed() -> None:
    records = [
        _record("a", "highs", "optimal", 100.0, 1.0),
        _record("a", "greedy", "feasible", 110.0, 0.01, exact=False),
        *(_record("a", "random", "feasible", value, 0.01, exact=False, seed=seed)
          for seed, value in enumerate([120.0, 100.0, 130.0])),
        _record("b", "highs", "optimal", 200.0, 1.0),
        _record("b", "greedy", "feasible", 200.0, 0.01, exact=False),
        *(_record("b", "random", "feasible", value, 0.01, exact=False, seed=seed)
          for seed, value in enumerate([220.0, 240.0, 260.0])),
    ]
    text = "\n".join(heuristic_gap_section(analyse(records)))
    # greedy: gaps 0.1 and 0: mean 5 %, max 10 %, one at the best value
    assert "| wave | total_time, fixed, capacity on | greedy | 2 | 1 | 5 % | 10 % | - | 0 | 0 |" \
        in text
    # random: gaps 0.2, 0, 0.3, 0.1, 0.2, 0.3: mean 18.33 %; best seeds 0 and 0.1: 5 %
    assert "| wave | total_time, fixed, capacity on | random | 6 | 1 | 18.3 % | 30 % | 5 % | " \
        "0 | 0 |" in text
    assert heuristic_gap_section(analyse(records[:1])) == []


def test_report_reads_its_table_from_the_store(tmp_path: Path) -> None:
    sweeps = sweeps_from_dict({
        "instances": ["x"], "solvers": ["bnb"], "time_limit_s": 1,
        "report": {"compare": "bnb", "against": ["highs", "cpsat"], "shift_s": 0,
                   "note": "Measured on a loaded machine."}})
    store = tmp_path / "runs.sqlite"
    with Store(store) as s:
        s.begin_sweep("2026-12-17T15:00", "aar-opt bench s.toml", sweep_text(sweeps), "{}")
        for record in [*_speedup_example(), _record("z", "greedy", "feasible", 1.0, 0.01,
                                                    exact=False, repeats=3)]:
            s.insert(record)
        assert stored_report_specs(s.sweeps()) == [
            ReportSpec(("bnb",), ("highs", "cpsat"), 0.0, "Measured on a loaded machine.")]
    text = write_report(store, tmp_path / "out").read_text()
    assert "Measured on a loaded machine." in text
    plain = sweeps_from_dict({"instances": ["x"], "solvers": ["bnb"], "time_limit_s": 1})
    assert stored_report_specs([{"sweep": sweep_text(plain)}]) == []
    assert "## Speed-up against `highs`, `cpsat`" in text and ">40x" in text
    assert "Repeated runs: 1 runs 3 times" in text and "**median**" in text


def test_lp_gap_closed_by_the_disaggregated_form() -> None:
    lp = [_record(sha, "highs-lp", "bound", None, 0.01, bound=bound, sequencing=form)
          for sha, form, bound in [("a", Sequencing.AGGREGATED, 80.0),
                                   ("a", Sequencing.DISAGGREGATED, 95.0),
                                   ("b", Sequencing.AGGREGATED, 150.0),
                                   ("b", Sequencing.DISAGGREGATED, 200.0)]]
    records = [_record("a", "highs", "optimal", 100.0, 1.0),
               _record("b", "highs", "optimal", 200.0, 1.0), *lp]
    text = "\n".join(relaxation_section(records))
    # a: (95 - 80) / (100 - 80) = 75 %; b: (200 - 150) / (200 - 150) = 100 %
    assert "closes 75-100 % (median 88 %) of the gap" in text and "on the 2 cases" in text
    assert "| wave-a | total_time | fixed | on | aggregated | interval | highs-lp | bound | 80 " \
        "| 100 | 0.2 |" in text
    assert "closes" not in "\n".join(relaxation_section(records[:3]))


@pytest.mark.parametrize(("table", "message"), [
    ({"compare": "bnb", "against": ["highs"], "versus": 1}, "unknown key.*versus"),
    ({"compare": "bnb"}, "both 'compare' and 'against'"),
    ({"compare": "bnb", "against": ["bnb"]}, "in both compare and against"),
    ({"compare": [], "against": ["highs"]}, "report.compare"),
    ({"compare": "bnb", "against": "highs", "shift_s": -1}, "shift_s"),
])
def test_bad_report_tables_are_rejected(table: dict[str, object], message: str) -> None:
    with pytest.raises((ValueError, TypeError), match=message):
        sweeps_from_dict({"instances": ["x"], "solvers": ["bnb"], "time_limit_s": 1,
                          "report": table})


def test_repeats_enter_the_run_id_and_the_kill_time(tmp_path: Path) -> None:
    options = SolveOptions(order=Order.FIXED)
    assert run_id("s", "dp", options, 1) == run_id("s", "dp", options)
    assert run_id("s", "dp", options, 3) != run_id("s", "dp", options)
    path = tmp_path / "a.json"
    path.write_text(json.dumps(three_receivers() | {"name": "tiny-a"}))
    once, thrice = (plan_sweep(sweeps_from_dict({
        "instances": [str(path)], "solvers": ["greedy"], "time_limit_s": 5, "grace_s": 2,
        "repeats": repeats})) for repeats in (1, 3))
    assert once.runs[0].run_id != thrice.runs[0].run_id
    assert (once.runs[0].kill_after_s, thrice.runs[0].kill_after_s) == (7.0, 17.0)
    with pytest.raises(ValueError, match="repeats 0 must be an integer >= 1"):
        sweeps_from_dict({"instances": ["x"], "solvers": ["dp"], "time_limit_s": 1,
                          "repeats": 0})


def test_a_repeated_run_keeps_the_median_times_and_resumes(tmp_path: Path) -> None:
    path = tmp_path / "a.json"
    path.write_text(json.dumps(three_receivers() | {"name": "tiny-a"}))
    plan = plan_sweep(sweeps_from_dict({
        "instances": [str(path)], "solvers": ["greedy"], "capacity": [False],
        "time_limit_s": 5, "repeats": 3, "seeds": [0, 1]}))
    store = tmp_path / "runs.sqlite"
    with Store(store) as s:
        first = run_sweep(plan, s, jobs=1)
        again = run_sweep(plan, s, jobs=1)
        records = s.records()
    assert (first.done, first.failed, again.done, again.skipped) == (2, 0, 0, 2)
    assert len({r.run_id for r in records}) == 2
    for record in records:
        assert record.repeats == 3 and record.status == "feasible" and record.valid is True
        times = json.loads(record.extra)["repeat_s"]
        assert len(times) == 3
        assert record.solve_s == sorted(t[1] for t in times)[1]
        assert record.build_s == sorted(t[0] for t in times)[1]


STUDIES = {  # sweep file: runs planned before the noise seeds, compare, against
    "bnb.toml": (72, ("bnb",), ("highs", "cpsat")),
    "milp.toml": (108, ("pulp-cbc", "pulp-highs", "cvxpy-highs", "ortools-scip",
                        "ortools-cbc", "highs (aggregated)"), ("highs",)),
    "special.toml": (1647, ("dp", "lap"), ("highs", "cpsat")),  # without the 100,000
}


@pytest.mark.parametrize("name", sorted(STUDIES))
def test_study_sweep_files_parse_and_plan(name: str) -> None:
    runs, compare, against = STUDIES[name]
    sweeps = load_sweep(REPO / "benchmarks" / name)
    (spec,) = {sweep.report for sweep in sweeps}
    assert (spec.compare, spec.against) == (compare, against)
    # special.toml's instance of 100,000 receivers takes long to generate: planned apart
    plan = plan_sweep([sweep for sweep in sweeps if name != "special.toml"
                       or sweep.generate == ()])
    first = [r for r in plan.runs if r.repeat_of is None]
    assert len(first) == runs and plan.inapplicable == 0
    # every solver seed 0 run is timed again with seeds 1 and 2 if it solves; random's seven
    # seeds are its schedules
    timed = {r.run_id for r in first if r.options.seed == 0 and r.solver != "random"}
    noise = [r for r in plan.runs if r.repeat_of is not None]
    assert len(noise) == 2 * len(timed) and {r.repeat_of for r in noise} == timed
    assert {r.options.seed for r in noise} == {1, 2}
    assert set(compare) | set(against) <= {r.solver for r in plan.runs} | {"highs (aggregated)"}
    assert {r.repeats for r in plan.runs} == ({1} if name == "bnb.toml" else {1, 3})
