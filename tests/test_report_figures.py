"""The report's figures, checked on the matplotlib objects they are drawn from: at most 8
series an axes, each in its own colour and marker, one style per method across a report,
legends outside the axes, exact solvers apart from heuristics; profiles end at the unsolved
edge and are drawn over 5 problems or more; fuel bars from zero; sizes drawn as they are; a
traced and an untraced run of one solver are one series; quartile bands only over 3 runs or
more; per-problem curves mark where each run ended and say when their trace is a log's.

Figures are caught where they are written (``plots.save``), so that every test goes through
the functions the report calls.
"""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from matplotlib.collections import Collection, PathCollection, PolyCollection
from matplotlib.colors import to_hex, to_rgb
from matplotlib.container import BarContainer
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from aar_opt.bench.record import RunRecord
from aar_opt.bench.store import Store
from aar_opt.report import anytime_plots, plots
from aar_opt.report.analysis import analyse
from aar_opt.report.anytime import measure_all, problem_figure
from aar_opt.report.bound_curves import make_incumbent_bound_figure, step_values, value_window
from aar_opt.report.build import write_report
from aar_opt.report.cases import cases
from aar_opt.report.metrics import performance_profile
from aar_opt.solvers.registry import SOLVERS, get_solver
from tests.helpers import stored_run

EXACT = ("S01", "S02", "S03", "S04", "S05", "S06", "S07", "S08", "S09", "S10", "pulp-cbc",
         "ortools-scip")
HEURISTICS = ("H1", "H2")
SIZES = (10, 10, 20, 20, 40, 40)  # receivers of problems p1 ... p6
MAX_SERIES = 8  # the house style's limit per axes (STYLE.md)


@pytest.fixture
def drawn(monkeypatch: pytest.MonkeyPatch) -> Iterator[list[tuple[Figure, Path]]]:
    """Every figure written while the test runs, with its path."""
    found: list[tuple[Figure, Path]] = []
    original = plots.save

    def catch(figure: Figure, path: Path) -> Path:
        found.append((figure, path))
        return original(figure, path)

    monkeypatch.setattr(plots, "save", catch)
    yield found


def _untraced(record: RunRecord) -> RunRecord:
    """``record`` as a run made without trace callbacks (its own run id)."""
    return dataclasses.replace(record, run_id=record.run_id + "-untraced",
                               extra=json.dumps({**json.loads(record.extra), "trace": False}))


def _traced_run(instance: str, solver: str, j: int, n: int, **changes: Any) -> RunRecord:
    """``solver`` (the j-th) on ``instance``: an incumbent 50 % off at half its time, then
    the optimum 100, proved."""
    time_s = 1.0 + 0.5 * j + 0.1 * n
    return stored_run(instance, solver, time_s=time_s, n=n,
                      trace=[[time_s / 2, 150.0, 50.0], [time_s, 100.0, 100.0]], **changes)


def _twelve_solver_store(path: Path, problems: int = len(SIZES)) -> Path:
    """12 exact solvers and 2 heuristics on ``problems`` problems; S10 killed on p1 (no
    schedule there), an untraced run of S01 beside its traced one on p1."""
    with Store(path) as store:
        for i, n in enumerate(SIZES[:problems], start=1):
            instance = f"p{i}"
            for j, solver in enumerate(EXACT):
                if (solver, i) == ("S10", 1):
                    store.insert(stored_run(instance, solver, n=n, status="time_limit",
                                            objective=None))
                    continue
                store.insert(_traced_run(instance, solver, j, n))
            for j, solver in enumerate(HEURISTICS):
                store.insert(stored_run(instance, solver, exact=False, status="feasible",
                                        objective=110.0 + j, time_s=0.01, n=n,
                                        trace=[[0.01, 110.0 + j, math.nan]]))
        store.insert(_untraced(stored_run("p1", "S01", time_s=0.5, n=SIZES[0])))
    return path


def _look(handle: Any) -> tuple[str, str]:
    """(colour, marker) of a legend handle: a line, a scatter (its marker path) or bars."""
    if isinstance(handle, Line2D):
        return to_hex(handle.get_color()), f"line {handle.get_marker()}"
    if isinstance(handle, PathCollection):
        return (to_hex(tuple(np.asarray(handle.get_facecolor())[0])),
                f"scatter {np.asarray(handle.get_paths()[0].vertices).round(3).tolist()}")
    assert isinstance(handle, BarContainer), handle
    return to_hex(handle.patches[0].get_facecolor()), "bar"


