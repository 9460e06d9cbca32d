"""IBM CPLEX through the ``cplex`` package (``cplex``): the canonical model as columns, ranged
rows and one coefficient list, traced by CPLEX's generic callback.

Rows keep their kind: ``E``, ``L``, ``G``, or ``R`` (CPLEX's range runs from the right-hand
side, here the lower side, up by the range value). Options: ``timelimit``,
``mip.tolerances.mipgap``, ``threads``, ``randomseed``. The callback, in CPLEX's global
progress context, records the incumbent when there is one and the bound (throttled by the
recorder); CPLEX may call it from several threads at once, which the trace's lock covers.
"""

from __future__ import annotations

import functools
import math
from typing import Any

import numpy as np

from aar_opt.model import MilpModel
from aar_opt.options import SolveOptions
from aar_opt.solvers.base import Status
from aar_opt.solvers.callback_milp import CxTrace, Outcome, finite_or_nan
from aar_opt.solvers.commercial import CommercialMilp, SizeLimit

SIZE_ERROR = "CPLEX Error  1016:"  # "Community Edition. Problem size limits exceeded."
SEED_LIMIT = 2_100_000_000  # the randomseed parameter's largest value

_OPTIMAL = frozenset({"MIP_optimal", "optimal_tolerance"})
_INFEASIBLE = frozenset({"MIP_infeasible", "MIP_infeasible_or_unbounded", "MIP_unbounded"})
_STOPPED_WITH_SOLUTION = frozenset({
    "MIP_time_limit_feasible", "MIP_dettime_limit_feasible", "node_limit_feasible",
    "MIP_abort_feasible", "mem_limit_feasible", "solution_limit", "MIP_feasible",
})


def cplex_status(status: str, has_solution: bool) -> Status:
    """Our status from CPLEX's status name (``solution.status``) and whether it holds a
    solution. ``MIP_unbounded`` and ``MIP_infeasible_or_unbounded`` read as infeasible (the
    canonical objective is bounded)."""
    if status in _OPTIMAL:
        return Status.OPTIMAL if has_solution else Status.ERROR
    if status in _INFEASIBLE:
        return Status.INFEASIBLE
    if status in _STOPPED_WITH_SOLUTION and has_solution:
        return Status.FEASIBLE
    if status == "MIP_time_limit_infeasible":
        return Status.TIME_LIMIT_NO_SOLUTION
    return Status.ERROR


@functools.cache
def _status_names() -> dict[int, str]:
    import cplex

    codes = cplex.Cplex().solution.status
    names: dict[int, str] = {}
    for name in sorted(n for n in dir(codes) if not n.startswith("_")):
        value = getattr(codes, name)
        if isinstance(value, int):
            names.setdefault(value, name)
    return names


def _silent_cplex() -> Any:
    import cplex

    solver = cplex.Cplex()
    for stream in (solver.set_log_stream, solver.set_results_stream,
                   solver.set_warning_stream, solver.set_error_stream):
        stream(None)
    return solver


def row_senses(model: MilpModel, infinity: float) -> tuple[str, Any, Any]:
    """Per row its CPLEX sense (``E``, ``L``, ``G``, ``R``), right-hand side and range value
    (a ranged row runs from its lower side up by the range; a row with no finite side is
    ``G`` against minus ``infinity``)."""
    lower, upper = model.row_lower, model.row_upper
    finite_lower, finite_upper = np.isfinite(lower), np.isfinite(upper)
    senses = np.select([lower == upper, finite_lower & finite_upper, finite_upper],
                       ["E", "R", "L"], default="G")
    rhs = np.where(finite_lower, lower, np.where(finite_upper, upper, -infinity))
    ranges = np.where(senses == "R", upper - lower, 0.0)
    return "".join(senses.tolist()), rhs, ranges


