"""Speed-up of a method against a named reference set, with proven/unproven semantics.

Per case (a problem: instance, objective, order, capacity, seed) on which the compared method
and at least one reference method ran, the reference time is the best counted time of the
reference runs that proved the case, or, when none did, their best counted time (the limit).
The speed-up is the reference time over the method's counted time:

- plain when both the method and a reference method proved the case;
- ``>`` (a lower bound) when only the method proved it: the reference would take longer;
- ``<`` (an upper bound) when only a reference method proved it: the method would take
  longer than its limit;
- ``-`` when neither did.

Per capacity setting and family (and over all), the ratio of the shifted geometric means of the
reference times and of the method's times (the shift named in the sweep's ``[report]``
table); it is a lower bound when some cases are ``>`` and none ``<``, an upper bound the other
way round. The least plain ratio of a group says whether the method was ever slower.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from aar_opt.report.analysis import AnalysedRun, ProblemKey
from aar_opt.report.document import number, table
from aar_opt.report.metrics import shifted_geomean
from aar_opt.report.spec import ReportSpec

MIN_RATIO_TIME_S = 1e-6  # about the clock's resolution: a zero time would make a ratio infinite
EXACT, LOWER, UPPER = "", ">", "<"


@dataclass(frozen=True, slots=True)
class Speedup:
    """One case: the method's run, the reference run whose time counts, the ratio and its
    kind (:data:`EXACT`, :data:`LOWER` or :data:`UPPER`; ratio ``None`` when neither proved)."""

    run: AnalysedRun
    reference: AnalysedRun
    reference_s: float
    ratio: float | None
    kind: str

    @property
    def text(self) -> str:
        """The ratio as the report writes it, e.g. ``>12.5x``."""
        return "-" if self.ratio is None else f"{self.kind}{number(self.ratio, 3)}x"


def _time(seconds: float) -> float:
    return max(seconds, MIN_RATIO_TIME_S)


def speedups(runs: Sequence[AnalysedRun], method: str,
             against: Sequence[str]) -> list[Speedup]:
    """The cases of ``method`` that the ``against`` methods also ran, ordered by family, size
    and instance name."""
    mine: dict[ProblemKey, AnalysedRun] = {}
    references: dict[ProblemKey, list[AnalysedRun]] = defaultdict(list)
    for run in runs:
        if run.method == method:
            kept = mine.get(run.problem)
            if kept is None or run.counted_s < kept.counted_s:
                mine[run.problem] = run
        elif run.method in against:
            references[run.problem].append(run)
    found = []
    for key, run in mine.items():
        if not references[key]:
            continue
        proved = [r for r in references[key] if r.solved]
        reference = min(proved or references[key], key=lambda r: r.counted_s)
        ratio: float | None = _time(reference.counted_s) / _time(run.counted_s)
        if run.solved:
            kind = EXACT if proved else LOWER
        elif proved:
            kind = UPPER
        else:
            kind, ratio = EXACT, None
        found.append(Speedup(run=run, reference=reference, reference_s=reference.counted_s,
                             ratio=ratio, kind=kind))
    return sorted(found, key=lambda s: (s.run.record.family, s.run.record.n_receivers,
                                        s.run.record.instance_name, s.run.problem))


def family_ratio(cases: Sequence[Speedup], shift_s: float) -> tuple[float | None, str]:
    """Shifted geometric mean of the reference times over that of the method's times, and
    its kind: :data:`LOWER` when some cases are lower bounds and none upper bounds,
    :data:`UPPER` the other way round, ``~`` when both occur (neither a bound); cases that
    neither side proved are left out."""
    cases = [c for c in cases if c.ratio is not None]
    if not cases:
        return None, EXACT
    ours = shifted_geomean([_time(c.run.counted_s) for c in cases], shift_s)
    theirs = shifted_geomean([_time(c.reference_s) for c in cases], shift_s)
    kinds = {c.kind for c in cases}
    kind = "~" if {LOWER, UPPER} <= kinds else LOWER if LOWER in kinds else (
        UPPER if UPPER in kinds else EXACT)
    return (theirs / ours if ours > 0 else None), kind


def _build_ratio(cases: Sequence[Speedup]) -> float | None:
    """Geometric mean of reference build over method build, on cases both proved."""
    ratios = [c.reference.record.build_s / c.run.record.build_s for c in cases
              if c.kind == EXACT and c.ratio is not None and c.run.record.build_s
              and c.reference.record.build_s]
    return float(np.exp(np.mean(np.log(ratios)))) if ratios else None


def _groups(found: Sequence[Speedup]) -> list[tuple[str, str, list[Speedup]]]:
    """The cases per capacity setting and family, each setting's "all", and over every
    setting when there are several: (capacity "on" / "off" / "all", family, cases)."""
    by_setting: dict[str, list[Speedup]] = defaultdict(list)
    for case in found:
        by_setting["on" if case.run.record.capacity else "off"].append(case)
    groups: list[tuple[str, str, list[Speedup]]] = []
    for capacity, cases in sorted(by_setting.items(), reverse=True):  # "on" first
        by_family: dict[str, list[Speedup]] = defaultdict(list)
        for case in cases:
            by_family[case.run.record.family].append(case)
        groups += [(capacity, family, group) for family, group in sorted(by_family.items())]
        groups.append((capacity, "all", cases))
    if len(by_setting) > 1:
        groups.append(("all", "all", list(found)))
    return groups


def _shown(run: AnalysedRun) -> str:
    return number(run.counted_s, 3) if run.solved else f">{number(run.counted_s, 3)}"


def speedup_section(runs: Sequence[AnalysedRun], spec: ReportSpec) -> list[str]:
    """The speed-up tables of the ``compare`` methods against the ``against`` set (none when
    no case has both)."""
    against = ", ".join(f"`{name}`" for name in spec.against)
    cases = {method: speedups(runs, method, spec.against) for method in spec.compare}
    if not any(cases.values()):
        return []
    lines = [
        f"## Speed-up against {against}", "",
        f"Per case, speed-up = best time of {against} (among the runs that proved the case, "
        "else their counted time, the limit) / the method's time; times are build plus solve "
        "seconds, `>` a time that did not prove the case (counted as the limit). `>` before a "
        "speed-up: only the method proved the case (a lower bound); `<`: the method did not "
        "prove it and a reference method did (an upper bound); `-`: neither proved it. Per "
        "capacity setting and family: shifted geometric mean "
        f"(shift {spec.shift_s:g} s) of the reference times "
        "over that of the method's times on the cases with a ratio, a bound when its cases "
        "are (`~`: some cases of each kind, neither); `build speed-up`: geometric mean of the "
        "reference's build time over the method's, on the cases both proved; `least plain`: "
        "the smallest speed-up among the cases both proved (below 1x: the method was slower).",
        "",
    ]
    summary = []
    for method, found in cases.items():
        for capacity, family, group in _groups(found):
            ratio, kind = family_ratio(group, spec.shift_s)
            plain = [c.ratio for c in group if c.kind == EXACT and c.ratio is not None]
            summary.append([
                method, capacity, family, len(group), sum(c.run.solved for c in group),
                sum(c.reference.solved for c in group),
                "-" if ratio is None else f"{kind}{number(ratio, 3)}x",
                number(_build_ratio(group), 3),
                " / ".join(str(sum(c.kind == k and c.ratio is not None for c in group))
                           for k in (EXACT, LOWER, UPPER)),
                f"{number(min(plain), 3)}x" if plain else "-",
            ])
    lines += [table(["method", "capacity", "family", "cases", "method proved",
                     "reference proved", "speed-up", "build speed-up", "plain / > / <",
                     "least plain"], summary, left=3), ""]
    for method, found in cases.items():
        if not found:
            continue
        rows = [[c.run.record.instance_name, c.run.record.objective_kind, c.run.record.order,
                 "on" if c.run.record.capacity else "off", c.run.record.seed,
                 _shown(c.run), c.reference.method, _shown(c.reference), c.text]
                for c in found]
        lines += [f"### `{method}`", "",
                  table(["instance", "objective", "order", "capacity", "seed",
                         f"{method} (s)", "fastest reference", "its time (s)", "speed-up"],
                        rows, left=4), ""]
    return lines