def _method(label: str) -> str:
    """The method a legend entry names: ``pulp-cbc (log, 0.01 s): one run`` -> pulp-cbc."""
    return label.split(":")[0].split(" (")[0]


def _check_figure(figure: Figure) -> dict[str, tuple[str, str]]:
    """At most 8 series per axes, distinct colours and markers, every legend clear of every
    axes; returns each method's look."""
    figure.canvas.draw()
    renderer = figure.canvas.get_renderer()  # type: ignore[attr-defined]
    legends = [found for axes in figure.axes if (found := axes.get_legend()) is not None]
    looks: dict[str, tuple[str, str]] = {}
    for axes in figure.axes:
        handles, labels = axes.get_legend_handles_labels()
        assert len(labels) <= MAX_SERIES, labels
        seen = [_look(h) for h in handles]
        assert len({c for c, _ in seen}) == len(seen), labels
        assert len({m for _, m in seen}) == len(seen) or {m for _, m in seen} == {"bar"}
        looks.update(zip(map(_method, labels), seen, strict=True))
        box = axes.get_window_extent(renderer)
        for found in legends:
            assert not found.get_window_extent(renderer).overlaps(box), labels
    assert legends or not any(a.get_legend_handles_labels()[0] for a in figure.axes)
    return looks


def _data(line: Line2D) -> tuple[np.ndarray, np.ndarray]:
    return np.asarray(line.get_xdata()), np.asarray(line.get_ydata())


def _offsets(collection: Collection) -> np.ndarray:
    return np.asarray(collection.get_offsets())


def _series(figure: Figure) -> list[str]:
    return [label for axes in figure.axes for label in axes.get_legend_handles_labels()[1]]


def test_every_figure_of_a_report_is_clean(tmp_path: Path,
                                           drawn: list[tuple[Figure, Path]]) -> None:
    store = _twelve_solver_store(tmp_path / "r.sqlite")
    write_report(store, tmp_path / "out")
    colours: dict[str, str] = {}
    markers: dict[tuple[str, str], str] = {}  # by kind of figure and method
    for figure, path in drawn:
        looks = _check_figure(figure)
        if path.name == "fuel_indexes.png":  # the series are the two indexes; methods ticks
            for axes in figure.axes:
                ticks = {t.get_text() for t in axes.get_xticklabels()}
                assert ticks <= set(EXACT) or ticks <= set(HEURISTICS), ticks
            continue
        methods = set(looks)
        assert methods <= set(EXACT) or methods <= set(HEURISTICS), (path.name, methods)
        for method, (colour, marker) in looks.items():  # one look a method, every figure
            assert colours.setdefault(method, colour) == colour, (path.name, method)
            kind = marker.split()[0]
            assert markers.setdefault((kind, method), marker) == marker, (path.name, method)
        assert not any("untraced" in label for label in _series(figure)), path.name
    assert set(colours) == {*EXACT, *HEURISTICS}
    names = {path.name for _, path in drawn}
    slug = "total-time-fixed-capacity-on"
    for expected in (f"profile-{slug}.png", f"time_vs_size-{slug}.png",
                     f"gap_vs_size-{slug}-heuristics.png", f"gap_over_time-{slug}.png",
                     f"anytime_profile-{slug}.png", "gap_over_time-problem-1.png",
                     "fuel_indexes.png", "incumbent_bound-1.png"):  # p1 is open: S10 killed
        assert expected in names, sorted(names)


def test_profile_ends_at_the_unsolved_edge(tmp_path: Path,
                                           drawn: list[tuple[Figure, Path]]) -> None:
    # ratios A: 1, 2, 1, 1, 1; B: 2, 1, 4, inf, inf: the largest finite ratio is 4 and B
    # solved 3 of 5
    times = [[1.0, 2.0], [2.0, 1.0], [1.0, 4.0], [3.0, math.inf], [1.0, math.inf]]
    plots.profile_plot(["A", "B"], performance_profile(times), tmp_path / "p.png")
    (figure, _), = drawn
    figure.canvas.draw()
    (axes,) = figure.axes
    edge = axes.get_xlim()[1]
    ticks = {t.get_text(): t.get_position()[0] for t in axes.get_xticklabels()}
    assert ticks["unsolved"] == pytest.approx(edge)
    assert edge == pytest.approx(4.0 * plots.UNSOLVED_AT) and edge < 2 * 4.0
    ends = {line.get_label(): (_data(line)[0][-1], _data(line)[1][-1])
            for line in axes.get_lines() if not str(line.get_label()).startswith("_")}
    assert ends == {"A": (edge, 1.0), "B": (edge, 0.6)}


