"""Speed-up of a method against a named reference set, with proven/unproven semantics.

Per problem (instance, objective, order, capacity; :mod:`aar_opt.report.cases`) on which the
compared method and at least one reference method ran, each method's time is its case's
**median** over solver seeds (build plus solve, the limit for an unsolved run), and a case is
proved when every one of its runs solved (:attr:`~aar_opt.report.cases.Case.proved`). The
reference time is the least median of the reference cases that proved the problem, or, when
none did, their least median (the limit). The speed-up is the reference time over the
method's time:

- plain when both the method and a reference method proved the problem;
- ``>`` (a lower bound) when only the method proved it: the reference would take longer;
- ``<`` (an upper bound) when only a reference method proved it: the method would take
  longer than its limit;
- ``-`` when neither did.

A plain speed-up is **within the noise** when the two cases' times are
(:func:`aar_opt.report.cases.within_noise`). Per capacity setting and family (and over all),
the ratio of the shifted geometric means of the reference times and of the method's times (the
shift named in the sweep's ``[report]`` table); it is a lower bound when some cases are ``>``
and none ``<``, an upper bound the other way round. The least plain ratio of a group says
whether the method was ever slower.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from aar_opt.bench.record import RunRecord
from aar_opt.report.analysis import AnalysedRun, Group
from aar_opt.report.cases import Case, cases, noise_rule, within_noise
from aar_opt.report.document import number, table
from aar_opt.report.metrics import shifted_geomean
from aar_opt.report.spec import ReportSpec

MIN_RATIO_TIME_S = 1e-6  # about the clock's resolution: a zero time would make a ratio infinite
EXACT, LOWER, UPPER = "", ">", "<"


@dataclass(frozen=True, slots=True)
class Speedup:
    """One problem: the method's case, the reference case whose time counts, the ratio, its
    kind (:data:`EXACT`, :data:`LOWER` or :data:`UPPER`; ratio ``None`` when neither proved)
    and whether a plain ratio is within the noise."""

    case: Case
    reference: Case
    ratio: float | None
    kind: str
    noisy: bool

    @property
    def record(self) -> RunRecord:
        """The record of the method's run of median time (instance, settings)."""
        return self.case.typical.record

    @property
    def text(self) -> str:
        """The ratio as the report writes it, e.g. ``>12.5x`` or ``1.1x (within noise)``."""
        if self.ratio is None:
            return "-"
        return f"{self.kind}{number(self.ratio, 3)}x" + (" (within noise)" if self.noisy
                                                         else "")


def _time(seconds: float) -> float:
    return max(seconds, MIN_RATIO_TIME_S)


def speedups(runs: Sequence[AnalysedRun], method: str, against: Sequence[str],
             noise: float) -> list[Speedup]:
    """The problems of ``method`` that the ``against`` methods also ran, ordered by family,
    size and instance name; ``noise`` is the single-run noise ratio of
    :func:`~aar_opt.report.cases.within_noise`."""
    mine: dict[Group, Case] = {}
    references: dict[Group, list[Case]] = defaultdict(list)
    for case in cases(runs):
        if case.method == method:
            mine[case.problem] = case
        elif case.method in against:
            references[case.problem].append(case)
    found = []
    for key, case in mine.items():
        if not references[key]:
            continue
        proved = [c for c in references[key] if c.proved]
        reference = min(proved or references[key], key=lambda c: c.median_s)
        ratio: float | None = _time(reference.median_s) / _time(case.median_s)
        if case.proved:
            kind = EXACT if proved else LOWER
        elif proved:
            kind = UPPER
        else:
            kind, ratio = EXACT, None
        noisy = (kind == EXACT and ratio is not None
                 and within_noise(case, reference, noise))
        found.append(Speedup(case=case, reference=reference, ratio=ratio, kind=kind,
                             noisy=noisy))
    return sorted(found, key=lambda s: (s.record.family, s.record.n_receivers,
                                        s.record.instance_name, s.case.problem))


def family_ratio(cases: Sequence[Speedup], shift_s: float) -> tuple[float | None, str]:
    """Shifted geometric mean of the reference times over that of the method's times, and
    its kind: :data:`LOWER` when some cases are lower bounds and none upper bounds,
    :data:`UPPER` the other way round, ``~`` when both occur (neither a bound); cases that
    neither side proved are left out."""
    cases = [c for c in cases if c.ratio is not None]
    if not cases:
        return None, EXACT
    ours = shifted_geomean([_time(c.case.median_s) for c in cases], shift_s)
    theirs = shifted_geomean([_time(c.reference.median_s) for c in cases], shift_s)
    kinds = {c.kind for c in cases}
    kind = "~" if {LOWER, UPPER} <= kinds else LOWER if LOWER in kinds else (
        UPPER if UPPER in kinds else EXACT)
    return (theirs / ours if ours > 0 else None), kind


