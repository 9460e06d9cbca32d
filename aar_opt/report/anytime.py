"""The report's anytime view (SPEC §11): integrals per run and per method, gap-over-time
figures, a performance profile on the primal integral, and ``anytime.csv``.

Every applicable run with a finite time limit counts (heuristics too: their one record at the
end), except a run stored before traces were kept (not failed, yet without a record) and a
run made without trace callbacks (the overhead baseline, ``SolveOptions.trace`` off). A failed
run (crashed, killed, or its schedule rejected) counts as holding no incumbent, whatever its
trace says. The integrals are those of
:mod:`aar_opt.report.integrals` over [0, the run's time limit], the primal gap against the
best known objective of the run's problem (:mod:`aar_opt.report.analysis`).
"""

from __future__ import annotations

import csv
import json
import math
from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

from aar_opt.bench.record import SOLVED_STATUSES
from aar_opt.report import anytime_plots, plots
from aar_opt.report.analysis import AnalysedRun, Group, methods
from aar_opt.report.document import number, table
from aar_opt.report.integrals import (
    TARGET_GAP,
    primal_dual_integral,
    primal_gap_curve,
    primal_integral,
    time_to_bound,
    time_to_first,
    time_to_gap,
    time_to_gap_report,
)
from aar_opt.report.metrics import performance_profile
from aar_opt.solvers.trace import TracePoint

CSV_NAME = "anytime.csv"
CSV_COLUMNS = ("run_id", "solver", "instance", "objective", "order", "capacity", "seed",
               "time_limit_s", "records", "primal_integral", "primal_dual_integral",
               "time_to_first_s", "time_to_1pct_s")
MAX_PROBLEM_FIGURES = 4  # problems drawn one by one: the largest with the most methods
EARLY_SHARE = 0.1  # of the limit: by then a run should hold a schedule and a bound
PROFILE_TAUS = (1.0, 2.0, 4.0, 10.0)

Groups = Sequence[tuple[str, str, list[AnalysedRun]]]


@dataclass(frozen=True, slots=True)
class AnytimeRun:
    """A run's anytime measures (s); ``None`` for a time never reached."""

    run: AnalysedRun
    trace: tuple[TracePoint, ...]
    limit_s: float
    primal_integral: float
    primal_dual_integral: float
    time_to_first_s: float | None
    time_to_1pct_s: float | None
    time_to_bound_s: float | None
    time_to_gap_report_s: float | None

    def curve(self, times_s: ArrayLike) -> NDArray[np.float64]:
        """The run's primal gap to the best known at each of ``times_s``."""
        best = math.nan if self.run.best is None else self.run.best
        return primal_gap_curve(self.trace, best, times_s)


def measure(run: AnalysedRun) -> AnytimeRun | None:
    """The anytime measures of ``run``; ``None`` without a finite time limit, for a run
    stored before traces were kept and for one made without trace callbacks."""
    r = run.record
    if r.time_limit_s is None or not math.isfinite(r.time_limit_s) or r.time_limit_s <= 0:
        return None
    if not (r.trace or r.failed) or not r.traced:
        return None
    trace = () if r.failed else r.trace
    best = math.nan if run.best is None else run.best
    return AnytimeRun(
        run=run, trace=trace, limit_s=r.time_limit_s,
        primal_integral=primal_integral(trace, best, r.time_limit_s),
        primal_dual_integral=primal_dual_integral(trace, r.time_limit_s),
        time_to_first_s=time_to_first(trace), time_to_1pct_s=time_to_gap(trace, TARGET_GAP),
        time_to_bound_s=time_to_bound(trace), time_to_gap_report_s=time_to_gap_report(trace))


def measure_all(runs: Sequence[AnalysedRun]) -> list[AnytimeRun]:
    """The anytime measures of every run that has a time limit."""
    return [found for run in runs if (found := measure(run)) is not None]


def write_csv(rows: Sequence[AnytimeRun], path: Path) -> Path:
    """``anytime.csv``: one line per run (:data:`CSV_COLUMNS`), empty cells where never
    reached."""
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(CSV_COLUMNS)
        for a in rows:
            r = a.run.record
            writer.writerow([
                r.run_id, a.run.method, r.instance_name, r.objective_kind, r.order, r.capacity,
                r.seed, a.limit_s, len(a.trace), a.primal_integral, a.primal_dual_integral,
                *("" if t is None else t for t in (a.time_to_first_s, a.time_to_1pct_s)),
            ])
    return path


def _summary_rows(rows: Sequence[AnytimeRun]) -> list[list[object]]:
    found = []
    for method in methods(a.run for a in rows):
        mine = [a for a in rows if a.run.method == method]
        firsts = [a.time_to_first_s for a in mine if a.time_to_first_s is not None]
        bounds = [a.time_to_bound_s for a in mine if a.time_to_bound_s is not None]
        early = sum(a.time_to_gap_report_s is not None
                    and a.time_to_gap_report_s <= EARLY_SHARE * a.limit_s for a in mine)
        found.append([
            method, len(mine), sum(len(a.trace) > 1 for a in mine),
            number(float(np.mean([a.primal_integral / a.limit_s for a in mine])), 3),
            number(float(np.mean([a.primal_dual_integral / a.limit_s for a in mine])), 3),
            number(float(np.median(firsts)) if firsts else None, 3),
            number(float(np.median(bounds)) if bounds else None, 3),
            f"{early}/{len(mine)}",
            f"{sum(a.time_to_1pct_s is not None for a in mine)}/{len(mine)}",
        ])
    return found


