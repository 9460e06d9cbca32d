"""FICO Xpress through the ``xpress`` package (``xpress``): the canonical model loaded whole as
arrays (``loadMIP``, column-wise), traced by Xpress's callbacks.

Rows keep their kind: ``E``, ``L``, ``G``, or ``R`` (a ranged row, right-hand side its upper
side); columns are continuous or integer. Options: ``timelimit``, ``miprelstop``, ``threads``,
``randomseed``. The integer-solution callback records each new incumbent
(``mipobjval``, with ``bestbound``); the node-LP callback samples the bound (throttled by the
recorder). Xpress calls the callbacks one at a time (its ``mutexcallbacks`` default).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np

from aar_opt.model import MilpModel
from aar_opt.options import SolveOptions
from aar_opt.solvers.base import Status
from aar_opt.solvers.callback_milp import CxTrace, Outcome, finite_or_nan
from aar_opt.solvers.commercial import CommercialMilp, SizeLimit

SIZE_ERROR = "?120 "  # "Problem has too many rows and columns"
SEED_LIMIT = 2**31 - 1


@contextmanager
def _quiet() -> Iterator[Any]:
    """The ``xpress`` module, with its licence notice (a warning on first use) silenced."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        import xpress

        yield xpress


def _problem(xpress: Any) -> Any:
    problem = xpress.problem()
    problem.controls.outputlog = 0
    return problem


def row_types(model: MilpModel) -> tuple[list[str], Any, Any]:
    """Per row its Xpress type (``E``, ``L``, ``G``, ``R``, or ``N`` with no finite side), the
    right-hand side (the upper side of a ranged row) and the range (upper minus lower)."""
    lower, upper = model.row_lower, model.row_upper
    finite_lower, finite_upper = np.isfinite(lower), np.isfinite(upper)
    kinds = np.select(
        [lower == upper, finite_lower & finite_upper, finite_upper, finite_lower],
        ["E", "R", "L", "G"], default="N")
    rhs = np.where(finite_upper, upper, np.where(finite_lower, lower, 0.0))
    ranges = np.where(kinds == "R", upper - lower, 0.0)
    return kinds.tolist(), rhs, ranges


def xpress_status(solve_status: str, sol_status: str, stop: str) -> Status:
    """Our status from Xpress's ``SolveStatus``, ``SolStatus`` and ``StopType`` names.

    ``UNBOUNDED`` reads as infeasible (the canonical objective is bounded); a stop at the
    requested gap (``MIPGAP``) is optimal.
    """
    if sol_status == "OPTIMAL" or (sol_status == "FEASIBLE" and stop == "MIPGAP"):
        return Status.OPTIMAL
    if sol_status in ("INFEASIBLE", "UNBOUNDED"):
        return Status.INFEASIBLE
    if solve_status == "STOPPED":
        if sol_status == "FEASIBLE":
            return Status.FEASIBLE
        return Status.TIME_LIMIT_NO_SOLUTION if stop == "TIMELIMIT" else Status.ERROR
    return Status.ERROR


class XpressSolver(CommercialMilp):
    """The canonical MILP through FICO Xpress."""

    name = "xpress"
    install_hint = "pip install -e '.[commercial]' (or: pip install xpress)"
    packages = ("xpress",)
    module = "xpress"
    size_limit = SizeLimit("the Xpress Community licence", max_rows_plus_cols=5000)

    def version(self) -> str:
        """The package's version and the optimizer library's."""
        with _quiet() as xpress:
            return f"xpress {xpress.__version__} (optimizer {xpress.getVersion()})"

    def probe(self, n_cols: int) -> str | None:
        """Solve ``min sum x`` over ``n_cols`` binaries; Xpress's error, ``None`` on success."""
        with _quiet() as xpress:
            problem = _problem(xpress)
            try:
                problem.loadMIP("", None, None, None, np.ones(n_cols),
                                np.zeros(n_cols + 1, dtype=np.int64), None, [], [],
                                np.zeros(n_cols), np.ones(n_cols), coltype=["B"] * n_cols,
                                entind=np.arange(n_cols))
                problem.optimize()
            except xpress.SolverError as error:
                return str(error)
        return None

    def is_size_error(self, message: str) -> bool:
        """Xpress's "problem has too many rows and columns" (error 120)."""
        return message.startswith(SIZE_ERROR)

    def _load(self, model: MilpModel) -> Any:
        with _quiet() as xpress:
            problem = _problem(xpress)
            csc = model.A.tocsc()
            csc.sort_indices()
            kinds, rhs, ranges = row_types(model)
            integer = np.flatnonzero(model.integer)
            problem.loadMIP(
                "aar_opt", kinds, rhs, ranges, model.c, csc.indptr.astype(np.int64), None,
                csc.indices.astype(np.int64), csc.data,
                np.where(np.isfinite(model.col_lower), model.col_lower, -xpress.infinity),
                np.where(np.isfinite(model.col_upper), model.col_upper, xpress.infinity),
                coltype=["I"] * len(integer), entind=integer)
            return problem

    def _configure(self, handle: Any, options: SolveOptions, limit_s: float | None) \
            -> dict[str, Any]:
        controls = handle.controls
        if limit_s is not None:
            controls.timelimit = float(limit_s)
        controls.miprelstop = float(options.gap)
        controls.threads = int(options.threads)
        controls.randomseed = int(options.seed) % SEED_LIMIT
        return {}

    def _attach(self, handle: Any, trace: CxTrace) -> None:
        def on_solution(problem: Any, data: Any) -> None:
            trace.incumbent(problem.attributes.mipobjval, problem.attributes.bestbound)

        def on_node(problem: Any, data: Any) -> None:
            trace.bound(problem.attributes.bestbound)

        handle.addIntsolCallback(trace.guarded(on_solution))
        handle.addNodeLPSolvedCallback(trace.guarded(on_node))

    def _optimize(self, handle: Any) -> None:
        handle.optimize()

    def _outcome(self, handle: Any, options: SolveOptions) -> Outcome:
        from xpress import SolStatus, SolveStatus, StopType

        attributes = handle.attributes
        names = (SolveStatus(attributes.solvestatus).name, SolStatus(attributes.solstatus).name,
                 StopType(attributes.stopstatus).name)
        status = xpress_status(*names)
        x = np.asarray(handle.getSolution()) if status.has_schedule else None
        bound = finite_or_nan(attributes.bestbound) if status is not Status.INFEASIBLE \
            else math.nan
        message = "" if status in (Status.OPTIMAL, Status.INFEASIBLE) \
            else f"Xpress stopped: {'/'.join(names)}"
        return Outcome(status=status, x=x, bound_cx=bound, nodes=int(attributes.nodes),
                       message=message, extra={"xpress_status": "/".join(names)})
