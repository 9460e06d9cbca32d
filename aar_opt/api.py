"""The Python interface: one call per step of the ``aar-opt`` tour, over the same code paths.

Instances and schedules may be given as objects or as paths of their JSON files. Units are
those of the model: times in seconds (``_s``), fuel in kilograms (``_kg``), positions in
metres (``_m``); objectives in their own units and sense (``total_time``, ``makespan`` and
``weighted_time`` in s, minimised; ``mean_fuel`` and ``min_fuel`` in kg, maximised).

Errors: bad input (a value, a kind, a file, a name) raises :class:`InputError`, whose
message names the field, the aircraft and the value, as the command line's exit-2 line
does; a solver that does not apply to the options raises :class:`NotApplicableError` (an
:class:`InputError`) with the reason. Infeasibility, a time limit without a schedule or a
schedule the validator rejects are statuses of the :class:`Result`, not exceptions.

Solver libraries, the MILP model and the simulation are imported by the calls that use
them, so ``generate_instance``, ``validate_schedule`` and the file functions need numpy alone.
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from aar_opt import instance_format as _instance_format
from aar_opt import schedule as _schedule
from aar_opt.generate import Generated
from aar_opt.generate import generate as _generate
from aar_opt.instance import Instance
from aar_opt.options import (
    DEFAULT_GAP,
    CapacityForm,
    Objective,
    Order,
    Sequencing,
    SolveOptions,
)
from aar_opt.result import Result
from aar_opt.schedule import Schedule
from aar_opt.solvers.base import Status
from aar_opt.validate import Objectives, Validation
from aar_opt.validate import validate as _validate

if TYPE_CHECKING:
    from aar_opt.sim import SimResult

__all__ = [
    "Generated", "InputError", "Instance", "NotApplicableError", "Objective", "Objectives",
    "Order", "Result", "Schedule", "SolverInfo", "Status", "Validation", "export",
    "generate_instance", "generate_with_witness", "list_solvers", "load_instance",
    "load_schedule", "make_schedule", "save_instance", "save_schedule", "simulate", "solve",
    "validate_schedule",
]

InstanceLike = Instance | str | Path
"""An :class:`Instance`, or the path of its ``aar-opt/instance@1`` JSON file."""
ScheduleLike = Schedule | str | Path
"""A :class:`Schedule` (e.g. ``Result.schedule``), or the path of its JSON file."""

EXPORT_FORMATS = ("mps", "lp", "cpsat")


class InputError(ValueError):
    """Bad input: the message names the field, the aircraft and the value, e.g.
    ``receiver R7: fuel_kg -3.0 must be >= 0``.

    Raised for what the command line answers with exit status 2: a bad value or kind in an
    instance or schedule, an unreadable file, an unknown solver, family or id, an option out
    of range. The original exception is its ``__cause__``.
    """


class NotApplicableError(InputError):
    """The named solver does not apply to the problem or the options; the message is the
    solver's reason (e.g. ``dp does not apply: order free not supported ...``), and
    ``result`` the refusal as a :class:`Result` (status ``error``, that reason its message),
    which the command line prints as its answer."""

    def __init__(self, result: Result) -> None:
        super().__init__(result.message)
        self.result = result


@contextlib.contextmanager
def _input_errors() -> Iterator[None]:
    """Turn the exceptions the command line maps to exit status 2 into :class:`InputError`."""
    try:
        yield
    except InputError:
        raise
    except (ValueError, TypeError, KeyError, OSError) as error:
        # a KeyError's str() quotes its message; the CLI prints args[0] too
        message = error.args[0] if isinstance(error, KeyError) and error.args else error
        raise InputError(str(message)) from error


def _instance(instance: InstanceLike) -> Instance:
    """The instance, read from its file or checked field by field (a JSON round trip)."""
    with _input_errors():
        if isinstance(instance, Instance):
            return _instance_format.check_instance(instance)
        if isinstance(instance, str | Path):
            return _instance_format.load_instance(instance)
        raise TypeError(f"instance {type(instance).__name__!r} must be an Instance or a path")


def _schedule_of(schedule: ScheduleLike | Result, instance: Instance) -> Schedule:
    with _input_errors():
        if isinstance(schedule, Result):
            if schedule.schedule is None:
                raise ValueError(f"result of {schedule.solver} has no schedule "
                                 f"(status {schedule.status}: {schedule.message})")
            return schedule.schedule
        if isinstance(schedule, Schedule):
            return schedule
        if isinstance(schedule, str | Path):
            return _schedule.load_schedule(schedule, instance)
        raise TypeError(f"schedule {type(schedule).__name__!r} must be a Schedule, a Result "
                        "or a path")


def _options(objective: Objective | str, order: Order | str, capacity: bool,
             time_limit: float | None, threads: int, seed: int, gap: float,
             sequencing: Sequencing | str, capacity_form: CapacityForm | str) -> SolveOptions:
    with _input_errors():
        for name, value, kind in (("objective", objective, Objective), ("order", order, Order),
                                  ("sequencing", sequencing, Sequencing),
                                  ("capacity_form", capacity_form, CapacityForm)):
            if value not in {str(v) for v in kind}:
                raise ValueError(f"{name} {value!r} must be one of "
                                 f"{', '.join(str(v) for v in kind)}")
        if not isinstance(capacity, bool):
            raise TypeError(f"capacity {capacity!r} must be True or False")
        return SolveOptions(
            objective=Objective(objective), order=Order(order), capacity=capacity,
            sequencing=Sequencing(sequencing), capacity_form=CapacityForm(capacity_form),
            time_limit_s=math.inf if time_limit is None else float(time_limit),
            threads=threads, seed=seed, gap=gap,
        )


# --------------------------------------------------------------------------- files


def load_instance(path: str | Path) -> Instance:
    """Read and check an ``aar-opt/instance@1`` JSON file.

    Raises
    ------
    InputError
        Unreadable file or JSON, or a bad field (the message names the aircraft and value).
    """
    return _instance(path)


def save_instance(instance: Instance, path: str | Path) -> None:
    """Write ``instance`` as ``aar-opt/instance@1`` JSON (checked first: :class:`InputError`)."""
    checked = _instance(instance)
    with _input_errors():
        _instance_format.save_instance(checked, path)


def load_schedule(path: str | Path, instance: InstanceLike) -> Schedule:
    """Read an ``aar-opt/schedule@1`` JSON file against ``instance`` (ids to indices).

    A broken schedule (a receiver missing or twice) loads: :func:`validate_schedule` reports it.
    :class:`InputError` for what cannot be read (unknown ids, wrong kinds, a bad side).
    """
    return _schedule_of(path, _instance(instance))


def save_schedule(result: Result, path: str | Path) -> None:
    """Write the validated schedule of ``result`` as ``aar-opt/schedule@1`` JSON (slot times
    and queue points as the validator derives them, and the validator's objectives), the
    file ``aar-opt solve -o`` writes. :class:`InputError` when the result has no schedule."""
    document = result.schedule_document()
    with _input_errors():
        if document is None:
            raise ValueError(f"no schedule to write to {path} ({result.status})")
        import json

        Path(path).write_text(json.dumps(document, indent=1) + "\n")


def generate_instance(family: str, receivers: int, tankers: int = 1, seed: int = 0,
             tightness: float = 0.0) -> Instance:
    """A seeded instance of a family, feasible by construction (a witness schedule exists).

    Parameters
    ----------
    family : str
        ``"paper"``, ``"wave"``, ``"stream"`` or ``"tight"``.
    receivers, tankers : int
        Fleet sizes (>= 1).
    seed : int
        >= 0; the same arguments give the same instance.
    tightness : float
        In [0, 1]: 0 leaves the family's fuel reserves, 1 sets each receiver's reserve to
        its fuel (kg) at refuel start in the witness schedule.

    Raises
    ------
    InputError
        A bad argument (named), or no feasible draw found.

    Examples
    --------
    >>> instance = generate_instance("paper", 5, 1, seed=0)
    >>> instance.name, instance.n_receivers, instance.n_tankers
    ('paper-n5-k1-s0', 5, 1)
    """
    return generate_with_witness(family, receivers, tankers, seed, tightness).instance


def generate_with_witness(family: str, receivers: int, tankers: int = 1, seed: int = 0,
                          tightness: float = 0.0) -> Generated:
    """As :func:`generate_instance`, with the witness schedule that makes the instance feasible
    (``witness``, valid in the fixed order with capacity) and the number of seeded draws
    the generator took (``draws``).

    Examples
    --------
    >>> made = generate_with_witness("paper", 5, 1, seed=0)
    >>> validate_schedule(made.instance, made.witness).valid
    True
    """
    with _input_errors():
        return _generate(family, receivers, tankers, seed, tightness)


# --------------------------------------------------------------------------- solve


def solve(instance: InstanceLike, solver: str = "auto", objective: Objective | str = "total_time",
          order: Order | str = "fixed", capacity: bool = True, time_limit: float | None = None,
          threads: int = 1, seed: int = 0, gap: float = DEFAULT_GAP, *,
          sequencing: Sequencing | str = "disaggregated",
          capacity_form: CapacityForm | str = "interval") -> Result:
    """Solve ``instance`` with one solver; the schedule is checked by the validator.

    Parameters
    ----------
    instance : Instance or path
    solver : str
        A name of :func:`list_solvers`; ``"auto"`` runs the exact method the project's benchmarks
        show fastest for the case (``Result.chosen``, ``Result.reason``).
    objective : str
        ``total_time`` (s), ``mean_fuel`` (kg, maximised), ``min_fuel`` (kg, maximised),
        ``makespan`` (s) or ``weighted_time`` (s).
    order : str
        Sequencing C3: ``fixed`` (the paper's priority order), ``classes`` or ``free``.
    capacity : bool
        Enforce the queue capacity C4.
    time_limit : float, optional
        Wall seconds for the solve; ``None`` for none.
    threads, seed : int
        Solver threads (>= 1) and random seed.
    gap : float
        Relative optimality gap in [0, 1) at which an exact solver may stop.
    sequencing, capacity_form : str
        The MILP's row forms of C3 (``aggregated``/``disaggregated``) and C4
        (``interval``/``cumulative``); the other solvers state them their own way.

    Returns
    -------
    Result
        Its status says how the solve ended; a schedule the validator rejects, or whose
        objective differs from the validator's, makes it an ``error`` with the reason. A
        solver whose package is missing gives an ``error`` with the install hint.

    Raises
    ------
    InputError
        A bad instance or option, an unknown solver name.
    NotApplicableError
        The solver does not apply to these options or this problem (the message says why).

    Examples
    --------
    >>> result = solve(generate_instance("paper", 5, 1, seed=0), solver="highs")
    >>> result.status, result.is_optimal(), result.is_feasible()
    (<Status.OPTIMAL: 'optimal'>, True, True)
    >>> round(result.objective, 1) == round(result.objectives.total_time_s, 1)
    True
    >>> solve(generate_instance("paper", 5, 1, seed=0), solver="dp")  # dp needs capacity=False
    Traceback (most recent call last):
    ...
    aar_opt.api.NotApplicableError: dp does not apply: capacity on not supported
    """
    from aar_opt.slots import build_problem
    from aar_opt.solvers import run

    checked_instance = _instance(instance)
    options = _options(objective, order, capacity, time_limit, threads, seed, gap, sequencing,
                       capacity_form)
    with _input_errors():
        if not isinstance(solver, str):
            raise TypeError(f"solver {solver!r} must be a solver name")
        problem = build_problem(checked_instance)
        # run.solve turns a crashing solver into an error result: what escapes is the name
        checked = run.solve(problem, solver, options)
    if not checked.applies:
        raise NotApplicableError(Result._of(problem, checked))
    return Result._of(problem, checked)


# --------------------------------------------------------------------------- check, fly


def validate_schedule(instance: InstanceLike, schedule: ScheduleLike | Result,
             order: Order | str | None = None, capacity: bool | None = None) -> Validation:
    """Check a schedule against every constraint and recompute its objectives.

    The validator uses the instance and the schedule alone, nothing a solver built.

    Parameters
    ----------
    instance : Instance or path
    schedule : Schedule, Result or path
    order : str, optional
        The sequencing C3 to check: ``fixed``, ``classes`` or ``free``; by default the
        order a :class:`Result` was solved in, else ``fixed``.
    capacity : bool, optional
        Check the queue capacity C4; by default as a :class:`Result` was solved, else True.

    Returns
    -------
    Validation
        ``valid``; ``violations`` (kind, receiver id, slot label, message); ``objectives``
        (``total_time_s``, ``mean_fuel_kg``, ``min_fuel_kg``, ``makespan_s``,
        ``weighted_time_s``; ``None`` unless every receiver has exactly one slot); per
        assignment ``time_s``, ``fuel_kg`` at refuel start and ``queue_points``.

    Examples
    --------
    >>> instance = generate_instance("paper", 5, 1, seed=0)
    >>> plan = solve(instance, solver="bnb").schedule
    >>> validate_schedule(instance, plan).valid
    True
    >>> broken = make_schedule(plan.receiver[1:], plan.tanker[1:], plan.side[1:],
    ...                        plan.passes[1:], plan.time_s[1:])
    >>> [(v.kind, v.receiver) for v in validate_schedule(instance, broken).violations]
    [('missing', 'R1')]
    """
    checked = _instance(instance)
    plan = _schedule_of(schedule, checked)
    with _input_errors():
        solved = schedule.options if isinstance(schedule, Result) else SolveOptions()
        order = solved.order if order is None else order
        capacity = solved.capacity if capacity is None else capacity
        if order not in {str(o) for o in Order}:
            raise ValueError(f"order {order!r} must be one of {', '.join(map(str, Order))}")
        return _validate(checked, plan, Order(order), capacity=capacity)


def make_schedule(receiver: Any, tanker: Any, side: Any, passes: Any,
                  time_s: Any | None = None) -> Schedule:
    """A schedule from aligned sequences of receiver, tanker, side (0 = A, 1 = B) and pass
    indices; ``time_s`` the stated slot times (NaN, i.e. unstated, by default)."""
    import numpy as np

    with _input_errors():
        n = len(receiver)
        times = np.full(n, np.nan) if time_s is None else time_s
        return _schedule.make_schedule(receiver, tanker, side, passes, times)


def simulate(instance: InstanceLike, schedule: ScheduleLike | Result, step_s: float | None = None,
             fail_docking: Iterable[str] = (), solver: str = "highs") -> SimResult:
    """Fly a schedule in the kinematic simulation and report it against the plan.

    Parameters
    ----------
    instance : Instance or path
    schedule : Schedule, Result or path
    step_s : float, optional
        Sampling step in seconds (``aar_opt.sim.DEFAULT_STEP_S`` by default).
    fail_docking : iterable of str
        Dockings that fail: ``"R3"`` (its planned slot) or ``"R3:T1-A-2"``
        (tanker-side-pass); the remaining receivers are then re-planned with ``solver``.
    solver : str
        Solver for re-planning after a failure.

    Returns
    -------
    SimResult
        ``receivers`` (per receiver: met its slot, timing error in s, fuel in kg against
        the plan), the separations, re-plans and warnings; ``to_dict()`` is the report
        ``aar-opt simulate --json`` prints.
    """
    from aar_opt.sim import DEFAULT_STEP_S, parse_failure
    from aar_opt.sim import simulate as _simulate

    checked = _instance(instance)
    plan = _schedule_of(schedule, checked)
    with _input_errors():
        failures = [parse_failure(checked, plan, text) for text in fail_docking]
        return _simulate(checked, plan, step_s=DEFAULT_STEP_S if step_s is None else step_s,
                         failures=failures, solver=solver)


# --------------------------------------------------------------------------- export


def export(instance: InstanceLike, format: str, path: str | Path,
           objective: Objective | str = "total_time", order: Order | str = "fixed",
           capacity: bool = True, *, sequencing: Sequencing | str = "disaggregated",
           capacity_form: CapacityForm | str = "interval") -> dict[str, Any]:
    """Write the model of ``instance`` to ``path``.

    ``mps`` and ``lp`` write the canonical MILP (objective in its own sense: the fuel
    objectives maximised, in kg; times in s); ``cpsat`` writes the CP-SAT model protobuf
    (text format when ``path`` ends in ``.txt`` or ``.pbtxt``, binary otherwise) with times
    and fuel scaled to integers (``ticks_per_unit`` in the answer).

    Returns
    -------
    dict
        The model's sizes (``rows``, ``cols``, ``binaries``, ``nonzeros`` and per row family
        for a MILP; ``variables``, ``constraints`` and
        ``ticks_per_unit`` for CP-SAT).

    Examples
    --------
    >>> import os, tempfile
    >>> path = os.path.join(tempfile.mkdtemp(), "paper.mps")
    >>> sizes = export(generate_instance("paper", 5, 1, seed=0), "mps", path)
    >>> os.path.getsize(path) > 0
    True
    """
    from aar_opt.slots import build_problem

    checked = _instance(instance)
    options = _options(objective, order, capacity, None, 1, 0, DEFAULT_GAP, sequencing,
                       capacity_form)
    with _input_errors():
        if format not in EXPORT_FORMATS:
            raise ValueError(f"format {format!r} must be one of {', '.join(EXPORT_FORMATS)}")
        problem = build_problem(checked)
        if format == "cpsat":
            from aar_opt.solvers.cpsat import build_cpsat_model

            built = build_cpsat_model(problem, options)
            if not built.model.export_to_file(str(path)):
                raise OSError(f"CP-SAT could not write {path}")
            proto = built.model.proto
            return {"variables": len(proto.variables), "constraints": len(proto.constraints),
                    "ticks_per_unit": built.ticks_per_unit}
        from aar_opt.model import build_model
        from aar_opt.model.export import write_milp

        model = build_model(problem, options)
        write_milp(model, path, format)
        summary: dict[str, Any] = model.summary()
        return summary


# --------------------------------------------------------------------------- solvers


@dataclass(frozen=True, slots=True)
class SolverInfo:
    """A registered solver: whether it can run here, its version and what it takes.

    ``kind`` is ``exact``, ``heuristic`` or ``relaxation``; ``version`` the installed
    versions of the packages it needs (``None`` when one is missing; then
    ``install_hint`` says what to install); ``features`` the order modes, objectives,
    capacity settings and MILP row forms it takes; ``trace_source`` where its anytime
    trace comes from (``callbacks``, ``log`` or ``end``).
    """

    name: str
    available: bool
    version: str | None
    kind: str | None
    features: dict[str, Any] | None
    trace_source: str | None
    install_hint: str | None

    @property
    def exact(self) -> bool:
        """True for a method that proves optimality."""
        return self.kind == "exact"


def list_solvers(check: bool = False) -> list[SolverInfo]:
    """Every registered solver, in registry order, available or not (``aar-opt solvers``).

    ``check`` imports each library and asks it for its version (slower) instead of reading
    the installed packages' metadata.

    Examples
    --------
    >>> {s.name: s.available for s in list_solvers()}["highs"]
    True
    """
    from aar_opt.solvers.registry import SOLVERS, solver_entry

    found = []
    for name in SOLVERS:
        entry = solver_entry(name, check)
        f = entry["features"]
        kind = None if f is None else (
            "relaxation" if f["relaxation"] else "exact" if f["exact"] else "heuristic")
        found.append(SolverInfo(name=name, available=entry["available"],
                                version=entry["version"], kind=kind, features=f,
                                trace_source=entry["trace_source"],
                                install_hint=entry.get("install_hint")))
    return found
