"""Every registered solver on the tiny instance set, generated from the registry.

For each solver in ``SOLVERS`` × tiny instance × order mode × capacity on/off × objective ×
sequencing form × capacity form (those that can change the solver's run, as a sweep plans
them), through :func:`aar_opt.solvers.run.solve` (which validates every schedule and compares
objectives with the validator's):

- an **exact** solver (``features.exact``) reports ``optimal`` with the brute-force optimum
  within the suite's agreement tolerance (:func:`tests.helpers.agree`) and a bound on the
  right side of it, or ``infeasible`` where brute force finds no schedule; its forms agree;
  all exact solvers agree with each other;
- a **relaxation** (``features.relaxation``) reports a bound, no schedule, on the right side
  of the optimum (or ``infeasible`` where brute force finds no schedule);
- a **heuristic** returns a valid schedule never better than the optimum, or no schedule
  with an honest status: ``time_limit_no_solution`` or an ``error`` it reported itself (not a
  crash, not a schedule the validator rejects), and ``infeasible`` only where brute force
  finds no schedule either (a heuristic may say it found nothing, never that nothing exists).

A case outside a solver's declared features is no test case of the matrix: it is listed in
:data:`NOT_APPLICABLE` and checked to be refused, with the reason, by ``run.solve``; a run of
the matrix that ``supports`` refuses fails (with the reason), and every solver must take at
least one case. The instances make every mode count: for each objective, capacity changes
some optimum in every order, and each looser order changes some optimum. A
heuristic may give up on a case, but must find a schedule on
:data:`HEURISTIC_FOUND_SHARE` of the matrix's feasible cases. A registered solver that cannot be
imported or is not installed fails, naming its install hint; a solver of an optional extra
(``commercial``) whose package is missing is skipped with that reason (pytest's ``-ra``
lists it): nothing is skipped silently.

Instances: the fixtures in ``tests/fixtures`` and, from ``instances/<family>/small/``, up to
:data:`PER_FAMILY` files per family with n <= 7 whose brute force stays within
:data:`MAX_ASSIGNMENTS`; a family with no such file is represented by a tiny generated
instance (:data:`GENERATED`). These limits keep this file within about two minutes on two
busy cores; larger instances are the benchmarks' business. A Hypothesis property adds random
tiny instances (one random option set each) under the same checks.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Iterator
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from aar_opt.generate import FAMILIES
from aar_opt.instance import Instance
from aar_opt.instance_format import instance_from_dict, load_instance
from aar_opt.options import CapacityForm, Objective, Order, Sequencing, SolveOptions
from aar_opt.slots import build_problem
from aar_opt.solvers.base import Solver, SolveResult, Status
from aar_opt.solvers.registry import SOLVERS, get_solver
from aar_opt.solvers.run import solve
from tests.brute_force import BruteForce, assignment_count
from tests.helpers import (
    FIXTURES,
    GENERATED_PREFIX,
    agree,
    brute_optima,
    optional_solver_missing,
    problem_of,
    slack,
)

TIME_LIMIT_S = 30.0
MAX_RECEIVERS = 7
MAX_ASSIGNMENTS = 1_500_000
PER_FAMILY = 1
GENERATED = {"paper": (4, 1), "wave": (4, 1), "tight": (6, 2), "stream": (6, 2)}
REPO = Path(__file__).resolve().parents[1]


def _small_files() -> dict[str, list[Path]]:
    """Per family, the first files within reach of the brute force."""
    chosen: dict[str, list[Path]] = {}
    for path in sorted(REPO.glob("instances/*/small/*.json")):
        family = path.parent.parent.name
        instance = load_instance(path)
        if instance.n_receivers > MAX_RECEIVERS:
            continue
        if (assignment_count(build_problem(instance)) <= MAX_ASSIGNMENTS
                and len(chosen.get(family, [])) < PER_FAMILY):
            chosen.setdefault(family, []).append(path)
    return chosen


def _instances() -> dict[str, str]:
    found = {p.stem: str(p) for p in sorted(FIXTURES.glob("*.json"))}
    small = _small_files()
    for family in FAMILIES:
        if family in small:
            found.update({f"{family}/{p.stem}": str(p) for p in small[family]})
        else:
            n, k = GENERATED[family]
            found[f"{family}/generated-n{n}-k{k}"] = f"{GENERATED_PREFIX}{family}:{n}:{k}:0"
    return found


# queue capacity changes every optimum in every order: brute force says so in
# test_the_instances_tell_every_mode_apart
CAPACITY_BINDS = f"{GENERATED_PREFIX}wave:5:1:3"
INSTANCES = {**_instances(), "wave/capacity-binds-n5-k1-s3": CAPACITY_BINDS}
CASES = [(order, capacity) for order in Order for capacity in (True, False)]


def _case_id(order: Order, capacity: bool) -> str:
    return f"{order}-{'cap' if capacity else 'nocap'}"


@cache
def _solver(name: str) -> Solver:
    """The registered solver, or a test failure naming why it cannot be used (a skip naming
    the package for a solver of an optional extra that is not installed)."""
    missing = optional_solver_missing(name)
    if missing:
        pytest.skip(missing)
    try:
        solver = get_solver(name)
    except Exception as error:  # an unimportable plug-in is a visible failure
        pytest.fail(f"solver {name} ({SOLVERS[name]}) cannot be loaded: "
                    f"{type(error).__name__}: {error}")
    if not solver.is_available():
        pytest.fail(f"solver {name} is registered but not installed: {solver.install_hint}")
    return solver


def _options(solver: Solver, order: Order, capacity: bool,
             objectives: tuple[Objective, ...] = tuple(Objective)) -> Iterator[SolveOptions]:
    """Every objective in every sequencing and capacity form that can change the solver's
    run (as a sweep plans them: each distinct run once)."""
    planned: dict[SolveOptions, None] = {}
    for objective, sequencing, form in itertools.product(objectives, Sequencing, CapacityForm):
        planned.setdefault(solver.features.planned(SolveOptions(
            objective=objective, order=order, capacity=capacity, sequencing=sequencing,
            capacity_form=form, time_limit_s=TIME_LIMIT_S)))
    yield from planned


def _takes(solver: Solver, path: str, options: SolveOptions) -> bool:
    refusal = solver.features.refusal(options) or solver.supports(problem_of(path), options)
    return refusal is None


@cache
def _run(name: str, path: str, options: SolveOptions) -> SolveResult:
    return solve(problem_of(path), name, options).result


def _describe(name: str, instance: str, options: SolveOptions) -> str:
    return (f"{name} on {instance} ({options.order}, capacity "
            f"{'on' if options.capacity else 'off'}, {options.objective}, {options.sequencing}, "
            f"{options.capacity_form})")


@pytest.mark.parametrize("name", list(SOLVERS))
def test_registered_solver_is_usable(name: str) -> None:
    solver = _solver(name)
    assert solver.name == name
    assert solver.version()


@pytest.mark.parametrize("name", list(SOLVERS))
def test_every_solver_takes_part_of_the_matrix(name: str) -> None:
    solver = _solver(name)
    taken = sum(_takes(solver, path, options) for path in INSTANCES.values()
                for order, capacity in CASES for options in _options(solver, order, capacity))
    assert taken > 0, f"{name} refuses every case of the tiny set"


def _check_exact(name: str, instance: str, options: SolveOptions, result: SolveResult,
                 optimum: float | None) -> list[str]:
    where = _describe(name, instance, options)
    if optimum is None:
        if result.status is not Status.INFEASIBLE:
            return [f"{where}: brute force finds no schedule, solver says {result.status} "
                    f"({result.objective}) {result.message}"]
        return []
    if result.status is not Status.OPTIMAL:
        return [f"{where}: status {result.status}, expected optimal {optimum}: "
                f"{result.message}"]
    problems = []
    if not agree(result.objective, optimum):
        problems.append(f"{where}: objective {result.objective!r} != brute force {optimum!r}")
    sense = options.objective
    if math.isfinite(result.bound) and (
            (sense.maximise and result.bound < optimum - slack(optimum))
            or (not sense.maximise and result.bound > optimum + slack(optimum))):
        problems.append(f"{where}: bound {result.bound!r} is past the optimum {optimum!r}")
    return problems


def _check_relaxation(name: str, instance: str, options: SolveOptions, result: SolveResult,
                      optimum: float | None) -> list[str]:
    """A relaxation's bound is never past the optimum; it says infeasible only with cause."""
    where = _describe(name, instance, options)
    if result.status is Status.INFEASIBLE:
        return [] if optimum is None else [f"{where}: infeasible, brute force {optimum!r}"]
    if result.status is not Status.BOUND or result.slot is not None:
        return [f"{where}: status {result.status}, expected a bound: {result.message}"]
    if optimum is None:
        return []
    if options.objective.better(result.bound, optimum) or agree(result.bound, optimum):
        return []
    return [f"{where}: bound {result.bound!r} is past the optimum {optimum!r}"]


