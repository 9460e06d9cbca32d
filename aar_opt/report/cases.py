"""Cases of a report: one method on one problem, over its solver seeds, and the noise of
their times.

A **problem** is (instance content hash, objective, order, capacity): an instance stored
twice under two names, or run by two parts of a sweep, is one problem. A **case** is a method
on a problem with all its runs, one per solver seed; where a store holds several runs of one
method, problem and seed (two parts of a sweep with different limits), the one with the
largest time limit counts, then the latest.

A case's time is the **median** of its runs' counted times (``AnalysedRun.counted_s``: build
plus solve when solved, the limit otherwise), its spread the **interquartile range** (numpy's
linear quantiles; zero for one run).

**Noise**: two cases' times are within the noise when their medians differ by less than
:data:`NOISE_FLOOR_S` (a few of a loaded scheduler's time slices), or when their interquartile
ranges overlap, where both have two runs or more; otherwise when the slower is less than
:func:`noise_ratio` times the faster. That ratio is measured on the store itself: the
median, over the cases with two or more runs that all solved, of the slowest run's time over
the fastest's; without such cases it is the spread of the sweep's calibration workload
(:mod:`aar_opt.bench.provenance`); without either, :data:`DEFAULT_NOISE_RATIO`.

Each problem gets a **difficulty label** from its exact runs: ``easy`` when every exact
method that ran it proved it within the limit in every run, ``medium`` when some but not all
did, ``hard`` when none did (open at the limit).
"""

from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from statistics import median
from typing import Any

import numpy as np

from aar_opt.bench.provenance import provenance_of
from aar_opt.report.analysis import AnalysedRun, Group, methods
from aar_opt.report.metrics import Profile, performance_profile

DEFAULT_NOISE_RATIO = 1.25  # no repeats and no calibration: a quarter, as two loaded cores give
MIN_TIME_S = 1e-3  # the clock's useful resolution for a whole run (s)
# below this difference (s) two times are within the noise whatever their ratio: on this
# project's two loaded cores a 2 ms dp solve took 12 to 14 ms in 2 of 10 runs
NOISE_FLOOR_S = 0.02
EASY, MEDIUM, HARD = "easy", "medium", "hard"


def distinct_runs(runs: Iterable[AnalysedRun]) -> list[AnalysedRun]:
    """One run per (problem, method, solver seed): the largest time limit, then the latest."""
    chosen: dict[tuple[Group, str, int], AnalysedRun] = {}
    for run in runs:
        key = (run.group, run.method, run.record.seed)
        held = chosen.get(key)
        if held is None or _rank(run) > _rank(held):
            chosen[key] = run
    return list(chosen.values())


def _rank(run: AnalysedRun) -> tuple[float, str]:
    limit = run.record.time_limit_s
    return (math.inf if limit is None else limit, run.record.started_at)