class _Progress:
    """CPLEX's generic callback object: its ``invoke`` reads the global progress."""

    def __init__(self, trace: CxTrace) -> None:
        self.invoke = trace.guarded(self._invoke)
        self._trace = trace

    def _invoke(self, context: Any) -> None:
        info = context.info
        bound = context.get_double_info(info.best_bound)
        if context.get_int_info(info.feasible):
            self._trace.incumbent(context.get_double_info(info.best_solution), bound)
        else:
            self._trace.bound(bound)


class CplexSolver(CommercialMilp):
    """The canonical MILP through IBM CPLEX."""

    name = "cplex"
    install_hint = "pip install -e '.[commercial]' (or: pip install cplex)"
    packages = ("cplex",)
    module = "cplex"
    size_limit = SizeLimit("CPLEX Community Edition", max_cols=1000, max_rows=1000)

    def version(self) -> str:
        """The CPLEX library's version."""
        return f"cplex {_silent_cplex().get_version()}"

    def probe(self, n_cols: int) -> str | None:
        """Solve ``min sum x`` over ``n_cols`` binaries; CPLEX's error, ``None`` on success."""
        import cplex

        solver = _silent_cplex()
        try:
            solver.variables.add(obj=[1.0] * n_cols, lb=[0.0] * n_cols, ub=[1.0] * n_cols,
                                 types="B" * n_cols)
            solver.solve()
        except cplex.exceptions.CplexError as error:
            return str(error)
        finally:
            solver.end()
        return None

    def is_size_error(self, message: str) -> bool:
        """CPLEX's "Community Edition. Problem size limits exceeded" (error 1016)."""
        return message.startswith(SIZE_ERROR)

    def _load(self, model: MilpModel) -> Any:
        import cplex

        solver = _silent_cplex()
        infinity = cplex.infinity
        solver.variables.add(
            obj=model.c.tolist(),
            lb=np.where(np.isfinite(model.col_lower), model.col_lower, -infinity).tolist(),
            ub=np.where(np.isfinite(model.col_upper), model.col_upper, infinity).tolist(),
            types="".join(np.where(model.integer, "I", "C").tolist()))
        senses, rhs, ranges = row_senses(model, infinity)
        solver.linear_constraints.add(senses=senses, rhs=rhs.tolist(),
                                      range_values=ranges.tolist())
        coo = model.A.tocoo()
        solver.linear_constraints.set_coefficients(
            list(zip(coo.row.tolist(), coo.col.tolist(), coo.data.tolist(), strict=True)))
        return solver

    def _configure(self, handle: Any, options: SolveOptions, limit_s: float | None) \
            -> dict[str, Any]:
        parameters = handle.parameters
        if limit_s is not None:
            parameters.timelimit.set(float(limit_s))
        parameters.mip.tolerances.mipgap.set(float(options.gap))
        parameters.threads.set(int(options.threads))
        parameters.randomseed.set(int(options.seed) % SEED_LIMIT)
        return {}

    def _attach(self, handle: Any, trace: CxTrace) -> None:
        from cplex.callbacks import Context

        handle.set_callback(_Progress(trace), Context.id.global_progress)

    def _optimize(self, handle: Any) -> None:
        handle.solve()

    def _outcome(self, handle: Any, options: SolveOptions) -> Outcome:
        solution = handle.solution
        name = _status_names().get(solution.get_status(), str(solution.get_status()))
        has_solution = solution.get_solution_type() != solution.type.none
        status = cplex_status(name, has_solution)
        x = np.asarray(solution.get_values()) if status.has_schedule else None
        bound = _bound(solution) if status is not Status.INFEASIBLE else math.nan
        message = "" if status in (Status.OPTIMAL, Status.INFEASIBLE) \
            else f"CPLEX stopped: {name}"
        outcome = Outcome(status=status, x=x, bound_cx=bound,
                          nodes=int(solution.progress.get_num_nodes_processed()),
                          message=message, extra={"cplex_status": name})
        handle.end()
        return outcome


def _bound(solution: Any) -> float:
    """CPLEX's bound on ``c @ x``, NaN when it has none."""
    import cplex

    try:
        return finite_or_nan(float(solution.MIP.get_best_objective()))
    except cplex.exceptions.CplexError:
        return math.nan