def _check(solver: Solver) -> Callable[..., list[str]]:
    if solver.features.relaxation:
        return _check_relaxation
    return _check_exact if solver.features.exact else _check_heuristic


def _check_heuristic(name: str, instance: str, options: SolveOptions, result: SolveResult,
                     optimum: float | None) -> list[str]:
    where = _describe(name, instance, options)
    if result.status.has_schedule:
        if optimum is None:
            return [f"{where}: a schedule where brute force finds none ({result.objective})"]
        if options.objective.better(result.objective, optimum) and not agree(
                result.objective, optimum):
            return [f"{where}: objective {result.objective!r} better than the optimum "
                    f"{optimum!r}"]
        if result.status is Status.OPTIMAL and not agree(result.objective, optimum):
            return [f"{where}: claims optimal at {result.objective!r}, optimum {optimum!r}"]
        return []
    if result.status is Status.INFEASIBLE and optimum is not None:
        return [f"{where}: says infeasible, brute force finds the optimum {optimum!r}: "
                f"{result.message}"]
    if result.status is Status.ERROR and (
            "traceback" in result.extra or result.message.startswith(
                ("validator rejects", "solver objective", "status "))):
        return [f"{where}: {result.message}"]
    return []


def _declared_refusal(name: str, order: Order, capacity: bool) -> str | None:
    """Why the solver's declared features refuse (order, capacity) for every objective;
    ``None`` when they take it for some objective, or when the solver cannot be loaded
    (then every case is generated, and fails where :func:`_solver` reports why)."""
    try:
        features = get_solver(name).features
    except Exception:  # reported by test_registered_solver_is_usable and every case
        return None
    refusals = [features.refusal(SolveOptions(objective=objective, order=order,
                                              capacity=capacity)) for objective in Objective]
    return None if None in refusals else refusals[0]


