"""Report statistics against hand-computed values, and the report files written from a store."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from aar_opt.bench.record import RunRecord
from aar_opt.bench.store import Store
from aar_opt.cli import main
from aar_opt.report.analysis import analyse, best_known, disagreements
from aar_opt.report.cases import profile
from aar_opt.report.metrics import (
    counted_time_s,
    performance_profile,
    primal_gap,
    shifted_geomean,
)
from tests.helpers import stored_run


def test_shifted_geomean_by_hand() -> None:
    # exp(mean(log(t + 10))) - 10 = (11 * 20 * 110) ** (1/3) - 10
    assert shifted_geomean([1.0, 10.0, 100.0]) == pytest.approx(24200 ** (1 / 3) - 10)
    assert shifted_geomean([2.0, 8.0], shift_s=0.0) == pytest.approx(4.0)
    assert shifted_geomean([5.0]) == pytest.approx(5.0)
    assert math.isnan(shifted_geomean([]))
    with pytest.raises(ValueError, match="finite"):
        shifted_geomean([1.0, math.inf])


def test_counted_time_puts_unsolved_runs_at_the_limit() -> None:
    assert counted_time_s(True, 3.0, 20.0) == 3.0
    assert counted_time_s(True, 25.0, 20.0) == 20.0
    assert counted_time_s(False, 3.0, 20.0) == 20.0
    assert counted_time_s(False, None, None) == math.inf


def test_performance_profile_by_hand() -> None:
    # problem  A    B      ratios A, B
    # p1       1    2      1, 2
    # p2       4    2      2, 1
    # p3       3    inf    1, inf
    # p4       inf  inf    inf, inf   (counted, never reached)
    times = [[1.0, 2.0], [4.0, 2.0], [3.0, math.inf], [math.inf, math.inf]]
    prof = performance_profile(times)
    inf = math.inf
    assert np.array_equal(prof.ratios, np.array([[1, 2], [2, 1], [1, inf], [inf, inf]]))
    assert np.array_equal(prof.taus, [1.0, 2.0])
    assert np.array_equal(prof.rho, [[0.5, 0.25], [0.75, 0.5]])
    assert np.array_equal(prof.at(1.5), [0.5, 0.25])
    assert np.array_equal(prof.at(1e9), [0.75, 0.5])
    assert np.array_equal(prof.at(math.inf), [0.75, 0.5])  # solved at all


def test_primal_gap_by_hand() -> None:
    assert primal_gap(110.0, 100.0) == pytest.approx(0.1)
    assert primal_gap(None, 100.0) is None


def _example() -> list[RunRecord]:
    return [
        # solver X: solved in 2 s and 8 s, killed on the third: counted 2, 8, 20 (the limit)
        stored_run("p1", "X", time_s=2.0), stored_run("p2", "X", time_s=8.0),
        stored_run("p3", "X", status="time_limit", objective=None),
        # solver Y: 4 s, 4 s, and a feasible (unproved) 150 at the limit on p3
        stored_run("p1", "Y", time_s=4.0), stored_run("p2", "Y", time_s=4.0),
        stored_run("p3", "Y", status="feasible", objective=150.0, time_s=20.0,
                trace=[[1.0, 200.0, math.nan], [10.0, 150.0, math.nan]]),
        # a heuristic: never in the profile, gap 0.5 against the best known 100 on p1
        stored_run("p1", "H", exact=False, status="feasible", objective=150.0, time_s=0.01),
    ]


def test_analysis_of_the_example() -> None:
    runs = analyse(_example())
    assert best_known(_example())[("p1", "total_time", "fixed", True)] == 100.0
    counted = {(r.method, r.record.instance_name): r.counted_s for r in runs}
    assert counted[("X", "p3")] == 20.0 and counted[("Y", "p3")] == 20.0
    assert counted[("X", "p1")] == 2.0
    gaps = {(r.method, r.record.instance_name): r.gap_to_best for r in runs}
    assert gaps[("H", "p1")] == pytest.approx(0.5) and gaps[("X", "p3")] is None
    names, prof = profile(runs)
    assert names == ["X", "Y"]
    # ratios: p1 X 1, Y 2; p2 X 2, Y 1; p3 both unsolved
    assert np.array_equal(prof.at(1.0), [1 / 3, 1 / 3])
    assert np.array_equal(prof.at(2.0), [2 / 3, 2 / 3])
    assert not disagreements(runs)
    wrong = disagreements(analyse([*_example(), stored_run("p1", "Z", objective=101.0),
                                   stored_run("p2", "Z", status="infeasible", objective=None)]))
    assert [(r.method, r.record.instance_name) for r in wrong] == [("Z", "p1"), ("Z", "p2")]


def test_profile_counts_each_problem_once_at_its_median_over_seeds() -> None:
    runs = analyse([
        # X: p1 over seeds 0-2 in 1, 9 and 2 s (median 2 s); Y: p1 once in 4 s
        *(stored_run("p1", "X", time_s=t, seed=k) for k, t in enumerate([1.0, 9.0, 2.0])),
        stored_run("p1", "Y", time_s=4.0),
        # p2: X proves seed 0 in 1 s, runs out of time on seed 1: not solved; Y 3 s
        stored_run("p2", "X", time_s=1.0),
        stored_run("p2", "X", status="feasible", objective=110.0, time_s=20.0, seed=1),
        stored_run("p2", "Y", time_s=3.0),
    ])
    names, prof = profile(runs)
    assert names == ["X", "Y"] and prof.ratios.shape == (2, 2)
    # p1: X 1 (2 s), Y 2 (4 s); p2: X unsolved, Y 1
    assert np.array_equal(prof.at(1.0), [0.5, 0.5])
    assert np.array_equal(prof.at(2.0), [0.5, 1.0])
    assert np.array_equal(prof.at(math.inf), [0.5, 1.0])


def test_report_files_and_numbers(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    store = tmp_path / "r.sqlite"
    with Store(store) as s:
        for record in _example():
            s.insert(record)
    assert main(["report", "--store", str(store), "-o", str(tmp_path / "out")]) == 0
    assert "report.md" in capsys.readouterr().out
    out = tmp_path / "out"
    slug = "total-time-fixed-capacity-on"
    assert not (out / f"profile-{slug}.png").exists()  # 3 problems: the table alone
    for name in ("report.md", f"time_vs_size-{slug}.png",
                 f"gap_vs_size-{slug}.png", "fuel_indexes.png"):
        assert (out / name).stat().st_size > 0, name
    text = (out / "report.md").read_text()
    # the summary's shift is 2.5 % of the 20 s limit, 0.5 s: X counts 2, 8 and 20 (killed):
    # (2.5 * 8.5 * 20.5) ** (1/3) - 0.5 = 7.08; Y 4, 4 and 20 (unproved): 6.96, the best;
    # X scaled 7.08 / 6.96 = 1.02. X failed once, Y left one problem unsolved
    assert "with shift 0.5 s" in text
    assert "| Y | 3 | 2 | 1 | 0 | 6.96 | 1 |  |" in text
    assert "| X | 3 | 2 | 0 | 1 | 7.08 | 1.02 | within noise of Y |" in text  # 1.02 < 1.25
    assert "| X | 0.333 | 0.667 | 0.667 | 0.667 | 0.667 |" in text
    # anytime: the runs without a trace are left out, but for X's killed run on p3, which
    # counts as never holding an incumbent (gap 1 for the 20 s limit). Y on p3 (best known
    # 150): gap 1 on [0, 1), 50/200 on [1, 10), 0 after: 1 + 2.25 = 3.25 s; no bound: 20 s;
    # over the 20 s limit: 1 and 1 for X, 0.1625 and 1 for Y
    assert "| X | 1 | 0 | 1 | 1 | - | - | 0/1 | 0/1 |" in text
    assert "| Y | 1 | 1 | 0.163 | 1 | 1 | - | 0/1 | 0/1 |" in text  # no bound: no gap report
    lines = (out / "anytime.csv").read_text().splitlines()
    assert lines[0].startswith("run_id,solver,instance,") and len(lines) == 3
    assert "3 runs" not in text and "1 runs crashed, were killed" in text
    assert main(["report", "--store", str(store), "-o", str(out), "--format", "html"]) == 0
    page = (out / "report.html").read_text()
    assert "<table>" in page and f'<img src="time_vs_size-{slug}.png"' in page


def test_report_without_traces_says_so(tmp_path: Path) -> None:
    store = tmp_path / "r.sqlite"
    with Store(store) as s:
        s.insert(stored_run("p1", "X"))  # as stored before traces were kept
    main(["report", "--store", str(store), "-o", str(tmp_path)])
    assert "No run in this store has a trace" in (tmp_path / "report.md").read_text()
    assert (tmp_path / "anytime.csv").read_text().count("\n") == 1  # the header


def test_report_bad_input(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["report", "--store", str(tmp_path / "none.sqlite"), "-o", "x"]) == 2
    assert "no such file" in capsys.readouterr().err
    Store(tmp_path / "empty.sqlite").close()
    assert main(["report", "--store", str(tmp_path / "empty.sqlite"), "-o", "x"]) == 2
    assert "holds no run" in capsys.readouterr().err