def _profile(rows: Sequence[AnytimeRun], slug: str, label: str, out: Path,
             styles: plots.Styles) -> list[str]:
    """Performance profile on the primal integral over the problems every method ran: drawn
    from :data:`~aar_opt.report.plots.MIN_PROFILE_PROBLEMS` problems on, the exact solvers
    and the heuristics in figures of their own; the table in any case."""
    names = methods(a.run for a in rows)
    cells: dict[Group, dict[str, list[float]]] = defaultdict(lambda: defaultdict(list))
    for a in rows:
        cells[a.run.group][a.run.method].append(a.primal_integral)
    complete = [key for key, by in cells.items() if len(by) == len(names)]
    if len(names) < 2 or not complete:
        return []
    prof = performance_profile(np.array([[float(np.median(cells[key][m])) for m in names]
                                         for key in complete]))
    lines: list[str] = []
    if len(complete) < plots.MIN_PROFILE_PROBLEMS:
        lines += [f"Profile on the primal integral over {len(complete)} problems, fewer than "
                  f"{plots.MIN_PROFILE_PROBLEMS}: the table alone, no figure.", ""]
    else:
        lines += [f"Profile on the primal integral (each method's median over solver seeds) over "
                  f"{len(complete)} problems, the ratios "
                  "against the best method of each problem (heuristics included); exact "
                  "solvers and heuristics are drawn apart.", ""]
        for kind, exact in plots.CLASSES:
            shown = {a.run.method for a in rows if a.run.record.exact is exact}
            if not shown:
                continue
            columns, part = plots.profile_columns(names, prof, shown)
            name = f"anytime_profile-{slug}{'' if exact else '-heuristics'}.png"
            plots.profile_plot(columns, part, out / name, f"{label}; {kind}",
                               measure="primal integral", styles=styles)
            lines += [f"![performance profile on the primal integral, {label}, {kind}]"
                      f"({name})", ""]
    return [*lines, table(["method", *(f"rho({tau:g})" for tau in PROFILE_TAUS)],
                          [[m, *(number(float(prof.at(tau)[j]), 3) for tau in PROFILE_TAUS)]
                           for j, m in enumerate(names)]), ""]


def _trace_note(a: AnytimeRun) -> str:
    """The log note of the run's trace (:func:`anytime_plots.log_note`); an ``auto`` run's
    is its chosen solver's."""
    r = a.run.record
    solver = r.solver
    if solver == "auto":
        solver = str(json.loads(r.extra or "{}").get("chosen", solver))
    return anytime_plots.log_note(solver, a.limit_s)


def _quartiles(rows: Sequence[AnytimeRun], slug: str, label: str, out: Path,
               styles: plots.Styles) -> list[str]:
    """The gap over time per method, the exact solvers and the heuristics apart."""
    lines: list[str] = []
    for kind, exact in plots.CLASSES:
        chosen = [a for a in rows if a.run.record.exact is exact]
        if not chosen:
            continue
        times = anytime_plots.curve_times(max(a.limit_s for a in chosen),
                                          _first_record_s(chosen))
        by_method = {m: np.array([a.curve(times) for a in chosen if a.run.method == m])
                     for m in methods(a.run for a in chosen)}
        notes = {a.run.method: _trace_note(a) for a in sorted(chosen, key=lambda a: a.limit_s)}
        most = max(len(gaps) for gaps in by_method.values())
        what = ("median and quartiles where a method has "
                f"{anytime_plots.MIN_QUARTILE_RUNS} or more runs"
                if most >= anytime_plots.MIN_QUARTILE_RUNS
                else "one run per method" if most == 1 else "median of the runs")
        name = f"gap_over_time-{slug}{'' if exact else '-heuristics'}.png"
        anytime_plots.gap_quartiles_plot(by_method, times, out / name,
                                         f"Primal gap over time, {kind}: {what}\n{label}",
                                         styles, notes)
        lines += [f"![primal gap over time, {kind}, {what}, {label}]({name})", ""]
    return lines


def _first_record_s(rows: Sequence[AnytimeRun]) -> float:
    """The earliest positive record time of ``rows`` (inf when none)."""
    return min((p.t_s for a in rows for p in a.trace if p.t_s > 0), default=math.inf)


def _outcome(a: AnytimeRun) -> str:
    """How the run ended, one of :data:`anytime_plots.OUTCOMES`."""
    r = a.run.record
    if r.failed:
        return "failed"
    if not r.exact:
        return "ended"
    return "proved" if r.status in SOLVED_STATUSES else "stopped"


