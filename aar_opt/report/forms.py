"""Report sections on the model's forms: LP relaxation bounds, and the two capacity forms.

A relaxation's run (``highs-lp``: a bound and no schedule) is never a solved run and is left
out of every solver statistic; its bound is listed in a section of its own, against the best
known value of its problem. Where the store holds MILP runs in both capacity forms, a section
compares them per case (instance, objective, order, sequencing form, solver): rows and
nonzeros of the model, LP bound, and time, with the ratios cumulative / interval per family.
"""

from __future__ import annotations

import json
import math
from collections import defaultdict
from collections.abc import Sequence
from typing import Any

import numpy as np

from aar_opt.bench.record import RunRecord
from aar_opt.options import CapacityForm, Sequencing
from aar_opt.report.analysis import AnalysedRun, best_known
from aar_opt.report.document import number, table
from aar_opt.report.metrics import DEFAULT_SHIFT_S, primal_gap, shifted_geomean

INTERVAL, CUMULATIVE = str(CapacityForm.INTERVAL), str(CapacityForm.CUMULATIVE)
AGGREGATED, DISAGGREGATED = str(Sequencing.AGGREGATED), str(Sequencing.DISAGGREGATED)
LP_RTOL = 1e-9  # LP optima this close are the same bound (simplex round-off)
Case = tuple[str, str, str, str]  # instance hash, objective, order, sequencing


def _case(record: RunRecord) -> Case:
    """The model a run solved, whatever the solver and its seed (the form apart)."""
    return (record.instance_sha, record.objective_kind, record.order, record.sequencing)


def _same(a: float | None, b: float | None) -> bool:
    return a is not None and b is not None and math.isclose(a, b, rel_tol=LP_RTOL)


def _model(record: RunRecord) -> dict[str, Any] | None:
    found: dict[str, Any] | None = json.loads(record.extra or "{}").get("model")
    return found


def relaxation_section(records: Sequence[RunRecord]) -> list[str]:
    """LP bounds of the relaxation runs, with their gap to the best known value (none when
    the store holds no relaxation run)."""
    relaxations = [r for r in records if r.relaxation]
    if not relaxations:
        return []
    best = best_known(records)
    seeds: dict[tuple[Any, ...], list[RunRecord]] = defaultdict(list)
    for r in relaxations:  # one row per case, over its solver seeds
        seeds[r.instance_sha, r.objective_kind, r.order, r.capacity, r.sequencing,
              r.capacity_form, r.solver].append(r)
    rows = []
    for found in sorted(seeds.values(), key=lambda f: (
            f[0].family, f[0].n_receivers, f[0].instance_name, f[0].objective_kind,
            f[0].order, f[0].sequencing, f[0].capacity_form)):
        r = min(found, key=lambda run: run.seed)
        known = best.get((r.instance_sha, r.objective_kind, r.order, r.capacity))
        times = [run.solve_s for run in found if run.solve_s is not None]
        rows.append([r.instance_name, r.objective_kind, r.order,
                     "on" if r.capacity else "off", r.sequencing, r.capacity_form, r.solver,
                     r.status,
                     number(r.bound, 9), number(known, 9), number(primal_gap(r.bound, known), 3),
                     number(float(np.median(times)) if times else None, 3),
                     f"{number(min(times), 3)}–{number(max(times), 3)}" if len(times) > 1
                     else "-", len(found)])
    return ["## LP relaxation bounds", "",
            "Runs of a relaxation (a bound, no schedule: never counted as solved, nor in any "
            "table above), one row per case over its solver seeds (the bound of the first). "
            "Gap = |LP bound - best known| / |best known|, the best known value from the other "
            "runs of the store; time = the LP's seconds, the median over the seeds, with their "
            "range.", "",
            table(["instance", "objective", "order", "capacity", "sequencing", "capacity form",
                   "method", "status", "LP bound", "best known", "gap", "time (s)", "range",
                   "runs"], rows, left=8), "", *_gap_closed(relaxations, best)]


def _gap_closed(relaxations: Sequence[RunRecord], best: dict[Any, float]) -> list[str]:
    """Share of the gap between the aggregated LP and the best known value that the
    disaggregated LP closes, over the cases with both (none without such a case)."""
    bounds: dict[tuple[Any, ...], dict[str, float]] = defaultdict(dict)
    for r in relaxations:
        if r.bound is not None:
            key = (r.instance_sha, r.objective_kind, r.order, r.capacity, r.capacity_form)
            bounds[key][r.sequencing] = r.bound
    closed = []
    for (sha, objective, order, capacity, _), by_form in bounds.items():
        known = best.get((sha, objective, order, capacity))
        aggregated, disaggregated = by_form.get(AGGREGATED), by_form.get(DISAGGREGATED)
        if known is not None and aggregated is not None and disaggregated is not None and (
                not math.isclose(known, aggregated, rel_tol=LP_RTOL)):
            closed.append((disaggregated - aggregated) / (known - aggregated))
    if not closed:
        return []
    return [f"The disaggregated (time-indexed) LP closes {100 * min(closed):.0f}-"
            f"{100 * max(closed):.0f} % (median {100 * float(np.median(closed)):.0f} %) of the "
            "gap between the aggregated LP and the best known value, on the "
            f"{len(closed)} cases with both LP bounds.", ""]


