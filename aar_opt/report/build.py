"""The benchmark report: Markdown (or HTML) plus PNG plots, from the runs of a result store."""

from __future__ import annotations

import logging
import math
import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from aar_opt.bench.record import FAILED_STATUSES, RunRecord
from aar_opt.bench.store import Store
from aar_opt.report import plots
from aar_opt.report.analysis import (
    AGREEMENT_RTOL,
    AnalysedRun,
    analyse,
    disagreements,
    fuel_indexes,
    invalid_bounds,
    settings_label,
)
from aar_opt.report.anytime import anytime_section
from aar_opt.report.baseline import baseline_section
from aar_opt.report.bound_curves import open_problem_figures
from aar_opt.report.capacity import capacity_join_section
from aar_opt.report.cases import cases, distinct_runs, noise_ratio, profile
from aar_opt.report.document import number, table, to_html
from aar_opt.report.forms import capacity_form_section, relaxation_section
from aar_opt.report.header import header_lines
from aar_opt.report.heuristics import heuristic_gap_section
from aar_opt.report.memory import memory_section
from aar_opt.report.metrics import DEFAULT_SHIFT_S
from aar_opt.report.notes import notes_section
from aar_opt.report.overhead import harness_section
from aar_opt.report.problem_table import problem_section
from aar_opt.report.spec import ReportSpec, stored_report_specs
from aar_opt.report.speedup import speedup_section
from aar_opt.report.summary import summary_section
from aar_opt.report.trace_cost import trace_cost_section
from aar_opt.report.unproven import unproven_section

logger = logging.getLogger(__name__)

FORMATS = ("md", "html")
PROFILE_TAUS = (1.0, 2.0, 4.0, 10.0)
MAX_FAILURES_LISTED = 60


def _by_settings(runs: Sequence[AnalysedRun]) -> list[tuple[str, str, list[AnalysedRun]]]:
    """Runs grouped by settings (objective, order, capacity), largest group first, with a
    file-name slug per group."""
    groups: dict[str, list[AnalysedRun]] = {}
    for run in runs:
        groups.setdefault(settings_label(run.record), []).append(run)
    ordered = sorted(groups.items(), key=lambda item: -len(item[1]))
    return [(label, re.sub(r"[^a-z0-9]+", "-", label).strip("-"), group)
            for label, group in ordered]


def _profile_section(runs: Sequence[AnalysedRun], out: Path) -> list[str]:
    lines = [
        "## Performance profiles", "",
        "Dolan–Moré profiles of the exact solvers, one per setting, on the problems (instance, "
        "objective, order, capacity) that each of them ran, a solver's time on a problem being "
        "its median over solver seeds, and a problem solved when every seed's run proved it: "
        "rho(tau) is the fraction of "
        "problems a solver solved within tau times the fastest solver's time; unsolved "
        "problems never count: a curve ends at the right edge, marked `unsolved`, at the "
        "fraction its solver solved. Heuristics are left out (they do not prove optimality). "
        f"A figure is drawn over {plots.MIN_PROFILE_PROBLEMS} problems or more (over fewer, "
        f"the table alone), with at most {plots.MAX_SERIES} solvers a panel, each solver in "
        "the same colour and marker in every figure. A traced and an untraced run of one "
        "solver count as one solver, by its traced runs where it has any (the untraced ones "
        "are the trace-overhead baseline, compared in a section of their own).", "",
    ]
    styles = plots.report_styles(runs)
    for label, slug, group in _by_settings(runs):
        names, prof = profile(plots.figure_runs(group), exact_only=True)
        names = [plots.without_untraced(name) for name in names]
        lines += [f"### {label}", ""]
        if len(names) < 2 or prof.ratios.shape[0] == 0:
            lines += ["Fewer than two exact solvers ran these problems: no profile.", ""]
            continue
        if prof.ratios.shape[0] < plots.MIN_PROFILE_PROBLEMS:
            lines += [f"{prof.ratios.shape[0]} problems, fewer than "
                      f"{plots.MIN_PROFILE_PROBLEMS}: the table alone, no figure.", ""]
        else:
            name = f"profile-{slug}.png"
            plots.profile_plot(names, prof, out / name, label, styles=styles)
            lines += [f"![performance profile, {label}]({name})", ""]
        rows = [[method, *(number(float(prof.at(tau)[j]), 3) for tau in PROFILE_TAUS),
                 number(float(prof.at(math.inf)[j]), 3)] for j, method in enumerate(names)]
        lines += [table(["method", *(f"rho({tau:g})" for tau in PROFILE_TAUS), "solved"],
                        rows), ""]
    return lines