# the matrix as the solvers declare it: a case outside a solver's features is no test case
# of the matrix; test_solver_refuses_outside_its_features checks it is refused, with why
TAKEN = [(name, order, capacity) for name in SOLVERS for order, capacity in CASES
         if _declared_refusal(name, order, capacity) is None]
REFUSED = [(name, order, capacity) for name in SOLVERS for order, capacity in CASES
           if _declared_refusal(name, order, capacity) is not None]
MATRIX = [pytest.param(name, instance, order, capacity,
                       id=f"{name}-{instance}-{_case_id(order, capacity)}")
          for name, order, capacity in TAKEN for instance in INSTANCES]


@pytest.mark.parametrize(("name", "instance", "order", "capacity"), MATRIX)
def test_solver_against_brute_force(
    name: str, instance: str, order: Order, capacity: bool
) -> None:
    solver = _solver(name)
    path = INSTANCES[instance]
    optima = brute_optima(path, order, capacity)
    check = _check(solver)
    problems: list[str] = []
    for options in _options(solver, order, capacity):
        problems += _not_taken(name, solver, path, options)
        if _takes(solver, path, options):
            result = _run(name, path, options)
            problems += check(name, instance, options, result, optima[options.objective])
    assert not problems, "\n".join(problems)


def _not_taken(name: str, solver: Solver, source: str, options: SolveOptions) -> list[str]:
    """What is wrong with a run the solver does not take: one outside its declared features
    must be refused by ``run.solve`` with that reason (not applicable, never a pass); a run
    its features declare must not be refused by ``supports`` (a declared mode refused)."""
    where = _describe(name, source, options)
    declared = solver.features.refusal(options)
    if declared is not None:
        checked = solve(problem_of(source), name, options)
        if checked.applies or checked.result.message != f"{name} does not apply: {declared}":
            return [f"{where}: outside its features ({declared}), but run.solve says "
                    f"{checked.result.status}: {checked.result.message}"]
        return []
    refusal = solver.supports(problem_of(source), options)
    return [] if refusal is None else [f"{where}: its features declare it, supports refuses: "
                                       f"{refusal}"]


