"""HiGHS through ``highspy``: the canonical model passed whole, as arrays (CSC, integrality).

HiGHS is given the time limit less the model build
(:func:`~aar_opt.solvers.base.library_limit_s`). It keeps it only between phases: at 300
receivers and 6 tankers in the classes order with capacity, presolve took 9 s and the root
after its first LP 7.5 s more, during which neither its clock nor an interrupt callback is
read; only the harness's hard kill bounds such a run.

The model is handed over in one ``passModel`` call, as numpy arrays; HiGHS's dual bound is
converted to the objective's own sense. A schedule is returned only when HiGHS says it holds a
feasible primal solution (with no incumbent the column values mean nothing).
"""

from __future__ import annotations

import importlib.util
import logging
import math
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from aar_opt.model import MilpModel, build_model, decode, exact_objective
from aar_opt.options import SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.base import MILP_FEATURES, SolveResult, Status, library_limit_s, no_schedule
from aar_opt.solvers.trace import TraceRecorder

logger = logging.getLogger(__name__)

_FEASIBLE_POINT = 2  # HiGHS primal_solution_status: 0 none, 1 infeasible point, 2 feasible
_COLWISE = 1  # HiGHS MatrixFormat.kColwise
_scheduler_threads: list[int] = []  # thread count HiGHS's process-wide scheduler was built with


def new_highs(threads: int = 1) -> Any:
    """A silent HiGHS instance that will run on ``threads`` threads.

    The core class is used because the ``highspy.Highs`` wrapper prints its banner to stdout
    on construction, before any option can switch the output off. HiGHS keeps one thread
    scheduler per process and refuses a run with another thread count, so the scheduler is
    rebuilt when the count changes.
    """
    import highspy

    core = getattr(highspy, "_Highs", highspy.Highs)
    h = core()
    h.setOptionValue("output_flag", False)
    if _scheduler_threads and _scheduler_threads[0] != threads:
        h.resetGlobalScheduler(True)
        _scheduler_threads.clear()
    if not _scheduler_threads:
        _scheduler_threads.append(threads)
    h.setOptionValue("threads", int(threads))
    return h


def pass_model(h: Any, model: MilpModel, relax: bool = False, own_sense: bool = False) -> None:
    """Hand the whole model to HiGHS in one call, as arrays (CSC matrix, integrality).

    ``relax`` drops integrality; ``own_sense`` states the objective in its own sense
    (maximise the fuel objectives), as the exported files do. The array form of
    ``passModel`` copies each array at once; filling a ``HighsLp`` field by field converts
    element by element and costs several times the model build on large models.
    """
    import highspy

    csc = model.A.tocsc()
    csc.sort_indices()
    flip = model.sense if own_sense else 1.0
    integrality = np.zeros(model.n_cols, dtype=np.int32) if relax else \
        model.integer.astype(np.int32)
    status = h.passModel(
        model.n_cols, model.n_rows, int(csc.nnz), _COLWISE,
        -1 if own_sense and model.sense < 0 else 1, float(flip * model.offset),
        np.ascontiguousarray(flip * model.c, dtype=np.float64),
        np.ascontiguousarray(model.col_lower, dtype=np.float64),
        np.ascontiguousarray(model.col_upper, dtype=np.float64),
        np.ascontiguousarray(model.row_lower, dtype=np.float64),
        np.ascontiguousarray(model.row_upper, dtype=np.float64),
        csc.indptr.astype(np.int32), csc.indices.astype(np.int32),
        np.ascontiguousarray(csc.data, dtype=np.float64), integrality,
    )
    if status == highspy.HighsStatus.kError:
        raise ValueError(f"HiGHS refused the model ({model.n_rows} rows, {model.n_cols} columns)")


def _apply_options(h: Any, options: SolveOptions, limit_s: float | None,
                   mip: bool = True) -> None:
    if limit_s is not None:
        h.setOptionValue("time_limit", float(limit_s))
    h.setOptionValue("random_seed", int(options.seed))
    if mip:
        h.setOptionValue("mip_rel_gap", float(options.gap))


def trace_highs(h: Any, model: MilpModel, recorder: TraceRecorder) -> None:
    """Tell ``recorder`` each improving solution of the MIP solve that ``h`` will run, and its
    dual bound as HiGHS checks for an interrupt (the recorder throttles those).

    Values arrive on the model HiGHS minimises (``c @ x + offset``) and are turned into the
    objective's own sense; an infinite dual bound (before the root LP) is no bound. The
    low-level ``setCallback`` is used: the core class has no event subscription.
    """
    from highspy import cb

    improving = cb.HighsCallbackType.kCallbackMipImprovingSolution
    sense = float(model.sense)

    def on_event(kind: Any, message: str, out: Any, data_in: Any, user: Any) -> None:
        dual = out.mip_dual_bound
        bound = sense * dual if math.isfinite(dual) else math.nan
        if kind == improving:
            recorder.incumbent(sense * out.objective_function_value, bound)
        else:
            recorder.bound(bound)

    h.setCallback(recorder.guarded(on_event), None)
    h.startCallback(improving)
    h.startCallback(cb.HighsCallbackType.kCallbackMipInterrupt)


