"""The demo: the paper's scenario solved by every registered solver, checked and reported.

It generates the paper's Sec. V scenario (``generate("paper", 11, 1, seed=0)``: one tanker,
11 receivers released together), then runs, each in its own process with a hard time limit
(:func:`aar_opt.bench.harness.execute`), and each schedule validated and its objective checked
(:func:`aar_opt.solvers.run.solve`):

- every exact solver on the paper's setting (fixed order, queue capacity on) for the total
  time and for the two fuel objectives (the paper's two indexes); a solver whose features
  refuse that setting runs on the first of :data:`FALLBACK_SETTINGS` it takes, labelled so;
- every heuristic on total time, the random baseline with seeds 0–6 (the paper's Fig. 9).

A solver that cannot be loaded or whose library is missing is listed as unavailable with the
reason. The report (``report.md``), a Fig. 9-style bar plot (``fuel_indexes.png``), the
primal gap over time of the exact solvers on total time (``gap_over_time.png``, from their
traces), the instance (``instance.json``) and the rows (``runs.json``, each with its trace)
go into the output folder.
"""

from __future__ import annotations

import json
import logging
import os
import platform
from collections.abc import Sequence
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path

from aar_opt.bench.harness import execute
from aar_opt.bench.record import NOT_APPLICABLE, RunRecord, RunSpec, instance_hash, run_id
from aar_opt.generate import generate
from aar_opt.instance_format import instance_to_dict, save_instance
from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.report.analysis import AGREEMENT_RTOL, analyse
from aar_opt.report.anytime import measure_all, problem_figure
from aar_opt.report.document import number, table
from aar_opt.report.plots import fuel_bars
from aar_opt.solvers.base import Features, Status
from aar_opt.solvers.registry import get_solver, solver_names

logger = logging.getLogger(__name__)

DEFAULT_OUTPUT = Path("results/demo")
TIME_LIMIT_S = 20.0
GRACE_S = 5.0
RANDOM_SEEDS = tuple(range(7))
EXACT_OBJECTIVES = (Objective.TOTAL_TIME, Objective.MEAN_FUEL, Objective.MIN_FUEL)
PAPER_SETTING = (Order.FIXED, True)
FALLBACK_SETTINGS = ((Order.FIXED, False), (Order.CLASSES, True), (Order.FREE, True),
                     (Order.FREE, False))


@dataclass(frozen=True, slots=True)
class DemoResult:
    """What the demo ran: the rows, the unavailable solvers (name → reason), the report path."""

    records: tuple[RunRecord, ...]
    unavailable: dict[str, str]
    report: Path

    @property
    def all_valid(self) -> bool:
        """True when every applicable run returned a schedule the validator accepts, or, for
        a relaxation, its bound."""
        return all(r.status in (NOT_APPLICABLE, str(Status.BOUND))
                   or (r.status in ("optimal", "feasible") and r.valid is True)
                   for r in self.records)


def _setting(features: Features, objective: Objective) -> tuple[Order, bool] | None:
    for order, capacity in (PAPER_SETTING, *FALLBACK_SETTINGS):
        options = SolveOptions(objective=objective, order=order, capacity=capacity)
        if features.refusal(options) is None:
            return order, capacity
    return None


def _plan(sha: str, name: str, n: int, k: int) -> tuple[list[RunSpec], dict[str, str]]:
    runs: list[RunSpec] = []
    unavailable: dict[str, str] = {}
    for solver in solver_names():
        try:
            plugin = get_solver(solver)
        except Exception as error:  # any load failure: listed as unavailable, with why
            unavailable[solver] = f"cannot be loaded: {type(error).__name__}: {error}"
            continue
        if not plugin.is_available():
            unavailable[solver] = f"not installed: {plugin.install_hint}"
            continue
        exact = plugin.features.exact
        objectives = EXACT_OBJECTIVES if exact else (Objective.TOTAL_TIME,)
        seeds = RANDOM_SEEDS if solver == "random" else (0,)
        for objective in objectives:
            setting = _setting(plugin.features, objective)
            if setting is None:
                continue
            for seed in seeds:
                options = SolveOptions(objective=objective, order=setting[0],
                                       capacity=setting[1], time_limit_s=TIME_LIMIT_S,
                                       seed=seed)
                runs.append(RunSpec(
                    run_id=run_id(sha, solver, options), instance_sha=sha, instance_name=name,
                    source="generate:paper(receivers=11,tankers=1,seed=0)", family="paper",
                    instance_set="demo", n_receivers=n, n_tankers=k, solver=solver,
                    exact=exact, options=options, kill_after_s=TIME_LIMIT_S + GRACE_S))
    return runs, unavailable


