"""Mittelmann-style summaries: per exact solver, over one common set of problems, the solved
count, the failures and the shifted geometric mean of time scaled so that the best is 1.

A summary compares solvers on the same problems only. Over one setting (objective, order,
capacity), the main table holds the exact methods that ran every problem of the setting; a
method that ran fewer (a licence's size limit, a mode it does not take: its runs are
``not_applicable`` and not counted) gets a table of its own over the problems it ran, with
every method that ran all of those. Problems are counted once by instance content hash
(:mod:`aar_opt.report.cases`).

Each problem counts its case's median counted time (the limit when unsolved). The shift of
the geometric mean is :func:`shift_for_limit` of the largest time limit, or the sweep's
``[report] shift_s`` when it names one.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence

from aar_opt.bench.record import FAILED_STATUSES
from aar_opt.report.analysis import Group
from aar_opt.report.cases import Case
from aar_opt.report.document import number, table
from aar_opt.report.metrics import shifted_geomean

SHIFT_SHARE = 0.025  # the shift is this share of the time limit: 1 s at 40 s, 15 s at 600 s
MIN_SHIFT_S = 0.01


def shift_for_limit(limit_s: float) -> float:
    """The shift (s) of the geometric mean suited to a time limit: :data:`SHIFT_SHARE` of it,
    rounded to one significant figure, at least :data:`MIN_SHIFT_S`."""
    return max(float(f"{limit_s * SHIFT_SHARE:.1g}"), MIN_SHIFT_S)


def comparison_sets(found: Sequence[Case]) -> list[tuple[list[str], list[Group]]]:
    """The (methods, problems) of each summary table over the exact cases ``found``: first
    the methods that ran every problem, then one table per smaller problem set a method ran,
    with every method that ran all of it."""
    ran: dict[str, set[Group]] = defaultdict(set)
    for case in found:
        if case.exact:
            ran[case.method].add(case.problem)
    everything = set().union(*ran.values()) if ran else set()
    subsets = [everything] + sorted({frozenset(p) for p in ran.values() if p != everything},
                                    key=lambda p: (-len(p), sorted(p)))
    sets = []
    for problems in subsets:
        members = [m for m, mine in ran.items() if problems <= mine]
        if members:
            sets.append((members, sorted(problems)))
    return sets


def summary_rows(found: Sequence[Case], members: Sequence[str], problems: Sequence[Group],
                 shift_s: float, noise: float) -> list[list[object]]:
    """One row per member method: method, problems, solved, unsolved at the limit, failed,
    shifted geometric mean (s), that mean over the best method's (best first), and whether
    it is within the ``noise`` ratio of the mean of the method above."""
    chosen = set(problems)
    counted: list[tuple[float, str, int, int, int]] = []
    for method in members:
        mine = [c for c in found if c.method == method and c.problem in chosen]
        failed = sum(any(r.record.status in FAILED_STATUSES for r in c.runs) for c in mine)
        solved = sum(c.proved for c in mine)
        sgm = shifted_geomean([c.median_s for c in mine], shift_s)
        counted.append((sgm, method, len(mine), solved, failed))
    counted.sort()
    best = counted[0][0] if counted else 1.0
    rows: list[list[object]] = []
    for k, (sgm, method, total, solved, failed) in enumerate(counted):
        above = counted[k - 1] if k else None
        close = above is not None and sgm < noise * max(above[0], MIN_SHIFT_S)
        rows.append([method, total, solved, total - solved - failed, failed, number(sgm, 3),
                     number(sgm / best if best > 0 else 1.0, 3),
                     f"within noise of {above[1]}" if close and above else ""])
    return rows


def _problem_count(found: Sequence[Case], method: str) -> int:
    return sum(c.method == method for c in found)


def summary_section(settings: Sequence[tuple[str, list[Case]]], shift_s: float | None,
                    limit_s: float | None, noise: float) -> list[str]:
    """The report's summary section: per setting, one table per comparison set."""
    shift = shift_s if shift_s is not None else shift_for_limit(limit_s or 1.0 / SHIFT_SHARE)
    lines = [
        "## Summary of the exact solvers", "",
        "Per setting (objective, order, capacity), over problems every solver of the table "
        "ran (each instance counted once, by content hash): problems solved (proved optimal "
        "or infeasible in every run), unsolved at the limit, failed (crashed, killed past the "
        "limit or rejected by the validator), and the shifted geometric mean of the time, "
        f"with shift {number(shift, 3)} s, each problem counting its median over solver seeds "
        "and its time limit when unsolved; \"scaled\" divides by the best solver's mean. A "
        "solver that ran fewer problems (a licence's size limit, a mode it does not take) "
        "is compared on those alone, in a table of its own. A mean less than "
        f"{number(noise, 3)} times the one above it is marked within the noise (the ratio "
        "of the per-problem tables).", "",
    ]
    headers = ["solver", "problems", "solved", "unsolved", "failed", "time (s)", "scaled",
               "noise"]
    for label, found in settings:
        exact = [c for c in found if c.exact]
        if not exact:
            continue
        lines += [f"### {label}", ""]
        for i, (members, problems) in enumerate(comparison_sets(exact)):
            if i:
                smallest = [m for m in members if _problem_count(exact, m) == len(problems)]
                lines += [f"On the {len(problems)} problems that "
                          + ", ".join(f"`{m}`" for m in smallest) + " ran:", ""]
            lines += [table(headers, summary_rows(exact, members, problems, shift, noise)), ""]
    return lines