def _ratio(a: float | None, b: float | None) -> float | None:
    if a is None or b is None or b == 0:
        return None
    return a / b


def _geomean(values: Sequence[float | None]) -> float | None:
    found = [v for v in values if v is not None and v > 0 and math.isfinite(v)]
    return float(np.exp(np.mean(np.log(found)))) if found else None


def capacity_form_section(records: Sequence[RunRecord],
                          runs: Sequence[AnalysedRun]) -> list[str]:
    """The two capacity forms side by side (none unless the store holds both)."""
    on = [r for r in records if r.capacity]
    if {r.capacity_form for r in on} < {INTERVAL, CUMULATIVE}:
        return []
    sizes: dict[tuple[Case, str], dict[str, Any]] = {}
    lp: dict[tuple[Case, str], float | None] = {}
    for r in on:
        model = _model(r)
        if model is not None:
            sizes[_case(r), r.capacity_form] = model
        if r.relaxation:
            lp[_case(r), r.capacity_form] = r.bound
    timed: dict[tuple[Case, str, int], dict[str, AnalysedRun]] = defaultdict(dict)
    for run in runs:
        r = run.record
        if r.capacity and r.exact:
            timed[_case(r), r.solver, r.seed][r.capacity_form] = run
    pairs = sorted(((case, solver, by_form[INTERVAL], by_form[CUMULATIVE])
                    for (case, solver, _), by_form in timed.items()
                    if set(by_form) == {INTERVAL, CUMULATIVE}),
                   key=lambda p: (p[2].record.family, p[2].record.n_receivers,
                                  p[2].record.instance_name, p[0], p[1], p[2].record.seed))
    rows: list[list[object]] = []
    per_family: dict[tuple[str, str], list[Any]] = defaultdict(list)
    for case, solver, a, b in pairs:
        size_a, size_b = sizes.get((case, INTERVAL), {}), sizes.get((case, CUMULATIVE), {})
        cells = [(size_a.get("rows"), size_b.get("rows")),
                 (size_a.get("nonzeros"), size_b.get("nonzeros")),
                 (lp.get((case, INTERVAL)), lp.get((case, CUMULATIVE)))]
        r = a.record
        rows.append([r.instance_name, r.objective_kind, r.order, solver, r.seed,
                     *(f"{number(x, 9)} / {number(y, 9)}" for x, y in cells),
                     f"{_shown_time(a)} / {_shown_time(b)}",
                     number(_ratio(b.counted_s, a.counted_s), 3)])
        for family in (r.family, "all"):
            per_family[family, solver].append((a, b, cells))
    if not rows:
        return []
    lines = [
        "## Capacity forms: interval and cumulative", "",
        "Capacity on. Each cell: interval / cumulative. Rows and nonzeros of the whole model "
        "(from the solver's model sizes), the LP relaxation bound (from the relaxation runs), "
        "and the build plus solve time in seconds (`>` the limit: not proved); the ratio is "
        "the counted time of cumulative over interval.", "",
        table(["instance", "objective", "order", "method", "seed", "rows", "nonzeros",
               "LP bound", "time (s)", "time ratio"], rows, left=4), "",
        "### Per family", "",
        f"Geometric mean of the ratio cumulative / interval of rows and nonzeros; shifted "
        f"geometric mean (shift {DEFAULT_SHIFT_S:g} s) of the counted time of each form; the "
        f"cases whose two LP bounds agree within {LP_RTOL:g} (relative) out of those with "
        "both; the cases each form proved out of the cases run in both.", "",
    ]
    summary = []
    for (family, solver), found in sorted(per_family.items(),
                                          key=lambda item: (item[0][0] == "all", item[0])):
        times = [[pair[k].counted_s for pair in found] for k in (0, 1)]
        summary.append([
            family, solver, len(found),
            number(_geomean([_ratio(c[0][1], c[0][0]) for _, _, c in found]), 3),
            number(_geomean([_ratio(c[1][1], c[1][0]) for _, _, c in found]), 3),
            *(number(shifted_geomean(t), 3) if all(map(math.isfinite, t)) else "-"
              for t in times),
            f"{sum(_same(*c[2]) for _, _, c in found)} / "
            f"{sum(None not in c[2] for _, _, c in found)}",
            f"{sum(p[0].solved for p in found)} / {sum(p[1].solved for p in found)}",
        ])
    lines += [table(["family", "method", "cases", "rows ratio", "nonzeros ratio",
                     "interval sgm (s)", "cumulative sgm (s)", "LP bound equal",
                     "proved (int / cum)"],
                    summary, left=2), ""]
    return lines


def _shown_time(run: AnalysedRun) -> str:
    if run.solved:
        return number(run.counted_s, 3)
    return f">{number(run.counted_s, 3)}"

