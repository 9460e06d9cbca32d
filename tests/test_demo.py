"""The demo on a reduced registry: report, figure, unavailable solvers, exit status."""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path

import pytest

from aar_opt.cli import main
from aar_opt.instance_format import load_instance
from aar_opt.solvers import registry
from tests.helpers import plugin_path


@pytest.fixture(autouse=True)
def _fresh_solver_cache() -> Iterator[None]:
    registry.get_solver.cache_clear()
    yield
    registry.get_solver.cache_clear()


@pytest.fixture
def small_registry(monkeypatch: pytest.MonkeyPatch) -> dict[str, str]:
    """The fast solvers of the registry plus one whose module does not exist."""
    solvers = {name: registry.SOLVERS[name] for name in ("bnb", "dp", "greedy", "random")}
    solvers["absent"] = "aar_opt.solvers.no_such_module:Nothing"
    monkeypatch.setattr(registry, "SOLVERS", solvers)
    return solvers


def test_demo_writes_report_and_figure(tmp_path: Path, small_registry: dict[str, str],
                                       capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["demo", "-o", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "absent unavailable: cannot be loaded" in out
    instance = load_instance(tmp_path / "instance.json")
    assert instance.name == "paper-n11-k1-s0" and instance.n_receivers == 11
    rows = json.loads((tmp_path / "runs.json").read_text())
    # bnb and dp: three objectives (dp in the fixed order with capacity off, its only
    # setting), greedy once, random with seeds 0-6
    assert sorted((r["solver"], r["objective_kind"], r["seed"]) for r in rows) == sorted(
        [(s, o, 0) for s in ("bnb", "dp") for o in ("total_time", "mean_fuel", "min_fuel")]
        + [("greedy", "total_time", 0)] + [("random", "total_time", s) for s in range(7)])
    assert all(r["valid"] is True and r["status"] in ("optimal", "feasible") for r in rows)
    assert {r["capacity"] for r in rows if r["solver"] == "dp"} == {False}
    assert {r["capacity"] for r in rows if r["solver"] != "dp"} == {True}
    # every row keeps its trace, closed by its end state
    assert all(r["trace"] and r["trace"][-1][1] == r["objective"] for r in rows)
    # the random baseline never beats the exact optimum of dp on its own objective
    best_fuel = next(r["mean_fuel_kg"] for r in rows
                     if r["solver"] == "dp" and r["objective_kind"] == "mean_fuel")
    assert max(r["mean_fuel_kg"] for r in rows if r["solver"] == "random") <= best_fuel + 1e-6
    report = (tmp_path / "report.md").read_text()
    assert "| absent | cannot be loaded" in report
    assert "| random s6 | fixed | on | feasible | yes |" in report
    assert (tmp_path / "fuel_indexes.png").stat().st_size > 10_000
    assert (tmp_path / "gap_over_time.png").stat().st_size > 10_000
    assert "where the trace comes from: bnb callbacks" in report


def test_demo_exits_0_with_a_relaxation_bound(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                              capsys: pytest.CaptureFixture[str]) -> None:
    """highs-lp answers with a bound and no schedule: that is its result, not a failure."""
    monkeypatch.setattr(registry, "SOLVERS", {name: registry.SOLVERS[name]
                                              for name in ("greedy", "highs-lp")})
    assert main(["demo", "-o", str(tmp_path)]) == 0
    rows = json.loads((tmp_path / "runs.json").read_text())
    assert {(r["solver"], r["status"]) for r in rows} == {("greedy", "feasible"),
                                                          ("highs-lp", "bound")}
    capsys.readouterr()


def test_demo_exits_1_when_a_run_is_invalid(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                           capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setenv("PYTHONPATH", plugin_path())
    plugin = "tests.harness_solvers:Miscounting"
    monkeypatch.setattr(registry, "SOLVERS", {"greedy": registry.SOLVERS["greedy"],
                                              plugin: plugin})
    assert main(["demo", "-o", str(tmp_path)]) == 1
    rows = json.loads((tmp_path / "runs.json").read_text())
    assert {(r["solver"], r["status"]) for r in rows} == {("greedy", "feasible"),
                                                          (plugin, "error")}
    assert f"| {plugin} | fixed | on | error | no |" in (tmp_path / "report.md").read_text()
    capsys.readouterr()
