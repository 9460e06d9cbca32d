"""Figures of the anytime view: primal gap over time, per problem and per method's quartiles.

Drawn as :mod:`aar_opt.report.plots` draws (matplotlib's object API on the Agg canvas); time
on a log axis up to the limit, from :data:`FIRST_TIME_SHARE` of it or earlier when a run's
first record comes earlier (down to :data:`EARLIEST_TIME_SHARE`); gap from 0 to 1 (Berthold's
gap function never leaves [0, 1]).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from numpy.typing import NDArray

from aar_opt.report.plots import markers, save

FloatArray = NDArray[np.float64]

FIRST_TIME_SHARE = 1e-4  # the curves start at this share of the time limit (a log axis)
EARLIEST_TIME_SHARE = 1e-7  # ... or before a first record, down to this share
CURVE_POINTS = 200  # sample times per curve: smooth enough at the figures' width


def curve_times(limit_s: float, first_record_s: float = math.inf) -> FloatArray:
    """Log-spaced sample times (s) up to ``limit_s``, from :data:`FIRST_TIME_SHARE` of it or
    half ``first_record_s`` when that is earlier (not before :data:`EARLIEST_TIME_SHARE`)."""
    start = max(min(FIRST_TIME_SHARE * limit_s, first_record_s / 2),
                EARLIEST_TIME_SHARE * limit_s)
    return np.geomspace(start, limit_s, CURVE_POINTS)


def _axes(figure: Figure, times_s: FloatArray, title: str) -> Axes:
    axes = figure.add_subplot()
    axes.set_xscale("log")
    axes.set_xlim(float(times_s[0]), float(times_s[-1]))
    axes.set_ylim(-0.02, 1.02)
    axes.set_xlabel("time since the solve started (s)")
    axes.set_ylabel("primal gap to the best known (Berthold)")
    axes.set_title(title, fontsize=10)
    axes.grid(alpha=0.3, which="both")
    return axes


def gap_curves_plot(curves: Mapping[str, FloatArray], times_s: FloatArray, path: Path,
                    title: str) -> Path:
    """One step curve of the primal gap per method (``curves``: gap at each of ``times_s``)."""
    figure = Figure(figsize=(6.4, 4.2))
    axes = _axes(figure, times_s, title)
    for (name, gaps), marker in zip(curves.items(), markers(len(curves)), strict=True):
        axes.step(times_s, gaps, where="post", label=name, marker=marker,
                  markevery=max(1, len(times_s) // 8), markersize=4)
    if curves:
        axes.legend(fontsize=8, loc="best")
    return save(figure, path)


def gap_quartiles_plot(runs_by_method: Mapping[str, FloatArray], times_s: FloatArray,
                       path: Path, title: str) -> Path:
    """The median primal gap over time per method, its quartiles shaded;
    ``runs_by_method[m]`` holds one row of gaps (at ``times_s``) per run of method m."""
    figure = Figure(figsize=(6.4, 4.2))
    axes = _axes(figure, times_s, title)
    for name, gaps in runs_by_method.items():
        low, median, high = np.quantile(gaps, [0.25, 0.5, 0.75], axis=0)
        (line,) = axes.step(times_s, median, where="post",
                            label=f"{name} ({gaps.shape[0]} runs)")
        axes.fill_between(times_s, low, high, step="post", alpha=0.2,
                          color=line.get_color())
    if runs_by_method:
        axes.legend(fontsize=8, loc="best")
    return save(figure, path)
