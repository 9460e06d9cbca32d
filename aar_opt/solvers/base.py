"""The solver interface: status, capability flags, the result every solver returns, the Protocol."""

from __future__ import annotations

import dataclasses
import enum
import math
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

from aar_opt.options import CapacityForm, Objective, Order, Sequencing, SolveOptions
from aar_opt.schedule import Schedule, make_schedule
from aar_opt.slots import Problem
from aar_opt.solvers.trace import TracePoint, TraceRecorder

IntArray = NDArray[np.int64]

ALL_ORDERS = frozenset(Order)
ALL_OBJECTIVES = frozenset(Objective)
BOTH_CAPACITY = frozenset({True, False})


TRACE_SOURCES = ("callbacks", "log", "end")
"""Where a solver's trace comes from: the library's callbacks during the solve, the solver's
log read afterwards, or one record at the end (a method without intermediate results)."""


class Status(enum.StrEnum):
    """How a solve ended."""

    OPTIMAL = "optimal"
    FEASIBLE = "feasible"
    INFEASIBLE = "infeasible"
    TIME_LIMIT_NO_SOLUTION = "time_limit_no_solution"
    ERROR = "error"
    BOUND = "bound"  # a relaxation's answer: a bound and no schedule

    @property
    def has_schedule(self) -> bool:
        """True for the statuses that come with a schedule."""
        return self in (Status.OPTIMAL, Status.FEASIBLE)


@dataclass(frozen=True, slots=True)
class Features:
    """What a solver handles: order modes, objectives, capacity settings; exact or heuristic.

    ``sequencing`` and ``capacity_form`` are the linear forms of C3 and C4 the solver reads
    (the canonical MILP's front ends read both); empty when the solver states those
    constraints its own way, so that the form does not change its run. ``relaxation`` marks a
    method that returns a bound and no schedule (neither exact nor a heuristic).
    """

    exact: bool
    orders: frozenset[Order] = ALL_ORDERS
    objectives: frozenset[Objective] = ALL_OBJECTIVES
    capacity: frozenset[bool] = BOTH_CAPACITY
    sequencing: frozenset[Sequencing] = frozenset()
    capacity_form: frozenset[CapacityForm] = frozenset()
    relaxation: bool = False

    def refusal(self, options: SolveOptions) -> str | None:
        """Why these features do not cover ``options``; ``None`` when they do."""
        if options.order not in self.orders:
            return f"order {options.order} not supported (supports {sorted(self.orders)})"
        if options.objective not in self.objectives:
            return (f"objective {options.objective} not supported "
                    f"(supports {sorted(self.objectives)})")
        if options.capacity not in self.capacity:
            return f"capacity {'on' if options.capacity else 'off'} not supported"
        return None

    def planned(self, options: SolveOptions) -> SolveOptions:
        """``options`` with each form that cannot change this solver's run set to its default:
        a form the solver does not read, the sequencing form in the free order (no C3), the
        capacity form without capacity. Runs that differ only there are one run."""
        default = SolveOptions()
        sequencing = options.sequencing if (
            options.sequencing in self.sequencing and options.order is not Order.FREE
        ) else default.sequencing
        capacity_form = options.capacity_form if (
            options.capacity_form in self.capacity_form and options.capacity
        ) else default.capacity_form
        return dataclasses.replace(options, sequencing=sequencing, capacity_form=capacity_form)


MILP_FEATURES = Features(exact=True, sequencing=frozenset(Sequencing),
                         capacity_form=frozenset(CapacityForm))
"""A front end of the canonical MILP: exact, every setting, and it reads both row forms."""


LEAST_LIBRARY_S = 0.05  # a library is never given less time (unless the limit itself is
# less): some read 0 as "no limit"


def library_limit_s(options: SolveOptions, build_s: float) -> float | None:
    """The seconds a solver's library may search: the run's time limit less the ``build_s``
    seconds its model build took, so that the whole solve keeps the limit; at least
    :data:`LEAST_LIBRARY_S` or the limit, whichever is less; ``None`` for a run without a
    limit."""
    if not math.isfinite(options.time_limit_s):
        return None
    least = min(LEAST_LIBRARY_S, options.time_limit_s)
    return max(least, options.time_limit_s - build_s)


def relative_gap(objective: float, bound: float) -> float:
    """|objective - bound| / max(|objective|, 1e-9); inf when either is not finite."""
    if not (math.isfinite(objective) and math.isfinite(bound)):
        return math.inf
    return abs(objective - bound) / max(abs(objective), 1e-9)


