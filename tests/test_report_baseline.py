"""The report's comparison of a store with a baseline store of the same sweep, on hand-made
stores whose ratios and counts are worked out in the comments."""

from __future__ import annotations

from pathlib import Path

import pytest

from aar_opt.bench.record import RunRecord
from aar_opt.bench.store import Store
from aar_opt.cli import main
from aar_opt.report.analysis import analyse
from aar_opt.report.baseline import DIFFERS, OPEN, SAME, pairs
from aar_opt.report.build import write_report
from tests.helpers import stored_run


def _seeds(instance: str, solver: str, times_s: list[float], **kw: object) -> list[RunRecord]:
    return [stored_run(instance, solver, time_s=t, seed=k, **kw)  # type: ignore[arg-type]
            for k, t in enumerate(times_s)]


def _before() -> list[RunRecord]:
    return [
        *_seeds("a", "bnb", [2.0, 2.2, 2.4]),
        stored_run("b", "bnb", time_s=1.0),
        stored_run("c", "bnb", time_s=1.0),
        stored_run("d", "bnb", time_s=1.0),
        stored_run("e", "bnb", time_s=1.0),
        stored_run("f", "bnb", status="infeasible", objective=None, time_s=1.0),
    ]


def _now() -> list[RunRecord]:
    return [
        # a: faster beyond the noise, the ranges 1.05-1.15 and 2.1-2.3 apart: 1.1 / 2.2
        *_seeds("a", "bnb", [1.0, 1.1, 1.2]),
        # b: another optimum, 101 against 100: differs
        stored_run("b", "bnb", objective=101.0, time_s=1.0),
        # c: open now (feasible at the limit): no time ratio
        stored_run("c", "bnb", status="feasible", objective=100.0, time_s=20.0),
        # d: 1.1 s against 1 s, single runs under a 1.25 noise ratio: within the noise
        stored_run("d", "bnb", time_s=1.1),
        # e: 3 s against 1 s: slower beyond the noise
        stored_run("e", "bnb", time_s=3.0),
        # f: infeasible in both: the same result
        stored_run("f", "bnb", status="infeasible", objective=None, time_s=0.5),
        # a method the baseline never ran: not compared
        stored_run("a", "highs", time_s=5.0),
    ]


def test_pairs_match_results_and_time_ratios() -> None:
    # g: seed 0 as before, 1 s; seeds 1 and 2, which the baseline lacks, 5 s: compared on
    # seed 0 alone, 1x
    now = [*_now(), *_seeds("g", "bnb", [1.0, 5.0, 5.0])]
    before = [*_before(), stored_run("g", "bnb", time_s=1.0)]
    found = {p.now.typical.record.instance_name: p
             for p in pairs(analyse(now), analyse(before), 1.25)}
    assert sorted(found) == ["a", "b", "c", "d", "e", "f", "g"]
    assert {name: p.result for name, p in found.items()} == {
        "a": SAME, "b": DIFFERS, "c": OPEN, "d": SAME, "e": SAME, "f": SAME, "g": SAME}
    assert found["g"].ratio == pytest.approx(1.0) and len(found["g"].now.runs) == 1
    assert found["a"].ratio == pytest.approx(0.5) and not found["a"].noisy
    assert found["c"].ratio is None and not found["c"].noisy
    assert found["d"].ratio == pytest.approx(1.1) and found["d"].noisy
    assert found["e"].ratio == pytest.approx(3.0) and not found["e"].noisy
    assert found["f"].ratio == pytest.approx(0.5)


def _store(path: Path, records: list[RunRecord]) -> Path:
    with Store(path) as store:
        for record in records:
            store.insert(record)
    return path


def test_report_section_against_a_baseline(tmp_path: Path) -> None:
    now = _store(tmp_path / "now.sqlite", _now())
    before = _store(tmp_path / "before.sqlite", _before())
    text = write_report(now, tmp_path / "out", baseline=before).read_text()
    assert "## Against the baseline store" in text
    # 6 problems: 4 the same, 1 differs, c open; proved before 6, now 5; 5 timed
    # (a b d e f): ratios 0.5, 1, 1.1, 3, 0.5, geometric mean (0.5 * 1.1 * 3 * 0.5) ** (1/5);
    # within the noise (the store's own ratio, 1.2 from a's seeds) b (1 against 1) and d
    # (1.1); faster beyond it a and f; slower e
    mean = (0.5 * 1.0 * 1.1 * 3.0 * 0.5) ** (1 / 5)
    row = (f"| bnb | total_time, fixed, capacity on | 6 | 4 | 1 | 6 | 5 | 5 | {mean:.3g} | "
           "0.5–3 | 2 | 2 | 1 |")
    assert row in text
    # listed: b (differs) and e (slower); not a, d or f
    assert "| b | bnb | total_time, fixed, capacity on | differs | 100 | 101 |" in text
    assert "| e | bnb | total_time, fixed, capacity on | same | 100 | 100 | 1 | 1 | 3 | 1 | 3x |" \
        in text
    assert "| d | bnb |" not in text.split("## Against the baseline store")[1].split("##")[0]
    assert "highs" not in text.split("## Against the baseline store")[1].split("\n## ")[0]
    plain = write_report(now, tmp_path / "plain").read_text()
    assert "## Against the baseline store" not in plain


def test_a_missing_baseline_is_named(tmp_path: Path) -> None:
    now = _store(tmp_path / "now.sqlite", _now())
    with pytest.raises(ValueError, match="nowhere.sqlite: no such store"):
        write_report(now, tmp_path / "out", baseline=tmp_path / "nowhere.sqlite")


def test_cli_report_with_a_baseline(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    now = _store(tmp_path / "now.sqlite", _now())
    before = _store(tmp_path / "before.sqlite", _before())
    out = tmp_path / "out"
    assert main(["report", "--store", str(now), "-o", str(out), "--baseline", str(before)]) == 0
    text = (out / "report.md").read_text()
    assert "## Against the baseline store" in text
    # the header's command rebuilds the report with its baseline
    assert f"--baseline {before}" in text
    assert main(["report", "--store", str(now), "-o", str(out),
                 "--baseline", str(tmp_path / "nowhere.sqlite")]) == 2
    assert "nowhere.sqlite: no such store" in capsys.readouterr().err