def _label(record: RunRecord) -> str:
    if record.solver == "random":
        return f"random s{record.seed}"
    if record.exact:
        return f"{record.solver} ({record.objective_kind})"
    return record.solver


def _paper_setting(record: RunRecord) -> bool:
    return (record.order, record.capacity) == (str(PAPER_SETTING[0]), PAPER_SETTING[1])


def _figure(records: Sequence[RunRecord], out: Path) -> list[str]:
    """Fig. 9: random s0–s6, the heuristics, and each objective's optimum (paper setting)."""
    valid = [r for r in records if r.valid and r.min_fuel_kg is not None
             and r.mean_fuel_kg is not None and _paper_setting(r)]
    bars = [r for r in valid if r.solver == "random"]
    bars += [r for r in valid if not r.exact and r.solver != "random"]
    for objective in EXACT_OBJECTIVES:
        optimal = [r for r in valid if r.exact and r.status == "optimal"
                   and r.objective_kind == objective]
        if optimal:
            bars.append(optimal[0])
    if not bars:
        return ["No valid schedule on the paper's setting: no figure drawn.", ""]
    labels = [f"optimum {r.objective_kind} ({r.solver})" if r.exact else _label(r)
              for r in bars]
    fuel_bars(labels, [r.min_fuel_kg or 0.0 for r in bars], [r.mean_fuel_kg or 0.0 for r in bars],
              out / "fuel_indexes.png",
              "Fuel at refuel start, paper scenario (fixed order, capacity on)")
    return ["![fuel at refuel start per method](fuel_indexes.png)", "",
            "As the paper's Fig. 9: the random assignments in sequence order (seeds 0–6), the "
            "heuristics, and one optimal schedule per objective (the exact solvers agree on "
            "the optimum).", ""]


def _gap_figure(records: Sequence[RunRecord], out: Path) -> list[str]:
    """The primal gap over time of every exact solver on total time, paper setting."""
    runs = [a for a in measure_all(analyse(records)) if a.run.record.exact
            and a.run.record.objective_kind == Objective.TOTAL_TIME
            and _paper_setting(a.run.record)]
    if not runs:
        return ["No exact run on total time in the paper's setting: no figure drawn.", ""]
    problem_figure(runs, out / "gap_over_time.png",
                   "Primal gap over time, total time, paper scenario (fixed order, capacity on)")
    sources = ", ".join(f"{name} {get_solver(name).trace_source}"
                        for name in dict.fromkeys(a.run.record.solver for a in runs))
    return ["![primal gap over time per exact solver](gap_over_time.png)", "",
            "Berthold's gap of each exact solver's incumbent to the optimum over the solve "
            "(1 before its first incumbent), from its trace; where the trace comes from: "
            f"{sources} (`end`: one record when the solve ends).", ""]


