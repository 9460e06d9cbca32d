"""Figures of the anytime view: primal gap over time, per problem and per method's quartiles.

Drawn as :mod:`aar_opt.report.plots` draws (matplotlib's object API on the Agg canvas, at most
:data:`~aar_opt.report.plots.MAX_SERIES` series a panel, each method in its report-wide
style, the legend right of the axes); time on a log axis up to the limit, from
:data:`FIRST_TIME_SHARE` of it or earlier when a run's first record comes earlier (down to
:data:`EARLIEST_TIME_SHARE`); gap from 0 to 1 (Berthold's gap function never leaves [0, 1]).
A series whose trace was read from a solver's log says so in its legend entry, with the
log's time step (:data:`LOG_TIME_STEPS_S`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from numpy.typing import NDArray

from aar_opt.report import plots
from aar_opt.report.plots import Styles

FloatArray = NDArray[np.float64]

FIRST_TIME_SHARE = 1e-4  # the curves start at this share of the time limit (a log axis)
EARLIEST_TIME_SHARE = 1e-7  # ... or before a first record, down to this share
CURVE_POINTS = 200  # sample times per curve: smooth enough at the figures' width
MIN_QUARTILE_RUNS = 3  # fewer runs have no quartiles worth shading
LOG_TIME_STEPS_S: dict[str, tuple[tuple[float, float], ...]] = {
    # (until s, step s): the clock a solver's log prints, for the solvers whose trace is read
    # from their log (trace_source "log"). CBC prints two decimals, "(2.63 seconds)"; SCIP's
    # five-character time cell reads "12.3s" below 100 s and "123s" from there on.
    "pulp-cbc": ((math.inf, 0.01),),
    "ortools-cbc": ((math.inf, 0.01),),
    "ortools-scip": ((100.0, 0.1), (math.inf, 1.0)),
}
OUTCOMES = ("proved", "stopped", "failed")  # how a run ended; only "proved" is filled


def log_note(solver: str, limit_s: float) -> str:
    """``"log, 0.1 s"``-style note for a solver whose trace is read from its log (the time
    steps reached within ``limit_s``), ``""`` for any other solver."""
    steps = LOG_TIME_STEPS_S.get(solver)
    if steps is None:
        return ""
    parts: list[str] = []
    since = 0.0
    for until, step in steps:
        if not parts:
            parts.append(f"{step:g} s")
        elif since < limit_s:
            parts.append(f"{step:g} s past {since:g} s")
        since = until
    return "log, " + "; ".join(parts)


def noted(method: str, note: str) -> str:
    """``method`` with ``note`` in its brackets: ``pulp-cbc (log, 0.01 s)``."""
    if not note:
        return method
    return f"{method[:-1]}; {note})" if method.endswith(")") else f"{method} ({note})"


def curve_times(limit_s: float, first_record_s: float = math.inf) -> FloatArray:
    """Log-spaced sample times (s) up to ``limit_s``, from :data:`FIRST_TIME_SHARE` of it or
    half ``first_record_s`` when that is earlier (not before :data:`EARLIEST_TIME_SHARE`)."""
    start = max(min(FIRST_TIME_SHARE * limit_s, first_record_s / 2),
                EARLIEST_TIME_SHARE * limit_s)
    return np.geomspace(start, limit_s, CURVE_POINTS)


@dataclass(frozen=True, slots=True)
class Curve:
    """One run's primal gap at a figure's sample times, and where the run ended: ``end_s``
    (s since the solve started) at gap ``end_gap``, its ``outcome`` one of
    :data:`OUTCOMES`; ``note`` says where its trace came from when that was a log."""

    method: str
    gaps: FloatArray
    end_s: float
    end_gap: float
    outcome: str
    note: str = ""


def _panel(axes: Axes, times_s: FloatArray) -> None:
    axes.set_xscale("log")
    axes.set_xlim(float(times_s[0]), float(times_s[-1]))
    axes.set_ylim(-0.02, 1.02)
    axes.set_ylabel("primal gap to the best known\n(Berthold)", fontsize=8)
    axes.grid(alpha=0.3, which="both")


def make_gap_curves_figure(curves: Sequence[Curve], times_s: FloatArray, title: str,
                           styles: Styles) -> Figure:
    """One step curve of the primal gap per method (``curves``: gap at each of ``times_s``),
    and a marker where the run ended: filled when it proved its result, open when it stopped
    (at the limit or failed)."""
    by_method = {c.method: c for c in curves}

    def draw(axes: Axes, name: str, k: int, of: int) -> None:
        c, style = by_method[name], styles.of(name)
        end_s = min(max(c.end_s, float(times_s[0])), float(times_s[-1]))
        axes.step(times_s, c.gaps, where="post", color=style.colour,
                  linestyle=style.linestyle, marker=style.marker,
                  markevery=plots.mark_every(len(times_s), k, of), markersize=3,
                  label=f"{noted(name, c.note)}: {c.outcome} at {c.end_s:.3g} s")
        plots.end_marker(axes, end_s, c.end_gap, style, c.outcome == "proved")

    figure, panels = plots.paged_figure(styles, by_method, lambda a: _panel(a, times_s), draw)
    return plots.finish_paged(figure, panels, title, "time since the solve started (s); "
                              "large marker: the solve's end (filled: proved)")


def gap_curves_plot(curves: Sequence[Curve], times_s: FloatArray, path: Path, title: str,
                    styles: Styles | None = None) -> Path:
    """:func:`make_gap_curves_figure` written to ``path`` (styles from the curves' methods
    by default)."""
    found = Styles.ordered(sorted(c.method for c in curves)) if styles is None else styles
    return plots.save(make_gap_curves_figure(curves, times_s, title, found), path)


def make_gap_quartiles_figure(runs_by_method: Mapping[str, FloatArray], times_s: FloatArray,
                              title: str, styles: Styles,
                              notes: Mapping[str, str] | None = None) -> Figure:
    """The primal gap over time per method; ``runs_by_method[m]`` holds one row of gaps (at
    ``times_s``) per run of method m. A method of :data:`MIN_QUARTILE_RUNS` runs or more is
    drawn as its median with the quartiles shaded; of two runs as their median; of one run
    as that run's curve; each legend entry says which."""
    notes = notes or {}

    def draw(axes: Axes, name: str, k: int, of: int) -> None:
        gaps, style = runs_by_method[name], styles.of(name)
        count = gaps.shape[0]
        label = noted(name, notes.get(name, ""))
        if count >= MIN_QUARTILE_RUNS:
            low, middle, high = np.quantile(gaps, [0.25, 0.5, 0.75], axis=0)
            axes.fill_between(times_s, low, high, step="post", alpha=0.2, color=style.colour)
            label += f": median, quartiles of {count} runs"
        else:
            middle = np.median(gaps, axis=0)
            label += ": one run" if count == 1 else f": median of {count} runs"
        axes.step(times_s, middle, where="post", label=label, color=style.colour,
                  linestyle=style.linestyle, marker=style.marker,
                  markevery=plots.mark_every(len(times_s), k, of), markersize=3)

    figure, panels = plots.paged_figure(styles, runs_by_method, lambda a: _panel(a, times_s),
                                        draw)
    return plots.finish_paged(figure, panels, title, "time since the solve started (s)")


def gap_quartiles_plot(runs_by_method: Mapping[str, FloatArray], times_s: FloatArray,
                       path: Path, title: str, styles: Styles | None = None,
                       notes: Mapping[str, str] | None = None) -> Path:
    """:func:`make_gap_quartiles_figure` written to ``path``."""
    found = Styles.ordered(sorted(runs_by_method)) if styles is None else styles
    return plots.save(make_gap_quartiles_figure(runs_by_method, times_s, title, found, notes),
                      path)
