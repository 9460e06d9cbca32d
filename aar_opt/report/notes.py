"""Paragraphs for the top of a report: the sweep's own notes and how repeated runs are timed."""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence

from aar_opt.bench.record import RunRecord
from aar_opt.report.spec import ReportSpec


def notes_section(records: Sequence[RunRecord], specs: Sequence[ReportSpec]) -> list[str]:
    """The ``note`` of each ``[report]`` table, and a line on the runs with ``repeats``."""
    lines = [line for spec in specs if spec.note for line in (spec.note, "")]
    repeats = Counter(r.repeats for r in records if r.repeats > 1)
    if repeats:
        counts = ", ".join(f"{count} runs {times} times" for times, count in sorted(
            repeats.items()))
        lines += [f"Repeated runs: {counts}, each in one process (the sweep's `repeats`; the "
                  "first solves warm up imports and first calls). Such a run keeps the last "
                  "solve's result and the **median** build and solve times of its solves "
                  "(each solve's times in `extra.repeat_s`).", ""]
    return lines
