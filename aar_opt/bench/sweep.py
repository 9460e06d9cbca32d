"""Sweep files: instances × solvers × options × seeds, parsed from TOML (:mod:`.plan` expands
them to runs).

A sweep file (SPEC §10)::

    name = "reference"                  # optional label
    instances = ["instances/wave/small/*.json"]   # globs, relative to the working directory
    solvers = ["highs", "cpsat"]        # registered names, or "module:Class" plug-ins
    objectives = ["total_time"]
    orders = ["fixed"]
    capacity = [true]
    sequencing = ["disaggregated"]      # optional
    capacity_form = ["interval"]        # optional: C4 rows "interval" or "cumulative"
    seeds = [0]                         # solver seeds
    noise_seeds = [1, 2]                # optional: more seeds where the first one solved ([]: none)
    time_limit_s = 60
    threads = 1
    gap = 1e-6                          # optional relative gap
    grace_s = 10                        # optional: hard kill at time_limit_s + grace_s
    repeats = 1                         # optional: solves per run process (see below)
    trace = [true]                      # optional: [false] runs without trace callbacks

    [[generate]]                        # optional generator specs, any number
    family = "wave"
    receivers = [20, 40]                # int or list
    tankers = [2]                       # int or list (default 1)
    seeds = [0, 1]                      # instance seeds (default [0])
    tightness = 0.5                     # float or list (optional)
    set = "small"                       # optional label for reports

A file may also hold ``[[part]]`` tables: each part is a grid of its own, its keys overriding
the top-level ones (e.g. one part with capacity on for the solvers that take it, one without
capacity for the dynamic program); the sweep is the union of the parts' runs.

``noise_seeds`` measure the noise of the times: each run made with the first of ``seeds``
whose time is a measurement (:attr:`aar_opt.bench.record.RunRecord.measured`: proved, a
heuristic's valid schedule, a relaxation's bound) is made again with each noise seed, after
every other run of the sweep, so the samples are minutes apart. A run stopped at its limit is
not repeated: its time is the limit, not a measurement. A solver that ignores seeds is simply
timed again.

``repeats = N`` (for runs of milliseconds) solves each run N times in its one process, the
first solves warming up; the row keeps the last result and the median build and solve times
(each solve's in ``extra.repeat_s``). It is part of the run id, and the process is killed
past N times the time limit plus grace. A ``[report]`` table (:mod:`aar_opt.report.spec`)
names what the report compares; it is stored with the sweep.

An instance's family is the generator family, or for files the part of the instance name
before the first ``-``; its set is the generator spec's ``set`` or the file's folder name.
"""

from __future__ import annotations

import glob
import itertools
import json
import logging
import math
import tomllib
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from aar_opt.bench.record import instance_hash
from aar_opt.instance import Instance
from aar_opt.instance_format import instance_to_dict, load_instance
from aar_opt.options import (
    DEFAULT_GAP,
    CapacityForm,
    Objective,
    Order,
    Sequencing,
    SolveOptions,
)
from aar_opt.report.spec import ReportSpec, report_spec_from_dict
from aar_opt.solvers.registry import SOLVERS

logger = logging.getLogger(__name__)

DEFAULT_GRACE_S = 10.0
_KEYS = frozenset({
    "name", "part", "instances", "generate", "solvers", "objectives", "orders", "capacity",
    "sequencing", "capacity_form", "seeds", "time_limit_s", "threads", "gap", "grace_s",
    "repeats", "report", "trace", "noise_seeds",
})
_GENERATE_KEYS = frozenset({"family", "receivers", "tankers", "seeds", "tightness", "set"})


@dataclass(frozen=True, slots=True)
class GeneratorSpec:
    """One ``[[generate]]`` table: every combination of its lists is one instance."""

    family: str
    receivers: tuple[int, ...]
    tankers: tuple[int, ...]
    seeds: tuple[int, ...]
    tightness: tuple[float, ...] | None
    set: str


@dataclass(frozen=True, slots=True)
class Sweep:
    """A parsed sweep file (see the module docstring); times in seconds."""

    name: str
    instances: tuple[str, ...]
    generate: tuple[GeneratorSpec, ...]
    solvers: tuple[str, ...]
    objectives: tuple[Objective, ...]
    orders: tuple[Order, ...]
    capacity: tuple[bool, ...]
    sequencing: tuple[Sequencing, ...]
    capacity_form: tuple[CapacityForm, ...]
    seeds: tuple[int, ...]
    time_limit_s: float
    threads: int
    gap: float
    grace_s: float
    repeats: int = 1
    report: ReportSpec = ReportSpec()
    trace: tuple[bool, ...] = (True,)
    noise_seeds: tuple[int, ...] = ()


@dataclass(frozen=True, slots=True)
class SweepInstance:
    """An instance of the sweep with its labels and its JSON dict (what the run process gets)."""

    sha: str
    name: str
    source: str
    family: str
    instance_set: str
    n_receivers: int
    n_tankers: int
    data: dict[str, Any]