@pytest.mark.parametrize(("name", "order", "capacity"), [
    pytest.param(*case, id=f"{case[0]}-{_case_id(*case[1:])}") for case in REFUSED])
def test_solver_refuses_outside_its_features(name: str, order: Order, capacity: bool) -> None:
    """A case a solver does not declare is refused by ``run.solve``, with the reason, and
    nothing is run (no result with a status of its own)."""
    _solver(name)
    reason = _declared_refusal(name, order, capacity)
    assert reason
    for path in INSTANCES.values():
        checked = solve(problem_of(path), name, SolveOptions(
            order=order, capacity=capacity, time_limit_s=TIME_LIMIT_S))
        assert not checked.applies and checked.result.status is Status.ERROR
        assert checked.result.message == f"{name} does not apply: {reason}"


#: the (order, capacity) cases each solver does not apply to, by its features: listed as not
#: applicable, each checked refused with its reason, never counted as a pass
NOT_APPLICABLE = {
    "dp": [case for case in CASES if case != (Order.FIXED, False)],
    "lap": [case for case in CASES if case != (Order.FREE, False)],
}


def test_the_matrix_leaves_out_only_what_solvers_refuse() -> None:
    """Every solver has cases in the matrix; the cases left out are the listed ones."""
    assert {name for name, _, _ in TAKEN} == set(SOLVERS)
    assert len(TAKEN) + len(REFUSED) == len(SOLVERS) * len(CASES)
    assert sorted(REFUSED) == sorted((name, order, capacity)
                                     for name, cases in NOT_APPLICABLE.items()
                                     for order, capacity in cases)


def _binds(a: float | None, b: float | None) -> bool:
    """Two brute-force optima of one instance are both found and apart beyond agreement."""
    return a is not None and b is not None and not agree(a, b)


@pytest.mark.parametrize("objective", list(Objective))
def test_the_instances_tell_every_mode_apart(objective: Objective) -> None:
    """For each objective, some instance of the matrix has a brute-force optimum that queue
    capacity changes (feasible both ways), in every order, and one that each looser order
    changes (fixed against classes, classes against free), with capacity on and off: a solver
    that ignores capacity or an order's sequencing in any mode fails the matrix."""
    optima = {(path, order, capacity): brute_optima(path, order, capacity)[objective]
              for path in INSTANCES.values() for order, capacity in CASES}
    for order in Order:
        assert any(_binds(optima[path, order, True], optima[path, order, False])
                   for path in INSTANCES.values()), f"capacity never binds: {order}"
    for capacity in (True, False):
        for tight, loose in ((Order.FIXED, Order.CLASSES), (Order.CLASSES, Order.FREE)):
            assert any(_binds(optima[path, tight, capacity], optima[path, loose, capacity])
                       for path in INSTANCES.values()), (tight, loose, capacity)