def _size_section(runs: Sequence[AnalysedRun], out: Path) -> list[str]:
    lines = [
        "## Time and gap versus size", "",
        "Counted time (unsolved at the limit) and the relative gap of each run's objective to "
        "the best known value of its problem, against the number of receivers, drawn at the "
        f"true n (the methods' markers set {plots.DODGE_PT:g} pt apart around it, so that "
        "they do not hide one another). A run that found no schedule where another run found "
        f"one sits on the gap figure's top row `{plots.NO_SCHEDULE}`, counted in its legend "
        "entry. The exact solvers and the heuristics have figures of their own; a traced and "
        "an untraced run of one solver are one solver, by its traced runs where it has any.",
        "",
    ]
    styles = plots.report_styles(runs)
    for label, slug, group in _by_settings(runs):
        lines += [f"### {label}", ""]
        for kind, exact in plots.CLASSES:
            chosen = plots.of_class(group, exact)
            if not chosen:
                continue
            end = f"{slug}{'' if exact else '-heuristics'}.png"
            time_plot, gap_plot = f"time_vs_size-{end}", f"gap_vs_size-{end}"
            plots.versus_size_plot(chosen, "time", out / time_plot, f"{label}; {kind}", styles)
            plots.versus_size_plot(chosen, "gap", out / gap_plot, f"{label}; {kind}", styles)
            lines += [f"![time versus size, {label}, {kind}]({time_plot})", "",
                      f"![gap versus size, {label}, {kind}]({gap_plot})", ""]
    return lines


def _fuel_section(runs: Sequence[AnalysedRun], out: Path) -> list[str]:
    rows = fuel_indexes(runs)
    lines = [
        "## Fuel at refuel start (the paper's two indexes)", "",
        "Minimum and mean fuel of the receivers at the start of their refuelling (kg, larger "
        "is better), from the validator, averaged over each method's valid schedules, per "
        "family and settings (objective optimised, order, capacity).", "",
    ]
    if not rows:
        return [*lines, "No valid schedule in the store.", ""]
    lines += [table(["family", "settings", "method", "min fuel (kg)", "mean fuel (kg)",
                     "runs"], [[f, o, m, number(a, 6), number(b, 6), c]
                               for f, o, m, a, b, c in rows], left=3), ""]
    first = rows[0][:2]
    mine = plots.figure_runs(r for r in runs if (r.record.family,
                                                  settings_label(r.record)) == first)
    exact = {plots.figure_method(r): r.record.exact for r in mine}
    bars = sorted(((plots.without_untraced(m), a, b) for _, _, m, a, b, _ in fuel_indexes(mine)),
                  key=lambda bar: (not exact[bar[0]], bar[0]))
    plots.fuel_bars([m for m, _, _ in bars], [a for _, a, _ in bars], [b for _, _, b in bars],
                    out / "fuel_indexes.png", f"Fuel at refuel start: {first[0]}; {first[1]}",
                    exact=[exact[m] for m, _, _ in bars])
    return [*lines, "![fuel indexes](fuel_indexes.png)", "",
            f"The figure shows family {first[0]}, settings {first[1]}: bars from 0 kg, the "
            "exact solvers and the heuristics in panels of their own, the values printed on "
            f"the bars where they differ by less than {plots.TINY_SPREAD:.0%}; a traced and "
            "an untraced run of one solver are one bar, by its traced runs where it has any.",
            ""]


def _agreement_section(runs: Sequence[AnalysedRun]) -> list[str]:
    wrong, cut = disagreements(runs), invalid_bounds(runs)
    lines = ["## Agreement of the exact solvers", ""]
    if not wrong:
        lines += [f"Every `optimal` result of an exact solver is within {AGREEMENT_RTOL:g} "
                  "(relative) of the best known value of its problem, and no exact solver "
                  "declared a problem `infeasible` that another run solved.", ""]
    else:
        rows = [[r.record.instance_name, r.record.objective_kind, r.record.order,
                 r.record.capacity, r.method, r.record.status, number(r.record.objective, 9),
                 number(r.best, 9), number(r.gap_to_best, 3)] for r in wrong]
        lines += [f"{len(wrong)} exact results contradict the best known value (`optimal` "
                  f"off by more than {AGREEMENT_RTOL:g}, or `infeasible` where a schedule "
                  "exists):", "",
                  table(["instance", "objective", "order", "capacity", "method", "status",
                         "objective value", "best known", "gap"], rows, left=6), ""]
    if not cut:
        return [*lines, "No bound of an exact solver cuts off the best known value of its "
                "problem.", ""]
    rows = [[r.record.instance_name, r.record.objective_kind, r.record.order, r.method,
             r.record.status, number(r.record.bound, 9), number(r.best, 9)] for r in cut]
    return [*lines, f"{len(cut)} bounds reported by exact solvers cut off a valid schedule "
            "(a lower bound above the best known value, or an upper bound below it): they "
            "are wrong, and the per-problem tables show them as reported.", "",
            table(["instance", "objective", "order", "method", "status", "bound",
                   "best known"], rows, left=5), ""]


