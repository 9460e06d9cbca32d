"""MIPLIB-style per-problem tables: the instance and its model's size, its difficulty label,
and per method the status, time, nodes, primal and dual values and the final gap.

One table per setting (objective, order, capacity). A problem's first row names the instance
(counted once by content hash: other names of the same file follow in brackets), its family,
receivers x tankers, the rows, columns and nonzeros of the canonical MILP of its setting (as
a MILP solver of the store built it; ``-`` when none did) and its label
(:func:`aar_opt.report.cases.difficulty`). Each method's row gives its case over solver
seeds (:mod:`aar_opt.report.cases`): the median counted time and its interquartile range,
and of its median run the status, nodes, peak resident memory, primal value (the
incumbent), dual value (the bound), final gap and gap to the best known value of the
problem. The last column compares
the exact methods' solved cases of a problem with its fastest: the ratio of times, and
``within noise`` where :func:`aar_opt.report.cases.within_noise` says so.
"""

from __future__ import annotations

import json
from collections import Counter
from collections.abc import Sequence

from aar_opt.report.analysis import Group
from aar_opt.report.cases import Case, difficulty, noise_rule, within_noise
from aar_opt.report.document import number, table

GAP_ZERO = 1e-9  # a final gap below this is round-off of a proof: shown as 0 %
HEADERS = ("instance", "family", "n x K", "rows", "columns", "nonzeros", "label", "method",
           "status", "time (s)", "IQR (s)", "nodes", "peak (MiB)", "primal", "dual", "gap",
           "gap to best",
           "runs", "against the fastest")


def model_size(found: Sequence[Case]) -> tuple[int, int, int] | None:
    """(rows, columns, nonzeros) of the MILP some run of these cases built, or ``None``."""
    for case in found:
        for run in case.runs:
            model = json.loads(run.record.extra or "{}").get("model")
            if isinstance(model, dict) and {"rows", "cols", "nonzeros"} <= model.keys():
                return int(model["rows"]), int(model["cols"]), int(model["nonzeros"])
    return None


def final_gap(primal: float | None, dual: float | None, reported: float | None) -> float | None:
    """The gap the solver reported, else ``|primal - dual| / max(|primal|, |dual|)``."""
    if reported is not None:
        return reported
    if primal is None or dual is None:
        return None
    scale = max(abs(primal), abs(dual))
    return 0.0 if scale == 0 else abs(primal - dual) / scale


def _percent(gap: float | None) -> str:
    if gap is None:
        return "-"
    return "0 %" if gap < GAP_ZERO else f"{number(100 * gap, 3)} %"


def _status(case: Case) -> str:
    counts = Counter(run.record.status for run in case.runs)
    if len(counts) == 1:
        return next(iter(counts))
    return ", ".join(f"{status} x{count}" for status, count in counts.most_common())


def _against(case: Case, fastest: Case | None, noise: float) -> str:
    if fastest is None or not case.exact or not case.proved:
        return ""  # heuristics prove nothing: no ratio to a proof
    if case is fastest:
        return "fastest"
    ratio = case.median_s / max(fastest.median_s, 1e-9)
    return f"{number(ratio, 3)}x" + (" (within noise)" if within_noise(case, fastest, noise)
                                     else "")


def _names(found: Sequence[Case]) -> str:
    names = list(dict.fromkeys(run.record.instance_name for c in found for run in c.runs))
    return names[0] + (f" (also {', '.join(names[1:])})" if len(names) > 1 else "")


def problem_rows(found: Sequence[Case], noise: float) -> list[list[object]]:
    """The rows of one setting's table (see the module docstring)."""
    by_problem: dict[Group, list[Case]] = {}
    for case in found:
        by_problem.setdefault(case.problem, []).append(case)
    labels = difficulty(found)
    rows: list[list[object]] = []

    def order(item: tuple[Group, list[Case]]) -> tuple[str, int, int, str]:
        r = item[1][0].runs[0].record
        return (r.family, r.n_receivers, r.n_tankers, r.instance_name)

    for problem, mine in sorted(by_problem.items(), key=order):
        mine.sort(key=lambda c: (not c.exact, c.median_s, c.method))
        solved = [c for c in mine if c.exact and c.proved]
        fastest = min(solved, key=lambda c: c.median_s) if solved else None
        record = mine[0].runs[0].record
        size = model_size(mine)
        head: list[object] = [_names(mine), record.family,
                              f"{record.n_receivers} x {record.n_tankers}",
                              *(size if size else ("-", "-", "-")), labels.get(problem, "-")]
        for i, case in enumerate(mine):
            r = case.typical.record
            q1, q3 = case.quartiles_s
            spread = number(q3 - q1, 3) if len(case.runs) > 1 else "-"
            rows.append([*(head if i == 0 else [""] * len(head)), case.method, _status(case),
                         number(case.median_s, 3), spread,
                         r.nodes if r.nodes >= 0 else "-", number(r.peak_rss_mb, 4),
                         number(r.objective, 7),
                         number(r.bound, 7), _percent(final_gap(r.objective, r.bound, r.gap)),
                         _percent(case.typical.gap_to_best), len(case.runs),
                         _against(case, fastest, noise)])
    return rows


def problem_section(settings: Sequence[tuple[str, list[Case]]], noise: float,
                    noise_source: str) -> list[str]:
    """The report's per-problem section: one table per setting."""
    lines = [
        "## Per-problem results", "",
        "One table per setting (objective, order, capacity). A problem's first row gives the "
        "instance (each file counted once, by content hash), its family, receivers x tankers, "
        "the size of its canonical MILP (rows, columns, nonzeros) and its label: `easy` when "
        "every exact solver proved it in every run, `medium` when some did, `hard` when none "
        "did within the limit. Per method: the status of its runs, the median time over "
        "solver seeds (build plus solve; the limit when unsolved) and its interquartile range, "
        "and of the median run the nodes, the peak resident memory of its process (MiB, "
        "interpreter and libraries included), the primal value (incumbent), the dual value "
        "(bound), the final gap and the gap to the best known value of the problem, in per "
        "cent; objectives in their own units (s for times, kg for "
        "fuel). The last column gives an exact solver's solved time over the fastest proof's; "
        f"\"within noise\" marks a difference below the noise: {noise_rule(noise)} "
        f"({noise_source}).", "",
    ]
    for label, found in settings:
        lines += [f"### {label}", "", table(HEADERS, problem_rows(found, noise), left=9), ""]
    return lines
