"""The report's PNG figures, drawn with matplotlib's object API on the Agg canvas.

No pyplot and no global backend switch: each ``make_*_figure`` function builds a
:class:`Figure`, and each ``*_plot`` function draws one and writes it through :func:`save`.

What every figure keeps to: at most :data:`MAX_SERIES` series per axes, each with its own
colour (the Okabe–Ito palette) and marker; a method keeps its colour and marker in every
figure of a report (:class:`Styles`, from the sorted method names), and methods beyond
:data:`MAX_SERIES` go into further panels of the figure; the legend sits right of the axes.
Exact solvers and heuristics are drawn in separate figures or panels (:data:`CLASSES`). A
traced and an untraced run of one solver are one method (:func:`figure_method`).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import FixedLocator, NullLocator
from matplotlib.transforms import ScaledTranslation

from aar_opt.report.analysis import AnalysedRun
from aar_opt.report.metrics import Profile

GAP_FLOOR = 1e-7
DPI = 120
PALETTE = ("#0072B2", "#E69F00", "#009E73", "#D55E00", "#56B4E9", "#CC79A7", "#000000",
           "#F0E442")  # Okabe and Ito's eight colours, told apart with any colour vision
MARKERS = ("o", "s", "^", "D", "v", "P", "X", "*")
LINESTYLES = ("-", "--", ":", "-.")  # one per page of MAX_SERIES methods
MAX_SERIES = len(PALETTE)
LEGEND_ANCHOR = (1.02, 1.0)  # axes fraction: the legend's upper left corner, right of the axes
PANEL_SIZE_IN = (6.4, 3.6)  # one panel's axes, legend to its right
CLASSES = (("exact solvers", True), ("heuristics", False))
UNTRACED_FORMS = (" (untraced)", ", untraced)")  # as AnalysedRun.method appends the form
MIN_PROFILE_PROBLEMS = 5  # a profile over fewer problems is a few steps: a table says as much
UNSOLVED_AT = 1.25  # unsolved problems sit at this multiple of the largest finite ratio
MAX_TICKS = 8  # tick labels an axis takes without crowding
DODGE_PT = 3.0  # methods' markers set apart around each n, in points: the data stay n
NO_SCHEDULE = "no schedule"
TINY_SPREAD = 0.05  # bars within this share of the largest get their values printed


def without_untraced(label: str) -> str:
    """A method label (:attr:`AnalysedRun.method`) without its ``untraced`` form."""
    bare, listed = UNTRACED_FORMS
    if label.endswith(bare):
        return label[: -len(bare)]
    if label.endswith(listed):
        return label[: -len(listed)] + ")"
    return label


def figure_method(run: AnalysedRun) -> str:
    """The method a figure draws ``run`` under: its label without the ``untraced`` form, so
    that a traced and an untraced run of one solver are one method."""
    return run.method if run.record.traced else without_untraced(run.method)


def figure_runs(runs: Iterable[AnalysedRun]) -> list[AnalysedRun]:
    """The runs a figure draws: an untraced run (the trace-overhead baseline) only when its
    method has no traced run among ``runs``; where both exist, the traced ones."""
    runs = list(runs)
    traced = {figure_method(r) for r in runs if r.record.traced}
    return [r for r in runs if r.record.traced or figure_method(r) not in traced]


def of_class(runs: Iterable[AnalysedRun], exact: bool) -> list[AnalysedRun]:
    """The runs of exact solvers (``exact``) or of heuristics."""
    return [r for r in runs if r.record.exact is exact]


@dataclass(frozen=True, slots=True)
class Style:
    """How a method's series looks: colour, marker, line style."""

    colour: str
    marker: str
    linestyle: str


