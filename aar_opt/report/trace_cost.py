"""What tracing costs: the seconds solvers spend in trace callbacks, and the solve time with
traces against the same run without them.

Every traced run of a solver that traces through callbacks reports ``trace_callback_s`` in
its ``extra``; its share of the run's solve time is the direct cost (SPEC §11 aims below
:data:`CALLBACK_SHARE_GOAL`). A sweep with ``trace = [true, false]`` also makes each run
without the callbacks; the ratio of the solve times of such a pair (same instance, solver
and options but the trace) is the whole cost, callbacks and what they disturb, noise
included.
"""

from __future__ import annotations

import json
import math
from collections import defaultdict
from collections.abc import Sequence

import numpy as np

from aar_opt.bench.record import RunRecord
from aar_opt.report.document import number, table

CALLBACK_SHARE_GOAL = 0.05
MIN_SOLVE_S = 1e-3  # shares and ratios of faster solves are clock noise: left out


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
    valid runs that differ only in the trace option."""
    pairs: dict[tuple[object, ...], dict[bool, RunRecord]] = defaultdict(dict)
    for r in records:
        if not r.failed and r.solve_s is not None and r.solve_s >= MIN_SOLVE_S:
            pairs[_pair_key(r)][r.traced] = r
    found: dict[str, list[float]] = defaultdict(list)
    for pair in pairs.values():
        if True in pair and False in pair:
            with_s, without_s = pair[True].solve_s, pair[False].solve_s
            assert with_s is not None and without_s is not None
            found[pair[True].solver].append(with_s / without_s)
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
        "solve time with traces over the same run without (pairs differing only there).", "",
        table(["solver", "runs", "median share", "largest share",
               f"over {CALLBACK_SHARE_GOAL:.0%}", "pairs", "time ratio with/without"], rows),
        "",
    ]
