"""Report section on the harness itself: runs per minute and overhead per run, per sweep.

A sweep's runs are the rows started between its start and its end (``bench`` invocations on
one store at the same time share them). The overhead of a run is ``launch_s`` (launch of its
process to the start of the build) plus ``store_s`` (end of the solve to the stored row).
"""

from __future__ import annotations

from collections.abc import Sequence
from datetime import datetime
from statistics import mean
from typing import Any

from aar_opt.bench.record import RunRecord
from aar_opt.report.document import number, table


def _instant(text: str) -> float:
    """Seconds since the epoch of an ISO 8601 instant."""
    return datetime.fromisoformat(text).timestamp()


def harness_section(records: Sequence[RunRecord],
                    sweeps: Sequence[dict[str, Any]]) -> list[str]:
    """One row per finished sweep that measured its overhead; nothing when none did."""
    rows = []
    for sweep in sweeps:
        if not sweep["done"] or not sweep["finished_at"]:
            continue
        start, end = _instant(sweep["started_at"]), _instant(sweep["finished_at"])
        runs = [r for r in records if r.launch_s is not None and r.store_s is not None
                and int(start) <= _instant(r.started_at) <= end]
        if not runs:
            continue
        elapsed_s = max(end - start, 1e-9)
        work_s = mean((r.prepare_s or 0.0) + (r.build_s or 0.0) + (r.solve_s or 0.0)
                      for r in runs)
        rows.append([sweep["id"], sweep["done"], number(elapsed_s, 3),
                     number(60.0 * sweep["done"] / elapsed_s, 4),
                     number(elapsed_s / sweep["done"], 3),
                     number(mean(r.launch_s or 0.0 for r in runs), 3),
                     number(mean(r.store_s or 0.0 for r in runs), 3), number(work_s, 3)])
    if not rows:
        return []
    return ["## Harness throughput", "",
            "Per sweep: runs done, elapsed seconds, runs per minute, elapsed seconds per run "
            "(all parallel jobs together), and per run the mean seconds from the launch of its "
            "process to the start of the build (launch), from the end of the solve to the "
            "stored row (store), and of the run's own work (prepare, build and solve).", "",
            table(["sweep", "runs", "elapsed (s)", "runs/min", "s per run", "launch (s)",
                   "store (s)", "work (s)"], rows), ""]
