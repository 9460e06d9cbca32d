"""Gurobi through gurobipy (``gurobi``): the canonical model as one matrix variable and matrix
constraints, traced by Gurobi's callback.

Rows become ``A x = b``, ``A x <= u`` or ``A x >= l`` by their finite sides; a ranged row
(both sides finite and apart) becomes two rows. Options: ``TimeLimit``, ``MIPGap``,
``Threads``, ``Seed``. The callback records each new incumbent at ``MIPSOL`` (its objective
and the bound then) and the bound at ``MIP`` (throttled by the recorder). Gurobi calls its
callback from one thread at a time.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from aar_opt.model import MilpModel
from aar_opt.options import SolveOptions
from aar_opt.solvers.base import Status
from aar_opt.solvers.callback_milp import CxTrace, Outcome, finite_or_nan
from aar_opt.solvers.commercial import CommercialMilp, SizeLimit
from aar_opt.solvers.milp_result import StatusNames

SIZE_ERROR = 10010  # "Model too large for size-limited license"
SEED_LIMIT = 2_000_000_000  # the Seed parameter's largest value


@dataclass(slots=True)
class _Run:
    env: Any
    model: Any
    x: Any
    callback: Any = None


def _env() -> Any:
    import gurobipy

    env = gurobipy.Env(empty=True)
    env.setParam("OutputFlag", 0)
    env.start()
    return env


def one_sided_rows(model: MilpModel) -> tuple[Any, Any, Any]:
    """The rows as (matrix, senses ``=``/``<``/``>``, right-hand sides), a ranged row split
    into its ``<`` and ``>`` halves; rows with no finite side are left out."""
    lower, upper = model.row_lower, model.row_upper
    equal = lower == upper
    has_upper = np.isfinite(upper) & ~equal
    has_lower = np.isfinite(lower) & ~equal
    rows = np.concatenate([np.flatnonzero(equal), np.flatnonzero(has_upper),
                           np.flatnonzero(has_lower)])
    senses = np.array(["="] * int(equal.sum()) + ["<"] * int(has_upper.sum())
                      + [">"] * int(has_lower.sum()))
    rhs = np.concatenate([upper[equal], upper[has_upper], lower[has_lower]])
    return model.A.tocsr()[rows], senses, rhs


GUROBI_STATUS = StatusNames(
    optimal=frozenset({"OPTIMAL"}),
    infeasible=frozenset({"INFEASIBLE", "INF_OR_UNBD", "UNBOUNDED"}),
    limits=frozenset({"TIME_LIMIT", "NODE_LIMIT", "ITERATION_LIMIT", "SOLUTION_LIMIT",
                      "INTERRUPTED", "WORK_LIMIT", "MEM_LIMIT", "USER_OBJ_LIMIT"}),
    time_limit="TIME_LIMIT")
gurobi_status = GUROBI_STATUS.status
"""Our status from Gurobi's status name (``GRB.Status``) and whether it holds a solution."""


@functools.cache
def _status_names() -> dict[int, str]:
    from gurobipy import GRB

    return {getattr(GRB.Status, n): n for n in dir(GRB.Status) if n.isupper()}


class GurobiSolver(CommercialMilp):
    """The canonical MILP through Gurobi."""

    name = "gurobi"
    install_hint = "pip install -e '.[commercial]' (or: pip install gurobipy)"
    packages = ("gurobipy",)
    module = "gurobipy"
    size_limit = SizeLimit("gurobipy's size-limited licence", max_cols=2000, max_rows=2000)

    def version(self) -> str:
        """gurobipy's version (that of the Gurobi library it carries)."""
        import gurobipy

        return "gurobi " + ".".join(str(v) for v in gurobipy.gurobi.version())

    def probe(self, n_cols: int) -> str | None:
        """Solve ``min sum x`` over ``n_cols`` binaries; Gurobi's error, ``None`` on success."""
        import gurobipy

        try:
            with _env() as env, gurobipy.Model(env=env) as model:
                model.addMVar(n_cols, vtype="B", obj=np.ones(n_cols))
                model.optimize()
        except gurobipy.GurobiError as error:
            return f"error {error.errno}: {error}"
        return None

    def is_size_error(self, message: str) -> bool:
        """Gurobi's "model too large for size-limited license" (error 10010)."""
        return message.startswith(f"error {SIZE_ERROR}:")

    def library_size(self, model: MilpModel) -> tuple[int, int]:
        """Rows as Gurobi receives them (a ranged row counts twice) and columns."""
        return one_sided_rows(model)[0].shape[0], model.n_cols

    def _load(self, model: MilpModel) -> _Run:
        import gurobipy

        env = _env()
        grb = gurobipy.Model("aar_opt", env=env)
        x = grb.addMVar(model.n_cols, lb=model.col_lower, ub=model.col_upper, obj=model.c,
                        vtype=np.where(model.integer, "I", "C"))
        matrix, senses, rhs = one_sided_rows(model)
        if matrix.shape[0]:
            grb.addMConstr(matrix, x, senses, rhs)
        return _Run(env, grb, x)

    def _configure(self, handle: _Run, options: SolveOptions, limit_s: float | None) \
            -> dict[str, Any]:
        params = handle.model.Params
        if limit_s is not None:
            params.TimeLimit = float(limit_s)
        params.MIPGap = float(options.gap)
        params.Threads = int(options.threads)
        params.Seed = int(options.seed) % SEED_LIMIT
        return {}

    def _attach(self, handle: _Run, trace: CxTrace) -> None:
        from gurobipy import GRB

        def on_callback(model: Any, where: int) -> None:
            if where == GRB.Callback.MIPSOL:
                trace.incumbent(model.cbGet(GRB.Callback.MIPSOL_OBJ),
                                model.cbGet(GRB.Callback.MIPSOL_OBJBND))
            elif where == GRB.Callback.MIP:
                trace.bound(model.cbGet(GRB.Callback.MIP_OBJBND))

        handle.callback = trace.guarded(on_callback)

    def _optimize(self, handle: _Run) -> None:
        handle.model.optimize(handle.callback)

    def _outcome(self, handle: _Run, options: SolveOptions) -> Outcome:
        grb = handle.model
        name = _status_names().get(grb.Status, str(grb.Status))
        status = gurobi_status(name, grb.SolCount > 0)
        x = np.asarray(handle.x.X) if status.has_schedule else None
        bound = _bound(grb) if status is not Status.INFEASIBLE else math.nan
        message = "" if status in (Status.OPTIMAL, Status.INFEASIBLE) \
            else f"Gurobi stopped: {name}"
        result = Outcome(status=status, x=x, bound_cx=bound, nodes=int(grb.NodeCount),
                         message=message, extra={"gurobi_status": name})
        grb.dispose()
        handle.env.dispose()
        return result


def _bound(grb: Any) -> float:
    """Gurobi's bound on ``c @ x``, NaN when it has none (stopped before the root LP)."""
    import gurobipy

    try:
        return finite_or_nan(float(grb.ObjBound))
    except (gurobipy.GurobiError, AttributeError):
        return math.nan
