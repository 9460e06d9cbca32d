"""Optimality gaps of the heuristics per family, objective and method.

A heuristic's gap on a problem is the relative gap of its valid schedule to the best known
value of the problem (:mod:`aar_opt.report.analysis`); the best known value is proved when an
exact run of the store proved it optimal. A heuristic with several seeds (``random``) also
gets the mean over problems of its best seed's gap.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence

import numpy as np

from aar_opt.report.analysis import AGREEMENT_RTOL, AnalysedRun, Group, settings_label
from aar_opt.report.document import number, table


def _percent(values: Sequence[float]) -> str:
    return "-" if not values else f"{number(100 * float(np.mean(values)), 3)} %"


def heuristic_gap_section(runs: Sequence[AnalysedRun]) -> list[str]:
    """Per family, settings and heuristic: runs, runs at the best known value, mean and
    largest gap, mean best-of-seeds gap, runs without a schedule (none without heuristics)."""
    heuristic = [run for run in runs if not run.record.exact]
    if not heuristic:
        return []
    proved: set[Group] = {run.group for run in runs if run.record.exact
                          and run.record.status == "optimal"}
    cells: dict[tuple[str, str, str], list[AnalysedRun]] = defaultdict(list)
    for run in heuristic:
        cells[run.record.family, settings_label(run.record), run.method].append(run)
    rows = []
    for (family, settings, method), group in sorted(cells.items()):
        gaps = [run.gap_to_best for run in group if run.gap_to_best is not None]
        best_of: dict[Group, float] = {}
        for run in group:
            if run.gap_to_best is not None:
                best_of[run.group] = min(best_of.get(run.group, np.inf), run.gap_to_best)
        seeds = len({run.record.seed for run in group})
        rows.append([
            family, settings, method, len(group), sum(g <= AGREEMENT_RTOL for g in gaps),
            _percent(gaps), "-" if not gaps else f"{number(100 * max(gaps), 3)} %",
            _percent(list(best_of.values())) if seeds > 1 else "-",
            len(group) - len(gaps), sum(run.group not in proved for run in group),
        ])
    return ["## Heuristic gaps", "",
            "Gap of each heuristic's schedule to the best known value of its problem "
            f"(relative; `at best` within {AGREEMENT_RTOL:g}); `best seed` the mean over "
            "problems of the best gap of the method's seeds; `no schedule` runs without a "
            "valid schedule; `best unproved` runs whose best known value no exact run proved "
            "optimal (their gaps are to an incumbent).", "",
            table(["family", "settings", "method", "runs", "at best", "mean gap", "max gap",
                   "best seed", "no schedule", "best unproved"], rows, left=3), ""]
