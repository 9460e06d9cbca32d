"""Solve an instance, check a schedule with the validator, fly it in the simulation.

Units: times in seconds, fuel in kilograms; objectives in their own units and sense.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING, Any

from aar_opt import schedule as _schedule
from aar_opt.api.inputs import (
    InstanceLike,
    NotApplicableError,
    ScheduleLike,
    as_instance,
    as_schedule,
    input_errors,
    solve_options,
)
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
from aar_opt.validate import Validation
from aar_opt.validate import validate as _validate

if TYPE_CHECKING:
    from aar_opt.sim import SimResult


def solve(instance: InstanceLike, solver: str = "auto", objective: Objective | str = "total_time",
          order: Order | str = "fixed", capacity: bool = True, time_limit: float | None = None,
          threads: int = 1, seed: int = 0, gap: float = DEFAULT_GAP, *,
          sequencing: Sequencing | str = "disaggregated",
          capacity_form: CapacityForm | str = "interval", watchdog: bool = False) -> Result:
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
    watchdog : bool
        Run the solve in a forked child process, killed once past ``time_limit`` (plus 5 % of
        it and 1 s) if its library has not stopped (HiGHS checks its limit rarely in presolve):
        the result is then ``time_limit_no_solution`` with the bound the solve had traced.
        ``aar-opt solve`` sets it; in a process with threads of its own (a notebook), forking
        is less safe.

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
    aar_opt.api.inputs.NotApplicableError: dp does not apply: capacity on not supported
    """
    from aar_opt.slots import build_problem
    from aar_opt.solvers import run

    checked_instance = as_instance(instance)
    options = solve_options(objective, order, capacity, time_limit, threads, seed, gap, sequencing,
                       capacity_form)
    with input_errors():
        if not isinstance(solver, str):
            raise TypeError(f"solver {solver!r} must be a solver name")
        problem = build_problem(checked_instance)
        # run.solve turns a crashing solver into an error result: what escapes is the name
        checked = run.solve(problem, solver, options, watched=watchdog)
    if not checked.applies:
        raise NotApplicableError(Result._of(problem, checked))
    return Result._of(problem, checked)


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
    checked = as_instance(instance)
    plan = as_schedule(schedule, checked)
    with input_errors():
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

    with input_errors():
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

    checked = as_instance(instance)
    plan = as_schedule(schedule, checked)
    with input_errors():
        failures = [parse_failure(checked, plan, text) for text in fail_docking]
        return _simulate(checked, plan, step_s=DEFAULT_STEP_S if step_s is None else step_s,
                         failures=failures, solver=solver)
