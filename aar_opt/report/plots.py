"""The report's PNG figures, drawn with matplotlib's object API on the Agg canvas.

No pyplot and no global backend switch: each function builds a :class:`Figure`, saves it and
returns the path.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import NullLocator

from aar_opt.report.analysis import AnalysedRun, methods
from aar_opt.report.metrics import Profile

GAP_FLOOR = 1e-7
DPI = 120


def save(figure: Figure, path: Path) -> Path:
    """Lay out ``figure``, write it to ``path`` as PNG at :data:`DPI`; returns ``path``."""
    FigureCanvasAgg(figure)
    figure.tight_layout()
    figure.savefig(path, dpi=DPI)
    return path


def markers(count: int) -> list[str]:
    """``count`` marker symbols, cycling."""
    cycle = "os^vD<>pX*h"
    return [cycle[i % len(cycle)] for i in range(count)]


def profile_plot(names: Sequence[str], profile: Profile, path: Path, subtitle: str = "",
                 measure: str = "time") -> Path:
    """Step plot of rho_s(tau) for every method, tau on a log2 axis; ``measure`` names what
    the ratios compare (solve time by default)."""
    figure = Figure(figsize=(6.4, 4.2))
    axes = figure.add_subplot()
    top = float(profile.taus.max()) * 2.0 if len(profile.taus) else 2.0
    taus = np.concatenate([profile.taus, [top]])
    for j, (name, marker) in enumerate(zip(names, markers(len(names)), strict=True)):
        rho = np.concatenate([profile.rho[:, j], profile.rho[-1:, j]])
        axes.step(taus, rho, where="post", label=name, marker=marker, markevery=max(
            1, len(taus) // 8), markersize=4)
    axes.set_xscale("log", base=2)
    axes.set_xlim(1.0, top)
    axes.set_ylim(-0.02, 1.02)
    axes.set_xlabel(f"tau ({measure} / best {measure})")
    axes.set_ylabel("fraction of problems solved within tau" if measure == "time"
                    else f"fraction of problems within tau of the best {measure}")
    axes.set_title(f"Performance profile ({profile.ratios.shape[0]} problems)"
                   + (f"\n{subtitle}" if subtitle else ""), fontsize=10)
    axes.grid(alpha=0.3)
    axes.legend(fontsize=8, loc="lower right")
    return save(figure, path)


def versus_size_plot(runs: Sequence[AnalysedRun], quantity: str, path: Path,
                     subtitle: str = "") -> Path:
    """Counted time (``quantity="time"``) or gap to the best known (``"gap"``) against n."""
    figure = Figure(figsize=(6.4, 4.2))
    axes = figure.add_subplot()
    names = methods(runs)
    rng = np.random.default_rng(0)
    for name, marker in zip(names, markers(len(names)), strict=True):
        mine = [r for r in runs if r.method == name]
        if quantity == "time":
            points = [(r.record.n_receivers, max(r.counted_s, 1e-3)) for r in mine
                      if math.isfinite(r.counted_s)]
        else:
            points = [(r.record.n_receivers, max(r.gap_to_best, GAP_FLOOR)) for r in mine
                      if r.gap_to_best is not None]
        if not points:
            continue
        x, y = np.array(points, dtype=np.float64).T
        jitter = np.exp(rng.uniform(-0.04, 0.04, size=len(x)))  # keep overlapping points apart
        axes.scatter(x * jitter, y, label=name, marker=marker, s=18, alpha=0.75)
    axes.set_xscale("log")
    axes.set_yscale("log")
    ticks: list[int] = []
    for n in sorted({r.record.n_receivers for r in runs}):
        if not ticks or n >= 1.25 * ticks[-1]:  # labels of close sizes would overlap
            ticks.append(n)
    if len(ticks) <= 12:
        axes.set_xticks(ticks, [str(n) for n in ticks])
        axes.xaxis.set_minor_locator(NullLocator())
    axes.set_xlabel("receivers n")
    if quantity == "time":
        axes.set_ylabel("time (s); unsolved at the limit")
        axes.set_title("Time versus size" + (f"\n{subtitle}" if subtitle else ""), fontsize=10)
    else:
        axes.set_ylabel(f"relative gap to best known (floor {GAP_FLOOR:g})")
        axes.set_title("Gap to the best known versus size"
                       + (f"\n{subtitle}" if subtitle else ""), fontsize=10)
    axes.grid(alpha=0.3, which="both")
    if axes.get_legend_handles_labels()[0]:
        axes.legend(fontsize=7, ncols=2, loc="best")
    return save(figure, path)


def fuel_bars(labels: Sequence[str], min_fuel_kg: Sequence[float],
              mean_fuel_kg: Sequence[float], path: Path, title: str) -> Path:
    """Fig. 9-style grouped bars: min and mean fuel at refuel start (kg) per method."""
    figure = Figure(figsize=(max(6.4, 0.55 * len(labels) + 2), 4.2))
    axes = figure.add_subplot()
    x = np.arange(len(labels))
    axes.bar(x - 0.2, min_fuel_kg, width=0.4, label="minimum fuel at refuel start")
    axes.bar(x + 0.2, mean_fuel_kg, width=0.4, label="mean fuel at refuel start")
    values = np.concatenate([np.asarray(min_fuel_kg), np.asarray(mean_fuel_kg)])
    if values.size:
        low, high = float(values.min()), float(values.max())
        margin = max(high - low, 1.0) * 0.25
        axes.set_ylim(low - margin, high + margin)
    axes.set_xticks(x, labels, rotation=35, ha="right", fontsize=8)
    axes.set_ylabel("fuel (kg)")
    axes.set_title(title)
    axes.grid(alpha=0.3, axis="y")
    axes.legend(fontsize=8, loc="upper left")
    return save(figure, path)