@dataclass(frozen=True, slots=True)
class Case:
    """One method on one problem: its runs (one per solver seed), ordered by time."""

    problem: Group
    method: str
    runs: tuple[AnalysedRun, ...]

    @property
    def times_s(self) -> list[float]:
        """The runs' counted times (s)."""
        return [run.counted_s for run in self.runs]

    @property
    def median_s(self) -> float:
        """Median counted time (s)."""
        return float(median(self.times_s))

    @property
    def quartiles_s(self) -> tuple[float, float]:
        """First and third quartiles of the counted times (s)."""
        q1, q3 = np.quantile(self.times_s, [0.25, 0.75])
        return float(q1), float(q3)

    @property
    def solved(self) -> int:
        """How many of the runs solved the problem."""
        return sum(run.solved for run in self.runs)

    @property
    def proved(self) -> bool:
        """Whether every run solved the problem (the rule of the tables, the profiles and the
        speed-ups)."""
        return self.solved == len(self.runs)

    @property
    def typical(self) -> AnalysedRun:
        """The run of median time (the lower middle one for an even count)."""
        return self.runs[(len(self.runs) - 1) // 2]

    @property
    def exact(self) -> bool:
        """Whether the method is an exact solver."""
        return self.runs[0].record.exact


def cases(runs: Iterable[AnalysedRun]) -> list[Case]:
    """The cases of ``runs`` (after :func:`distinct_runs`), in first-seen order."""
    grouped: dict[tuple[Group, str], list[AnalysedRun]] = defaultdict(list)
    for run in distinct_runs(runs):
        grouped[run.group, run.method].append(run)
    return [Case(problem, method, tuple(sorted(found, key=lambda r: r.counted_s)))
            for (problem, method), found in grouped.items()]


def profile(runs: Sequence[AnalysedRun], exact_only: bool = True) -> tuple[list[str], Profile]:
    """Performance profile over the problems every profiled method ran, one row per problem:
    a method's time is its case's median (s), infinite when the case is not
    :attr:`~Case.proved`; heuristics left out when ``exact_only``."""
    chosen = [run for run in runs if run.record.exact or not exact_only]
    names = methods(chosen)
    cells: dict[Group, dict[str, float]] = defaultdict(dict)
    for case in cases(chosen):
        cells[case.problem][case.method] = case.median_s if case.proved else math.inf
    complete = [key for key, by in cells.items() if len(by) == len(names)]
    matrix = np.array([[cells[key][m] for m in names] for key in complete],
                      dtype=np.float64).reshape(len(complete), len(names))
    return names, performance_profile(matrix)


def measured_noise_ratio(found: Sequence[Case]) -> tuple[float, int] | None:
    """The median slowest-over-fastest time ratio of the cases with two or more runs that all
    solved, and how many such cases; ``None`` without any."""
    ratios = [max(c.times_s) / max(min(c.times_s), MIN_TIME_S) for c in found
              if len(c.runs) >= 2 and c.proved]
    return (float(median(ratios)), len(ratios)) if ratios else None


def calibration_ratio(sweeps: Sequence[dict[str, Any]]) -> float | None:
    """The slowest over the fastest pass of the calibration workload over every sweep's start
    and end (:mod:`aar_opt.bench.provenance`); ``None`` when no sweep recorded one."""
    times = [t for sweep in sweeps
             for moment in ("start", "end")
             for t in provenance_of(sweep).get(moment, {}).get("calibration_s", [])]
    return max(times) / min(times) if times and min(times) > 0 else None


def noise_ratio(found: Sequence[Case], sweeps: Sequence[dict[str, Any]]) -> tuple[float, str]:
    """The ratio below which two single-run times are within the noise, and where it comes
    from (a sentence for the report)."""
    measured = measured_noise_ratio(found)
    if measured is not None:
        ratio, count = measured
        return ratio, (f"the median slowest-to-fastest ratio over the {count} cases run with "
                       "several solver seeds or repeats that all solved")
    calibrated = calibration_ratio(sweeps)
    if calibrated is not None:
        return calibrated, "the spread of the sweeps' calibration workload"
    return DEFAULT_NOISE_RATIO, "no repeats and no calibration in the store: a default"


def noise_rule(ratio: float) -> str:
    """The rule of :func:`within_noise` in words, for a report's text."""
    return (f"medians less than {NOISE_FLOOR_S * 1e3:g} ms apart, overlapping interquartile "
            f"ranges, or for single runs a ratio under {ratio:.3g}")


def within_noise(a: Case, b: Case, ratio: float) -> bool:
    """Whether the difference between the times of ``a`` and ``b`` is within the noise
    (see the module docstring)."""
    if abs(a.median_s - b.median_s) < NOISE_FLOOR_S:
        return True
    if len(a.runs) >= 2 and len(b.runs) >= 2:
        (a1, a3), (b1, b3) = a.quartiles_s, b.quartiles_s
        return a1 <= b3 and b1 <= a3
    fast, slow = sorted((a.median_s, b.median_s))
    return slow < ratio * max(fast, MIN_TIME_S)


def difficulty(found: Iterable[Case]) -> dict[Group, str]:
    """The difficulty label of every problem that an exact method ran."""
    proved: dict[Group, list[bool]] = defaultdict(list)
    for case in found:
        if case.exact:
            proved[case.problem].append(case.proved)
    return {problem: EASY if all(flags) else MEDIUM if any(flags) else HARD
            for problem, flags in proved.items()}
