"""CBC's log read as a trace: incumbents and bounds with CBC's seconds, bounds kept valid."""

from __future__ import annotations

import math

import pytest

from aar_opt.model import build_model
from aar_opt.options import Objective, SolveOptions
from aar_opt.solvers.cbc_log import cbc_log_recorder, widened_lower
from tests.helpers import GENERATED_PREFIX, problem_of

# lines as CBC 2.10 prints them (a pulp-cbc run on wave n30 k2), with noise between
LOG = "\n".join([
    "Continuous objective value is 56305.9 - 0.01 seconds",
    "Cbc0038I Pass   1: suminf.   14.62157 (88) obj. 59906.3 iterations 180",
    "Cbc0038I Solution found of 81509.2",
    "Cbc0038I Mini branch and bound improved solution from 81509.2 to 58706.2 (2.63 seconds)",
    "Cbc0012I Integer solution of 56310.863 found by feasibility pump after 0 iterations and 0 "
    "nodes (3.01 seconds)",
    "Cbc0010I After 100 nodes, 12 on tree, 56310.863 best solution, best possible 56305.87 "
    "(3.50 seconds)",
    "Cbc0012I Integer solution of 56400 found after 10 iterations and 120 nodes (3.60 seconds)",
    "Cbc0001I Search completed - best objective 56305.86330772849, took 0 iterations and 0 nodes "
    "(3.9 seconds)",
])


def test_rounded_prints_widen_down_by_half_their_last_digit() -> None:
    assert widened_lower("56305.9") == pytest.approx(56305.85)
    assert widened_lower("110597") == pytest.approx(110596.5)
    assert widened_lower("1.25e+06") == pytest.approx(1.245e6)
    with pytest.raises(ValueError, match="'x1' is not a number"):
        widened_lower("x1")


@pytest.mark.parametrize("objective", [Objective.TOTAL_TIME, Objective.MEAN_FUEL], ids=str)
def test_log_replayed_on_cbc_clock_in_the_objectives_sense(objective: Objective) -> None:
    model = build_model(problem_of(f"{GENERATED_PREFIX}wave:4:1:0"),
                        SolveOptions(objective=objective))

    def own(cx: float) -> float:  # c @ x as CBC minimises it, in the objective's units
        return float(model.sense * (cx + model.offset))

    trace = cbc_log_recorder(LOG, model, objective.maximise).finish(math.nan, math.nan, 4.0)
    assert [p.t_s for p in trace] == [0.01, 2.63, 3.01, 3.5, 4.0]
    # the root LP bound 56305.9 is a bound down to 56305.85; the tree's 56305.87 tightens it;
    # the later, worse incumbent 56400 is no improvement
    assert math.isnan(trace[0].incumbent) and trace[0].bound == pytest.approx(own(56305.85))
    assert [p.incumbent for p in trace[1:4]] == pytest.approx(
        [own(58706.2), own(56310.863), own(56310.863)])
    assert trace[3].bound == pytest.approx(own(56305.865))
