"""The solve flow of the MILP front ends that trace through their library's callbacks.

``scip`` (PySCIPOpt) and the commercial front ends (``gurobi``, ``xpress``, ``cplex``) all
load the canonical model into a library object, set time limit, gap, threads and seed, attach
callbacks that feed a trace, solve and read status, incumbent, bound and node count back. This
module holds that flow once (:class:`CallbackMilp`); each library supplies the steps in its
own terms. The libraries see ``min c @ x`` (no offset, as every front end hands it over);
:class:`CxTrace` turns the values their callbacks report into the objective's own units and
sense before they reach the :class:`~aar_opt.solvers.trace.TraceRecorder`.
"""

from __future__ import annotations

import importlib.util
import math
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, TypeVar

from aar_opt.model import MilpModel, build_model
from aar_opt.options import SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.base import MILP_FEATURES, SolveResult, Status, library_limit_s
from aar_opt.solvers.milp_result import milp_result, reported_bound
from aar_opt.solvers.trace import TraceRecorder

F = TypeVar("F", bound=Callable[..., Any])

NO_VALUE = 1e20
"""Magnitude from which a library's objective or bound means "none yet" (SCIP's infinity is
1e20, Gurobi's 1e100, CPLEX's 1e75, each reported before the first incumbent or root LP)."""


def finite_or_nan(value: float) -> float:
    """``value`` when it is a real number below :data:`NO_VALUE` in magnitude, NaN otherwise."""
    return value if math.isfinite(value) and abs(value) < NO_VALUE else math.nan


class CxTrace:
    """A :class:`TraceRecorder` fed with values of the minimised ``c @ x``.

    Incumbents and bounds go to the recorder in the objective's own units and sense
    (``sense * (c @ x + offset)``, as :func:`reported_bound` converts). A lock makes the
    updates safe where a library calls its callbacks from several threads.
    """

    def __init__(self, model: MilpModel, maximise: bool) -> None:
        self.recorder = TraceRecorder(maximise)
        self._model = model
        self._lock = threading.Lock()

    def _own(self, value_cx: float) -> float:
        return reported_bound(self._model, finite_or_nan(value_cx))

    def incumbent(self, value_cx: float, bound_cx: float = math.nan) -> None:
        """A new incumbent of ``c @ x`` = ``value_cx`` (and the bound on it then, if known)."""
        with self._lock:
            self.recorder.incumbent(self._own(value_cx), self._own(bound_cx))

    def bound(self, bound_cx: float) -> None:
        """The library's bound on ``c @ x`` now (recorded throttled, when tighter)."""
        with self._lock:
            self.recorder.bound(self._own(bound_cx))

    def guarded(self, callback: F) -> F:
        """``callback`` timed and with its exceptions swallowed (see the recorder's)."""
        return self.recorder.guarded(callback)


@dataclass(frozen=True, slots=True)
class Outcome:
    """What a library says at the end of a solve.

    ``x`` the incumbent's column values (read only when ``status`` has a schedule);
    ``bound_cx`` the dual bound on ``c @ x`` (NaN when none); ``nodes`` branch-and-bound
    nodes; ``extra`` library details for the result (its own status name).
    """

    status: Status
    x: Any
    bound_cx: float
    nodes: int
    message: str = ""
    extra: dict[str, Any] = field(default_factory=dict)


class CallbackMilp:
    """The canonical MILP through a library whose callbacks report incumbents and bounds.

    A subclass names its library (``name``, ``install_hint``, ``packages``, the first being
    the module to import) and supplies :meth:`version`, :meth:`_load`, :meth:`_configure`,
    :meth:`_attach`, :meth:`_optimize` and :meth:`_outcome`.
    """

    name = ""
    features = MILP_FEATURES
    trace_source = "callbacks"
    install_hint = ""
    packages: tuple[str, ...] = ()
    module = ""  # the import name of the library

    def is_available(self) -> bool:
        """True when the library can be imported."""
        return importlib.util.find_spec(self.module) is not None

    def version(self) -> str:
        """The library's version."""
        raise NotImplementedError

    def supports(self, problem: Problem, options: SolveOptions) -> str | None:
        """Every problem and option set of the canonical model."""
        return None

    def _load(self, model: MilpModel) -> Any:
        """The library's model object holding ``min c @ x`` over ``model``'s rows and columns."""
        raise NotImplementedError

    def _configure(self, handle: Any, options: SolveOptions, limit_s: float | None) \
            -> dict[str, Any]:
        """Set the time limit (``limit_s`` seconds, none: no limit), relative gap, threads
        and seed; what was set goes to ``extra``."""
        raise NotImplementedError

    def _attach(self, handle: Any, trace: CxTrace) -> None:
        """Register the callbacks that tell ``trace`` each incumbent and, often, the bound."""
        raise NotImplementedError

    def _optimize(self, handle: Any) -> None:
        """Run the solve."""
        raise NotImplementedError

    def _outcome(self, handle: Any, options: SolveOptions) -> Outcome:
        """Status, incumbent, bound and nodes once the solve has ended."""
        raise NotImplementedError

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        """Build the canonical model, load it, solve it with a trace, and read the result.

        ``build_s`` covers the model build and the load into the library; the trace starts
        with the solve (no callbacks when ``options.trace`` is off) and ends with a record of
        the result's objective and bound.
        """
        version = self.version()
        started = time.perf_counter()
        model = build_model(problem, options)
        handle = self._load(model)
        build_s = time.perf_counter() - started
        extra = self._configure(handle, options, library_limit_s(options, build_s))
        trace = CxTrace(model, options.objective.maximise)
        if options.trace:
            self._attach(handle, trace)
        started = time.perf_counter()
        self._optimize(handle)
        solve_s = time.perf_counter() - started
        outcome = self._outcome(handle, options)
        return milp_result(
            solver=self.name, version=version, problem=problem, model=model, options=options,
            status=outcome.status, x=outcome.x, bound_cx=outcome.bound_cx, build_s=build_s,
            solve_s=solve_s, nodes=outcome.nodes, message=outcome.message,
            extra={**extra, **outcome.extra},
        ).traced(trace.recorder)
