"""Incumbent and bound over time on each problem some exact solver left open: the figure an
optimality-gap report is read from.

One figure per problem labelled ``medium`` or ``hard`` (:func:`aar_opt.report.cases.
difficulty`), at most :data:`MAX_FIGURES` a report (the largest first): per exact solver, the
trace of its median run (:attr:`aar_opt.report.cases.Case.typical`) as two step curves in its
colour, the incumbent solid and the bound dashed, over log time up to the limit, in the
objective's own units, a large marker where the run ended (filled when it proved its result),
and the best known value as a grey line; the y axis holds the incumbents and the bounds
near them, and the legend gives an unproved run's final incumbent and bound. A run with no
trace record (killed, crashed) is named
in the legend as such. Traces read from a solver's log say so with their time step.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from aar_opt.bench.record import SOLVED_STATUSES
from aar_opt.report import plots
from aar_opt.report.analysis import Group
from aar_opt.report.anytime_plots import curve_times, log_note, noted
from aar_opt.report.cases import EASY, Case, difficulty
from aar_opt.solvers.trace import TracePoint

MAX_FIGURES = 40  # one per open problem; the hard set has about that many
BOUND_REACH = 0.25  # bounds further than this share of the values from the best known: off
# the axes


def step_values(trace: Sequence[TracePoint], times_s: np.ndarray, field: str) -> np.ndarray:
    """The trace's ``field`` (``incumbent`` or ``bound``) held from each record on, at each
    of ``times_s``; NaN before the first record and where the record has none."""
    values = np.full(len(times_s), np.nan)
    for point in sorted(trace, key=lambda p: p.t_s):
        value = getattr(point, field)
        values[times_s >= point.t_s] = value
    return values


def _end(case: Case) -> tuple[float, float, bool]:
    """Where the typical run ended: the end of its solve (s), its last incumbent (NaN for
    none), whether it proved its result."""
    r = case.typical.record
    trace = r.trace
    end_s = r.solve_s if r.solve_s is not None else max((p.t_s for p in trace),
                                                         default=math.nan)
    incumbent = next((p.incumbent for p in sorted(trace, key=lambda p: -p.t_s)
                      if math.isfinite(p.incumbent)), math.nan)
    return end_s, incumbent, r.status in SOLVED_STATUSES


def make_incumbent_bound_figure(found: Sequence[Case], best: float | None, title: str,
                                styles: plots.Styles, unit: str) -> Figure:
    """The figure of one problem's exact cases ``found`` (see the module docstring)."""
    limit = max(c.typical.record.time_limit_s or 1.0 for c in found)
    first = min((p.t_s for c in found for p in c.typical.record.trace if p.t_s > 0),
                default=math.inf)
    times = curve_times(limit, first)
    by_method: dict[str, Case] = {}
    for case in found:  # a solver's traced runs where it has both kinds
        name = plots.without_untraced(case.method)
        if name not in by_method or case.typical.record.traced:
            by_method[name] = case
    window = value_window(found, best)

    def prepare(axes: Axes) -> None:
        _axes(axes, times, best, unit)
        if window is None:
            axes.text(0.5, 0.5, "no incumbent and no bound recorded", ha="center",
                      va="center", transform=axes.transAxes)
            axes.set_yticks([])
        else:
            axes.set_ylim(*window)

    figure, panels = plots.paged_figure(
        styles, by_method, prepare,
        lambda axes, name, k, of: _draw(axes, by_method[name], name, times, styles.of(name)))
    return plots.finish_paged(figure, panels, title, "time since the solve started (s); "
                              "solid: incumbent, dashed: bound, grey: best known;\nlarge "
                              "marker: the solve's end (filled: proved)")


def value_window(found: Sequence[Case], best: float | None) -> tuple[float, float] | None:
    """The y range of a figure: every incumbent and the best known value, and the bounds
    within :data:`BOUND_REACH` of the best known (a weak bound far off would flatten the
    curves; the legend gives its final value), with a margin; ``None`` with no value."""
    incumbents = [p.incumbent for c in found for p in c.typical.record.trace
                  if math.isfinite(p.incumbent)]
    anchor = [*incumbents, *([best] if best is not None else [])]
    bounds = [p.bound for c in found for p in c.typical.record.trace if math.isfinite(p.bound)]
    if anchor:
        scale = max(abs(v) for v in anchor) or 1.0
        centre = best if best is not None else incumbents[0]
        bounds = [b for b in bounds if abs(b - centre) <= BOUND_REACH * scale]
    values = anchor + bounds
    if not values:
        return None
    low, high = min(values), max(values)
    margin = max(high - low, 1e-3 * max(abs(low), abs(high), 1.0)) * 0.08
    return low - margin, high + margin