def _failure_section(records: Sequence[RunRecord]) -> list[str]:
    failed = [r for r in records if r.status in FAILED_STATUSES]
    lines = ["## Failed runs", ""]
    if not failed:
        return [*lines, "None.", ""]
    rows = [[r.instance_name, r.solver, r.objective_kind, r.order, r.capacity, r.status,
             r.message[:160]] for r in failed[:MAX_FAILURES_LISTED]]
    more = len(failed) - len(rows)
    return [*lines, f"{len(failed)} runs crashed, were killed or were rejected by the "
            "validator" + (f" ({more} not listed)" if more > 0 else "") + ".", "",
            table(["instance", "method", "objective", "order", "capacity", "status",
                   "reason"], rows, left=7), ""]


def _named_shift_s(specs: Sequence[ReportSpec]) -> float | None:
    """The shift a sweep's ``[report]`` table names, ``None`` when none does."""
    named = [spec.shift_s for spec in specs if spec.shift_s != DEFAULT_SHIFT_S]
    return named[0] if named else None


def _largest_limit_s(records: Sequence[RunRecord]) -> float | None:
    limits = [r.time_limit_s for r in records if r.time_limit_s is not None]
    return max(limits) if limits else None


def _read_store(path: str | Path) -> tuple[list[RunRecord], list[dict[str, Any]]]:
    """The runs and sweeps of a store; :class:`ValueError` when it is missing or empty."""
    if not Path(path).exists():
        raise ValueError(f"{path}: no such store")
    with Store(path, read_only=True) as store:
        records, sweeps = store.records(), store.sweeps()
    if not records:
        raise ValueError(f"{path}: the store holds no run")
    return records, sweeps


def write_report(store_path: str | Path, out_dir: str | Path, fmt: str = "md",
                 command: str = "", baseline: str | Path | None = None) -> Path:
    """Write ``report.md`` (or ``report.html``) and its PNG plots into ``out_dir``.

    The header lists the ``bench`` commands recorded in the store and ``command`` (the one
    that writes the report, when given). Every section counts one run per problem, method
    and solver seed (:func:`aar_opt.report.cases.distinct_runs`). With ``baseline``, another
    store of the same sweep (made at another commit, say), a section compares the two
    (:mod:`aar_opt.report.baseline`).
    """
    if fmt not in FORMATS:
        raise ValueError(f"format {fmt!r} is not one of {', '.join(FORMATS)}")
    out = Path(out_dir)
    records, sweeps = _read_store(store_path)
    before_records, before_sweeps = ([], []) if baseline is None else _read_store(baseline)
    out.mkdir(parents=True, exist_ok=True)
    runs = distinct_runs(analyse(records))
    specs = stored_report_specs(sweeps)
    settings = [(label, cases(group)) for label, _, group in _by_settings(runs)]
    noise, noise_source = noise_ratio([c for _, found in settings for c in found], sweeps)
    lines = [
        *header_lines(records, sweeps, command), *harness_section(records, sweeps),
        *notes_section(records, specs),
        *(line for spec in specs for line in speedup_section(runs, spec, noise)),
        *([] if baseline is None else baseline_section(
            runs, distinct_runs(analyse(before_records)), baseline, before_sweeps, sweeps,
            noise)),
        *capacity_join_section(runs), *heuristic_gap_section(runs),
        *summary_section(settings, _named_shift_s(specs), _largest_limit_s(records), noise),
        *_profile_section(runs, out),
        *_size_section(runs, out), *_fuel_section(runs, out),
        *anytime_section(_by_settings(runs), out),
        *open_problem_figures(settings, out, plots.report_styles(runs)),
        *trace_cost_section(records), *memory_section(runs), *unproven_section(runs),
        *_agreement_section(runs), *capacity_form_section(records, runs),
        *relaxation_section(records), *_failure_section(records),
        *problem_section(settings, noise, noise_source),
    ]
    markdown = "\n".join(lines)
    logger.info("report of %d runs into %s", len(records), out)
    if fmt == "html":
        path = out / "report.html"
        path.write_text(to_html(markdown, "Benchmark report"))
    else:
        path = out / "report.md"
        path.write_text(markdown)
    return path

