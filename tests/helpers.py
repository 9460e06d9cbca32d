"""Shared test helpers, imported as ``tests.helpers``: the agreement tolerance, the sample
instances as plain dicts, the tiny fixture instances and their cached brute-force optima, and
hand-made store rows for the report tests."""

from __future__ import annotations

import copy
import importlib.metadata
import math
import os
import re
import time
import tomllib
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import assume

from aar_opt.bench.record import RunRecord, RunSpec, make_record
from aar_opt.generate import generate
from aar_opt.geometry import racetracks
from aar_opt.instance_format import instance_from_dict, load_instance
from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.slots import Problem, build_problem
from aar_opt.solvers.bnb.capacity_lp import capacity_matrix
from aar_opt.solvers.bnb.chain_ascent import Ascent
from aar_opt.solvers.bnb.search import Search
from aar_opt.solvers.registry import get_solver
from tests.brute_force import BruteForce

AGREE_RTOL = 1e-5  # relative: two methods agree on an objective within this (CP-SAT scales)
AGREE_ATOL = 1e-6  # absolute, for objectives at zero
FIXTURES = Path(__file__).resolve().parent / "fixtures"
REPO = Path(__file__).resolve().parents[1]
GENERATED_PREFIX = "generate:"
# On the entry line of the sample tanker's point A (3 queue points, offset 300 m, turn radius
# 800 m: spacing l = 1900 m), 11 km from A along the route: the gate is at
# A + 4l outboard + 800 m beside = (-27,200, -9,894.3615), the procedure from it is
# 4l - 800 + 400π = 8,056.637 m, and this point lies 2,943.363 m straight beyond the gate.
# So d = 11,000 m: e = 11,000 / 110 = 100 s, ebar = 11,000 / 60 = 183.333 s.
ELEVEN_KM_FROM_A = [-27_200.0, -12_837.7245]

Optima = dict[Objective, float | None]


def agree(a: float, b: float) -> bool:
    """Two objective values are the same optimum (within :data:`AGREE_RTOL`, :data:`AGREE_ATOL`)."""
    return math.isclose(a, b, rel_tol=AGREE_RTOL, abs_tol=AGREE_ATOL)


def approx(value: float) -> Any:
    """``pytest.approx(value)`` within the agreement tolerance."""
    return pytest.approx(value, rel=AGREE_RTOL, abs=AGREE_ATOL)


def slack(value: float) -> float:
    """How far past ``value`` another method's value may lie and still agree with it."""
    return AGREE_RTOL * abs(value) + AGREE_ATOL


TANKER: dict[str, Any] = {
    "id": "T1", "speed_m_s": 150.0, "thrust_factor": 1.5, "refuel_time_s": 200.0,
    "operation_time_s": 120.0, "margin": 1.1, "center_m": [0.0, 0.0], "heading_rad": 0.0,
    "phase_s": 0.0,
}

RECEIVER: dict[str, Any] = {
    "id": "R1", "release_s": 0.0, "position_m": [-60000.0, 20000.0], "heading_rad": 0.0,
    "speed_min_m_s": 60.0, "speed_max_m_s": 110.0, "turn_radius_m": 800.0, "fuel_kg": 1500.0,
    "capacity_kg": 3000.0, "range_m_per_kg": 400.0, "loiter_burn_kg_s": 0.12,
    "reserve_kg": 600.0, "priority_class": None, "weight": 1.0,
}


def receiver(rid: str, **changes: Any) -> dict[str, Any]:
    """A copy of the sample receiver with a new id and the given fields changed."""
    record = copy.deepcopy(RECEIVER)
    record.update(id=rid, **changes)
    return record


def instance_dict(receivers: list[dict[str, Any]] | None = None, **changes: Any) -> dict[str, Any]:
    """The SPEC §9 example instance (one tanker), with the given receivers and top-level changes."""
    data: dict[str, Any] = {
        "format": "aar-opt/instance@1", "name": "sample", "travel": "euclidean",
        "gravity_m_s2": 9.80665, "horizon_passes": 16,
        "queue": {"points_per_side": 3, "offset_m": 300.0},
        "tankers": [copy.deepcopy(TANKER)],
        "receivers": receivers if receivers is not None else [copy.deepcopy(RECEIVER)],
    }
    data.update(changes)
    return data


