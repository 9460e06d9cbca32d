"""The ``[report]`` table of a sweep file: what the report compares beyond its usual sections.

::

    [report]
    compare = ["dp", "lap"]          # methods whose speed-up is reported (method labels)
    against = ["highs", "cpsat"]     # the reference set: its best time per case
    shift_s = 0.01                   # optional: shift of the geometric means (s)
    note = "Measured under load."    # optional: a paragraph at the top of the report

A method label is the solver's name, with its sequencing and capacity forms in brackets where
they are not the defaults (``highs (aggregated)``), as every table of the report writes it.
The table is stored with the sweep (the store's ``sweeps`` rows), so ``aar-opt report`` reads
it from the store alone.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from aar_opt.report.metrics import DEFAULT_SHIFT_S

_KEYS = frozenset({"compare", "against", "shift_s", "note"})


@dataclass(frozen=True, slots=True)
class ReportSpec:
    """Speed-up of the ``compare`` methods against the best of ``against`` (shift in s), and
    a note for the top of the report."""

    compare: tuple[str, ...] = ()
    against: tuple[str, ...] = ()
    shift_s: float = DEFAULT_SHIFT_S
    note: str = ""

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict (the inverse of :func:`report_spec_from_dict`; no comparison keys
        when the table names none)."""
        found: dict[str, Any] = {"shift_s": self.shift_s, "note": self.note}
        if self.compare:
            found |= {"compare": list(self.compare), "against": list(self.against)}
        return found


def _names(key: str, value: object) -> tuple[str, ...]:
    items: list[object] = list(value) if isinstance(value, list) else [value]
    names = tuple(item for item in items if isinstance(item, str) and item)
    if not names or len(names) != len(items):
        raise TypeError(f"sweep: report.{key} {value!r} must be a method name or a non-empty "
                        "list of them")
    return names


def report_spec_from_dict(data: object) -> ReportSpec:
    """A :class:`ReportSpec` from the parsed ``[report]`` table; ``ValueError``/``TypeError``
    naming the key (an unknown key, ``compare`` without ``against``, a method in both)."""
    if not isinstance(data, dict):
        raise TypeError("sweep: report must be a table ([report])")
    unknown = sorted(set(data) - _KEYS)
    if unknown:
        raise ValueError(f"sweep: report has unknown key(s) {', '.join(unknown)}; valid keys: "
                         f"{', '.join(sorted(_KEYS))}")
    if ("compare" in data) != ("against" in data):
        raise ValueError("sweep: report needs both 'compare' and 'against'")
    compare = _names("compare", data["compare"]) if "compare" in data else ()
    against = _names("against", data["against"]) if "against" in data else ()
    both = sorted(set(compare) & set(against))
    if both:
        raise ValueError(f"sweep: report method(s) {', '.join(both)} in both compare and against")
    shift = data.get("shift_s", DEFAULT_SHIFT_S)
    if not isinstance(shift, int | float) or isinstance(shift, bool) or not (
            math.isfinite(shift) and shift >= 0):
        raise ValueError(f"sweep: report.shift_s {shift!r} must be a finite number >= 0")
    note = data.get("note", "")
    if not isinstance(note, str):
        raise TypeError(f"sweep: report.note {note!r} must be a string")
    return ReportSpec(compare=compare, against=against, shift_s=float(shift), note=note)


def stored_report_specs(sweeps: Sequence[dict[str, Any]]) -> list[ReportSpec]:
    """The distinct ``[report]`` tables of the latest ``bench`` invocation that gave one, from
    the store's ``sweeps`` rows (their ``sweep`` column, the JSON of
    :func:`aar_opt.bench.sweep.sweep_text`); none for a store without one."""
    for row in reversed(sweeps):
        found: list[ReportSpec] = []
        for part in json.loads(row.get("sweep") or "[]"):
            spec = report_spec_from_dict(part.get("report", {}))
            if (spec.compare or spec.note) and spec not in found:
                found.append(spec)
        if found:
            return found
    return []