def problem_figure(rows: Sequence[AnytimeRun], path: Path, title: str,
                   styles: plots.Styles | None = None) -> Path:
    """The primal gap over time of each run in ``rows`` (the runs of one problem), each
    with a marker where it ended (styles from the runs by default)."""
    times = anytime_plots.curve_times(max(a.limit_s for a in rows), _first_record_s(rows))
    curves = []
    for a in rows:
        end_s = max((p.t_s for p in a.trace), default=a.limit_s)
        curves.append(anytime_plots.Curve(
            method=a.run.method, gaps=a.curve(times), end_s=end_s,
            end_gap=float(a.curve([min(end_s, a.limit_s)])[0]), outcome=_outcome(a),
            note=_trace_note(a)))
    found = plots.report_styles(a.run for a in rows) if styles is None else styles
    return anytime_plots.gap_curves_plot(curves, times, path, title, found)


def _problem_figures(rows: Sequence[AnytimeRun], out: Path, styles: plots.Styles) -> list[str]:
    first: dict[tuple[Group, str], AnytimeRun] = {}
    for a in rows:  # per problem and method, the run of the first solver seed
        key = (a.run.group, a.run.method)
        held = first.get(key)
        if a.run.record.exact and (held is None or a.run.record.seed < held.run.record.seed):
            first[key] = a
    by_problem: dict[Group, list[AnytimeRun]] = defaultdict(list)
    for (problem, _), a in first.items():
        by_problem[problem].append(a)
    chosen = sorted((group for group in by_problem.values() if len(group) > 1),
                    key=lambda g: (-len(g), -g[0].run.record.n_receivers,
                                   g[0].run.record.instance_name))[:MAX_PROBLEM_FIGURES]
    lines: list[str] = []
    for k, group in enumerate(chosen, start=1):
        r = group[0].run.record
        title = (f"{r.instance_name} (n = {r.n_receivers}), {r.objective_kind}, {r.order}, "
                 f"capacity {'on' if r.capacity else 'off'}, first solver seed")
        name = f"gap_over_time-problem-{k}.png"
        problem_figure(group, out / name, f"Primal gap over time, exact solvers\n{title}",
                       styles)
        lines += [f"![primal gap over time, {title}]({name})", ""]
    return lines


def anytime_section(groups: Groups, out: Path) -> list[str]:
    """The report section, its figures, and ``anytime.csv`` in ``out``; ``groups`` are the
    runs by settings as ``(label, file-name slug, runs)``."""
    measured = [(label, slug, measure_all(runs)) for label, slug, runs in groups]
    styles = plots.report_styles(run for _, _, runs in groups for run in runs)
    write_csv([a for _, _, rows in measured for a in rows], out / CSV_NAME)
    lines = [
        "## Anytime view: incumbents and bounds over time", "",
        "From each run's trace (one record per new incumbent, bound samples, and the end "
        "state; `traces` table). Per method: runs, runs with more than one record, the means "
        "of the **primal integral** (Berthold's gap of the incumbent to the best known value "
        "of the problem, integrated over [0, time limit]; 1 before the first incumbent) and "
        "of the **primal-dual integral** (the gap of the incumbent to the bound), each "
        "divided by the run's time limit (0: optimal at once, 1: nothing until the limit), "
        "the median times to the first incumbent and to the first bound, the runs that "
        f"held both by {EARLY_SHARE:.0%} of their limit (stopped then, still a gap report), "
        f"and the runs whose incumbent and bound came within {TARGET_GAP:.0%}. A failed run "
        f"counts as never holding an incumbent. Per run: `{CSV_NAME}`.", "",
    ]
    if not any(rows for _, _, rows in measured):
        return [*lines, "No run in this store has a trace and a time limit (runs stored "
                "before traces were kept have none).", ""]
    lines += [
        "The figures draw the exact solvers and the heuristics apart; a method with "
        f"{anytime_plots.MIN_QUARTILE_RUNS} or more runs as its median with the quartiles "
        "shaded, with fewer as their median or the one run's curve, as each legend entry "
        "says. A trace read from a solver's log is marked in the legend with the log's time "
        "step (e.g. `pulp-cbc (log, 0.01 s)`).", "",
    ]
    for label, slug, rows in measured:
        if not rows:
            continue
        lines += [f"### {label}", "",
                  table(["method", "runs", "traced", "primal integral / limit",
                         "primal-dual integral / limit", "first incumbent (s)",
                         "first bound (s)", f"both by {EARLY_SHARE:.0%}",
                         f"within {TARGET_GAP:.0%}"], _summary_rows(rows)), "",
                  *_quartiles(rows, slug, label, out, styles),
                  *_profile(rows, slug, label, out, styles)]
    problems = _problem_figures([a for _, _, rows in measured for a in rows], out, styles)
    if problems:
        lines += ["### Single problems", "",
                  "The primal gap over time of the exact solvers on up to "
                  f"{MAX_PROBLEM_FIGURES} problems (those with the most exact solvers, largest "
                  "first; the heuristics, one record at their end, are in the figures above). "
                  "A large marker shows where each run ended: filled when it proved its "
                  "result, open when it stopped at the limit or failed.", "", *problems]
    return lines