def three_receivers() -> dict[str, Any]:
    """Three receivers around one tanker, released together."""
    return instance_dict([
        receiver("R1"),
        receiver("R2", position_m=[-50000.0, -30000.0], heading_rad=1.0, fuel_kg=1450.0),
        receiver("R3", position_m=[40000.0, 30000.0], heading_rad=2.0, fuel_kg=1550.0),
    ])


def tiny_problem(family: str, n: int, k: int, seed: int, tightness: float) -> Problem:
    """A generated instance for property tests; draws the generator cannot make are rejected."""
    try:
        return build_problem(generate(family, n, k, seed, tightness).instance)
    except ValueError:
        assume(False)
        raise


def at_a(points_per_side: int = 2, classes: tuple[int | None, ...] = (None, None, None),
         weights: tuple[float, ...] = (1.0, 1.0, 1.0)) -> Problem:
    """The hand instance of ``tests/test_model.py``: three receivers (1300, 1500, 1700 kg at
    refuel start without holding) on point A's entry line of one tanker, each able to take
    A's passes while fuel lasts; no B slot.

    They have a 1 m turn radius (queue spacing 302 m) and sit :data:`AT_A_ROUTE_M` from A
    along the entry line, heading inbound; the fuel is raised by that route's cruise (/ 40
    m/kg) and the tanker's phase is :data:`AT_A_PHASE_S`, the route at 60 m/s: released at 0,
    each reaches A without holding exactly when the tanker passes it on pass 0, as if it sat
    on A, and every slot is that phase later. The earliest arrival is 6.9 s before.
    """
    data = instance_dict([receiver("R1", turn_radius_m=1.0)], horizon_passes=4)
    data["queue"]["points_per_side"] = points_per_side
    data["tankers"][0]["phase_s"] = AT_A_PHASE_S
    tracks = racetracks(instance_from_dict(data))
    beyond = AT_A_ROUTE_M - tracks.procedure_m
    position = (tracks.gate_m[0, 0] + beyond * tracks.outboard[0, 0]).tolist()
    data["receivers"] = [
        receiver(f"R{i + 1}", position_m=position, heading_rad=float(tracks.gate_heading_rad[0, 0]),
                 turn_radius_m=1.0, fuel_kg=fuel + AT_A_ROUTE_M / 40.0, loiter_burn_kg_s=0.5,
                 range_m_per_kg=40.0, reserve_kg=600.0, priority_class=classes[i],
                 weight=weights[i])
        for i, fuel in enumerate((1300.0, 1500.0, 1700.0))
    ]
    return build_problem(instance_from_dict(data))


#: route (m) of the :func:`at_a` receivers to A: the procedure of a 2-point queue with a 1 m
#: loiter radius, 3 * 302 - 1 + pi / 2
AT_A_ROUTE_M = 3 * 302.0 - 1.0 + math.pi / 2
#: the :func:`at_a` tanker's phase (s): that route at 60 m/s
AT_A_PHASE_S = AT_A_ROUTE_M / 60.0


# the period of the sample tanker (s): 2 (leg + pi R / v), R = v**2 / g
PERIOD_S = 2 * (352.0 + math.pi * (150.0**2 / 9.80665) / 150.0)


def fixture_path(name: str) -> Path:
    """Path of ``tests/fixtures/<name>.json``."""
    return FIXTURES / f"{name}.json"


@cache
def problem_of(source: str) -> Problem:
    """The problem of an instance file, built once per test session.

    ``source`` is a path, or ``generate:FAMILY:N:K:SEED`` for a generated instance.
    """
    if source.startswith(GENERATED_PREFIX):
        family, n, k, seed = source.removeprefix(GENERATED_PREFIX).split(":")
        return build_problem(generate(family, int(n), int(k), seed=int(seed)).instance)
    return build_problem(load_instance(source))


def root_ascent(name: str, objective: Objective = Objective.MEAN_FUEL,
                futility: bool = False) -> tuple[Search, Ascent]:
    """The ``bnb`` search of ``instances/<name>.json`` (classes order, capacity,
    ``objective``) and its root's ascent of the capacity multipliers from zero (60 s at
    most; with ``futility``, stopped once no multipliers can prove the incumbent)."""
    problem = build_problem(load_instance(REPO / "instances" / f"{name}.json"))
    search = Search(problem, SolveOptions(objective=objective, order=Order.CLASSES))
    rows, m = capacity_matrix(problem)
    stop = time.perf_counter() + 60
    found = search.open_root.ascent.run(rows, m, np.zeros(rows.shape[0]), search.state, stop,
                                        stop, futility=futility)
    assert found is not None
    return search, found


