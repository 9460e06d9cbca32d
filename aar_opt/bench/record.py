"""One benchmark run: what to run (:class:`RunSpec`) and the row it leaves (:class:`RunRecord`).

A run's status is the solver's (:class:`aar_opt.solvers.base.Status`) or one of the harness
statuses: ``time_limit`` (the run was killed past its time limit plus grace) and
``not_applicable`` (the solver refuses this problem with these options). Crashes, kills and
validator mismatches are failed runs: ``error`` or ``time_limit``, with the reason in
``message``.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import time
from dataclasses import dataclass, field
from typing import Any

from aar_opt.instance import Instance
from aar_opt.instance_format import instance_to_dict
from aar_opt.options import CapacityForm, SolveOptions
from aar_opt.solvers.trace import TracePoint

TIME_LIMIT = "time_limit"
NOT_APPLICABLE = "not_applicable"
FAILED_STATUSES = frozenset({"error", TIME_LIMIT})
SOLVED_STATUSES = frozenset({"optimal", "infeasible"})
MAX_EXTRA_CHARS = 10_000  # an entry longer is left out of the store: per-receiver lists of
# big instances; bnb's phases of its longest plan, each with its outcome, take about 2,000


def instance_hash(instance: Instance) -> str:
    """SHA-256 (hex) of the instance's canonical JSON: same content, same hash."""
    text = json.dumps(instance_to_dict(instance), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


def run_id(instance_sha: str, solver: str, options: SolveOptions, repeats: int = 1) -> str:
    """Run identity: hash of (instance content hash, solver, options including the seed,
    solves per run process).

    The capacity form enters only when it is not ``interval``, ``trace`` only when off, and
    ``repeats`` only when it is above 1, the values of every run stored before any of them
    existed: their run ids stay valid.
    """
    data = options.to_dict()
    if data["capacity_form"] == str(CapacityForm.INTERVAL):
        del data["capacity_form"]
    if data["trace"]:
        del data["trace"]
    found: dict[str, Any] = {"instance": instance_sha, "solver": solver, "options": data}
    if repeats > 1:
        found["repeats"] = repeats
    key = json.dumps(found, sort_keys=True)
    return hashlib.sha256(key.encode()).hexdigest()[:24]


@dataclass(frozen=True, slots=True)
class RunSpec:
    """One planned run: an instance (by content hash), a solver and its options.

    ``kill_after_s`` is the wall time after which the run's process group is killed
    (the time limit plus grace); ``exact`` the solver's capability flag, kept for reports.
    ``source`` is the instance file path or the generator call that made it; ``relaxation``
    marks a method that returns a bound and no schedule (``Features.relaxation``); ``repeats``
    is how many times the run process solves (:mod:`aar_opt.bench.sweep`). ``repeat_of`` is
    set on a noise-seed run (the sweep's ``noise_seeds``): the id of the run it repeats with
    another solver seed, whose time must be a measurement (:attr:`RunRecord.measured`) for
    this one to be made.
    """

    run_id: str
    instance_sha: str
    instance_name: str
    source: str
    family: str
    instance_set: str
    n_receivers: int
    n_tankers: int
    solver: str
    exact: bool
    options: SolveOptions
    kill_after_s: float
    relaxation: bool = False
    repeats: int = 1
    repeat_of: str | None = None


@dataclass(frozen=True, slots=True)
class RunRecord:
    """The flat row a run leaves in the store (times in s, fuel in kg, objective in its units).

    Objective, bound and gap are ``None`` when absent (no schedule, no bound). ``valid`` is the
    validator's verdict on the schedule (``None`` without one). ``objectives`` columns are the
    validator's recomputed values. ``packages``, ``machine`` and ``extra`` are JSON text;
    ``extra`` also carries the run's capacity form and whether it was a relaxation (see
    :attr:`capacity_form`, :attr:`relaxation`), which the table has no column for, and the
    instant the solve ended (:attr:`solved_at`).

    The harness's own overhead: ``launch_s`` from the launch of the run's process to the start
    of the build (``prepare_s`` onwards), ``store_s`` from the end of the solve (and of the
    check of its schedule) to the row handed to the store; both ``None`` for a run that died
    before it reported (and for rows stored before they were measured). On a cluster
    ``store_s`` spans two hosts' clocks.

    ``trace`` is the run's anytime trace (SPEC §11), kept in the store's ``traces`` table,
    not a column of ``runs``; empty for a run that died before it reported.
    """

    run_id: str
    instance_sha: str
    instance_name: str
    source: str
    family: str
    instance_set: str
    n_receivers: int
    n_tankers: int
    n_pairs: int | None
    solver: str
    solver_version: str
    exact: bool
    objective_kind: str
    order: str
    capacity: bool
    sequencing: str
    time_limit_s: float | None
    threads: int
    seed: int
    gap_target: float
    status: str
    objective: float | None
    bound: float | None
    gap: float | None
    nodes: int
    valid: bool | None
    total_time_s: float | None
    mean_fuel_kg: float | None
    min_fuel_kg: float | None
    makespan_s: float | None
    prepare_s: float | None
    build_s: float | None
    solve_s: float | None
    wall_s: float
    started_at: str
    host: str
    machine: str
    packages: str
    message: str
    extra: str
    launch_s: float | None = None
    store_s: float | None = None
    trace: tuple[TracePoint, ...] = field(default=(), compare=False)

    @property
    def failed(self) -> bool:
        """True for crashes, kills, errors and validator mismatches."""
        return self.status in FAILED_STATUSES

    @property
    def solved(self) -> bool:
        """True when an exact solver proved its result (``optimal`` or ``infeasible``, with no
        schedule the validator rejected), or a heuristic returned a valid schedule."""
        if self.exact:
            return self.status in SOLVED_STATUSES and self.valid is not False
        return self.status in ("optimal", "feasible") and self.valid is True

    @property
    def measured(self) -> bool:
        """True when the run's time is a measurement worth repeating: it solved
        (:attr:`solved`), or a relaxation returned its bound; a run stopped at its limit or
        failed measured nothing but the limit."""
        return self.solved or (self.relaxation and self.status == "bound")

    @property
    def capacity_form(self) -> str:
        """The capacity form of the run's options (``interval`` for rows stored before the
        option existed: the only form then)."""
        form: str = json.loads(self.extra or "{}").get("capacity_form",
                                                       str(CapacityForm.INTERVAL))
        return form

    @property
    def solved_at(self) -> float | None:
        """When the solve ended (s since the epoch, the run host's clock); ``None`` when the
        run died before it reported."""
        found: float | None = json.loads(self.extra or "{}").get("solved_at")
        return found

    def stored_now(self) -> RunRecord:
        """This record with ``store_s`` measured up to now (called just before the insert)."""
        if self.solved_at is None:
            return self
        return dataclasses.replace(self, store_s=max(0.0, time.time() - self.solved_at))

    @property
    def relaxation(self) -> bool:
        """True for a relaxation's run (a bound, no schedule): reports never count it as
        solved, and as failed only when it crashed or was killed."""
        return bool(json.loads(self.extra or "{}").get("relaxation", False))

    @property
    def peak_rss_mb(self) -> float | None:
        """The run process's peak resident memory (MiB; ``None`` for a run that died before
        it reported, or stored before it was measured)."""
        found = json.loads(self.extra or "{}").get("peak_rss_mb")
        return None if found is None else float(found)

    @property
    def traced(self) -> bool:
        """False for a run made without the solvers' trace callbacks (``SolveOptions.trace``
        off: the overhead baseline)."""
        return bool(json.loads(self.extra or "{}").get("trace", True))

    @property
    def repeats(self) -> int:
        """How many times the run process solved (1 unless the sweep set ``repeats``); its
        build and solve times are then the medians."""
        return int(json.loads(self.extra or "{}").get("repeats", 1))

    def to_row(self) -> dict[str, Any]:
        """Column name → value (the columns of table ``runs``; the trace is not one)."""
        return {name: getattr(self, name) for name in COLUMNS}

    @classmethod
    def from_row(cls, row: dict[str, Any], trace: tuple[TracePoint, ...] = ()) -> RunRecord:
        """Inverse of :meth:`to_row` (SQLite integers for booleans accepted), with ``trace``."""
        data = dict(row)
        for name in ("exact", "capacity"):
            data[name] = bool(data[name])
        if data["valid"] is not None:
            data["valid"] = bool(data["valid"])
        return cls(**data, trace=trace)


COLUMN_FIELDS: tuple[dataclasses.Field[Any], ...] = tuple(
    f for f in dataclasses.fields(RunRecord) if f.name != "trace")
"""The fields of :class:`RunRecord` that are columns of table ``runs``."""
COLUMNS: tuple[str, ...] = tuple(f.name for f in COLUMN_FIELDS)


def finite_or_none(value: float | None) -> float | None:
    """``value`` when it is a finite number, else ``None`` (for storage and export)."""
    if value is None or not math.isfinite(value):
        return None
    return float(value)


def make_record(
    spec: RunSpec, *, status: str, wall_s: float, started_at: str, host: str, machine: str,
    packages: str, message: str, result: dict[str, Any] | None = None,
    launched_at: float | None = None,
) -> RunRecord:
    """The row for ``spec``, from the child's ``result`` dict when it produced one.

    ``result`` holds ``solver_version``, ``objective``, ``bound``, ``gap``, ``nodes``,
    ``build_s``, ``solve_s``, ``prepare_s``, ``n_pairs``, ``valid``, ``objectives`` (validator
    values keyed like :class:`aar_opt.validate.Objectives`), ``extra``, ``trace`` (records as
    :meth:`TracePoint.to_list` gives them), and the instants
    ``started_at_s`` (the build began) and ``solved_at_s`` (the solve ended), in seconds since
    the epoch; ``launched_at`` is when the run's process was launched (same clock).
    """
    result = result or {}
    began, solved = result.get("started_at_s"), result.get("solved_at_s")
    launch_s = None if began is None or launched_at is None else max(0.0, began - launched_at)
    objectives = result.get("objectives") or {}
    o = spec.options
    return RunRecord(
        run_id=spec.run_id, instance_sha=spec.instance_sha, instance_name=spec.instance_name,
        source=spec.source, family=spec.family, instance_set=spec.instance_set,
        n_receivers=spec.n_receivers, n_tankers=spec.n_tankers, n_pairs=result.get("n_pairs"),
        solver=spec.solver, solver_version=result.get("solver_version", ""), exact=spec.exact,
        objective_kind=str(o.objective), order=str(o.order), capacity=o.capacity,
        sequencing=str(o.sequencing), time_limit_s=finite_or_none(o.time_limit_s),
        threads=o.threads, seed=o.seed, gap_target=o.gap, status=status,
        objective=finite_or_none(result.get("objective")),
        bound=finite_or_none(result.get("bound")), gap=finite_or_none(result.get("gap")),
        nodes=int(result.get("nodes", -1)), valid=result.get("valid"),
        total_time_s=finite_or_none(objectives.get("total_time_s")),
        mean_fuel_kg=finite_or_none(objectives.get("mean_fuel_kg")),
        min_fuel_kg=finite_or_none(objectives.get("min_fuel_kg")),
        makespan_s=finite_or_none(objectives.get("makespan_s")),
        prepare_s=result.get("prepare_s"), build_s=result.get("build_s"),
        solve_s=result.get("solve_s"), wall_s=wall_s, started_at=started_at, host=host,
        machine=machine, packages=packages, message=message,
        extra=_compact_extra({**(result.get("extra") or {}), **_spec_extra(spec),
                              **({} if solved is None else {"solved_at": solved})}),
        launch_s=launch_s,
        trace=tuple(TracePoint.from_list(point) for point in result.get("trace") or ()),
    )


def _spec_extra(spec: RunSpec) -> dict[str, Any]:
    """What the run's row keeps in ``extra`` from its spec (the table has no column for it)."""
    found: dict[str, Any] = {"capacity_form": str(spec.options.capacity_form)}
    if spec.relaxation:
        found["relaxation"] = True
    if spec.repeats > 1:
        found["repeats"] = spec.repeats
    if not spec.options.trace:
        found["trace"] = False
    return found


def _compact_extra(extra: dict[str, Any]) -> str:
    """The solver's ``extra`` as JSON, without entries longer than :data:`MAX_EXTRA_CHARS`
    (per-receiver lists on big instances); their keys are listed under ``dropped``."""
    kept: dict[str, str] = {}
    dropped = []
    for key, value in extra.items():
        text = json.dumps(value, default=str)
        if len(text) <= MAX_EXTRA_CHARS:
            kept[key] = text
        else:
            dropped.append(key)
    if dropped:
        kept["dropped"] = json.dumps(dropped)
    return "{" + ", ".join(f"{json.dumps(k)}: {v}" for k, v in kept.items()) + "}"
