"""From a MILP front end's solution to a :class:`SolveResult`, shared by the front ends.

Every front end hands the solver ``c @ x`` (minimised, without the model's constant
``offset``) and reads back a column vector and a dual bound on ``c @ x``; this module turns
them into the result in the objective's own units and sense, and makes sure no schedule is
reported without an incumbent.
"""

from __future__ import annotations

import functools
import math
import os
import sys
from dataclasses import dataclass
from typing import Any

import numpy as np

from aar_opt.model import MilpModel, decode, exact_objective
from aar_opt.options import SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.base import SolveResult, Status, no_schedule


def cbc_infeasible_at_limit(status: Status, limit: float | None, solve_s: float) -> bool:
    """Whether CBC's ``infeasible`` came once its time limit (``limit`` s) had run out.

    Cut short by its limit, CBC 2.10 can report infeasible on a feasible model (through PuLP,
    "Pre-processing says infeasible" on wave n100 k2 at 0.3 s on a loaded machine; through
    OR-Tools, on wave n200 k4): such a verdict is no proof, the run ended by its limit.
    """
    return status is Status.INFEASIBLE and limit is not None and solve_s >= limit


def unproven_message(backend: str, limit_s: float, run_limit_s: float) -> str:
    """The message of a run whose ``infeasible`` is not taken as a proof: the library's limit
    ``limit_s`` ran out, what the build left of the run's ``run_limit_s`` (s)."""
    return (f"{backend} reported infeasible after its {limit_s:.3g} s limit (the run's "
            f"{run_limit_s:g} s less the model build) ran out; not taken as a proof")


@dataclass(frozen=True, slots=True)
class StatusNames:
    """A MILP library's end-status names by what they mean: ``optimal`` (or stopped at the
    requested gap), ``infeasible`` (infeasible-or-unbounded and unbounded included: the
    canonical objective is bounded on its bounded columns), ``limits`` (stopped early),
    among them ``time_limit``."""

    optimal: frozenset[str]
    infeasible: frozenset[str]
    limits: frozenset[str]
    time_limit: str

    def status(self, name: str, has_solution: bool) -> Status:
        """Our status from the library's status ``name`` and whether it holds a solution."""
        if name in self.optimal:
            return Status.OPTIMAL if has_solution else Status.ERROR
        if name in self.infeasible:
            return Status.INFEASIBLE
        if name in self.limits:
            if has_solution:
                return Status.FEASIBLE
            return Status.TIME_LIMIT_NO_SOLUTION if name == self.time_limit else Status.ERROR
        return Status.ERROR


HIGHS_STATUS = StatusNames(
    optimal=frozenset({"kOptimal"}),
    infeasible=frozenset({"kInfeasible", "kUnboundedOrInfeasible"}),
    limits=frozenset({"kTimeLimit", "kIterationLimit", "kSolutionLimit", "kInterrupt",
                      "kObjectiveBound", "kObjectiveTarget", "kMemoryLimit"}),
    time_limit="kTimeLimit")
highs_status = HIGHS_STATUS.status
"""Our status from a HiGHS model status name and whether HiGHS holds a primal solution."""


def reported_bound(model: MilpModel, bound_cx: float) -> float:
    """A dual bound on ``c @ x`` as a bound in the objective's own units and sense (NaN if none)."""
    if not math.isfinite(bound_cx):
        return math.nan
    return float(model.sense * (bound_cx + model.offset))


def milp_result(
    *, solver: str, version: str, problem: Problem, model: MilpModel, options: SolveOptions,
    status: Status, x: Any, bound_cx: float, build_s: float, solve_s: float, nodes: int,
    message: str = "", extra: dict[str, Any] | None = None,
) -> SolveResult:
    """The result of a MILP solve.

    ``x`` is the column vector of the incumbent (ignored unless ``status`` has a schedule),
    ``bound_cx`` the solver's dual bound on ``c @ x`` (NaN when it has none). The objective
    is recomputed from the decoded assignment, free of the solver's rounding noise; ``extra``
    gains the model's sizes (``model``: rows, columns, nonzeros).
    """
    bound = reported_bound(model, bound_cx)
    extra = {"model": model.summary(), **(extra or {})}
    if not status.has_schedule:
        return no_schedule(solver, version, status, options, message, bound=bound,
                           build_s=build_s, solve_s=solve_s, nodes=nodes, extra=extra)
    values = np.asarray(x, dtype=np.float64)
    return SolveResult(
        solver=solver, solver_version=version, status=status, options=options,
        objective=exact_objective(problem, model, values), bound=bound, build_s=build_s,
        solve_s=solve_s, nodes=nodes, slot=decode(problem, model, values), message=message,
        extra=extra,
    )


@functools.cache
def quiet_highs_banner() -> None:
    """Discard the banner highspy prints once per process.

    The ``highspy.Highs`` wrapper (which PuLP and cvxpy construct) prints it with C
    ``printf`` on stdout on its first construction, before any option can switch output off;
    one construction here with file descriptor 1 pointed at the null device uses it up.
    """
    import highspy

    sys.stdout.flush()
    saved = os.dup(1)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 1)
            highspy.Highs()
    finally:
        os.dup2(saved, 1)
        os.close(saved)
