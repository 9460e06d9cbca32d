"""PuLP front ends of the canonical MILP: ``pulp-cbc`` (bundled CBC) and ``pulp-highs``.

The model is rebuilt as a PuLP ``LpProblem``: one variable per column, one
``LpAffineExpression`` per CSR row built from (variable, coefficient) pairs in one pass,
ranged rows split into a ``>=`` and a ``<=`` constraint. The constant ``offset`` is kept out
of PuLP's objective, so the solver's objective and bound are on ``c @ x``.

CBC runs as a subprocess reading an MPS file that PuLP writes: ``solve_s`` is CBC's own
wall clock from its log, and writing the file and reading the solution back count into
``build_s``. CBC's random seed 0 means "time of day", so seed ``s`` is passed as ``s + 1``.
HiGHS runs in process through highspy; PuLP adds its rows one by one, which counts into
``build_s``, and ``solve_s`` is HiGHS's run time.
"""

from __future__ import annotations

import abc
import functools
import importlib.util
import math
import re
import subprocess
import tempfile
import time
import warnings
from pathlib import Path
from typing import Any

import numpy as np

from aar_opt.model import MilpModel, build_model
from aar_opt.options import SolveOptions
from aar_opt.slots import FloatArray, Problem
from aar_opt.solvers.base import MILP_FEATURES, SolveResult, Status, library_limit_s
from aar_opt.solvers.cbc_log import cbc_log_recorder
from aar_opt.solvers.highs import highs_version, new_highs
from aar_opt.solvers.milp_result import (
    cbc_infeasible_at_limit,
    highs_status,
    milp_result,
    quiet_highs_banner,
    unproven_message,
)

INSTALL_HINT = "pip install 'pulp>=2.8,<3.4'"


def pulp_problem(model: MilpModel) -> tuple[Any, list[Any]]:
    """The model as a minimising PuLP ``LpProblem`` and its variables in column order."""
    import pulp

    lp = pulp.LpProblem("aar_opt", pulp.LpMinimize)
    n_cols = len(model.c)
    width = len(str(max(n_cols - 1, 0)))
    add = lp.add_variable if hasattr(lp, "add_variable") else pulp.LpVariable
    lower = [None if math.isinf(v) else v for v in model.col_lower.tolist()]
    upper = [None if math.isinf(v) else v for v in model.col_upper.tolist()]
    cats = [pulp.LpInteger if flag else pulp.LpContinuous for flag in model.integer.tolist()]
    # Zero-padded names sort in column order, the order PuLP hands columns to its solvers.
    variables = [add(f"x{j:0{width}d}", lower[j], upper[j], cats[j]) for j in range(n_cols)]
    nonzero = np.flatnonzero(model.c)
    lp.setObjective(pulp.LpAffineExpression(
        zip([variables[j] for j in nonzero.tolist()], model.c[nonzero].tolist(), strict=True)))
    csr = model.A.tocsr()
    start, index, value = csr.indptr.tolist(), csr.indices.tolist(), csr.data.tolist()
    row_width = len(str(max(len(model.row_lower) - 1, 0)))
    for i, (lo, up) in enumerate(zip(model.row_lower.tolist(), model.row_upper.tolist(),
                                     strict=True)):
        a, b = start[i], start[i + 1]
        terms = list(zip(map(variables.__getitem__, index[a:b]), value[a:b], strict=True))
        name = f"r{i:0{row_width}d}"
        if lo == up and math.isfinite(lo):
            lp.addConstraint(pulp.LpConstraint(terms, pulp.LpConstraintEQ, name, lo))
            continue
        if not math.isinf(lo):
            lp.addConstraint(pulp.LpConstraint(terms, pulp.LpConstraintGE, name + "_lo", lo))
        if not math.isinf(up):
            lp.addConstraint(pulp.LpConstraint(terms, pulp.LpConstraintLE, name + "_up", up))
    return lp, variables