def test_fewer_than_five_problems_give_a_table_and_no_profile(
        tmp_path: Path, drawn: list[tuple[Figure, Path]]) -> None:
    store = _twelve_solver_store(tmp_path / "r.sqlite", problems=4)
    out = tmp_path / "out"
    write_report(store, out)
    assert not [p for p in out.glob("*.png") if "profile" in p.name]
    assert not [path for _, path in drawn if "profile" in path.name]
    text = (out / "report.md").read_text()
    assert "\n4 problems, fewer than 5: the table alone, no figure.\n" in text
    assert "primal integral over 4 problems, fewer than 5: the table alone, no figure." in text
    assert "| S01 | " in text.split("## Performance profiles")[1]


def test_fuel_bars_start_at_zero_and_print_close_values(
        tmp_path: Path, drawn: list[tuple[Figure, Path]]) -> None:
    plots.fuel_bars(["A", "B", "C"], [812.0, 813.5, 815.0], [900.0, 900.2, 901.0],
                    tmp_path / "f.png", "fuel")
    (figure, _), = drawn
    (axes,) = figure.axes
    assert axes.get_ylim()[0] == 0.0
    assert {"812.0", "813.5", "815.0", "900.0", "900.2", "901.0"} <= {
        t.get_text() for t in axes.texts}


def test_sizes_are_drawn_as_they_are(tmp_path: Path,
                                     drawn: list[tuple[Figure, Path]]) -> None:
    records = [_traced_run(f"q{n}-{k}", solver, j, n)
               for n in (100, 200) for k in range(3) for j, solver in enumerate(EXACT[:3])]
    plots.versus_size_plot(analyse(records), "time", tmp_path / "t.png")
    (figure, _), = drawn
    (axes,) = figure.axes
    scatters = [c for c in axes.collections if isinstance(c, PathCollection)]
    assert len(scatters) == 3
    for collection in scatters:
        assert sorted(_offsets(collection)[:, 0].tolist()) == [100.0] * 3 + [200.0] * 3
    assert f"{plots.DODGE_PT:g} pt apart" in axes.get_xlabel()


def test_a_run_without_a_schedule_sits_on_the_top_row(
        tmp_path: Path, drawn: list[tuple[Figure, Path]]) -> None:
    records = [stored_run("p1", "A"), stored_run("p1", "B", status="time_limit",
                                                 objective=None)]
    plots.versus_size_plot(analyse(records), "gap", tmp_path / "g.png")
    (figure, _), = drawn
    figure.canvas.draw()
    (axes,) = figure.axes
    ticks = {t.get_text(): t.get_position()[1] for t in axes.get_yticklabels()}
    points = {c.get_label(): _offsets(c)[:, 1].tolist() for c in axes.collections
              if isinstance(c, PathCollection)}
    assert points == {"A": [plots.GAP_FLOOR], "B (1 with no schedule)": [ticks["no schedule"]]}
    assert ticks["no schedule"] > 1.0


def test_a_traced_and_an_untraced_run_of_one_solver_are_one_series(
        tmp_path: Path, drawn: list[tuple[Figure, Path]]) -> None:
    records = [_traced_run("p1", "A", 0, 11), _untraced(_traced_run("p1", "A", 1, 11)),
               _traced_run("p2", "A", 0, 22), _traced_run("p1", "B", 2, 11)]
    plots.versus_size_plot(analyse(records), "time", tmp_path / "t.png")
    (figure, _), = drawn
    assert sorted(_series(figure)) == ["A", "B"]
    (a,) = [c for c in figure.axes[0].collections if c.get_label() == "A"]
    assert len(_offsets(a)) == 2  # the traced runs of A: p1 and p2