#: the share of the matrix's feasible cases a heuristic must find a schedule for (both the
#: greedy and the random assignment find 240 of 250; the rest are dead ends with capacity)
HEURISTIC_FOUND_SHARE = 0.9


@pytest.mark.parametrize("name", [name for name in SOLVERS
                                  if not get_solver(name).features.exact
                                  and not get_solver(name).features.relaxation])
def test_heuristic_finds_schedules_where_they_exist(name: str) -> None:
    """A heuristic may give up on a case (time limit, a dead end it reports), not on most:
    one that always gives up fails here."""
    solver = _solver(name)
    found, gave_up = 0, []
    for instance, path in INSTANCES.items():
        for order, capacity in CASES:
            optima = brute_optima(path, order, capacity)
            for options in _options(solver, order, capacity):
                if optima[options.objective] is None or not _takes(solver, path, options):
                    continue
                result = _run(name, path, options)
                if result.status.has_schedule:
                    found += 1
                else:
                    gave_up.append(f"{_describe(name, instance, options)}: {result.status}")
    total = found + len(gave_up)
    assert total > 0, f"{name} takes no feasible case of the matrix"
    assert found >= HEURISTIC_FOUND_SHARE * total, (
        f"{name} found a schedule for {found} of {total} feasible cases; gave up on: "
        + "; ".join(gave_up[:10]))


def _exact_names() -> list[str]:
    names = []
    for name in SOLVERS:
        try:
            solver = get_solver(name)
        except Exception:  # reported by test_registered_solver_is_usable
            continue
        if solver.is_available() and solver.features.exact:
            names.append(name)
    return names


@pytest.mark.parametrize(("order", "capacity"), CASES, ids=[_case_id(*c) for c in CASES])
@pytest.mark.parametrize("instance", list(INSTANCES))
def test_exact_solvers_and_sequencing_forms_agree(
    instance: str, order: Order, capacity: bool
) -> None:
    """Every exact solver, in every sequencing form it has, finds the same optimum."""
    path = INSTANCES[instance]
    names = _exact_names()
    assert names, "no exact solver is registered and available"
    problems: list[str] = []
    for objective in Objective:
        seen: list[tuple[str, float]] = []
        for name in names:
            solver = get_solver(name)
            for options in _options(solver, order, capacity, (objective,)):
                if not _takes(solver, path, options):
                    continue
                result = _run(name, path, options)
                if result.status is Status.OPTIMAL:
                    seen.append((f"{name}/{options.sequencing}/{options.capacity_form}",
                                 result.objective))
                elif result.status is not Status.INFEASIBLE:
                    problems.append(f"{_describe(name, instance, options)}: {result.status}")
        for label, value in seen[1:]:
            if not agree(value, seen[0][1]):
                problems.append(f"{instance} {objective}: {label} {value!r} != "
                                f"{seen[0][0]} {seen[0][1]!r}")
    if brute_optima(path, order, capacity)[Objective.TOTAL_TIME] is None:
        for name in names:
            options = SolveOptions(order=order, capacity=capacity, time_limit_s=TIME_LIMIT_S)
            solver = get_solver(name)
            if _takes(solver, path, options):
                status = _run(name, path, options).status
                if status is not Status.INFEASIBLE:
                    problems.append(f"{name} on infeasible {instance}: {status}")
    assert not problems, "\n".join(problems)


def test_matrix_covers_every_mode_and_an_infeasible_case() -> None:
    assert len(INSTANCES) >= len(list(FIXTURES.glob("*.json"))) + len(FAMILIES)
    assert {order for order, _ in CASES} == set(Order)
    assert any(brute_optima(path, order, capacity)[Objective.TOTAL_TIME] is None
               for path in INSTANCES.values() for order, capacity in CASES)


