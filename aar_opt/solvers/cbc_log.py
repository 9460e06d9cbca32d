"""CBC's incumbents and bounds over time, read from its log (the anytime trace of ``pulp-cbc``).

CBC prints each new incumbent with the seconds since it started ("Cbc0012I Integer solution
of X found ... (T seconds)", "Cbc0038I ... improved solution from Y to X (T seconds)"), its
root LP value ("Continuous objective value is X - T seconds") and, during the tree search,
its bound ("Cbc0010I After N nodes, K on tree, X best solution, best possible Y (T
seconds)"). Values are on the model CBC minimises (``c @ x``), printed rounded: a bound is
widened by half its last printed digit so that it stays valid.
"""

from __future__ import annotations

import re
from decimal import Decimal, InvalidOperation

from aar_opt.model import MilpModel
from aar_opt.solvers.milp_result import reported_bound
from aar_opt.solvers.trace import TraceRecorder

_NUMBER = r"([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)"
_INCUMBENT = re.compile(
    rf"(?:Integer solution of {_NUMBER} found|improved solution from \S+ to {_NUMBER})"
    rf".*?\({_NUMBER} seconds\)")
_TREE_BOUND = re.compile(rf"best possible {_NUMBER} \({_NUMBER} seconds\)")
_ROOT_BOUND = re.compile(rf"^Continuous objective value is {_NUMBER} - {_NUMBER} seconds")


def widened_lower(text: str) -> float:
    """The least value that CBC's rounded print ``text`` can stand for (half its last digit
    below it)."""
    try:
        exponent = Decimal(text).as_tuple().exponent
    except InvalidOperation as error:
        raise ValueError(f"CBC log number {text!r} is not a number") from error
    half = 0.5 * 10.0 ** int(exponent) if isinstance(exponent, int) else 0.0
    return float(text) - half


def cbc_log_recorder(log: str, model: MilpModel, maximise: bool) -> TraceRecorder:
    """A recorder holding the incumbents and bounds of CBC's ``log``, each at the seconds the
    line gives (CBC's clock), in the objective's own units and sense (``maximise``)."""
    now = 0.0

    def clock() -> float:
        return now

    recorder = TraceRecorder(maximise, clock=clock)
    for line in log.splitlines():
        if found := _INCUMBENT.search(line):
            now = float(found.group(3))
            recorder.incumbent(reported_bound(model, float(found.group(1) or found.group(2))))
        elif found := _TREE_BOUND.search(line) or _ROOT_BOUND.search(line):
            now = float(found.group(2))
            recorder.bound(reported_bound(model, widened_lower(found.group(1))))
    return recorder
