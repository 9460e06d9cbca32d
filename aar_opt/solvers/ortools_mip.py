"""OR-Tools front ends of the canonical MILP: ``ortools-scip`` and ``ortools-cbc``.

The model is written as an ``MPModelProto`` (OR-Tools' own model format: one variable per
column, one ranged constraint per CSR row, its index and coefficient lists extended from the
row's slices) and loaded into a ``pywraplp.Solver`` created for SCIP or CBC. That is several
times faster than adding coefficients one call at a time. Time limit, threads and the
relative gap go through the wrapper's own parameters; the seed goes to SCIP as
``randomization/randomseedshift`` (OR-Tools' CBC wrapper takes no seed). Both time limits
are soft: CBC in particular may overrun its limit by seconds.

The wrapper has no callback: the trace is read from the backend's log, which it prints on the
process's standard output and error while it solves (caught by
:func:`aar_opt.solvers.solver_log.captured_output`; SCIP's table by
:mod:`aar_opt.solvers.scip_log`, CBC's lines by :mod:`aar_opt.solvers.cbc_log`).
"""

from __future__ import annotations

import contextlib
import functools
import importlib.util
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from aar_opt.model import MilpModel, build_model
from aar_opt.options import SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.base import MILP_FEATURES, SolveResult, Status, library_limit_s, no_schedule
from aar_opt.solvers.cbc_log import cbc_log_recorder
from aar_opt.solvers.milp_result import (
    cbc_infeasible_at_limit,
    milp_result,
    unproven_message,
)
from aar_opt.solvers.scip_log import scip_log_recorder
from aar_opt.solvers.solver_log import captured_output
from aar_opt.solvers.trace import TraceRecorder

LogReader = Callable[[str, MilpModel, bool], TraceRecorder]

INSTALL_HINT = "pip install 'ortools>=9.10,<10'"


def model_proto(model: MilpModel) -> Any:
    """The model as a minimising ``MPModelProto`` on ``c @ x`` (no objective offset, no names:
    the highs front end passes none either, and names cost build time)."""
    from ortools.linear_solver import linear_solver_pb2

    proto = linear_solver_pb2.MPModelProto(name="aar_opt", maximize=False)
    for lower, upper, cost, integer in zip(
        model.col_lower.tolist(), model.col_upper.tolist(), model.c.tolist(),
        model.integer.tolist(), strict=True,
    ):
        proto.variable.add(lower_bound=lower, upper_bound=upper, objective_coefficient=cost,
                           is_integer=integer)
    csr = model.A.tocsr()
    start, index, value = csr.indptr.tolist(), csr.indices.tolist(), csr.data.tolist()
    for i, (lower, upper) in enumerate(zip(
        model.row_lower.tolist(), model.row_upper.tolist(), strict=True,
    )):
        row = proto.constraint.add(lower_bound=lower, upper_bound=upper)
        row.var_index.extend(index[start[i]:start[i + 1]])
        row.coefficient.extend(value[start[i]:start[i + 1]])
    return proto


@functools.cache
def _version(backend: str) -> str:
    import ortools
    from ortools.linear_solver import pywraplp

    solver = pywraplp.Solver.CreateSolver(backend)
    version = solver.SolverVersion() if solver is not None else f"{backend} missing"
    return f"ortools {ortools.__version__}, {version}"  # type: ignore[attr-defined]