def _build_ratio(cases: Sequence[Speedup]) -> float | None:
    """Geometric mean of reference build over method build (of their runs of median time),
    on cases both proved."""
    builds = [(c.reference.typical.record.build_s, c.record.build_s) for c in cases
              if c.kind == EXACT and c.ratio is not None]
    ratios = [theirs / ours for theirs, ours in builds if theirs and ours]
    return float(np.exp(np.mean(np.log(ratios)))) if ratios else None


def _groups(found: Sequence[Speedup]) -> list[tuple[str, str, list[Speedup]]]:
    """The cases per capacity setting and family, each setting's "all", and over every
    setting when there are several: (capacity "on" / "off" / "all", family, cases)."""
    by_setting: dict[str, list[Speedup]] = defaultdict(list)
    for case in found:
        by_setting["on" if case.record.capacity else "off"].append(case)
    groups: list[tuple[str, str, list[Speedup]]] = []
    for capacity, members in sorted(by_setting.items(), reverse=True):  # "on" first
        by_family: dict[str, list[Speedup]] = defaultdict(list)
        for case in members:
            by_family[case.record.family].append(case)
        groups += [(capacity, family, group) for family, group in sorted(by_family.items())]
        groups.append((capacity, "all", members))
    if len(by_setting) > 1:
        groups.append(("all", "all", list(found)))
    return groups


def _shown(case: Case) -> str:
    return number(case.median_s, 3) if case.proved else f">{number(case.median_s, 3)}"


def speedup_section(runs: Sequence[AnalysedRun], spec: ReportSpec, noise: float) -> list[str]:
    """The speed-up tables of the ``compare`` methods against the ``against`` set (none when
    no problem has both); ``noise`` as in :func:`speedups`."""
    against = ", ".join(f"`{name}`" for name in spec.against)
    found_by = {method: speedups(runs, method, spec.against, noise) for method in spec.compare}
    if not any(found_by.values()):
        return []
    lines = [
        f"## Speed-up against {against}", "",
        f"Per problem, speed-up = best time of {against} (among the methods that proved the "
        "problem, else their time, the limit) / the method's time. A method's time is its "
        "median over solver seeds of build plus solve seconds, the limit for a run that did "
        "not solve; it proved the problem when every run did. `>` before a time: not proved "
        "(the limit counts). `>` before a speed-up: only the method proved the problem (a "
        "lower bound); `<`: the method did not prove it and a reference method did (an upper "
        "bound); `-`: neither proved it; `(within noise)`: the two times are within the noise "
        f"({noise_rule(noise)}). Per "
        "capacity setting and family: shifted geometric mean "
        f"(shift {spec.shift_s:g} s) of the reference times "
        "over that of the method's times on the cases with a ratio, a bound when its cases "
        "are (`~`: some cases of each kind, neither); `build speed-up`: geometric mean of the "
        "reference's build time over the method's, on the cases both proved; `least plain`: "
        "the smallest speed-up among the cases both proved (below 1x: the method was slower); "
        "`within noise`: the plain speed-ups within the noise.",
        "",
    ]
    summary = []
    for method, found in found_by.items():
        for capacity, family, group in _groups(found):
            ratio, kind = family_ratio(group, spec.shift_s)
            plain = [c.ratio for c in group if c.kind == EXACT and c.ratio is not None]
            summary.append([
                method, capacity, family, len(group), sum(c.case.proved for c in group),
                sum(c.reference.proved for c in group),
                "-" if ratio is None else f"{kind}{number(ratio, 3)}x",
                number(_build_ratio(group), 3),
                " / ".join(str(sum(c.kind == k and c.ratio is not None for c in group))
                           for k in (EXACT, LOWER, UPPER)),
                f"{number(min(plain), 3)}x" if plain else "-", sum(c.noisy for c in group),
            ])
    lines += [table(["method", "capacity", "family", "cases", "method proved",
                     "reference proved", "speed-up", "build speed-up", "plain / > / <",
                     "least plain", "within noise"], summary, left=3), ""]
    for method, found in found_by.items():
        if not found:
            continue
        rows = [[c.record.instance_name, c.record.objective_kind, c.record.order,
                 "on" if c.record.capacity else "off", len(c.case.runs), _shown(c.case),
                 c.reference.method, len(c.reference.runs), _shown(c.reference), c.text]
                for c in found]
        lines += [f"### `{method}`", "",
                  table(["instance", "objective", "order", "capacity", "runs",
                         f"{method} (s)", "fastest reference", "its runs", "its time (s)",
                         "speed-up"], rows, left=4), ""]
    return lines