def _values(model: MilpModel, variables: list[Any]) -> FloatArray:
    """Column values; a column in no row and not in the objective (PuLP passes it to no
    solver, so it has no value) takes the bound nearest to zero."""
    values = np.array([math.nan if v.varValue is None else v.varValue for v in variables])
    unset = np.isnan(values)
    values[unset] = np.clip(0.0, model.col_lower[unset], model.col_upper[unset])
    return values


class _PulpFrontEnd(abc.ABC):
    """What the PuLP front ends share: availability, model building, timing."""

    name = ""
    features = MILP_FEATURES
    install_hint = INSTALL_HINT
    packages: tuple[str, ...] = ()
    trace_source = "end"

    def is_available(self) -> bool:
        """True when PuLP imports and its solver is usable."""
        if importlib.util.find_spec("pulp") is None:
            return False
        return bool(self._command(SolveOptions(), None).available())

    def supports(self, problem: Problem, options: SolveOptions) -> str | None:
        """Every problem and option set of the canonical model."""
        return None

    @abc.abstractmethod
    def _command(self, options: SolveOptions, log_path: Path | None,
                 limit_s: float | None = None) -> Any:
        """The PuLP solver command for ``options`` with a time limit of ``limit_s`` seconds
        (none: no limit), logging to ``log_path`` where it can."""

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        """Build the canonical model, rebuild it in PuLP and solve it."""
        started = time.perf_counter()
        model = build_model(problem, options)
        lp, variables = pulp_problem(model)
        build_s = time.perf_counter() - started
        return self._run(problem, model, options, lp, variables, build_s)

    @abc.abstractmethod
    def _run(self, problem: Problem, model: MilpModel, options: SolveOptions, lp: Any,
             variables: list[Any], build_s: float) -> SolveResult:
        """Solve the PuLP problem and read the result back."""


_CBC_NUMBER = r"([-+0-9.eE]+|inf|-inf)"


def _log_number(text: str, label: str) -> float:
    """The number after ``label`` in a CBC log (last occurrence), NaN when absent."""
    found = re.findall(re.escape(label) + r"\s*" + _CBC_NUMBER, text)
    return float(found[-1]) if found else math.nan


class PulpCbc(_PulpFrontEnd):
    """The canonical MILP through PuLP's bundled CBC (a subprocess); the trace is read from
    CBC's log (:mod:`aar_opt.solvers.cbc_log`)."""

    name = "pulp-cbc"
    packages = ("pulp",)
    trace_source = "log"

    def _command(self, options: SolveOptions, log_path: Path | None,
                 limit_s: float | None = None) -> Any:
        import pulp

        with warnings.catch_warnings():
            # PuLP 3.x warns that 4.0 drops the bundled CBC; this front end is that CBC.
            warnings.filterwarnings("ignore", message="PULP_CBC_CMD is deprecated",
                                    category=DeprecationWarning)
            return pulp.PULP_CBC_CMD(
                msg=False, timeLimit=limit_s, gapRel=options.gap,
                threads=options.threads,
                options=[f"randomCbcSeed {options.seed + 1}", "timeMode elapsed"],
                logPath=None if log_path is None else str(log_path),
            )

    def version(self) -> str:
        """PuLP's version and the bundled CBC's."""
        import pulp

        cbc = _cbc_version(self._command(SolveOptions(), None).path)
        return f"pulp {pulp.__version__}, CBC {cbc}"

    def _run(self, problem: Problem, model: MilpModel, options: SolveOptions, lp: Any,
             variables: list[Any], build_s: float) -> SolveResult:
        import pulp

        with tempfile.TemporaryDirectory(prefix="aar-opt-cbc-") as folder:
            log_path = Path(folder) / "cbc.log"
            started = time.perf_counter()
            limit = library_limit_s(options, build_s)
            lp.solve(self._command(options, log_path, limit))
            elapsed = time.perf_counter() - started
            log = log_path.read_text(errors="replace")
        cbc_wall = _log_number(log, "(Wallclock seconds):")
        solve_s = cbc_wall if math.isfinite(cbc_wall) and cbc_wall <= elapsed else elapsed
        result_line = re.search(r"^Result - (.*)$", log, flags=re.MULTILINE)
        outcome = result_line.group(1).strip() if result_line else ""
        if lp.sol_status == pulp.LpSolutionOptimal:
            status = Status.OPTIMAL
        elif lp.sol_status == pulp.LpSolutionIntegerFeasible:
            status = Status.FEASIBLE
        elif "Stopped on time" in log:
            status = Status.TIME_LIMIT_NO_SOLUTION
        elif lp.status == pulp.LpStatusInfeasible:
            status = Status.INFEASIBLE
        else:
            status = Status.ERROR
        unproven = cbc_infeasible_at_limit(status, limit, solve_s)
        if unproven:
            status = Status.TIME_LIMIT_NO_SOLUTION
        bound_cx = _log_number(log, "Lower bound:")
        if status is Status.OPTIMAL and math.isnan(bound_cx):
            # CBC prints no bound once it has proved optimality within its ratio gap.
            bound_cx = _log_number(log, "Objective value:")
        nodes = _log_number(log, "Enumerated nodes:")
        message = "" if status is not Status.ERROR else (
            f"CBC: {outcome or 'no result line in its log'} (PuLP status "
            f"{pulp.LpStatus[lp.status]})")
        if unproven and limit is not None:
            message = unproven_message("CBC", limit, options.time_limit_s)
        result = milp_result(
            solver=self.name, version=self.version(), problem=problem, model=model,
            options=options, status=status, x=_values(model, variables) if status.has_schedule
            else None, bound_cx=bound_cx, build_s=build_s + elapsed - solve_s, solve_s=solve_s,
            nodes=int(nodes) if math.isfinite(nodes) else -1, message=message,
            extra={"cbc_result": outcome, "io_s": elapsed - solve_s},
        )
        if not options.trace:
            return result
        return result.traced(cbc_log_recorder(log, model, options.objective.maximise))