def test_quartiles_only_over_three_runs_or_more(tmp_path: Path,
                                                drawn: list[tuple[Figure, Path]]) -> None:
    times = np.geomspace(0.01, 10.0, 50)
    one, three = np.ones((1, 50)), np.vstack([np.ones(50), np.zeros(50), np.full(50, 0.5)])
    anytime_plots.gap_quartiles_plot({"A": one, "B": three}, times, tmp_path / "q.png", "q")
    (figure, _), = drawn
    (axes,) = figure.axes
    assert sorted(_series(figure)) == ["A: one run", "B: median, quartiles of 3 runs"]
    (band,) = [c for c in axes.collections if isinstance(c, PolyCollection)]
    line_b = next(line for line in axes.get_lines() if str(line.get_label()).startswith("B"))
    assert np.allclose(np.asarray(band.get_facecolor())[0][:3], to_rgb(str(line_b.get_color())))


def test_problem_figures_mark_the_end_and_the_log_traces(
        tmp_path: Path, drawn: list[tuple[Figure, Path]]) -> None:
    records = [stored_run("p1", "pulp-cbc", time_s=2.0,
                          trace=[[1.0, 150.0, 50.0], [2.0, 100.0, 100.0]]),
               stored_run("p1", "S01", status="feasible", objective=120.0, time_s=20.0,
                          trace=[[5.0, 120.0, 80.0], [20.0, 120.0, 80.0]])]
    problem_figure(measure_all(analyse(records)), tmp_path / "p.png", "p1")
    (figure, _), = drawn
    (axes,) = figure.axes
    assert sorted(_series(figure)) == ["S01: stopped at 20 s",
                                       "pulp-cbc (log, 0.01 s): proved at 2 s"]
    ends = sorted((float(_data(line)[0][0]), float(_data(line)[1][0]),
                   line.get_markerfacecolor() == "white")
                  for line in axes.get_lines() if len(_data(line)[0]) == 1)
    # pulp-cbc proved 100 (the best known) at 2 s: gap 0, filled; S01 stopped at the 20 s
    # limit holding 120: Berthold's gap 20 / 120, open
    assert ends == [(2.0, 0.0, False), (20.0, pytest.approx(20 / 120), True)]


def test_the_styles_hold_eight_methods_a_page() -> None:
    assert plots.MAX_SERIES == MAX_SERIES
    found = plots.Styles.ordered([f"E{i:02}" for i in range(11)], ["H1", "H2"])
    assert [len(page) for page in found.pages(found.index)] == [8, 3, 2]


def test_the_log_time_steps_cover_every_solver_traced_from_its_log() -> None:
    from_logs = {name for name in SOLVERS if get_solver(name).trace_source == "log"}
    assert set(anytime_plots.LOG_TIME_STEPS_S) == from_logs
    assert anytime_plots.log_note("ortools-scip", 20.0) == "log, 0.1 s"
    assert anytime_plots.log_note("ortools-scip", 300.0) == "log, 0.1 s; 1 s past 100 s"
    assert anytime_plots.log_note("highs", 20.0) == ""


def test_incumbent_and_bound_curves_hold_each_record_and_keep_far_bounds_off_the_axes() -> None:
    trace = [[1.0, math.nan, 300.0], [2.0, 150.0, 120.0], [4.0, 100.0, 100.0]]
    record = stored_run("p1", "A", time_s=4.0, trace=trace)
    times = np.array([0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 10.0])
    assert np.array_equal(step_values(record.trace, times, "incumbent"),
                          [np.nan, np.nan, np.nan, 150, 150, 100, 100], equal_nan=True)
    assert np.array_equal(step_values(record.trace, times, "bound"),
                          [np.nan, 300, 300, 120, 120, 100, 100], equal_nan=True)
    # a second solver stopped at 40 s with incumbent 90 and a far bound 400 (a weak LP)
    far = stored_run("p1", "B", status="feasible", objective=90.0, bound=400.0, time_s=20.0,
                     trace=[[5.0, 90.0, 400.0]])
    found = cases(analyse([record, far]))
    # values: incumbents 150, 100, 90, best 100, bounds within 25 % of 150 of 100: 120, 100;
    # 300 and 400 are off the axes; margin 8 % of 150 - 90
    low, high = value_window(found, 100.0)  # type: ignore[misc]
    assert (low, high) == (pytest.approx(90 - 4.8), pytest.approx(150 + 4.8))
    figure = make_incumbent_bound_figure(found, 100.0, "p1", plots.Styles.ordered(["A", "B"]),
                                         "s")
    labels = _series(figure)
    assert labels == ["A: proved at 4 s", "B: feasible at 20 s, incumbent 90, bound 400"]
    _check_figure(figure)