def _agreement(records: Sequence[RunRecord]) -> list[str]:
    """Optimum per objective and setting, and whether every exact solver found it."""
    groups: dict[tuple[str, str, bool], list[RunRecord]] = {}
    for r in records:
        if r.exact and r.status == "optimal" and r.objective is not None:
            groups.setdefault((r.objective_kind, r.order, r.capacity), []).append(r)
    rows = []
    for (objective, order, capacity), group in sorted(groups.items()):
        values = [r.objective for r in group if r.objective is not None]
        spread = (max(values) - min(values)) / max(abs(min(values)), 1e-9)
        rows.append([objective, order, "on" if capacity else "off",
                     ", ".join(r.solver for r in group), number(values[0], 9),
                     "yes" if spread <= AGREEMENT_RTOL else f"no (spread {spread:.2g})"])
    if not rows:
        return []
    return ["## Agreement of the exact solvers", "",
            table(["objective", "order", "capacity", "optimal solvers", "optimum",
                   f"agree within {AGREEMENT_RTOL:g}"], rows, left=4), ""]


def _report(records: Sequence[RunRecord], unavailable: dict[str, str], instance_name: str,
            draws: int, out: Path) -> Path:
    ordered = sorted(records, key=lambda r: (not r.exact, r.solver, r.objective_kind, r.seed))
    rows = [[_label(r), r.order, "on" if r.capacity else "off", r.status,
             "yes" if r.valid else "no" if r.valid is False else "-",
             number(r.objective, 9), number(r.bound, 9), number(r.total_time_s, 7),
             number(r.mean_fuel_kg, 6), number(r.min_fuel_kg, 6),
             number(None if r.solve_s is None else (r.build_s or 0.0) + r.solve_s, 3),
             r.message[:100]] for r in ordered]
    valid = sum(r.status in ("optimal", "feasible") and r.valid is True for r in records)
    lines = [
        "# Demo: the paper's scenario", "",
        "Command: `aar-opt demo`", "",
        f"- Machine: {platform.platform()}, {os.cpu_count()} CPUs, Python "
        f"{platform.python_version()}",
        f"- Run at {datetime.now(UTC).isoformat(timespec='seconds')}",
        f"- Instance `{instance_name}` (`instance.json`): one tanker, 11 receivers released "
        f"together, fuel drawn in [1400, 1600] kg; feasible draw found in {draws} draw(s)",
        f"- {len(records)} runs, {valid} with a valid schedule; each run in its own process, "
        f"time limit {TIME_LIMIT_S:g} s; every schedule checked by the validator, objectives "
        "recomputed", "",
        "## Results", "",
        "Objective value in its own units (total time in s, fuel in kg, larger is better); "
        "`total time`, `mean fuel` and `min fuel` recomputed by the validator for every "
        "schedule; time = build plus solve seconds.", "",
        table(["method", "order", "capacity", "status", "valid", "value", "bound",
               "total time (s)", "mean fuel (kg)", "min fuel (kg)", "time (s)", "message"],
              rows, left=5), "",
    ]
    if unavailable:
        lines += ["## Unavailable solvers", "",
                  table(["solver", "reason"], sorted(unavailable.items()), left=2), ""]
    lines += [*_agreement(records), "## Fuel at refuel start", "", *_figure(records, out),
              "## Incumbents over time", "", *_gap_figure(records, out)]
    path = out / "report.md"
    path.write_text("\n".join(lines))
    return path


def run_demo(out_dir: str | Path = DEFAULT_OUTPUT, jobs: int | None = None) -> DemoResult:
    """Generate, solve with every available solver, validate, and write the report."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    made = generate("paper", 11, 1, seed=0)
    instance = made.instance
    save_instance(instance, out / "instance.json")
    sha = instance_hash(instance)
    runs, unavailable = _plan(sha, instance.name, instance.n_receivers, instance.n_tankers)
    logger.info("demo: %d runs, %d solvers unavailable", len(runs), len(unavailable))
    order = {spec.run_id: i for i, spec in enumerate(runs)}
    records = sorted(execute(runs, {sha: instance_to_dict(instance)}, jobs=jobs),
                     key=lambda r: order[r.run_id])
    rows = [r.to_row() | {"trace": [p.to_list() for p in r.trace]} for r in records]
    (out / "runs.json").write_text(json.dumps(rows, indent=1) + "\n")
    report = _report(records, unavailable, instance.name, made.draws, out)
    return DemoResult(records=tuple(records), unavailable=unavailable, report=report)
