"""A store against a baseline store of the same sweep: the same results, and the change in time.

For a before/after study (the same sweep run at two commits, or on two machines), the report
of the new store gets a section comparing it, method by method and problem by problem
(:mod:`aar_opt.report.cases`: instance content hash, objective, order, capacity), with the
baseline store's cases of the same method on the same problem. Each side keeps only the runs
of the solver seeds both stores hold: a baseline of seed 0 made side by side with the new
store's seed 0 is compared with that run, not with noise seeds run later on a quieter or
busier machine.

- **Result**: *same* when both cases proved the problem (every run solved) with objectives
  within :data:`~aar_opt.report.analysis.AGREEMENT_RTOL` of each other (relative), or both
  proved it infeasible; *differs* when both proved it and their answers differ (a defect in one
  of the two); otherwise *open* in the store or in the baseline, or in both.
- **Time**, on the problems both proved: the ratio of this store's median time to the
  baseline's (below 1: faster now). Per method and setting the geometric mean of the ratios,
  their range, and how many are within the noise (:func:`~aar_opt.report.cases.within_noise`),
  faster or slower beyond it. The problems slower beyond the noise, and every result that
  differs, are listed.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from aar_opt.bench.provenance import provenance_of
from aar_opt.report.analysis import AGREEMENT_RTOL, AnalysedRun, Group, settings_label
from aar_opt.report.cases import MIN_TIME_S, Case, cases, noise_rule, within_noise
from aar_opt.report.document import number, table

SAME, DIFFERS, OPEN = "same", "differs", "open"
MAX_LISTED = 40  # rows of the listing of slower problems and differing results


@dataclass(frozen=True, slots=True)
class Pair:
    """One method on one problem in this store (``now``) and in the baseline (``before``)."""

    now: Case
    before: Case
    result: str
    ratio: float | None  # now's median time over before's, when both proved the problem
    noisy: bool  # the two times are within the noise


def _answer(case: Case) -> tuple[str, float | None]:
    record = case.typical.record
    return record.status, record.objective


def _result(now: Case, before: Case) -> str:
    if not (now.proved and before.proved):
        return OPEN
    (status_now, value_now), (status_before, value_before) = _answer(now), _answer(before)
    if status_now == "infeasible" or status_before == "infeasible":
        return SAME if status_now == status_before else DIFFERS
    if value_now is None or value_before is None:
        return DIFFERS
    scale = max(abs(value_now), abs(value_before), 1.0)
    return SAME if abs(value_now - value_before) <= AGREEMENT_RTOL * scale else DIFFERS


def pairs(runs: Sequence[AnalysedRun], baseline: Sequence[AnalysedRun],
          noise: float) -> list[Pair]:
    """The (method, problem) cases held by both stores, ordered by setting, family, size and
    instance name; ``noise`` is the single-run noise ratio of
    :func:`~aar_opt.report.cases.within_noise`."""
    before: dict[tuple[Group, str], Case] = {(c.problem, c.method): c for c in cases(baseline)}
    found = []
    for case in cases(runs):
        held = before.get((case.problem, case.method))
        if held is None:
            continue
        seeds = {run.record.seed for run in case.runs} & {run.record.seed for run in held.runs}
        if not seeds:
            continue
        now, old = _of_seeds(case, seeds), _of_seeds(held, seeds)
        both = now.proved and old.proved
        ratio = (max(now.median_s, MIN_TIME_S) / max(old.median_s, MIN_TIME_S)
                 if both else None)
        found.append(Pair(now=now, before=old, result=_result(now, old), ratio=ratio,
                          noisy=both and within_noise(now, old, noise)))

    def order(pair: Pair) -> tuple[str, str, str, int, str]:
        r = pair.now.typical.record
        return (pair.now.method, settings_label(r), r.family, r.n_receivers, r.instance_name)

    return sorted(found, key=order)


def _of_seeds(case: Case, seeds: set[int]) -> Case:
    """``case`` with the runs of ``seeds`` only."""
    return Case(case.problem, case.method,
                tuple(run for run in case.runs if run.record.seed in seeds))


def _summary_rows(found: Sequence[Pair]) -> list[list[object]]:
    groups: dict[tuple[str, str], list[Pair]] = defaultdict(list)
    for pair in found:
        groups[pair.now.method, settings_label(pair.now.typical.record)].append(pair)
    rows: list[list[object]] = []
    for (method, setting), members in groups.items():
        results = Counter(pair.result for pair in members)
        timed = [pair for pair in members if pair.ratio is not None]
        ratios = [pair.ratio for pair in timed if pair.ratio is not None]
        clear = [pair for pair in timed if not pair.noisy]
        geomean = float(np.exp(np.mean(np.log(ratios)))) if ratios else None
        rows.append([
            method, setting, len(members), results[SAME], results[DIFFERS],
            sum(pair.before.proved for pair in members), sum(pair.now.proved for pair in members),
            len(timed), number(geomean, 3),
            f"{number(min(ratios), 3)}–{number(max(ratios), 3)}" if ratios else "-",
            sum(pair.noisy for pair in timed),
            sum(pair.ratio is not None and pair.ratio < 1 for pair in clear),
            sum(pair.ratio is not None and pair.ratio > 1 for pair in clear),
        ])
    return rows


def _listed(pair: Pair) -> bool:
    """Whether the section lists ``pair``: its result differs, or it is slower beyond the
    noise."""
    return pair.result == DIFFERS or (pair.ratio is not None and pair.ratio > 1
                                      and not pair.noisy)


def _listed_rows(listed: Sequence[Pair]) -> list[list[object]]:
    rows = []
    for pair in listed[:MAX_LISTED]:
        r = pair.now.typical.record
        rows.append([r.instance_name, pair.now.method, settings_label(r), pair.result,
                     number(_answer(pair.before)[1], 7), number(_answer(pair.now)[1], 7),
                     number(pair.before.median_s, 3), len(pair.before.runs),
                     number(pair.now.median_s, 3), len(pair.now.runs),
                     "-" if pair.ratio is None else f"{number(pair.ratio, 3)}x"])
    return rows


def _commits(sweeps: Sequence[dict[str, Any]]) -> str:
    commits = dict.fromkeys(str(provenance_of(sweep).get("commit", "not recorded"))
                            for sweep in sweeps)
    return ", ".join(f"`{commit}`" for commit in commits) or "not recorded"


def baseline_section(runs: Sequence[AnalysedRun], baseline: Sequence[AnalysedRun],
                     baseline_path: str | Path, baseline_sweeps: Sequence[dict[str, Any]],
                     sweeps: Sequence[dict[str, Any]], noise: float) -> list[str]:
    """The section comparing this store's runs with a baseline store's (see the module
    docstring); ``sweeps`` and ``baseline_sweeps`` are the two stores' sweep rows, for their
    commits."""
    found = pairs(runs, baseline, noise)
    lines = [
        "## Against the baseline store", "",
        f"Baseline: `{baseline_path}`, {len(baseline)} runs, commit {_commits(baseline_sweeps)}; "
        f"this store: commit {_commits(sweeps)}. Per method and setting, over the problems "
        "both stores ran with that method, on the solver seeds both hold: how many have the "
        "same result (both proved, "
        f"objectives within a relative {AGREEMENT_RTOL:g}, or both infeasible) and how many "
        "differ; how many each store proved (every run solved); and on the problems both "
        "proved, this store's median time over the baseline's (below 1x: faster now): the "
        f"geometric mean, the range, and how many ratios are within the noise "
        f"({noise_rule(noise)}), faster or slower beyond it.", "",
    ]
    if not found:
        return [*lines, "No method ran a problem in both stores.", ""]
    lines += [table(["method", "setting", "problems", "same result", "differs",
                     "proved before", "proved now", "both proved", "time ratio",
                     "range", "within noise", "faster", "slower"],
                    _summary_rows(found), left=2), ""]
    listed = [pair for pair in found if _listed(pair)]
    if listed:
        more = len(listed) - MAX_LISTED
        lines += ["The problems whose result differs, or that are slower beyond the noise"
                  + (f" (the first {MAX_LISTED}; {more} more)" if more > 0 else "")
                  + "; objectives of the runs of median time, times in s:", "",
                  table(["instance", "method", "setting", "result", "value before",
                         "value now", "before (s)", "runs", "now (s)", "runs", "ratio"],
                        _listed_rows(listed), left=4), ""]
    else:
        lines += ["No result differs, and no problem is slower beyond the noise.", ""]
    return lines