class _OrtoolsMip:
    """The canonical MILP through OR-Tools' linear solver wrapper, for one backend."""

    name = ""
    backend = ""
    bound_without_incumbent = True
    infeasible_at_limit_is_proof = True
    # whether the backend runs the thread count the wrapper accepts (``extra.threads_set``)
    takes_threads = True
    features = MILP_FEATURES
    install_hint = INSTALL_HINT
    packages = ("ortools",)
    trace_source = "log"
    read_log: LogReader = staticmethod(cbc_log_recorder)

    def is_available(self) -> bool:
        """True when OR-Tools imports and was built with this backend."""
        if importlib.util.find_spec("ortools") is None:
            return False
        from ortools.linear_solver import pywraplp

        return pywraplp.Solver.CreateSolver(self.backend) is not None

    def version(self) -> str:
        """OR-Tools' version and the backend's own."""
        return _version(self.backend)

    def supports(self, problem: Problem, options: SolveOptions) -> str | None:
        """Every problem and option set of the canonical model."""
        return None

    def _seed_parameters(self, seed: int) -> str:
        """Backend-specific parameter text setting the random seed ("" when it has none)."""
        return ""

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        """Build the canonical model, load it into the backend and solve it."""
        from ortools.linear_solver import pywraplp

        version = self.version()
        started = time.perf_counter()
        model = build_model(problem, options)
        solver = pywraplp.Solver.CreateSolver(self.backend)
        error = solver.LoadModelFromProto(model_proto(model))
        build_s = time.perf_counter() - started
        if error:
            return no_schedule(self.name, version, Status.ERROR, options,
                               f"{self.backend} rejects the model: {error}", build_s=build_s)
        accepted = bool(solver.SetNumThreads(options.threads))
        extra: dict[str, Any] = {"threads_set": accepted and self.takes_threads}
        seed_text = self._seed_parameters(options.seed)
        if seed_text:
            extra["seed_set"] = bool(solver.SetSolverSpecificParametersAsString(seed_text))
        limit = library_limit_s(options, build_s)
        if limit is not None:
            solver.SetTimeLimit(max(1, round(limit * 1000)))
        parameters = pywraplp.MPSolverParameters()
        parameters.SetDoubleParam(parameters.RELATIVE_MIP_GAP, options.gap)
        if options.trace:
            solver.EnableOutput()
        capture: contextlib.AbstractContextManager[list[str]] = (
            captured_output() if options.trace else contextlib.nullcontext([]))
        with capture as log:
            started = time.perf_counter()
            code = solver.Solve(parameters)
            solve_s = time.perf_counter() - started
        statuses = {
            pywraplp.Solver.OPTIMAL: Status.OPTIMAL,
            pywraplp.Solver.FEASIBLE: Status.FEASIBLE,
            pywraplp.Solver.INFEASIBLE: Status.INFEASIBLE,
        }
        status = statuses.get(code, Status.ERROR)
        message = ""
        has_bound = status.has_schedule
        if code == pywraplp.Solver.NOT_SOLVED and limit is not None:
            status = Status.TIME_LIMIT_NO_SOLUTION
            has_bound = self.bound_without_incumbent
        elif (cbc_infeasible_at_limit(status, limit, solve_s) and limit is not None
              and not self.infeasible_at_limit_is_proof):
            status = Status.TIME_LIMIT_NO_SOLUTION
            message = unproven_message(self.backend, limit, options.time_limit_s)
        elif status is Status.ERROR:
            message = f"{self.backend} result status {code}"
        x = None
        if status.has_schedule:
            x = np.array([v.solution_value() for v in solver.variables()])
        result = milp_result(
            solver=self.name, version=version, problem=problem, model=model, options=options,
            status=status, x=x,
            bound_cx=solver.Objective().BestBound() if has_bound else float("nan"),
            build_s=build_s, solve_s=solve_s, nodes=int(solver.nodes()), message=message,
            extra=extra,
        )
        if not log:
            return result
        return result.traced(self.read_log("".join(log), model, options.objective.maximise))


class OrtoolsScip(_OrtoolsMip):
    """The canonical MILP through OR-Tools' SCIP."""

    name = "ortools-scip"
    backend = "SCIP"
    read_log = staticmethod(scip_log_recorder)
    # Stopped before its first LP (in presolve), the wrapper's SCIP bound reads 0.
    bound_without_incumbent = False

    def _seed_parameters(self, seed: int) -> str:
        return f"randomization/randomseedshift = {seed}"


class OrtoolsCbc(_OrtoolsMip):
    """The canonical MILP through OR-Tools' CBC."""

    name = "ortools-cbc"
    backend = "CBC"
    # Stopped by its limit early in the search, the wrapper's CBC can report "infeasible" on
    # a feasible model (seen on instances/wave/medium/wave-n200-k4-s0.json at 0.3 s).
    infeasible_at_limit_is_proof = False
    # The wrapper accepts a thread count and passes "-threads N" on, but this CBC, built
    # without threads, answers "No match for threads" and runs on one thread.
    takes_threads = False