@functools.cache
def _cbc_version(path: str) -> str:
    """The version CBC prints in its banner ("unknown" when it prints none)."""
    try:
        banner = subprocess.run([path, "-quit"], capture_output=True, text=True, timeout=30,
                                stdin=subprocess.DEVNULL, check=False).stdout
    except OSError:
        return "unknown"
    found = re.search(r"Version:\s*(\S+)", banner)
    return found.group(1) if found else "unknown"


class PulpHighs(_PulpFrontEnd):
    """The canonical MILP through PuLP's HiGHS interface (highspy, in process)."""

    name = "pulp-highs"
    packages = ("pulp", "highspy")

    def _command(self, options: SolveOptions, log_path: Path | None,
                 limit_s: float | None = None) -> Any:
        import pulp

        return pulp.HiGHS(msg=False, timeLimit=limit_s, gapRel=options.gap,
                          threads=options.threads, random_seed=options.seed)

    def version(self) -> str:
        """PuLP's version and highspy's."""
        import pulp

        return f"pulp {pulp.__version__}, HiGHS {highs_version()}"

    def _run(self, problem: Problem, model: MilpModel, options: SolveOptions, lp: Any,
             variables: list[Any], build_s: float) -> SolveResult:
        quiet_highs_banner()
        new_highs(options.threads)  # rebuilds HiGHS's process-wide scheduler if needed
        started = time.perf_counter()
        lp.solve(self._command(options, None, library_limit_s(options, build_s)))
        elapsed = time.perf_counter() - started
        highs = lp.solverModel
        info = highs.getInfo()
        solve_s = min(highs.getRunTime(), elapsed)
        model_status = highs.getModelStatus()
        status = highs_status(model_status.name, info.primal_solution_status == 2)
        message = "" if status is not Status.ERROR else f"HiGHS: {model_status.name}"
        return milp_result(
            solver=self.name, version=self.version(), problem=problem, model=model,
            options=options, status=status,
            x=_values(model, variables) if status.has_schedule else None,
            bound_cx=float(info.mip_dual_bound), build_s=build_s + elapsed - solve_s,
            solve_s=solve_s, nodes=int(info.mip_node_count), message=message,
            extra={"highs_status": model_status.name},
        )
