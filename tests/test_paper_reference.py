"""The paper's scenario (11 receivers, one tanker) by brute force in the fixed order.

:func:`tests.brute_force.fixed_order` enumerates only the assignments that meet the fixed
order (12,376 of them here), so the brute force reaches the paper's scenario there: it
agrees with the full enumeration on tiny instances, and on ``paper-n11-k1-s0`` with the
optima that every other exact solver of the reference benchmark published
(``results/reference/runs.csv``). The paper-scenario tests of ``tests/test_highs.py``
compare with it.
"""

from __future__ import annotations

import csv
import math

import pytest

from aar_opt.options import Objective, Order
from tests.brute_force import fixed_order
from tests.helpers import REPO, approx, brute_optima, problem_of

PAPER = str(REPO / "instances/paper/paper-n11-k1-s0.json")
RUNS = REPO / "results" / "reference" / "runs.csv"
# capacity binds in the fixed order on these (tests/test_highs.py, tests/test_milp_frontends.py)
TINY = ["generate:tight:5:1:1", "generate:wave:4:1:3", "generate:tight:7:2:5"]


@pytest.mark.parametrize("capacity", [True, False])
@pytest.mark.parametrize("source", TINY)
def test_the_fixed_order_enumeration_is_the_brute_force(source: str, capacity: bool) -> None:
    """Every objective's fixed-order optimum, with and without capacity, as the enumeration
    of every assignment finds it."""
    assert fixed_order(problem_of(source)).optima(Order.FIXED, capacity) == brute_optima(
        source, Order.FIXED, capacity)


def _published(capacity: bool) -> dict[str, float]:
    """The optimal total_time of paper-n11-k1-s0 in the fixed order by each solver but
    HiGHS and its front ends."""
    with RUNS.open(newline="") as file:
        return {row["solver"]: float(row["objective"]) for row in csv.DictReader(file)
                if row["instance_name"] == "paper-n11-k1-s0" and row["status"] == "optimal"
                and row["objective_kind"] == "total_time" and row["order"] == "fixed"
                and row["capacity"] == str(capacity) and "highs" not in row["solver"]}


@pytest.mark.parametrize(("capacity", "seconds"), [(True, 40_005.299445), (False, 39_605.246451)])
def test_paper_scenario_is_the_published_optimum(capacity: bool, seconds: float) -> None:
    """total_time, fixed order: 40,005.3 s with capacity and 39,605.2 s without, as bnb,
    CPLEX, Gurobi, Xpress and SCIP published; 12,376 assignments meet the order."""
    brute = fixed_order(problem_of(PAPER))
    assert len(brute.rows) == 12_376
    optimum = brute.optima(Order.FIXED, capacity)
    published = _published(capacity)
    assert {"bnb", "cplex", "gurobi", "xpress", "scip"} <= set(published)
    total = optimum[Objective.TOTAL_TIME]
    assert total is not None and total == pytest.approx(seconds, abs=1e-6)
    for solver, value in published.items():
        assert total == approx(value), solver
    assert all(value is not None and math.isfinite(value) for value in optimum.values())