def _random_instance(seed: int) -> Instance:
    """A random tiny instance: 1–2 tankers, 2–5 receivers, 2–3 passes, 1–2 queue points."""
    rng = np.random.default_rng(seed)
    k, n = int(rng.integers(1, 3)), int(rng.integers(2, 6))
    tankers = [{"id": f"T{j + 1}", "speed_m_s": 150.0, "thrust_factor": 1.5,
                "refuel_time_s": 200.0, "operation_time_s": 120.0, "margin": 1.1,
                "center_m": [0.0, 60000.0 * j], "heading_rad": float(rng.uniform(0, 2 * np.pi)),
                "phase_s": float(rng.uniform(0, 400))} for j in range(k)]
    classed = rng.random() < 0.5
    receivers = []
    for i in range(n):
        fuel = float(rng.uniform(1300, 1500))
        receivers.append({
            "id": f"R{i + 1}", "release_s": float(rng.uniform(0, 600)),
            "position_m": [float(rng.uniform(-50000, 50000)),
                           float(rng.uniform(-40000, 40000 + 60000 * (k - 1)))],
            "heading_rad": 0.0, "speed_min_m_s": 60.0, "speed_max_m_s": 110.0,
            "turn_radius_m": 800.0, "fuel_kg": fuel, "capacity_kg": 3000.0,
            "range_m_per_kg": 400.0, "loiter_burn_kg_s": float(rng.uniform(0.05, 0.2)),
            "reserve_kg": fuel - float(rng.uniform(100, 300)),
            "priority_class": int(rng.integers(1, 3)) if classed else None,
            "weight": float(rng.integers(1, 4)),
        })
    return instance_from_dict({
        "format": "aar-opt/instance@1", "name": f"random-{seed}", "travel": "euclidean",
        "gravity_m_s2": 9.80665, "horizon_passes": int(rng.integers(2, 4)),
        "queue": {"points_per_side": int(rng.integers(1, 3)), "offset_m": 300.0},
        "tankers": tankers, "receivers": receivers})


@settings(max_examples=12, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2**32 - 1), order=st.sampled_from(list(Order)),
       capacity=st.booleans(), objective=st.sampled_from(list(Objective)))
def test_random_tiny_instances_against_brute_force(
    seed: int, order: Order, capacity: bool, objective: Objective
) -> None:
    """Any random tiny instance: every solver meets the brute force, as on the fixed set."""
    problem = build_problem(_random_instance(seed))
    optimum = BruteForce(problem).optima(order, capacity)[objective]
    problems: list[str] = []
    for name in SOLVERS:
        if optional_solver_missing(name):  # reported as skipped by the registry tests
            continue
        solver = _solver(name)
        for options in _options(solver, order, capacity, (objective,)):
            if solver.features.refusal(options):  # declared: checked refused in the matrix
                continue
            refusal = solver.supports(problem, options)
            if refusal is not None:
                problems.append(f"{_describe(name, f'random-{seed}', options)}: its features "
                                f"declare it, supports refuses: {refusal}")
                continue
            result = solve(problem, name, options).result
            problems += _check(solver)(name, f"random-{seed}", options, result, optimum)
    assert not problems, "\n".join(problems)


def test_a_heuristic_may_not_claim_infeasibility_where_an_optimum_exists() -> None:
    options = SolveOptions(time_limit_s=TIME_LIMIT_S)
    nothing = SolveResult(solver="h", solver_version="0", status=Status.INFEASIBLE,
                          options=options, objective=math.inf, message="no slot left")
    assert _check_heuristic("h", "x", options, nothing, 3600.0) == [
        "h on x (fixed, capacity on, total_time, disaggregated, interval): says infeasible, "
        "brute force finds the optimum 3600.0: no slot left"]
    assert _check_heuristic("h", "x", options, nothing, None) == []
    found_nothing = SolveResult(solver="h", solver_version="0",
                                status=Status.TIME_LIMIT_NO_SOLUTION, options=options,
                                objective=math.inf)
    assert _check_heuristic("h", "x", options, found_nothing, 3600.0) == []
