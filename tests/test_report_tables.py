"""The report's solver tables against hand-computed values: cases over seeds (median, IQR),
the noise marks, the difficulty labels, the Mittelmann-style summary (common sets, scaled
shifted geometric means) and the MIPLIB-style per-problem rows, and the provenance header."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from aar_opt.bench.store import Store
from aar_opt.report.analysis import analyse
from aar_opt.report.build import write_report
from aar_opt.report.cases import (
    EASY,
    HARD,
    MEDIUM,
    NOISE_FLOOR_S,
    calibration_ratio,
    cases,
    difficulty,
    measured_noise_ratio,
    noise_ratio,
    within_noise,
)
from aar_opt.report.header import header_lines
from aar_opt.report.memory import memory_section
from aar_opt.report.problem_table import problem_rows
from aar_opt.report.summary import comparison_sets, shift_for_limit, summary_rows
from tests.helpers import stored_run

PROBLEM = ("p1", "total_time", "fixed", True)


def _case(found: list, method: str, instance: str = "p1"):  # type: ignore[no-untyped-def]
    (case,) = [c for c in found if c.method == method and c.problem[0] == instance]
    return case


def test_a_case_gathers_its_seeds_with_median_and_interquartile_range() -> None:
    # times 1, 2 and 4 s: median 2; numpy's linear quartiles 1.5 and 3
    found = cases(analyse([stored_run("p1", "A", seed=s, time_s=t)
                           for s, t in ((0, 4.0), (1, 1.0), (2, 2.0))]))
    (case,) = found
    assert case.problem == PROBLEM and len(case.runs) == 3
    assert case.median_s == 2.0 and case.quartiles_s == (1.5, 3.0)
    assert case.typical.record.seed == 2  # the run of median time
    assert case.solved == 3


def test_one_problem_per_instance_hash_and_one_run_per_seed() -> None:
    # the same file under two names (one hash); a second part ran seed 0 again at 60 s
    records = [stored_run("wave-a", "A", sha="h", time_s=3.0),
               stored_run("wave-b", "A", sha="h", time_s=5.0, time_limit_s=60.0),
               stored_run("wave-b", "B", sha="h", time_s=4.0)]
    found = cases(analyse(records))
    assert {c.problem[0] for c in found} == {"h"}
    a = _case(found, "A", "h")
    assert len(a.runs) == 1 and a.runs[0].record.time_limit_s == 60.0 and a.median_s == 5.0
    rows = problem_rows(found, noise=1.2)
    assert [row[0] for row in rows if row[0]] == ["wave-b"]  # one problem, as its runs name it


def test_within_noise_by_interquartile_overlap_or_by_the_measured_ratio() -> None:
    runs = [stored_run("p1", "A", seed=s, time_s=t) for s, t in enumerate((1.0, 1.1, 1.2))]
    runs += [stored_run("p1", "B", seed=s, time_s=t) for s, t in enumerate((1.15, 1.3, 1.4))]
    runs += [stored_run("p1", "C", seed=s, time_s=t) for s, t in enumerate((3.0, 3.1, 3.2))]
    runs += [stored_run("p2", "A", time_s=1.0), stored_run("p2", "B", time_s=1.1),
             stored_run("p2", "C", time_s=1.3)]
    found = cases(analyse(runs))
    a, b, c = (_case(found, m) for m in "ABC")
    # IQRs: A [1.05, 1.15], B [1.225, 1.35], C [3.05, 3.15]
    assert not within_noise(a, b, 1.2) and not within_noise(a, c, 1.2)
    wide_b = cases(analyse([*runs[:3], *(stored_run("p1", "B", seed=s, time_s=t)
                                         for s, t in enumerate((1.1, 1.14, 1.4)))]))
    assert within_noise(a, _case(wide_b, "B"), 1.2)  # B's IQR [1.12, 1.27] meets A's
    # p1: A 1.2/1.0, B 1.4/1.15, C 3.2/3.0: median ratio 1.2/1.0 = 1.2, from 3 cases
    assert measured_noise_ratio(found) == (pytest.approx(1.2), 3)
    a2, b2, c2 = (_case(found, m, "p2") for m in "ABC")
    assert within_noise(a2, b2, 1.2) and not within_noise(a2, c2, 1.2)
    # below the floor any ratio is noise: 2 ms against 15 ms (7.5x), but not 2 ms against 30
    tiny = cases(analyse([stored_run("p3", "A", time_s=0.002), stored_run("p3", "B", time_s=0.015),
                          stored_run("p3", "C", time_s=0.030)]))
    a3, b3, c3 = (_case(tiny, m, "p3") for m in "ABC")
    assert NOISE_FLOOR_S == 0.02
    assert within_noise(a3, b3, 1.2) and not within_noise(a3, c3, 1.2)


def test_noise_falls_back_on_the_calibration_spread() -> None:
    sweeps = [{"provenance": json.dumps({"start": {"calibration_s": [0.10, 0.12]},
                                         "end": {"calibration_s": [0.15]}})}]
    assert calibration_ratio(sweeps) == pytest.approx(1.5)
    single = cases(analyse([stored_run("p1", "A"), stored_run("p1", "B")]))
    assert noise_ratio(single, sweeps)[0] == pytest.approx(1.5)
    assert noise_ratio(single, [{"provenance": None}])[1].startswith("no repeats")


def test_difficulty_labels_from_the_exact_runs() -> None:
    records = [stored_run("p1", "A"), stored_run("p1", "B"),
               stored_run("p2", "A"), stored_run("p2", "B", status="feasible"),
               stored_run("p3", "A", status="time_limit", objective=None),
               stored_run("p3", "B", status="feasible"),
               stored_run("p3", "H", exact=False, status="feasible")]  # heuristics never count
    labels = difficulty(cases(analyse(records)))
    assert labels == {PROBLEM: EASY, ("p2", *PROBLEM[1:]): MEDIUM, ("p3", *PROBLEM[1:]): HARD}


def test_the_summary_compares_a_licence_limited_solver_on_its_subset_only() -> None:
    # A and B ran p1-p3; L (licence-limited) only p1, its other runs not_applicable
    records = [stored_run(p, m, time_s=t) for p, m, t in (
        ("p1", "A", 1.0), ("p2", "A", 3.0), ("p3", "A", 9.0),
        ("p1", "B", 2.0), ("p2", "B", 6.0), ("p3", "B", 20.0),
        ("p1", "L", 0.5))]
    records[5] = stored_run("p3", "B", status="feasible", time_s=20.0)  # unsolved at 20 s
    records += [stored_run(p, "L", status="not_applicable", objective=None) for p in ("p2", "p3")]
    found = cases(analyse(records))
    sets = comparison_sets(found)
    assert [(sorted(members), len(problems)) for members, problems in sets] == [
        (["A", "B"], 3), (["A", "B", "L"], 1)]
    shift = shift_for_limit(20.0)
    assert shift == 0.5
    # A: (1.5 * 3.5 * 9.5) ** (1/3) - 0.5 = 3.18; B: (2.5 * 6.5 * 20.5) ** (1/3) - 0.5 = 6.43
    rows = summary_rows(found, *sets[0], shift, noise=1.2)
    assert rows == [["A", 3, 3, 0, 0, "3.18", "1", ""], ["B", 3, 2, 1, 0, "6.43", "2.02", ""]]
    assert summary_rows(found, *sets[0], shift, noise=2.1)[1][7] == "within noise of A"
    on_p1 = summary_rows(found, *sets[1], shift, noise=1.2)
    assert [row[0] for row in on_p1] == ["L", "A", "B"] and on_p1[0][5] == "0.5"
    assert on_p1[1][6] == "2" and on_p1[2][6] == "4"  # one problem: 1 / 0.5 and 2 / 0.5
    assert shift_for_limit(40.0) == 1.0 and shift_for_limit(600.0) == 20.0


def test_the_per_problem_rows_give_size_status_values_gap_and_the_ratio_to_the_fastest() -> None:
    model = {"model": {"rows": 12, "cols": 30, "nonzeros": 95}}
    records = [stored_run("p1", "A", time_s=2.0, nodes=7, extra={**model, "peak_rss_mb": 812.25}),
               stored_run("p1", "B", time_s=5.0),
               stored_run("p1", "C", status="feasible", objective=110.0, bound=88.0,
                          time_s=20.0, nodes=40),
               stored_run("p1", "H", exact=False, status="feasible", objective=120.0,
                          time_s=0.5)]  # a heuristic: listed last, no ratio to a proof
    rows = problem_rows(cases(analyse(records)), noise=1.2)
    assert rows[0][:7] == ["p1", "paper", "11 x 1", 12, 30, 95, "medium"]
    assert rows[0][7:] == ["A", "optimal", "2", "-", 7, "812.2", "100", "100", "0 %", "0 %",
                           1, "fastest"]
    assert rows[1][7:] == ["B", "optimal", "5", "-", 1, "-", "100", "100", "0 %", "0 %", 1,
                           "2.5x"]  # B recorded no peak memory
    # C: gap |110 - 88| / 110 = 20 %, 10 % off the best known 100; unsolved, so no ratio
    assert rows[2][7:] == ["C", "feasible", "20", "-", 40, "-", "110", "88", "20 %", "10 %", 1,
                           ""]
    assert rows[1][:7] == [""] * 7
    assert rows[3][7] == "H" and rows[3][-1] == ""


def test_the_header_gives_the_provenance_of_each_sweep(tmp_path: Path) -> None:
    store = tmp_path / "runs.sqlite"
    provenance = {"commit": "0123abc", "sweep_sha256": "f" * 64, "jobs": 2,
                  "solvers": {"G": {"version": "g 1.0", "licence": "size-limited"}},
                  "start": {"load": [1.0, 0.5, 0.2], "calibration_s": [0.1, 0.11, 0.12]}}
    with Store(store) as s:
        sweep = s.begin_sweep("2026-12-22T12:00", "aar-opt bench hard.toml --store x", "[]",
                              "{}", provenance)
        s.insert(stored_run("p1", "G"))
        s.end_sweep(sweep, "2026-12-22T12:10", {"planned": 1, "done": 1, "skipped": 0,
                                                 "failed": 0, "lost": 0},
                    {"load": [2.0, 1.0, 0.5], "calibration_s": [0.2]})
        records, sweeps = s.records(), s.sweeps()
    text = "\n".join(header_lines(records, sweeps, "aar-opt report --store x -o y"))
    assert "| 1 | 2026-12-22T12:00 | 2026-12-22T12:10 | 1 | 0123abc | ffffffffffff | 2 | " \
           "1.00 | 2.00 | 110 ms (100–120) | 200 ms (200–200) |" in text
    assert "`G` 1, size-limited licence" in text
    assert "time limit 20 s" in text and "solver seeds 0" in text
    report = write_report(store, tmp_path / "out").read_text()
    assert "## Summary of the exact solvers" in report and "## Per-problem results" in report


def test_a_store_without_provenance_says_not_recorded() -> None:
    sweeps = [{"id": 1, "started_at": "2026-12-01", "finished_at": None, "done": 3,
               "command": "aar-opt bench old.toml", "provenance": None, "sweep": "[]"}]
    text = "\n".join(header_lines([stored_run("p1", "A")], sweeps, ""))
    assert "| 1 | 2026-12-01 | - | 3 | not recorded | not recorded | not recorded |" in text


def test_a_bound_that_cuts_off_a_valid_schedule_is_flagged() -> None:
    from aar_opt.options import Objective
    from aar_opt.report.analysis import invalid_bounds

    fuel = Objective.MEAN_FUEL  # maximised: a bound must not fall below a schedule's value
    records = [stored_run("p1", "A", kind=fuel, objective=880.0),
               stored_run("p1", "B", kind=fuel, status="time_limit_no_solution", objective=None,
                          bound=5e-7, time_s=40.0),
               stored_run("p1", "C", kind=fuel, status="feasible", objective=870.0,
                          bound=880.0 * (1 - 1e-7), time_s=40.0),  # within the tolerance
               stored_run("p2", "A", objective=100.0),  # minimised: a lower bound above 100
               stored_run("p2", "B", status="feasible", objective=120.0, bound=101.0)]
    flagged = {(r.record.instance_name, r.method) for r in invalid_bounds(analyse(records))}
    assert flagged == {("p1", "B"), ("p2", "B")}


def test_the_memory_section_gives_each_methods_median_and_largest_peak() -> None:
    records = [stored_run("p1", "A", extra={"peak_rss_mb": 300.0}),
               stored_run("p2", "A", n=500, extra={"peak_rss_mb": 900.0}),
               stored_run("p3", "A", extra={"peak_rss_mb": 400.0}),
               stored_run("p1", "B", extra={"peak_rss_mb": 250.0}),
               stored_run("p2", "B")]  # stored before the peak was measured: left out
    lines = "\n".join(memory_section(analyse(records))).splitlines()
    (a,) = [line for line in lines if line.startswith("| A |")]
    (b,) = [line for line in lines if line.startswith("| B |")]
    assert a == "| A | 3 | 400 | 900 | p2 (500 x 1), total_time, fixed, capacity on |"
    assert b == "| B | 1 | 250 | 250 | p1 (11 x 1), total_time, fixed, capacity on |"
    assert memory_section(analyse([stored_run("p1", "A")])) == []
