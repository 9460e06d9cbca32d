"""Report section on memory: the peak resident memory of each method's run processes.

Each run process records its peak resident set (:attr:`RunRecord.peak_rss_mb`, ``getrusage``'s
``ru_maxrss``, or its largest child's where that is more, as CBC's under PuLP), which counts
the interpreter and the libraries loaded before the run as well as the solve: tens of MiB of
every run.
"""

from __future__ import annotations

from collections.abc import Sequence
from statistics import median

from aar_opt.report.analysis import AnalysedRun, settings_label
from aar_opt.report.document import number, table


def memory_section(runs: Sequence[AnalysedRun]) -> list[str]:
    """Per method: how many runs recorded their peak memory, its median and largest value
    (MiB), and the run of the largest; nothing when no run recorded it."""
    measured = [(run.method, run.record, peak) for run in runs
                if (peak := run.record.peak_rss_mb) is not None]
    rows = []
    for method in dict.fromkeys(name for name, _, _ in measured):
        found = [(record, peak) for name, record, peak in measured if name == method]
        largest, most = max(found, key=lambda item: item[1])
        rows.append([method, len(found), number(median(peak for _, peak in found), 4),
                     number(most, 4), f"{largest.instance_name} ({largest.n_receivers} x "
                     f"{largest.n_tankers}), {settings_label(largest)}"])
    if not rows:
        return []
    return ["## Peak memory", "",
            "Per method: the runs that recorded their process's peak resident memory, its "
            "median and its largest value in MiB, and the run of the largest. The peak "
            "counts the interpreter and the libraries loaded before the run, tens of MiB, as "
            "well as the solve.", "",
            table(["method", "runs", "median (MiB)", "largest (MiB)", "largest at"], rows), ""]
