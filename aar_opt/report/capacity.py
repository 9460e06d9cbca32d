"""The join of each case with queue capacity to its optimum without capacity: does it bind?

For a case with capacity on (instance, objective, order), the optimum without capacity is the
best value of the exact runs of the same instance, objective and order with capacity off in
the same store that proved ``optimal``. Capacity only removes schedules, so the optimum with
capacity is never better. It **binds** (``yes``) when the best known value with capacity was
proved optimal, or an exact run's bound with capacity is, and it is worse than the optimum
without capacity by more than the agreement tolerance; it does not (``no``) when a valid
schedule with capacity reaches the optimum without it; ``?`` otherwise (neither proved).
"""

from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Sequence

from aar_opt.options import Objective
from aar_opt.report.analysis import AGREEMENT_RTOL, AnalysedRun
from aar_opt.report.document import number, table

Case = tuple[str, str, str]  # instance hash, objective, order


def _case(run: AnalysedRun) -> Case:
    r = run.record
    return (r.instance_sha, r.objective_kind, r.order)


def _close(a: float, b: float) -> bool:
    return math.isclose(a, b, rel_tol=AGREEMENT_RTOL, abs_tol=AGREEMENT_RTOL)


def optima_without_capacity(runs: Sequence[AnalysedRun]) -> dict[Case, float]:
    """Best proved-optimal value per case among the exact runs with capacity off."""
    found: dict[Case, float] = {}
    for run in runs:
        r = run.record
        if r.capacity or not r.exact or r.status != "optimal" or r.objective is None:
            continue
        key, kind = _case(run), Objective(r.objective_kind)
        if key not in found or kind.better(r.objective, found[key]):
            found[key] = r.objective
    return found


def binds(on: Sequence[AnalysedRun], optimum_off: float) -> str:
    """``yes``, ``no`` or ``?`` for the runs with capacity on of one case (see the module)."""
    kind = Objective(on[0].record.objective_kind)
    best = on[0].best
    if best is not None and _close(best, optimum_off):
        return "no"
    proved = [r.record.objective for r in on if r.record.exact and r.record.status == "optimal"
              and r.record.objective is not None]
    bounds = [r.record.bound for r in on if r.record.exact and r.record.bound is not None]
    worse = [value for value in [*proved, *bounds]
             if kind.better(optimum_off, value) and not _close(value, optimum_off)]
    return "yes" if worse else "?"


def capacity_join_section(runs: Sequence[AnalysedRun]) -> list[str]:
    """Per case with capacity on: its best value, the optimum without capacity, whether
    capacity binds; then the count per family (none when no case has both)."""
    off = optima_without_capacity(runs)
    cases: dict[Case, list[AnalysedRun]] = defaultdict(list)
    for run in runs:
        if run.record.capacity and _case(run) in off:
            cases[_case(run)].append(run)
    if not cases:
        return []
    rows, per_family = [], defaultdict(list)
    for key, on in sorted(cases.items(), key=lambda item: (
            item[1][0].record.family, item[1][0].record.n_receivers,
            item[1][0].record.instance_name, item[0][1:])):
        r = on[0].record
        proved = any(x.record.exact and x.record.status == "optimal" for x in on)
        verdict = binds(on, off[key])
        rows.append([r.instance_name, r.objective_kind, r.order, r.n_receivers, r.n_tankers,
                     number(on[0].best, 9) + ("" if proved else " (not proved)"),
                     number(off[key], 9), verdict])
        per_family[r.family].append(verdict)
        per_family["all"].append(verdict)
    summary = [[family, len(v), v.count("yes"), v.count("no"), v.count("?")]
               for family, v in sorted(per_family.items(), key=lambda i: (i[0] == "all", i[0]))]
    return ["## Capacity on against the optimum without capacity", "",
            "Per case with queue capacity on: the best known value with capacity (`not "
            "proved` when no exact run proved it optimal), the optimum of the same instance, "
            "objective and order with capacity off (an exact run's proved optimum in this "
            "store), and whether capacity binds: `yes` when the proved optimum or an exact "
            "bound with capacity is worse than the optimum without it (by more than "
            f"{AGREEMENT_RTOL:g}, relative), `no` when a schedule with capacity reaches it, "
            "`?` otherwise.", "",
            table(["instance", "objective", "order", "n", "tankers", "with capacity",
                   "without capacity", "capacity binds"], rows, left=3), "",
            table(["family", "cases", "binds", "does not", "unknown"], summary), ""]