@cache
def brute_force_of(source: str) -> BruteForce:
    """The brute-force enumeration of an instance (see :func:`problem_of`), built once."""
    return BruteForce(problem_of(source))


@cache
def brute_optima(source: str, order: Order, capacity: bool) -> Optima:
    """Brute-force optimum of every objective for (instance, order, capacity)."""
    return brute_force_of(source).optima(order, capacity)


def plugin_path() -> str:
    """``PYTHONPATH`` under which a run process imports ``tests.harness_solvers``."""
    return os.pathsep.join(p for p in (str(REPO), os.environ.get("PYTHONPATH", "")) if p)


@cache
def _optional_extras() -> dict[str, str]:
    """Distribution name → the optional extra of ``pyproject.toml`` that installs it."""
    with open(REPO / "pyproject.toml", "rb") as file:
        extras = tomllib.load(file)["project"]["optional-dependencies"]
    return {re.split(r"[^A-Za-z0-9_.-]", requirement, maxsplit=1)[0].lower(): extra
            for extra, requirements in extras.items() if extra != "test"
            for requirement in requirements}


@cache
def optional_solver_missing(name: str) -> str | None:
    """Why the registered solver ``name``, one of an optional extra, cannot run here (its
    package is not installed, or no licence works); ``None`` when it can, or when it is no
    optional solver (a core solver that cannot run is a failure, never a skip)."""
    try:
        solver = get_solver(name)
    except Exception:  # an unimportable plug-in fails where the caller loads it
        return None
    extras = {_optional_extras().get(package.lower()) for package in solver.packages}
    if not solver.packages or None in extras or solver.is_available():
        return None
    missing = [p for p in solver.packages if not _installed(p)]
    why = (f"{', '.join(missing)} not installed" if missing
           else "installed, but its licence does not work here")
    return (f"{name} needs {', '.join(solver.packages)} (optional extra "
            f"[{', '.join(sorted(e for e in extras if e))}]: {solver.install_hint}): {why}")


def _installed(distribution: str) -> bool:
    """Whether the distribution ``distribution`` is installed (by its package metadata)."""
    try:
        importlib.metadata.version(distribution)
    except importlib.metadata.PackageNotFoundError:
        return False
    return True


def solver_param(name: str) -> Any:
    """``name`` as a pytest parameter, skipped with the reason of
    :func:`optional_solver_missing` where that optional solver cannot run here."""
    reason = optional_solver_missing(name)
    return pytest.param(name, marks=pytest.mark.skipif(reason is not None, reason=reason or ""))


def stored_run(instance: str, solver: str, *, exact: bool = True, status: str = "optimal",
               objective: float | None = 100.0, bound: float | None = None,
               time_s: float = 1.0, family: str = "paper", n: int = 11, seed: int = 0,
               sha: str | None = None, time_limit_s: float = 20.0,
               kind: Objective = Objective.TOTAL_TIME, nodes: int = 1,
               extra: dict[str, Any] | None = None, started_at: str = "2026-12-13T21:00:00",
               trace: list[list[float]] | None = None) -> RunRecord:
    """A store row made by hand: ``solver`` on ``instance`` (content hash ``sha``, the name by
    default) with solver seed ``seed``; build 0 s and solve ``time_s``; a killed or crashed
    run (``status`` ``time_limit`` or ``error``) has no result. ``bound`` defaults to the
    objective (a proof)."""
    options = SolveOptions(objective=kind, time_limit_s=time_limit_s, seed=seed)
    spec = RunSpec(
        run_id=f"{instance}-{solver}-{kind}-{seed}-{time_limit_s:g}",
        instance_sha=sha or instance, instance_name=instance, source="", family=family,
        instance_set="small", n_receivers=n, n_tankers=1, solver=solver, exact=exact,
        options=options, kill_after_s=time_limit_s + 10.0,
    )
    result = None if status in ("time_limit", "error") else {
        "solver_version": "1", "objective": objective,
        "bound": objective if bound is None else bound, "nodes": nodes,
        "build_s": 0.0, "solve_s": time_s, "valid": True,
        "objectives": {"total_time_s": objective, "mean_fuel_kg": 1200.0,
                       "min_fuel_kg": 1000.0, "makespan_s": 50.0},
        "extra": extra or {}, "trace": trace or [],
    }
    return make_record(spec, status=status, wall_s=time_s + 0.5, started_at=started_at,
                       host="h", machine="{}", packages="{}",
                       message="killed" if status == "time_limit" else "", result=result)