@dataclass(frozen=True, slots=True)
class Styles:
    """A style index per method. Methods of index i and j share a panel only when
    ``i // MAX_SERIES == j // MAX_SERIES`` (a page), where colours ``i % MAX_SERIES`` and
    markers ``(i + page) % MAX_SERIES`` differ; across pages the line style differs too."""

    index: Mapping[str, int]

    @classmethod
    def ordered(cls, *classes: Sequence[str]) -> Styles:
        """Styles of the names of each class in the order given, each class from a new page
        (exact solvers and heuristics never share one)."""
        index: dict[str, int] = {}
        start = 0
        for names in classes:
            for name in names:
                if name not in index:
                    index[name] = start
                    start += 1
            start = -(-start // MAX_SERIES) * MAX_SERIES
        return cls(index)

    def of(self, method: str) -> Style:
        """The style of ``method``."""
        if method not in self.index:
            raise ValueError(f"method {method!r} has no style; styled: {', '.join(self.index)}")
        i = self.index[method]
        page = i // MAX_SERIES
        return Style(PALETTE[i % MAX_SERIES], MARKERS[(i + page) % MAX_SERIES],
                     LINESTYLES[page % len(LINESTYLES)])

    def pages(self, names: Iterable[str]) -> list[list[str]]:
        """``names`` in style order, one list per page: each fits one axes."""
        chosen = set(names)
        for name in chosen:
            self.of(name)  # raises for a method without a style
        found: dict[int, list[str]] = {}
        for name in sorted(chosen, key=self.index.__getitem__):
            found.setdefault(self.index[name] // MAX_SERIES, []).append(name)
        return list(found.values())


def report_styles(runs: Iterable[AnalysedRun]) -> Styles:
    """The report's styles: exact solvers' figure methods sorted by name, then the
    heuristics', from a new page (the same runs give the same styles in every section)."""
    runs = list(runs)
    exact = sorted({figure_method(r) for r in runs if r.record.exact})
    heuristics = sorted({figure_method(r) for r in runs if not r.record.exact} - set(exact))
    return Styles.ordered(exact, heuristics)


def new_figure(panels: int) -> tuple[Figure, list[Axes]]:
    """A figure of ``panels`` axes stacked (at least one), sharing the x axis."""
    rows = max(panels, 1)
    figure = Figure(figsize=(PANEL_SIZE_IN[0], PANEL_SIZE_IN[1] * rows + 0.6),
                    layout="constrained")
    grid = figure.subplots(rows, 1, sharex=True, squeeze=False)
    return figure, list(grid[:, 0])


def paged_figure(styles: Styles, names: Iterable[str], prepare: Callable[[Axes], None],
                 draw: Callable[[Axes, str, int, int], None]) -> tuple[Figure, list[Axes]]:
    """A figure of one panel per page of ``names`` (:meth:`Styles.pages`), each set up by
    ``prepare(axes)`` (the one panel of a figure without names too), on which
    ``draw(axes, name, k, of)`` draws the k-th of the page's ``of`` methods."""
    pages = styles.pages(names)
    figure, panels = new_figure(len(pages))
    for index, axes in enumerate(panels):
        prepare(axes)
        page = pages[index] if index < len(pages) else []
        for k, name in enumerate(page):
            draw(axes, name, k, len(page))
    return figure, panels


def finish_paged(figure: Figure, panels: Sequence[Axes], text: str, xlabel: str) -> Figure:
    """:func:`finish` for a :func:`paged_figure`: a legend outside each panel and ``xlabel``
    under the last."""
    for axes in panels:
        legend(axes)
    panels[-1].set_xlabel(xlabel)
    return finish(figure, panels, text)


def finish(figure: Figure, panels: Sequence[Axes], text: str,
           width_in: float = PANEL_SIZE_IN[0]) -> Figure:
    """``text`` above the figure (with several panels each says which part it is), and the
    figure widened by its widest legend, so that the axes keep ``width_in``; on the Agg
    canvas."""
    figure.suptitle(text, fontsize=10)
    for k, axes in enumerate(panels, start=1):
        if len(panels) > 1:
            axes.set_title(f"part {k} of {len(panels)} ({MAX_SERIES} methods a panel at most)",
                           fontsize=8)
    renderer = FigureCanvasAgg(figure).get_renderer()
    widths = [found.get_window_extent(renderer).width / figure.dpi
              for axes in figure.axes if (found := axes.get_legend()) is not None]
    figure.set_figwidth(width_in + max(widths, default=0.0) + 0.2)
    return figure


def mark_every(points: int, k: int, of: int) -> tuple[int, int]:
    """Every how many of ``points`` a line's markers go, about 8 a line, the k-th of ``of``
    lines starting further on: lines on the same samples do not hide each other's markers."""
    step = max(1, points // 8)
    return (k * step // max(of, 1), step)


def end_marker(axes: Axes, x: float, y: float, style: Style, proved: bool) -> None:
    """A large marker at (``x``, ``y``) where a run's solve ended: filled when it proved
    its result, open otherwise."""
    axes.plot([x], [y], linestyle="none", marker=style.marker, markersize=9,
              markeredgecolor=style.colour, markeredgewidth=1.5,
              markerfacecolor=style.colour if proved else "white", label="_end of the solve",
              zorder=3)


def legend(axes: Axes) -> None:
    """The legend of ``axes`` to its right, when it has labelled series."""
    if axes.get_legend_handles_labels()[0]:
        axes.legend(bbox_to_anchor=LEGEND_ANCHOR, loc="upper left", borderaxespad=0.0,
                    fontsize=7)


def save(figure: Figure, path: Path) -> Path:
    """Write ``figure`` to ``path`` as PNG at :data:`DPI`, the legends outside the axes
    included; returns ``path``."""
    FigureCanvasAgg(figure)
    figure.savefig(path, dpi=DPI, bbox_inches="tight")
    return path


def _log2_ticks(edge: float) -> list[float]:
    """Powers of two from 1 below ``edge``, at most :data:`MAX_TICKS`, none so close to the
    edge that its label would run into the edge's."""
    top = math.log2(edge)
    powers = [float(2 ** k) for k in range(0, math.floor(top) + 1)]
    step = max(1, math.ceil(len(powers) / MAX_TICKS))
    return [p for p in powers[::step] if top - math.log2(p) >= max(top / 10, 0.15) or p == 1]


def profile_columns(names: Sequence[str], profile: Profile,
                    chosen: Iterable[str]) -> tuple[list[str], Profile]:
    """The columns of ``profile`` (methods ``names``) named in ``chosen``, its ratios as they
    are (against the best of every method)."""
    keep = set(chosen)
    idx = [j for j, name in enumerate(names) if name in keep]
    return ([names[j] for j in idx],
            Profile(ratios=profile.ratios[:, idx], taus=profile.taus, rho=profile.rho[:, idx]))


def make_profile_figure(names: Sequence[str], profile: Profile, styles: Styles,
                        subtitle: str = "", measure: str = "time") -> Figure:
    """Step plot of rho_s(tau) for every method (``names``: the profile's columns), tau on a
    log2 axis up to :data:`UNSOLVED_AT` times the largest finite ratio, where the unsolved
    problems sit: each curve ends at that right edge at its method's solved fraction.
    ``measure`` names what the ratios compare (solve time by default)."""
    finite = profile.ratios[np.isfinite(profile.ratios)]
    largest = float(finite.max()) if finite.size else 1.0
    edge = largest * UNSOLVED_AT
    taus = np.concatenate([profile.taus, [edge]])
    pages = styles.pages(names)
    figure, panels = new_figure(len(pages))
    for axes, page in zip(panels, pages, strict=True):
        for k, name in enumerate(page):
            j, style = list(names).index(name), styles.of(name)
            rho = np.concatenate([profile.rho[:, j], profile.rho[-1:, j]])
            axes.step(taus, rho, where="post", label=name, color=style.colour,
                      linestyle=style.linestyle, marker=style.marker,
                      markevery=mark_every(len(taus), k, len(page)), markersize=4)
        axes.axvspan(largest, edge, color="0.92", zorder=0)
        axes.set_xscale("log", base=2)
        axes.set_xlim(1.0, edge)
        ticks = _log2_ticks(edge)
        axes.xaxis.set_major_locator(FixedLocator([*ticks, edge]))
        axes.xaxis.set_minor_locator(NullLocator())
        axes.set_xticklabels([f"{t:g}" for t in ticks] + ["unsolved"])
        axes.set_ylim(-0.02, 1.02)
        axes.set_ylabel("fraction of problems solved within tau" if measure == "time"
                        else f"fraction within tau of the best {measure}", fontsize=8)
        axes.grid(alpha=0.3)
        legend(axes)
    panels[-1].set_xlabel(f"tau ({measure} / best {measure}); unsolved problems at the right "
                          f"edge, {UNSOLVED_AT:g} x the largest ratio {largest:.3g}")
    return finish(figure, panels, f"Performance profile ({profile.ratios.shape[0]} problems)"
                  + (f"\n{subtitle}" if subtitle else ""))


def profile_plot(names: Sequence[str], profile: Profile, path: Path, subtitle: str = "",
                 measure: str = "time", styles: Styles | None = None) -> Path:
    """:func:`make_profile_figure` written to ``path`` (styles from ``names`` by default)."""
    found = Styles.ordered(sorted(names)) if styles is None else styles
    return save(make_profile_figure(names, profile, found, subtitle, measure), path)


def _size_ticks(axes: Axes, sizes: Sequence[int]) -> None:
    ticks: list[int] = []
    for n in sorted(set(sizes)):
        if not ticks or n >= 1.25 * ticks[-1]:  # labels of close sizes would overlap
            ticks.append(n)
    if len(ticks) <= 12:
        axes.set_xticks(ticks, [str(n) for n in ticks])
        axes.xaxis.set_minor_locator(NullLocator())


def _gap_ticks(axes: Axes, top_gap: float, row: float) -> None:
    """Decades from :data:`GAP_FLOOR` to ``top_gap``, and ``row`` labelled "no schedule"."""
    low, high = round(math.log10(GAP_FLOOR)), math.ceil(math.log10(top_gap))
    step = max(1, math.ceil((high - low + 1) / MAX_TICKS))
    decades = list(range(high, low - 1, -step))[::-1]
    axes.yaxis.set_major_locator(FixedLocator([10.0 ** k for k in decades] + [row]))
    axes.yaxis.set_minor_locator(NullLocator())
    axes.set_yticklabels([f"$10^{{{k}}}$" for k in decades] + [NO_SCHEDULE])
    axes.axhline(math.sqrt(row * 10.0 ** high), color="0.6", linewidth=0.8, linestyle="--")
    axes.set_ylim(GAP_FLOOR / 3, row * 3)


def make_versus_size_figure(runs: Sequence[AnalysedRun], quantity: str, styles: Styles,
                            subtitle: str = "") -> Figure:
    """Counted time (``quantity="time"``; unsolved at the limit) or gap to the best known
    (``"gap"``) against n, drawn at the true n: within a panel the methods' markers are set
    :data:`DODGE_PT` points apart (a display offset; the data stay n). Gap: a run without a
    schedule on a problem that has one sits on a top row "no schedule", counted in its legend
    entry. Runs as :func:`figure_runs` chooses them."""
    runs = figure_runs(runs)
    by_method: dict[str, list[AnalysedRun]] = {}
    for run in runs:
        by_method.setdefault(figure_method(run), []).append(run)
    gaps = [r.gap_to_best for r in runs if r.gap_to_best is not None]
    top_gap = max([1.0, *gaps])
    row = 10.0 ** (math.ceil(math.log10(top_gap)) + 1)
    pages = styles.pages(by_method)
    figure, panels = new_figure(len(pages))
    for axes, page in zip(panels, pages, strict=True):
        for k, name in enumerate(page):
            mine, style = by_method[name], styles.of(name)
            label = name
            if quantity == "time":
                points = [(r.record.n_receivers, max(r.counted_s, 1e-3)) for r in mine
                          if math.isfinite(r.counted_s)]
            else:
                points = [(r.record.n_receivers, max(r.gap_to_best, GAP_FLOOR)) for r in mine
                          if r.gap_to_best is not None]
                missing = [(r.record.n_receivers, row) for r in mine
                           if r.gap_to_best is None and r.best is not None]
                points += missing
                label += f" ({len(missing)} with {NO_SCHEDULE})" if missing else ""
            if not points:
                continue
            x, y = np.array(points, dtype=np.float64).T
            shift = ScaledTranslation((k - (len(page) - 1) / 2) * DODGE_PT / 72, 0,
                                      figure.dpi_scale_trans)
            axes.scatter(x, y, label=label, marker=style.marker, color=style.colour, s=18,
                         alpha=0.8, transform=axes.transData + shift)
            axes.update_datalim(np.column_stack([x, y]))  # shifted offsets are not counted
        sizes = [r.record.n_receivers for r in runs]
        axes.set_xscale("log")
        axes.set_yscale("log")
        axes.autoscale_view()
        if sizes:
            axes.set_xlim(min(sizes) / 1.2, max(sizes) * 1.2)
        _size_ticks(axes, sizes)
        if quantity == "time":
            axes.set_ylabel("time (s); unsolved at the limit", fontsize=8)
        else:
            axes.set_ylabel(f"relative gap to best known (floor {GAP_FLOOR:g})", fontsize=8)
            _gap_ticks(axes, top_gap, row)
        axes.grid(alpha=0.3, which="both")
        legend(axes)
    panels[-1].set_xlabel(f"receivers n (the methods' markers set {DODGE_PT:g} pt apart "
                          "around the true n)")
    return finish(figure, panels, ("Time versus size" if quantity == "time"
                                   else "Gap to the best known versus size")
                  + (f"\n{subtitle}" if subtitle else ""))


def versus_size_plot(runs: Sequence[AnalysedRun], quantity: str, path: Path,
                     subtitle: str = "", styles: Styles | None = None) -> Path:
    """:func:`make_versus_size_figure` of ``runs`` written to ``path`` (styles from the runs
    by default)."""
    found = report_styles(runs) if styles is None else styles
    return save(make_versus_size_figure(runs, quantity, found, subtitle), path)


def _decimals(spread: float) -> int:
    """Decimals that show a difference of ``spread`` (0 to 3)."""
    if spread <= 0:
        return 0
    return min(3, max(0, 1 - math.floor(math.log10(spread))))


def make_fuel_figure(labels: Sequence[str], min_fuel_kg: Sequence[float],
                     mean_fuel_kg: Sequence[float], title_text: str,
                     exact: Sequence[bool] | None = None) -> Figure:
    """Fig. 9-style grouped bars from 0 kg: min and mean fuel at refuel start (kg) per
    method. With ``exact`` (a flag per label) the exact solvers and the heuristics are two
    panels sharing the fuel axis. Values are printed on the bars when the methods' values of
    each index differ by less than :data:`TINY_SPREAD` of its largest."""
    flags = [True] * len(labels) if exact is None else list(exact)
    parts = [[i for i, flag in enumerate(flags) if flag is want] for _, want in CLASSES]
    parts = [part for part in parts if part] or [[]]
    width_in = max(PANEL_SIZE_IN[0], 0.55 * len(labels) + 1.5)
    figure = Figure(figsize=(width_in, 4.4), layout="constrained")
    grid = figure.subplots(1, len(parts), sharey=True, squeeze=False,
                           width_ratios=[max(len(part), 1) for part in parts])
    series = [(np.asarray(values, dtype=np.float64), name, colour) for values, name, colour in (
        (min_fuel_kg, "minimum fuel at refuel start", PALETTE[0]),
        (mean_fuel_kg, "mean fuel at refuel start", PALETTE[1]))]
    high = max((float(values.max()) for values, _, _ in series if values.size), default=1.0)
    spreads = [float(np.ptp(values)) if values.size else 0.0 for values, _, _ in series]
    tiny = len(labels) > 1 and all(spread < TINY_SPREAD * abs(values.max())
                                   for (values, _, _), spread in zip(series, spreads,
                                                                     strict=True))
    for axes, part in zip(grid[0], parts, strict=True):
        x = np.arange(len(part))
        for offset, (values, name, colour), spread in zip((-0.2, 0.2), series, spreads,
                                                          strict=True):
            heights = values[part] if part else values[:0]
            bars = axes.bar(x + offset, heights, width=0.4, label=name, color=colour)
            if tiny:
                axes.bar_label(bars, [f"{h:.{_decimals(spread)}f}" for h in heights],
                               rotation=90, fontsize=6, padding=2)
        axes.set_xticks(x, [labels[i] for i in part], rotation=35, ha="right", fontsize=8)
        if exact is not None and part:
            axes.set_title(CLASSES[0][0] if flags[part[0]] else CLASSES[1][0], fontsize=9)
        axes.grid(alpha=0.3, axis="y")
    grid[0][0].set_ylim(0.0, max(high, 1.0) * (1.2 if tiny else 1.08))
    grid[0][0].set_ylabel("fuel (kg), from 0")
    legend(grid[0][-1])
    return finish(figure, [], title_text + ("\n(values printed: the methods differ by less "
                                            f"than {TINY_SPREAD:.0%})" if tiny else ""),
                  width_in)


def fuel_bars(labels: Sequence[str], min_fuel_kg: Sequence[float],
              mean_fuel_kg: Sequence[float], path: Path, title: str,
              exact: Sequence[bool] | None = None) -> Path:
    """:func:`make_fuel_figure` written to ``path``."""
    return save(make_fuel_figure(labels, min_fuel_kg, mean_fuel_kg, title, exact), path)
