"""SCIP's incumbents and bounds over time, read from its log (the trace of ``ortools-scip``).

After presolve SCIP prints a table with a header row naming its columns; each row starts with
the solving time ("0.4s", "1.5m", "2.0h"), preceded by a letter or ``*`` when the row reports a
new incumbent, and holds the ``dualbound`` and ``primalbound`` ("--" when none), printed with
seven significant digits on the model SCIP minimises (``c @ x``). A bound is widened by half
its last printed digit so that it stays valid.
"""

from __future__ import annotations

import math

from aar_opt.model import MilpModel
from aar_opt.solvers.cbc_log import widened_lower
from aar_opt.solvers.milp_result import reported_bound
from aar_opt.solvers.trace import TraceRecorder

_UNIT_S = {"s": 1.0, "m": 60.0, "h": 3600.0, "d": 86400.0}


def scip_seconds(text: str) -> float:
    """Seconds of a SCIP time cell ("0.4s", "12s", "1.5m", "2.0h")."""
    text = text.strip()
    if not text or text[-1] not in _UNIT_S:
        raise ValueError(f"SCIP log time {text!r} has no unit (s, m, h or d)")
    return float(text[:-1]) * _UNIT_S[text[-1]]


def scip_log_recorder(log: str, model: MilpModel, maximise: bool) -> TraceRecorder:
    """A recorder holding the incumbents and bounds of SCIP's ``log``, each at the seconds its
    row gives, in the objective's own units and sense (``maximise``)."""
    now = 0.0

    def clock() -> float:
        return now

    recorder = TraceRecorder(maximise, clock=clock)
    columns: list[str] = []
    for line in log.splitlines():
        cells = [cell.strip() for cell in line.split("|")]
        if len(cells) < 3:
            continue
        if cells[0] == "time":
            columns = cells
            continue
        if not columns or len(cells) != len(columns):
            continue
        time_cell = cells[0].split()[-1] if cells[0] else ""
        try:
            now = scip_seconds(time_cell)
        except ValueError:
            continue
        row = dict(zip(columns, cells, strict=True))
        primal, dual = row.get("primalbound", "--"), row.get("dualbound", "--")
        bound = reported_bound(model, widened_lower(dual)) if _number(dual) else math.nan
        if _number(primal):
            recorder.incumbent(reported_bound(model, float(primal)), bound)
        else:
            recorder.bound(bound)
    return recorder


def _number(cell: str) -> bool:
    """True when a table cell holds a finite number."""
    try:
        return math.isfinite(float(cell))
    except ValueError:
        return False
