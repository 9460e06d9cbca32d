"""The classes order's incumbents from the free order's LP held to class windows."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from aar_opt.instance_format import load_instance
from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.slots import build_problem
from aar_opt.solvers.base import Status, schedule_from_slots
from aar_opt.solvers.bnb.search import Search
from aar_opt.solvers.run import solve
from aar_opt.validate import validate
from tests.helpers import agree

INSTANCES = Path(__file__).parent.parent / "instances"


@pytest.mark.parametrize("objective", [Objective.TOTAL_TIME, Objective.MEAN_FUEL])
def test_the_windows_of_an_optimum_give_that_optimum(objective: Objective) -> None:
    """wave-n50-k1-s0, classes order with capacity (which binds there): from no incumbent,
    the windows of HiGHS's optimal schedule give a schedule of the same value, which the
    validator passes; those of the optimum without capacity admit no schedule with
    capacity (its LP is infeasible), and nothing is offered."""
    problem = build_problem(load_instance(INSTANCES / "wave" / "medium" / "wave-n50-k1-s0.json"))
    options = SolveOptions(objective=objective, order=Order.CLASSES)
    optimum = solve(problem, "highs", options).result
    blind = solve(problem, "bnb", SolveOptions(objective=objective, order=Order.CLASSES,
                                               capacity=False)).result
    assert optimum.status is Status.OPTIMAL and blind.status is Status.OPTIMAL
    assert not agree(blind.objective, optimum.objective)
    for result in (optimum, blind):
        assert result.slot is not None
        pairs = [int(np.flatnonzero((problem.pairs.receiver == i)
                                    & (problem.pairs.slot == s))[0])
                 for i, s in enumerate(result.slot.tolist())]
        search = Search(problem, options)
        windows = search.open_root.windows
        assert windows is not None
        windows.offer(pairs, float("inf"))
        if result is blind:
            assert search.best.pairs is None
            continue
        assert search.best.pairs is not None
        slot = problem.pairs.slot[search.best.pairs]
        verdict = validate(problem.instance, schedule_from_slots(problem, slot), Order.CLASSES)
        assert verdict.valid, verdict.violations
        assert verdict.objectives is not None
        assert agree(verdict.objectives.value(objective), optimum.objective)