def _axes(axes: Axes, times: np.ndarray, best: float | None, unit: str) -> None:
    axes.set_xscale("log")
    axes.set_xlim(float(times[0]), float(times[-1]))
    axes.set_ylabel(f"objective ({unit})", fontsize=8)
    axes.grid(alpha=0.3, which="both")
    if best is not None:
        axes.axhline(best, color="0.6", linewidth=0.8, label="_best known")


def _draw(axes: Axes, case: Case, name: str, times: np.ndarray, style: plots.Style) -> None:
    r = case.typical.record
    label = noted(name, log_note(r.solver, r.time_limit_s or 0.0))
    if not r.trace:
        axes.plot([], [], color=style.colour, marker=style.marker,
                  label=f"{label}: {r.status}, no trace record")
        return
    incumbent = step_values(r.trace, times, "incumbent")
    bound = step_values(r.trace, times, "bound")
    end_s, end_value, proved = _end(case)
    last_bound = next((p.bound for p in sorted(r.trace, key=lambda p: -p.t_s)
                       if math.isfinite(p.bound)), math.nan)
    values = "" if proved else (f", incumbent {_value(end_value)}, bound "
                                f"{_value(last_bound)}")
    axes.step(times, incumbent, where="post", color=style.colour, linewidth=1.4,
              marker=style.marker, markersize=3, markevery=plots.mark_every(len(times), 0, 1),
              label=f"{label}: {'proved' if proved else r.status} at {end_s:.3g} s{values}")
    axes.step(times, bound, where="post", color=style.colour, linewidth=1.0, linestyle="--",
              label="_bound")
    if math.isfinite(end_value):
        plots.end_marker(axes, min(max(end_s, float(times[0])), float(times[-1])), end_value,
                         style, proved)


def _value(value: float) -> str:
    return "none" if not math.isfinite(value) else f"{value:.5g}"


def _title(case: Case, label: str) -> str:
    r = case.runs[0].record
    return (f"{r.instance_name} ({r.n_receivers} x {r.n_tankers}, {label}): "
            f"{r.objective_kind}, {r.order}, capacity {'on' if r.capacity else 'off'}")


def _unit(objective: str) -> str:
    return "kg" if "fuel" in objective else "s"


def open_problem_figures(settings: Sequence[tuple[str, list[Case]]], out: Path,
                         styles: plots.Styles) -> list[str]:
    """The report section: one figure per open problem, written into ``out``."""
    chosen: list[tuple[Group, list[Case], str]] = []
    for _, found in settings:
        labels = difficulty(found)
        by_problem: dict[Group, list[Case]] = {}
        for case in found:
            if case.exact:
                by_problem.setdefault(case.problem, []).append(case)
        chosen += [(problem, mine, labels[problem]) for problem, mine in by_problem.items()
                   if labels.get(problem, EASY) != EASY]
    lines = ["## Incumbent and bound over time on the open problems", ""]
    if not chosen:
        return [*lines, "Every exact solver proved every problem: no open problem to draw.",
                ""]
    chosen.sort(key=lambda item: (-item[1][0].runs[0].record.n_receivers, item[0]))
    shown = chosen[:MAX_FIGURES]
    lines += [
        f"One figure per problem that some exact solver left open ({len(chosen)}; "
        + (f"the {MAX_FIGURES} largest drawn; " if len(chosen) > MAX_FIGURES else "")
        + "largest first): per solver its median run's incumbent (solid) and bound (dashed) "
        "over log time up to the limit, a large marker where the run ended (filled when it "
        "proved its result), the best known value in grey. A trace read from a solver's log "
        "names its time step in the legend.", "",
    ]
    for k, (_, mine, label) in enumerate(shown, start=1):
        best = mine[0].runs[0].best
        name = f"incumbent_bound-{k}.png"
        title = _title(mine[0], label)
        plots.save(make_incumbent_bound_figure(
            mine, best, title, styles, _unit(mine[0].runs[0].record.objective_kind)), out / name)
        lines += [f"![incumbent and bound over time, {title}]({name})", ""]
    return lines
