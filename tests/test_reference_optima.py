"""The published optima of ``results/reference/`` hold against today's code.

``results/reference/runs.csv`` is the reference benchmark's store as a table. For every
problem of its small instances (at most :data:`SMALL_N` receivers: each instance file with
one objective, order, capacity and sequencing setting), the stored ``optimal`` runs agree
with each other within the suite's 1e-5, were made on the instance file as it is today (its
content hash), and HiGHS, solving that problem again now, proves the same optimum.
"""

from __future__ import annotations

import csv
import math
from collections import defaultdict
from functools import cache

import pytest

from aar_opt.bench.record import instance_hash
from aar_opt.instance_format import load_instance
from aar_opt.options import Objective, Order, Sequencing, SolveOptions
from aar_opt.slots import build_problem
from aar_opt.solvers.base import Status
from aar_opt.solvers.run import solve
from tests.helpers import REPO

RUNS = REPO / "results" / "reference" / "runs.csv"
SMALL_N = 12  # the small and paper sets (7 to 12 receivers); HiGHS proves each in a second
RTOL = 1e-5  # SPEC §6: optima compared at 1e-5
SOLVER = "highs"

Problem = tuple[str, str, str, str, str]  # source, objective, order, capacity, sequencing


@cache
def _published() -> dict[Problem, list[tuple[str, float, str]]]:
    """The optimal runs of each small problem: (solver, objective, instance hash)."""
    found: dict[Problem, list[tuple[str, float, str]]] = defaultdict(list)
    with RUNS.open(newline="") as file:
        for row in csv.DictReader(file):
            if row["status"] == "optimal" and int(row["n_receivers"]) <= SMALL_N:
                key = (row["source"], row["objective_kind"], row["order"], row["capacity"],
                       row["sequencing"])
                found[key].append((row["solver"], float(row["objective"]),
                                   row["instance_sha"]))
    return dict(found)


PROBLEMS = sorted(_published())


def test_the_small_problems_are_there() -> None:
    # 7 instance files (the paper scenario and six of the small set) in 3 settings
    assert len(PROBLEMS) == 21
    assert {key[1:] for key in PROBLEMS} == {
        ("total_time", "fixed", "True", "disaggregated"),
        ("total_time", "fixed", "False", "disaggregated"),
        ("total_time", "free", "False", "disaggregated")}


@pytest.mark.parametrize("key", PROBLEMS, ids=["-".join(k[:4]) for k in PROBLEMS])
def test_published_optimum_is_todays(key: Problem) -> None:
    source, objective, order, capacity, sequencing = key
    runs = _published()[key]
    published = runs[0][1]
    apart = [(solver, value) for solver, value, _ in runs
             if not math.isclose(value, published, rel_tol=RTOL)]
    assert not apart, (key, published, apart)
    instance = load_instance(REPO / source)
    assert {sha for _, _, sha in runs} == {instance_hash(instance)}, (
        f"{source} changed since the reference runs")
    options = SolveOptions(objective=Objective(objective), order=Order(order),
                           capacity=capacity == "True", sequencing=Sequencing(sequencing))
    result = solve(build_problem(instance), SOLVER, options).result
    assert result.status is Status.OPTIMAL, result.message
    assert result.objective == pytest.approx(published, rel=RTOL), (key, runs)