@dataclass(frozen=True, slots=True, eq=False)
class SolveResult:
    """What a solver returns.

    ``slot`` gives each receiver's slot index into ``problem.slots`` (``None`` without a
    schedule). ``objective`` is in the objective's own units and sense (``options.objective``),
    ``Objective.worst`` when there is no schedule; ``bound`` the best proven bound (NaN when
    none); ``build_s`` / ``solve_s`` wall seconds building the model and solving it;
    ``nodes`` branch-and-bound nodes or search branches (-1 when the solver does not say);
    ``trace`` the anytime records of the solve (SPEC §11), empty when the solver kept none.
    """

    solver: str
    solver_version: str
    status: Status
    options: SolveOptions
    objective: float
    bound: float = math.nan
    build_s: float = 0.0
    solve_s: float = 0.0
    nodes: int = -1
    slot: IntArray | None = None
    message: str = ""
    extra: dict[str, Any] = field(default_factory=dict)
    trace: tuple[TracePoint, ...] = ()

    @property
    def gap(self) -> float:
        """Relative gap between objective and bound (inf when either is missing)."""
        return relative_gap(self.objective, self.bound)

    def schedule(self, problem: Problem) -> Schedule | None:
        """The schedule as (tanker, side, pass) per receiver, or ``None``."""
        if self.slot is None:
            return None
        return schedule_from_slots(problem, self.slot, meta={
            "instance": problem.instance.name, "solver": self.solver,
            "options": self.options.to_dict(), "status": str(self.status),
            "objective": self.objective, "bound": self.bound,
        })

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict (non-finite numbers as strings "inf", "-inf", "nan")."""
        return {
            "solver": self.solver, "solver_version": self.solver_version,
            "status": str(self.status), "options": self.options.to_dict(),
            "objective": _encode(self.objective), "bound": _encode(self.bound),
            "gap": _encode(self.gap), "build_s": self.build_s, "solve_s": self.solve_s,
            "nodes": self.nodes, "slot": None if self.slot is None else self.slot.tolist(),
            "message": self.message, "extra": self.extra,
            "trace": [point.to_list() for point in self.trace],
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> SolveResult:
        """Inverse of :meth:`to_dict`."""
        return cls(
            solver=data["solver"], solver_version=data["solver_version"],
            status=Status(data["status"]), options=SolveOptions.from_dict(data["options"]),
            objective=float(data["objective"]), bound=float(data["bound"]),
            build_s=data["build_s"], solve_s=data["solve_s"], nodes=data["nodes"],
            slot=None if data["slot"] is None else np.asarray(data["slot"], dtype=np.int64),
            message=data["message"], extra=data.get("extra", {}),
            trace=tuple(TracePoint.from_list(p) for p in data.get("trace", [])),
        )

    def traced(self, recorder: TraceRecorder) -> SolveResult:
        """This result with ``recorder``'s records, closed by its end state at ``solve_s``,
        and the seconds its callbacks took in ``extra`` (see :meth:`TraceRecorder.extra`)."""
        return self.replace(trace=recorder.finish(self.objective, self.bound, self.solve_s),
                            extra={**self.extra, **recorder.extra()})

    def replace(self, **changes: Any) -> SolveResult:
        """A copy with fields replaced."""
        return dataclasses.replace(self, **changes)


def _encode(value: float) -> float | str:
    return value if math.isfinite(value) else str(value)


def schedule_from_slots(
    problem: Problem, slot: IntArray, meta: dict[str, Any] | None = None
) -> Schedule:
    """A schedule from one slot index per receiver (receivers in instance order)."""
    s = problem.slots
    slot = np.asarray(slot, dtype=np.int64)
    return make_schedule(
        np.arange(len(slot)), s.tanker[slot], s.side[slot], s.passes[slot], s.time_s[slot],
        meta=meta,
    )


def no_schedule(
    solver: str, version: str, status: Status, options: SolveOptions, message: str = "",
    **fields: Any,
) -> SolveResult:
    """A result without a schedule (objective set to the worst value of the objective)."""
    return SolveResult(solver=solver, solver_version=version, status=status, options=options,
                       objective=options.objective.worst, message=message, **fields)


class BuiltInSolver:
    """Defaults for the methods written in aar-opt itself (numpy and scipy only).

    Always available; the version is aar-opt's; every problem its features cover is taken
    (a subclass overrides ``supports`` for further limits).
    """

    install_hint = "part of aar-opt (numpy and scipy only)"
    packages: tuple[str, ...] = ()
    trace_source = "end"

    def is_available(self) -> bool:
        """Always True: nothing beyond the core dependencies is needed."""
        return True

    def version(self) -> str:
        """The aar-opt version (the method is the project's own)."""
        from aar_opt import __version__

        return __version__

    def supports(self, problem: Problem, options: SolveOptions) -> str | None:
        """No limit beyond the features (which ``run.solve`` checks)."""
        return None


class Solver(Protocol):
    """A solver plug-in. ``supports`` returns why it cannot take a problem, ``None`` if it can."""

    name: str
    features: Features
    install_hint: str
    packages: tuple[str, ...]  # the distributions it needs beyond aar-opt's, as pip names them
    trace_source: str  # where its anytime trace comes from: one of TRACE_SOURCES

    def is_available(self) -> bool:
        """True when the libraries it needs can be imported."""
        ...

    def version(self) -> str:
        """The version of the underlying solver library."""
        ...

    def supports(self, problem: Problem, options: SolveOptions) -> str | None:
        """Why this solver refuses (problem, options); ``None`` when it takes them."""
        ...

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        """Solve; never raises for infeasibility or limits, returns a status instead."""
        ...
