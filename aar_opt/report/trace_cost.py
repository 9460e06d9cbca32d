"""What tracing costs: the seconds solvers spend in trace callbacks, and the solve time with
traces against the same run without them.

Every traced run of a solver that traces through callbacks reports ``trace_callback_s`` in
its ``extra``; its share of the run's solve time is the direct cost (SPEC §11 aims below
:data:`CALLBACK_SHARE_GOAL`). A sweep with ``trace = [true, false]`` also makes each run
without the callbacks; the ratio of the solve times of such a pair (same instance, solver
and options but the trace, both solved, the untraced in at least :data:`MIN_RATIO_SOLVE_S`)
is the whole cost, callbacks and what they disturb, noise included.
"""

from __future__ import annotations

import json
import math
from collections import defaultdict
from collections.abc import Sequence

import numpy as np

from aar_opt.bench.record import SOLVED_STATUSES, RunRecord
from aar_opt.report.document import number, table

CALLBACK_SHARE_GOAL = 0.05
MIN_SOLVE_S = 1e-3  # callback shares of faster solves are clock noise: left out
MIN_RATIO_SOLVE_S = 0.1  # time ratios of faster solves are start-up noise: left out


def callback_share(record: RunRecord) -> float | None:
    """Seconds in trace callbacks over solve seconds; ``None`` when not measured or the
    solve took under :data:`MIN_SOLVE_S`."""
    spent = json.loads(record.extra or "{}").get("trace_callback_s")
    if spent is None or record.solve_s is None or record.solve_s < MIN_SOLVE_S:
        return None
    return float(spent) / record.solve_s


def _pair_key(record: RunRecord) -> tuple[object, ...]:
    return (record.instance_sha, record.solver, record.objective_kind, record.order,
            record.capacity, record.sequencing, record.capacity_form, record.seed,
            record.time_limit_s, record.threads)


def traced_ratios(records: Sequence[RunRecord]) -> dict[str, list[float]]:
    """Per solver, solve seconds with traces over solve seconds without, one per pair of
    solved runs that differ only in the trace option (the untraced one at least
    :data:`MIN_RATIO_SOLVE_S`)."""
    pairs: dict[tuple[object, ...], dict[bool, float]] = defaultdict(dict)
    for r in records:
        if r.status in SOLVED_STATUSES and r.solve_s is not None:
            pairs[_pair_key(r)][r.traced] = r.solve_s
    found: dict[str, list[float]] = defaultdict(list)
    for key, pair in pairs.items():
        if True in pair and pair.get(False, 0.0) >= MIN_RATIO_SOLVE_S:
            found[str(key[1])].append(pair[True] / pair[False])
    return dict(found)


def trace_cost_section(records: Sequence[RunRecord]) -> list[str]:
    """The section; nothing when no run measured its callbacks."""
    shares: dict[str, list[float]] = defaultdict(list)
    for r in records:
        if r.traced and not r.failed and (share := callback_share(r)) is not None:
            shares[r.solver].append(share)
    if not any(shares.values()):
        return []
    ratios = traced_ratios(records)
    rows = []
    for solver in sorted(shares):
        found, mine = shares[solver], ratios.get(solver, [])
        rows.append([solver, len(found), number(float(np.median(found)), 3),
                     number(max(found), 3),
                     sum(share > CALLBACK_SHARE_GOAL for share in found), len(mine),
                     number(math.exp(float(np.mean(np.log(mine)))) if mine else None, 4)])
    return [
        "## Cost of the traces", "",
        "Per solver: the share of the solve time spent inside trace callbacks (median and "
        f"largest over its runs of at least {MIN_SOLVE_S:g} s; the goal is under "
        f"{CALLBACK_SHARE_GOAL:.0%}) and the runs above that goal; and, where the sweep also "
        "ran without trace callbacks (`trace = [true, false]`), the geometric mean of the "
        "solve time with traces over the same run without (pairs differing only there, both "
        f"solved, the untraced in at least {MIN_RATIO_SOLVE_S:g} s).", "",
        table(["solver", "runs", "median share", "largest share",
               f"over {CALLBACK_SHARE_GOAL:.0%}", "pairs", "time ratio with/without"], rows),
        "",
    ]