def highs_version() -> str:
    """The version of the HiGHS library."""
    import highspy

    return str(getattr(highspy, "_Highs", highspy.Highs)().version())


@dataclass(frozen=True, slots=True)
class LpBound:
    """The LP relaxation of a model: status, optimum in the objective's own sense, seconds."""

    status: str
    objective: float
    seconds: float
    iterations: int


def solve_lp_relaxation(model: MilpModel, options: SolveOptions | None = None) -> LpBound:
    """Solve the model with every integrality dropped (a bound on the MILP optimum)."""
    import highspy

    options = options or SolveOptions()
    started = time.perf_counter()
    h = new_highs(options.threads)
    pass_model(h, model, relax=True)
    _apply_options(h, options, library_limit_s(options, time.perf_counter() - started),
                   mip=False)
    h.run()
    status = h.getModelStatus()
    info = h.getInfo()
    value = math.nan
    if status == highspy.HighsModelStatus.kOptimal:
        value = model.sense * info.objective_function_value
    return LpBound(status=h.modelStatusToString(status), objective=float(value),
                   seconds=time.perf_counter() - started,
                   iterations=int(info.simplex_iteration_count))


class HighsBacked:
    """What the solvers that run HiGHS on the canonical model share: the library, its
    version, and every problem the model can express."""

    install_hint = "pip install highspy"
    packages = ("highspy",)
    trace_source = "end"

    def is_available(self) -> bool:
        """True when ``highspy`` can be imported."""
        return importlib.util.find_spec("highspy") is not None

    def version(self) -> str:
        """HiGHS library version."""
        return highs_version()

    def supports(self, problem: Problem, options: SolveOptions) -> str | None:
        """HiGHS takes every problem the model can express."""
        return None


class HighsSolver(HighsBacked):
    """HiGHS branch-and-cut on the canonical model (every order, objective and capacity)."""

    name = "highs"
    features = MILP_FEATURES
    trace_source = "callbacks"

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        """Build the model, pass it to HiGHS, solve, and read status, incumbent and bound;
        the trace comes from HiGHS's callbacks (:func:`trace_highs`)."""
        version = highs_version()
        started = time.perf_counter()
        model = build_model(problem, options)
        model_s = time.perf_counter() - started
        h = new_highs(options.threads)
        pass_model(h, model)
        build_s = time.perf_counter() - started
        _apply_options(h, options, library_limit_s(options, build_s))
        started = time.perf_counter()
        recorder = TraceRecorder(options.objective.maximise)
        if options.trace:
            trace_highs(h, model, recorder)
        h.run()
        solve_s = time.perf_counter() - started
        status = h.getModelStatus()
        fields: dict[str, Any] = {
            "build_s": build_s, "solve_s": solve_s, "nodes": int(h.getInfo().mip_node_count),
            "extra": {"model": model.summary(), "model_s": model_s,
                      "model_status": h.modelStatusToString(status)}}
        return self._result(h, problem, model, options, version, fields).traced(recorder)

    def _result(self, h: Any, problem: Problem, model: MilpModel, options: SolveOptions,
                version: str, fields: dict[str, Any]) -> SolveResult:
        """The result of the run ``h`` has finished; ``fields`` the result's seconds, node
        count and ``extra``."""
        import highspy

        status = h.getModelStatus()
        info = h.getInfo()
        bound = model.sense * info.mip_dual_bound if math.isfinite(info.mip_dual_bound) \
            else math.nan
        infeasible = (highspy.HighsModelStatus.kInfeasible,
                      highspy.HighsModelStatus.kUnboundedOrInfeasible)
        if status in infeasible:
            return no_schedule(self.name, version, Status.INFEASIBLE, options, **fields)
        has_point = info.primal_solution_status == _FEASIBLE_POINT
        if not has_point:
            if status in (highspy.HighsModelStatus.kTimeLimit,
                          highspy.HighsModelStatus.kInterrupt,
                          highspy.HighsModelStatus.kIterationLimit,
                          highspy.HighsModelStatus.kSolutionLimit):
                return no_schedule(self.name, version, Status.TIME_LIMIT_NO_SOLUTION, options,
                                   f"HiGHS stopped ({h.modelStatusToString(status)}) with no "
                                   "incumbent", bound=bound, **fields)
            return no_schedule(self.name, version, Status.ERROR, options,
                               f"HiGHS ended with {h.modelStatusToString(status)} and no "
                               "solution", **fields)
        x = np.asarray(h.getSolution().col_value, dtype=np.float64)
        slot = decode(problem, model, x)
        objective = exact_objective(problem, model, x)
        optimal = status == highspy.HighsModelStatus.kOptimal
        return SolveResult(
            solver=self.name, solver_version=version,
            status=Status.OPTIMAL if optimal else Status.FEASIBLE, options=options,
            objective=objective, bound=bound, slot=slot,
            message="" if optimal else f"HiGHS stopped: {h.modelStatusToString(status)}",
            **fields,
        )