def _list(where: str, value: object, kind: type | tuple[type, ...]) -> tuple[Any, ...]:
    items = value if isinstance(value, list) else [value]
    for item in items:
        if not isinstance(item, kind) or (kind is int and isinstance(item, bool)):
            raise TypeError(f"sweep: {where} entry {item!r} must be {_kind_name(kind)}")
    if not items:
        raise ValueError(f"sweep: {where} must not be empty")
    return tuple(items)


def _kind_name(kind: type | tuple[type, ...]) -> str:
    kinds = kind if isinstance(kind, tuple) else (kind,)
    return " or ".join(k.__name__ for k in kinds)


def _enum_list(where: str, value: object, enum: Any) -> tuple[Any, ...]:
    names = _list(where, value, str)
    valid = [str(e) for e in enum]
    for item in names:
        if item not in valid:
            raise ValueError(f"sweep: {where} entry {item!r} is not one of {', '.join(valid)}")
    return tuple(enum(item) for item in names)


def _generator(index: int, table: object) -> GeneratorSpec:
    where = f"generate[{index}]"
    if not isinstance(table, dict):
        raise TypeError(f"sweep: {where} must be a table")
    unknown = sorted(set(table) - _GENERATE_KEYS)
    if unknown:
        raise ValueError(f"sweep: {where} has unknown key(s) {', '.join(unknown)}")
    if "family" not in table or "receivers" not in table:
        raise ValueError(f"sweep: {where} needs 'family' and 'receivers'")
    tightness = table.get("tightness")
    label = table.get("set", "")
    if not isinstance(label, str):
        raise TypeError(f"sweep: {where}.set {label!r} must be a string")
    return GeneratorSpec(
        family=_list(f"{where}.family", table["family"], str)[0],
        receivers=_list(f"{where}.receivers", table["receivers"], int),
        tankers=_list(f"{where}.tankers", table.get("tankers", 1), int),
        seeds=_list(f"{where}.seeds", table.get("seeds", 0), int),
        tightness=None if tightness is None else tuple(
            float(t) for t in _list(f"{where}.tightness", tightness, (int, float))),
        set=label,
    )


def _number(key: str, value: object, positive: bool = True) -> float:
    if not isinstance(value, int | float) or isinstance(value, bool):
        raise TypeError(f"sweep: {key} {value!r} must be a number")
    if not math.isfinite(value) or (positive and value <= 0) or value < 0:
        raise ValueError(f"sweep: {key} {value!r} must be a finite number "
                         f"{'> 0' if positive else '>= 0'}")
    return float(value)


def sweep_from_dict(data: dict[str, Any]) -> Sweep:
    """A :class:`Sweep` from the parsed TOML; ``ValueError``/``TypeError`` naming the key."""
    unknown = sorted(set(data) - _KEYS)
    if unknown:
        raise ValueError(f"sweep: unknown key(s) {', '.join(unknown)}; "
                         f"valid keys: {', '.join(sorted(_KEYS))}")
    for key in ("solvers", "time_limit_s"):
        if key not in data:
            raise ValueError(f"sweep: missing key {key!r}")
    if "instances" not in data and "generate" not in data:
        raise ValueError("sweep: needs 'instances' (globs) or [[generate]] tables")
    generate = data.get("generate", [])
    if not isinstance(generate, list):
        raise TypeError("sweep: generate must be an array of tables ([[generate]])")
    threads, repeats = data.get("threads", 1), data.get("repeats", 1)
    for key, value in (("threads", threads), ("repeats", repeats)):
        if not isinstance(value, int) or isinstance(value, bool) or value < 1:
            raise ValueError(f"sweep: {key} {value!r} must be an integer >= 1")
    name = data.get("name", "")
    if not isinstance(name, str):
        raise TypeError(f"sweep: name {name!r} must be a string")
    seeds = _list("seeds", data.get("seeds", 0), int)
    noise_seeds = _list("noise_seeds", data["noise_seeds"], int) if data.get("noise_seeds") else ()
    if repeated := sorted(set(seeds) & set(noise_seeds)):
        raise ValueError(f"sweep: noise_seeds {repeated} are already in seeds; a noise seed "
                         "repeats the first seed's runs with another seed")
    solvers = _list("solvers", data["solvers"], str)
    for solver in solvers:
        if solver not in SOLVERS and ":" not in solver:
            raise ValueError(f"sweep: unknown solver {solver!r}; valid names: "
                             f"{', '.join(SOLVERS)} (or module:Class)")
    return Sweep(
        name=name,
        instances=_list("instances", data["instances"], str) if "instances" in data else (),
        generate=tuple(_generator(i, t) for i, t in enumerate(generate)),
        solvers=solvers,
        objectives=_enum_list("objectives", data.get("objectives", "total_time"), Objective),
        orders=_enum_list("orders", data.get("orders", "fixed"), Order),
        capacity=_list("capacity", data.get("capacity", True), bool),
        sequencing=_enum_list("sequencing", data.get("sequencing", "disaggregated"),
                              Sequencing),
        capacity_form=_enum_list("capacity_form",
                                 data.get("capacity_form", str(SolveOptions().capacity_form)),
                                 CapacityForm),
        seeds=seeds,
        noise_seeds=noise_seeds,
        time_limit_s=_number("time_limit_s", data["time_limit_s"]),
        threads=threads,
        gap=_number("gap", data.get("gap", DEFAULT_GAP), positive=False),
        grace_s=_number("grace_s", data.get("grace_s", DEFAULT_GRACE_S), positive=False),
        repeats=repeats,
        report=report_spec_from_dict(data.get("report", {})),
        trace=_list("trace", data.get("trace", True), bool),
    )


