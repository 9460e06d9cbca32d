"""Report section on the runs a method left unproven at its limit, and why: for a method
that records its phases (``extra.phases``, as ``bnb`` does:
:class:`~aar_opt.solvers.bnb.plan.PhaseRecord`), which phase gave the best bound, which ran
out of time, and which did not run, with the reason each gave.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from typing import Any

from aar_opt.options import Objective
from aar_opt.report.analysis import AnalysedRun, settings_label
from aar_opt.report.document import table
from aar_opt.report.problem_table import final_gap
from aar_opt.solvers.bnb.plan import OUT_OF_TIME, PROVED, SKIPPED

UNPROVEN = ("feasible", "time_limit_no_solution")  # stopped at the limit without a proof


def best_bound_phase(phases: Sequence[dict[str, Any]], maximise: bool) -> str:
    """The name of the phase whose bound is the best of ``phases`` (the largest for a
    minimised objective, the least for a maximised one; ``-`` when none gave one), the
    first such on ties."""
    bounded = [(p["bound"], p["name"]) for p in phases
               if p.get("bound") is not None and math.isfinite(p["bound"])]
    if not bounded:
        return "-"
    best = min(b for b, _ in bounded) if maximise else max(b for b, _ in bounded)
    return next(name for bound, name in bounded if bound == best)


def not_run(phases: Sequence[dict[str, Any]]) -> str:
    """The phases skipped for a reason other than a proof, grouped by reason:
    ``reason: name, name; reason: name``."""
    by_reason: dict[str, list[str]] = {}
    for phase in phases:
        outcome = phase.get("outcome", "")
        if outcome.startswith(SKIPPED) and outcome != PROVED:
            by_reason.setdefault(outcome.removeprefix(SKIPPED), []).append(phase["name"])
    return "; ".join(f"{', '.join(names)}: {reason}" for reason, names in by_reason.items())


def _row(run: AnalysedRun, phases: list[dict[str, Any]]) -> list[object]:
    r = run.record
    gap = final_gap(r.objective, r.bound, r.gap)
    ran_out = [p["name"] for p in phases if p.get("outcome") == OUT_OF_TIME]
    notes = [f"{p['name']}: {p['note']}" for p in phases if p.get("note")]
    return [r.instance_name, f"{r.n_receivers} x {r.n_tankers}", settings_label(r), run.method,
            r.status, "-" if gap is None else f"{100 * gap:.3g} %",
            best_bound_phase(phases, Objective(r.objective_kind).maximise),
            ", ".join(ran_out) or "-", not_run(phases) or "-", "; ".join(notes) or "-"]


def unproven_section(runs: Sequence[AnalysedRun]) -> list[str]:
    """One row per run of an exact method with phase records that stopped at its limit
    unproven (first solver seed only; nothing when there is none)."""
    rows = []
    for run in runs:
        r = run.record
        if not r.exact or r.status not in UNPROVEN or r.seed != 0:
            continue
        phases = json.loads(r.extra or "{}").get("phases")
        if phases:
            rows.append(_row(run, phases))
    if not rows:
        return []
    rows.sort(key=lambda row: (str(row[3]), str(row[2]), str(row[1]), str(row[0])))
    return ["## Runs left unproven, and why", "",
            "Per run of a method that records its phases, stopped at its limit without a "
            "proof (solver seed 0): its final gap; the phase whose bound was the best; the "
            "phases that ran out of their share of the limit; the phases that did not run, "
            "with the reason each gave (phases skipped because the bound already proved the "
            "incumbent are left out); and what a phase noted of the form it took.", "",
            table(["instance", "n x K", "setting", "method", "status", "gap", "bound from",
                   "out of time", "not run (why)", "notes"], rows, left=10), ""]
