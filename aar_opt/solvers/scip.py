"""SCIP through PySCIPOpt (``scip``): the canonical model, traced by SCIP's events.

The model goes in as one variable per column and one ranged linear constraint per row, the
coefficients added column by column from the sparse matrix (one call per nonzero, faster than
building a PySCIPOpt expression per row). Options: ``time_limit_s`` → ``limits/time``,
``gap`` → ``limits/gap``, ``seed`` → ``randomization/randomseedshift``. SCIP's branch and
bound is sequential: ``threads`` is not used (the result says ``threads_used: 1``); SCIP's
concurrent mode races differently configured solvers, which is another method.

An event handler records each new incumbent (``BESTSOLFOUND``) and the dual bound when it
improves (``DUALBOUNDIMPROVED``, throttled by the recorder). Inside the best-solution event
SCIP's primal bound still holds the previous incumbent, so the new objective is read from the
best solution itself.
"""

from __future__ import annotations

import functools
import math
from typing import Any

import numpy as np

from aar_opt.model import MilpModel
from aar_opt.options import SolveOptions
from aar_opt.solvers.base import Status
from aar_opt.solvers.callback_milp import CallbackMilp, CxTrace, Outcome, finite_or_nan
from aar_opt.solvers.milp_result import StatusNames

SEED_LIMIT = 2**31 - 1  # randomization/randomseedshift is a C int

SCIP_STATUS = StatusNames(
    optimal=frozenset({"optimal", "gaplimit"}),  # gaplimit: stopped at the requested gap
    infeasible=frozenset({"infeasible", "inforunbd", "unbounded"}),
    limits=frozenset({"timelimit", "nodelimit", "totalnodelimit", "stallnodelimit",
                      "memlimit", "sollimit", "bestsollimit", "restartlimit",
                      "userinterrupt", "primallimit", "duallimit"}),
    time_limit="timelimit")
scip_status = SCIP_STATUS.status
"""Our status from SCIP's status name and whether SCIP holds a feasible solution."""


@functools.cache
def _version() -> str:
    import pyscipopt

    scip = pyscipopt.Model()
    return (f"scip {scip.getMajorVersion()}.{scip.getMinorVersion()}.{scip.getTechVersion()} "
            f"(pyscipopt {pyscipopt.__version__})")


def _bound_or_none(value: float) -> float | None:
    """A column or row bound for PySCIPOpt (``None`` for an infinite one)."""
    return value if math.isfinite(value) else None


def scip_model(model: MilpModel) -> tuple[Any, list[Any]]:
    """A silent ``pyscipopt.Model`` minimising ``c @ x`` over ``model``, and its variables."""
    import pyscipopt

    scip = pyscipopt.Model("aar_opt")
    scip.hideOutput()
    columns = [
        scip.addVar(vtype="I" if integer else "C", lb=_bound_or_none(lower),
                    ub=_bound_or_none(upper), obj=cost)
        for integer, lower, upper, cost in zip(
            model.integer.tolist(), model.col_lower.tolist(), model.col_upper.tolist(),
            model.c.tolist(), strict=True)
    ]
    rows = [
        scip.addCons(pyscipopt.scip.ExprCons(pyscipopt.Expr(), _bound_or_none(lower),
                                             _bound_or_none(upper)))
        for lower, upper in zip(model.row_lower.tolist(), model.row_upper.tolist(),
                                strict=True)
    ]
    coo = model.A.tocoo()
    for i, j, value in zip(coo.row.tolist(), coo.col.tolist(), coo.data.tolist(), strict=True):
        scip.addCoefLinear(rows[i], columns[j], value)
    return scip, columns


class ScipSolver(CallbackMilp):
    """The canonical MILP through PySCIPOpt (SCIP bundled in its wheels)."""

    name = "scip"
    install_hint = "pip install 'pyscipopt>=5,<7'"
    packages = ("pyscipopt",)
    module = "pyscipopt"

    def version(self) -> str:
        """The version of the SCIP that PySCIPOpt carries, and PySCIPOpt's."""
        return _version()

    def _load(self, model: MilpModel) -> tuple[Any, list[Any]]:
        return scip_model(model)

    def _configure(self, handle: tuple[Any, list[Any]], options: SolveOptions,
                   limit_s: float | None) -> dict[str, Any]:
        scip, _ = handle
        if limit_s is not None:
            scip.setParam("limits/time", float(limit_s))
        scip.setParam("limits/gap", float(options.gap))
        scip.setParam("randomization/randomseedshift", int(options.seed) % SEED_LIMIT)
        return {"threads_used": 1}

    def _attach(self, handle: tuple[Any, list[Any]], trace: CxTrace) -> None:
        from pyscipopt import SCIP_EVENTTYPE

        scip, _ = handle

        def on_event(model: Any, event: Any) -> None:
            if event.getType() == SCIP_EVENTTYPE.BESTSOLFOUND:
                trace.incumbent(model.getSolObjVal(model.getBestSol()), model.getDualbound())
            else:
                trace.bound(model.getDualbound())

        scip.attachEventHandlerCallback(
            trace.guarded(on_event),
            [SCIP_EVENTTYPE.BESTSOLFOUND, SCIP_EVENTTYPE.DUALBOUNDIMPROVED], name="aar_trace")

    def _optimize(self, handle: tuple[Any, list[Any]]) -> None:
        handle[0].optimize()

    def _outcome(self, handle: tuple[Any, list[Any]], options: SolveOptions) -> Outcome:
        scip, columns = handle
        name = str(scip.getStatus())
        best = scip.getBestSol() if scip.getNSols() > 0 else None
        status = scip_status(name, best is not None)
        x = None
        if status.has_schedule:
            x = np.array([scip.getSolVal(best, column) for column in columns])
        message = "" if status is Status.OPTIMAL or status is Status.INFEASIBLE \
            else f"SCIP stopped: {name}"
        bound = finite_or_nan(scip.getDualbound()) if status is not Status.INFEASIBLE \
            else math.nan
        return Outcome(status=status, x=x, bound_cx=bound, nodes=int(scip.getNTotalNodes()),
                       message=message, extra={"scip_status": name})