def sweeps_from_dict(data: dict[str, Any],
                     overrides: dict[str, Any] | None = None) -> list[Sweep]:
    """The grids of a parsed sweep file: one per ``[[part]]`` table, or the file itself;
    ``overrides`` (sweep keys, e.g. from the command line) replace keys everywhere."""
    overrides = overrides or {}
    parts = data.get("part")
    if parts is None:
        return [sweep_from_dict(data | overrides)]
    if not isinstance(parts, list) or not parts:
        raise TypeError("sweep: part must be a non-empty array of tables ([[part]])")
    common = {key: value for key, value in data.items() if key != "part"}
    found = []
    for index, part in enumerate(parts):
        if not isinstance(part, dict):
            raise TypeError(f"sweep: part[{index}] must be a table")
        if "part" in part:
            raise ValueError(f"sweep: part[{index}] cannot hold parts")
        merged = common | part | overrides
        merged.setdefault("name", f"{common.get('name', '')}[{index}]")
        found.append(sweep_from_dict(merged))
    return found


def load_sweep(path: str | Path, overrides: dict[str, Any] | None = None) -> list[Sweep]:
    """Read and check a sweep TOML file; one :class:`Sweep` per part (``overrides`` as in
    :func:`sweeps_from_dict`)."""
    try:
        data = tomllib.loads(Path(path).read_text())
    except tomllib.TOMLDecodeError as error:
        raise ValueError(f"{path}: not valid TOML ({error})") from None
    return sweeps_from_dict(data, overrides)


def _sweep_instance(instance: Instance, source: str, family: str, label: str) -> SweepInstance:
    return SweepInstance(
        sha=instance_hash(instance), name=instance.name, source=source, family=family,
        instance_set=label, n_receivers=instance.n_receivers, n_tankers=instance.n_tankers,
        data=instance_to_dict(instance),
    )


def _generated(spec: GeneratorSpec) -> Iterable[SweepInstance]:
    from aar_opt.generate import generate

    tightness: tuple[float | None, ...] = spec.tightness or (None,)
    for n, k, seed, tight in itertools.product(spec.receivers, spec.tankers, spec.seeds,
                                               tightness):
        arguments: dict[str, Any] = {"seed": seed}
        if tight is not None:
            arguments["tightness"] = tight
        made = generate(spec.family, n, k, **arguments)
        call = ",".join([f"receivers={n}", f"tankers={k}"]
                        + [f"{key}={value}" for key, value in arguments.items()])
        yield _sweep_instance(made.instance, f"generate:{spec.family}({call})", spec.family,
                              spec.set)


def sweep_instances(sweep: Sweep) -> list[SweepInstance]:
    """Every instance of the sweep (files matched by the globs, then generated), deduplicated
    by content; ``ValueError`` for a glob that matches nothing."""
    found: list[SweepInstance] = []
    for pattern in sweep.instances:
        paths = sorted(glob.glob(pattern, recursive=True))
        if not paths:
            raise ValueError(f"sweep: instances glob {pattern!r} matches no file")
        for path in paths:
            instance = load_instance(path)
            family = instance.name.split("-", 1)[0]
            found.append(_sweep_instance(instance, path, family, Path(path).parent.name))
    for spec in sweep.generate:
        found.extend(_generated(spec))
    unique: dict[str, SweepInstance] = {}
    for item in found:
        unique.setdefault(item.sha, item)
    return list(unique.values())


def sweep_text(sweeps: Sequence[Sweep]) -> str:
    """The sweeps as a JSON list, for the store's record of what was run."""
    return json.dumps([_sweep_data(sweep) for sweep in sweeps])


def _sweep_data(sweep: Sweep) -> dict[str, Any]:
    return {
        "name": sweep.name, "instances": list(sweep.instances),
        "generate": [
            {"family": g.family, "receivers": list(g.receivers), "tankers": list(g.tankers),
             "seeds": list(g.seeds), "tightness": None if g.tightness is None else list(
                 g.tightness), "set": g.set} for g in sweep.generate],
        "solvers": list(sweep.solvers), "objectives": [str(o) for o in sweep.objectives],
        "orders": [str(o) for o in sweep.orders], "capacity": list(sweep.capacity),
        "sequencing": [str(s) for s in sweep.sequencing],
        "capacity_form": [str(f) for f in sweep.capacity_form], "seeds": list(sweep.seeds),
        "noise_seeds": list(sweep.noise_seeds),
        "time_limit_s": sweep.time_limit_s, "threads": sweep.threads, "gap": sweep.gap,
        "grace_s": sweep.grace_s, "repeats": sweep.repeats, "report": sweep.report.to_dict(),
        "trace": list(sweep.trace),
    }
