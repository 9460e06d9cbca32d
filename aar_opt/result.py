"""The result of one solve through the Python interface (:func:`aar_opt.api.solve`): the
solver's answer after the validator checked its schedule.

Units: times in seconds, fuel in kilograms, the objective in its own units and sense.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from aar_opt import schedule as _schedule
from aar_opt.instance import Instance
from aar_opt.options import SolveOptions
from aar_opt.schedule import Schedule
from aar_opt.solvers.base import Status
from aar_opt.solvers.trace import TracePoint
from aar_opt.validate import Objectives, Validation

if TYPE_CHECKING:
    from aar_opt.slots import Problem
    from aar_opt.solvers.run import CheckedRun


def _number(value: float) -> float | None:
    return float(value) if math.isfinite(value) else None


def _json_ready(value: Any) -> Any:
    """``value`` with every non-finite number as ``None``, tuples as lists, and what JSON has
    no type for as its text."""
    if isinstance(value, dict):
        return {str(key): _json_ready(item) for key, item in value.items()}
    if isinstance(value, list | tuple):
        return [_json_ready(item) for item in value]
    if isinstance(value, bool | int | str) or value is None:
        return value
    if isinstance(value, float):
        return _number(value)
    try:
        return _number(float(value))  # numpy scalars
    except (TypeError, ValueError):
        return str(value)


@dataclass(frozen=True, slots=True, eq=False)
class Result:
    """One solve, after the validator checked its schedule.

    Attributes
    ----------
    instance : Instance
        The instance solved.
    solver : str
        The solver asked for (``"auto"`` or a registered name).
    chosen : str
        The method that ran: for ``auto`` the one it picked, else ``solver``.
    reason : str or None
        Why ``auto`` picked ``chosen`` (the rule and its benchmark report); ``None`` for a
        named solver.
    solver_version : str
        The version of the library (or of aar-opt for the project's own methods).
    status : Status
        ``optimal``, ``feasible``, ``infeasible``, ``time_limit_no_solution``, ``error``
        (also: a schedule the validator rejected, a missing package) or ``bound`` (a
        relaxation: a bound, no schedule). A :class:`str` enum: ``status == "optimal"``.
    objective : float
        In the objective's own units and sense; ``inf`` (``-inf`` for the fuel objectives)
        without a schedule.
    bound : float
        The best proven bound (NaN when none).
    gap : float
        ``|objective - bound| / max(|objective|, 1e-9)``; ``inf`` when either is missing.
    build_s, solve_s : float
        Wall seconds building the model and solving it.
    nodes : int
        Branch-and-bound nodes or search branches (-1 when the solver does not say).
    message : str
        The solver's or the validator's word (the diagnosis of an infeasible instance, why a
        schedule was rejected, the install hint of a missing package).
    options : SolveOptions
        The options solved under.
    schedule : Schedule or None
        The schedule, present only when the validator accepted it.
    validation : Validation or None
        The validator's verdict on the schedule; its ``objectives`` are every objective
        recomputed from the instance and the schedule alone.
    trace : tuple of TracePoint
        The anytime trace: (seconds into the solve, incumbent, bound) records.
    extra : dict
        The solver's own details, JSON-ready: a MILP's model size (``model``), ``bnb``'s
        phases before its search with the seconds each took and what it found (``phases``),
        a library's own status.
    """

    instance: Instance
    solver: str
    chosen: str
    reason: str | None
    solver_version: str
    status: Status
    objective: float
    bound: float
    gap: float
    build_s: float
    solve_s: float
    nodes: int
    message: str
    options: SolveOptions
    schedule: Schedule | None
    validation: Validation | None
    trace: tuple[TracePoint, ...]
    extra: dict[str, Any]

    @classmethod
    def _of(cls, problem: Problem, checked: CheckedRun) -> Result:
        result, validation = checked.result, checked.validation
        # a schedule the validator rejected (status error) is not the result's schedule
        accepted = validation is not None and result.status.has_schedule
        return cls(
            instance=problem.instance, solver=result.solver,
            chosen=result.extra.get("chosen", result.solver), reason=result.extra.get("reason"),
            solver_version=result.solver_version, status=result.status,
            objective=result.objective, bound=result.bound, gap=result.gap,
            build_s=result.build_s, solve_s=result.solve_s, nodes=result.nodes,
            message=result.message, options=result.options,
            schedule=result.schedule(problem) if accepted else None,
            validation=validation if accepted else None, trace=result.trace,
            extra=dict(result.extra),
        )

    @property
    def objectives(self) -> Objectives | None:
        """The validator's objectives of the schedule (s and kg); ``None`` without one."""
        return None if self.validation is None else self.validation.objectives

    def is_optimal(self) -> bool:
        """True when the schedule is proven optimal (within ``options.gap``)."""
        return self.status is Status.OPTIMAL

    def is_feasible(self) -> bool:
        """True when there is a schedule the validator accepted (optimal or not)."""
        return self.schedule is not None

    def is_infeasible(self) -> bool:
        """True when the solver proved that no schedule exists (``message`` says why)."""
        return self.status is Status.INFEASIBLE

    def has_result(self) -> bool:
        """True for a schedule, a proof of infeasibility or a relaxation's bound: what the
        command line answers with exit status 0."""
        return self.is_feasible() or self.status in (Status.INFEASIBLE, Status.BOUND)

    def schedule_document(self) -> dict[str, Any] | None:
        """The ``aar-opt/schedule@1`` JSON object of the schedule; ``None`` without one."""
        if self.schedule is None or self.validation is None:
            return None
        objectives = self.objectives.to_dict() if self.objectives is not None else {}
        return _schedule.schedule_to_dict(self.instance, self.schedule, self.validation.time_s,
                                          self.validation.queue_points, objectives)

    def to_dict(self) -> dict[str, Any]:
        """The ``aar-opt solve --json`` object (non-finite numbers as ``None``)."""
        document = self.schedule_document()
        return {
            "instance": self.instance.name, "solver": self.solver,
            "solver_version": self.solver_version, "chosen": self.chosen,
            "reason": self.reason, "status": str(self.status),
            "objective": _number(self.objective), "bound": _number(self.bound),
            "gap": _number(self.gap), "build_s": self.build_s, "solve_s": self.solve_s,
            "nodes": self.nodes, "options": self.options.to_dict(), "message": self.message,
            "schedule": None if document is None else document["assignments"],
            "objectives": None if document is None else document["objectives"],
            "extra": _json_ready(self.extra),
        }
