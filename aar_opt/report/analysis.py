"""From stored runs to the report's numbers: best known values, gaps, counted times, tables.

A **problem** is an (instance, objective, order, capacity) combination (a :data:`Group`); its
best known value is the best objective of any valid run on it. A run is **solved**
(:attr:`~aar_opt.bench.record.RunRecord.solved`) when an exact solver proved its result
(``optimal`` or ``infeasible``), or a heuristic returned a valid schedule. Runs a solver
declared ``not_applicable``, and a relaxation's runs (a bound, no schedule; see
:mod:`aar_opt.report.forms`), are left out of every statistic. A method is the solver's name,
with the sequencing and capacity forms of its run where they are not the defaults.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from statistics import fmean

from aar_opt.bench.record import FAILED_STATUSES, NOT_APPLICABLE, RunRecord
from aar_opt.options import Objective, SolveOptions
from aar_opt.report.metrics import counted_time_s, primal_gap

AGREEMENT_RTOL = 1e-5

Group = tuple[str, str, str, bool]


@dataclass(frozen=True, slots=True)
class AnalysedRun:
    """A stored run with its derived values (times in s, objective in its own units)."""

    record: RunRecord
    solved: bool
    time_s: float | None
    counted_s: float
    best: float | None
    gap_to_best: float | None

    @property
    def method(self) -> str:
        """The solver name, as reports label it, with its forms where not the defaults,
        e.g. ``highs (cumulative)``, and ``untraced`` for a run without trace callbacks."""
        r, default = self.record, SolveOptions()
        forms = [form for form, usual in ((r.sequencing, default.sequencing),
                                          (r.capacity_form, default.capacity_form))
                 if form != str(usual)] + ([] if r.traced else ["untraced"])
        return f"{r.solver} ({', '.join(forms)})" if forms else r.solver

    @property
    def group(self) -> Group:
        """(instance hash, objective, order, capacity): runs sharing a best known value."""
        r = self.record
        return (r.instance_sha, r.objective_kind, r.order, r.capacity)


def _has_value(record: RunRecord) -> bool:
    return (record.status not in FAILED_STATUSES and record.valid is True
            and record.objective is not None)


def best_known(records: Iterable[RunRecord]) -> dict[Group, float]:
    """Best objective of any valid run per (instance, objective, order, capacity)."""
    best: dict[Group, float] = {}
    for r in records:
        if not _has_value(r):
            continue
        assert r.objective is not None
        key = (r.instance_sha, r.objective_kind, r.order, r.capacity)
        kind = Objective(r.objective_kind)
        if key not in best or kind.better(r.objective, best[key]):
            best[key] = r.objective
    return best


def analyse(records: Sequence[RunRecord]) -> list[AnalysedRun]:
    """Derived values of every applicable run."""
    best = best_known(records)
    found = []
    for r in records:
        if r.status == NOT_APPLICABLE or r.relaxation:
            continue
        time_s = None if r.solve_s is None else (r.build_s or 0.0) + r.solve_s
        group = (r.instance_sha, r.objective_kind, r.order, r.capacity)
        found.append(AnalysedRun(
            record=r, solved=r.solved, time_s=time_s,
            counted_s=counted_time_s(r.solved, time_s, r.time_limit_s),
            best=best.get(group),
            gap_to_best=primal_gap(r.objective, best.get(group)) if _has_value(r) else None,
        ))
    return found


def methods(runs: Iterable[AnalysedRun]) -> list[str]:
    """Method names in first-seen order."""
    return list(dict.fromkeys(run.method for run in runs))


def invalid_bounds(runs: Iterable[AnalysedRun]) -> list[AnalysedRun]:
    """Exact runs whose bound cuts off the best known value of their problem by more than
    :data:`AGREEMENT_RTOL` (relative): a lower bound above a valid schedule's objective, or an
    upper bound below it, claims what a schedule disproves."""
    found = []
    for run in runs:
        r = run.record
        if not r.exact or r.bound is None or run.best is None:
            continue
        slack = AGREEMENT_RTOL * max(abs(run.best), 1.0)
        if Objective(r.objective_kind).better(run.best, r.bound + (
                slack if Objective(r.objective_kind).maximise else -slack)):
            found.append(run)
    return found


def disagreements(runs: Iterable[AnalysedRun]) -> list[AnalysedRun]:
    """Exact runs that claim ``optimal`` with an objective off the best known by > 1e-5, or
    ``infeasible`` where another run found a valid schedule."""
    return [run for run in runs if run.record.exact and (
        (run.record.status == "optimal" and run.gap_to_best is not None
         and run.gap_to_best > AGREEMENT_RTOL)
        or (run.record.status == "infeasible" and run.best is not None))]


def settings_label(record: RunRecord) -> str:
    """Objective, order and capacity of a run, e.g. ``total_time, fixed, capacity on``."""
    return (f"{record.objective_kind}, {record.order}, capacity "
            f"{'on' if record.capacity else 'off'}")


def fuel_indexes(runs: Sequence[AnalysedRun]) -> list[tuple[str, str, str, float, float, int]]:
    """Mean over valid runs of the paper's two indexes per (family, settings, method):
    ``(family, settings, method, min_fuel_kg, mean_fuel_kg, runs)``, settings as
    :func:`settings_label` gives them."""
    cells: dict[tuple[str, str, str], list[tuple[float, float]]] = defaultdict(list)
    for run in runs:
        r = run.record
        if _has_value(r) and r.min_fuel_kg is not None and r.mean_fuel_kg is not None:
            cells[r.family, settings_label(r), run.method].append((r.min_fuel_kg,
                                                                   r.mean_fuel_kg))
    rows = []
    for (family, settings, method), group in cells.items():
        min_fuel, mean_fuel = zip(*group, strict=True)
        rows.append((family, settings, method, fmean(min_fuel), fmean(mean_fuel), len(group)))
    return sorted(rows, key=lambda row: (row[0], row[1]))
