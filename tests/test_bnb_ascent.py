"""The one subgradient ascent of ``bnb`` (:mod:`aar_opt.solvers.bnb.subgradient`) under each
bound's rule gives the bounds of the four ascents it replaced: the values below are theirs,
on the same instances from the greedy's incumbent, run to their step limits."""

from __future__ import annotations

import math

import numpy as np
import pytest

from aar_opt.generate import generate
from aar_opt.instance_format import load_instance
from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.slots import build_problem
from aar_opt.solvers.bnb.capacity_lp import capacity_matrix
from aar_opt.solvers.bnb.plan import Found
from aar_opt.solvers.bnb.search import Search
from aar_opt.solvers.bnb.subgradient import AscentRule, ascend
from tests.helpers import REPO

REPRODUCED_RTOL = 1e-12  # the same steps in the same order: equal up to rounding
MEDIUM = REPO / "instances"


def _search(name: str, objective: Objective, order: Order, capacity: bool = True) -> Search:
    """The search of ``instances/<name>.json`` with the greedy's incumbent."""
    search = Search(build_problem(load_instance(MEDIUM / f"{name}.json")),
                    SolveOptions(objective=objective, order=order, capacity=capacity))
    search.greedy(search.root, math.inf)
    return search


@pytest.mark.parametrize(("name", "capacity", "value", "step"), [
    ("wave/medium/wave-n50-k1-s0", True, -1128.473614162507, 68),
    ("wave/medium/wave-n50-k1-s0", False, -1132.0223847332961, 0),
    ("wave/medium/wave-n100-k2-s0", True, -1180.7575081294622, 97),
    ("wave/medium/wave-n100-k2-s0", False, -1181.0036592308893, 96),
    ("tight/medium/tight-n50-k1-s0", True, -779.8131954396331, 100),
])
def test_bucket_relaxation(name: str, capacity: bool, value: float, step: int) -> None:
    """The fixed order's bucket relaxation, mean_fuel: its bound and the step it came at."""
    search = _search(name, Objective.MEAN_FUEL, Order.FIXED, capacity)
    assert search.fixed is not None
    found = search.fixed.bucket_lagrangian(search.root, math.inf)
    assert isinstance(found, Found) and found.lag is not None
    assert found.bound == pytest.approx(value, rel=REPRODUCED_RTOL)
    assert found.lag.iterations == step


@pytest.mark.parametrize(("name", "value"), [
    ("wave/medium/wave-n50-k1-s0", -1128.473613250082),
    ("wave/medium/wave-n100-k2-s0", -1179.1470713232468),
    ("tight/medium/tight-n50-k1-s0", -779.5071344561795),
])
def test_priced_sequence(name: str, value: float) -> None:
    """The fixed order's priced sequence DP, mean_fuel with capacity."""
    search = _search(name, Objective.MEAN_FUEL, Order.FIXED)
    assert search.fixed is not None
    found = search.fixed.priced_sequence(search.root, math.inf)
    assert isinstance(found, Found)
    assert found.bound == pytest.approx(value, rel=REPRODUCED_RTOL)


@pytest.mark.parametrize(("name", "value", "chains"), [
    ("wave/medium/wave-n50-k1-s0", -1141.806140148915, 3),
    ("wave/medium/wave-n100-k2-s0", -1186.201584843208, 60),
])
def test_class_chain_ascent(name: str, value: float, chains: int) -> None:
    """The ascent over the exact class chain from zero, classes order, mean_fuel with
    capacity: its bound and the chains it solved."""
    search = _search(name, Objective.MEAN_FUEL, Order.CLASSES)
    assert search.open_root is not None
    rows, m = capacity_matrix(search.problem)
    found = search.open_root.ascent.run(rows, m, np.zeros(rows.shape[0]), search.state,
                                        math.inf, math.inf)
    assert found is not None
    assert found.value == pytest.approx(value, rel=REPRODUCED_RTOL)
    assert len(found.schedules) == chains


@pytest.mark.parametrize(("n", "k", "seed", "level", "banned"), [
    (20, 1, 0, 9201.209671157989, 155), (30, 2, 2, 7600.999293565296, 470)])
def test_bottleneck_proof(n: int, k: int, seed: int, level: float, banned: int) -> None:
    """The Lagrangian proof of the bottleneck incumbent, classes order, makespan with
    capacity: the level it proves and the pairs it bans."""
    problem = build_problem(generate("wave", n, k, seed).instance)
    search = Search(problem, SolveOptions(objective=Objective.MAKESPAN, order=Order.CLASSES))
    search.greedy(search.root, math.inf)
    assert search.open_root is not None
    found = search.open_root.level_proof(search.root, math.inf)
    assert found.bans is not None
    assert found.bound == pytest.approx(level, rel=REPRODUCED_RTOL)
    assert int(found.bans.sum()) == banned


def test_a_polyak_ascent_on_a_one_dimensional_dual() -> None:
    """The dual of min 1 - 2x subject to x <= 1/2, x in {0, 1}: L(lam) = min over x of
    1 - 2x + lam (x - 1/2), whose maximum, 0 at lam = 2 (where both x tie), Polyak steps
    towards the goal 0 reach."""

    def evaluate(lam: np.ndarray) -> tuple[float, np.ndarray, int]:
        value0, value1 = -0.5 * lam[0] + 1.0, 0.5 * lam[0] - 1.0
        x = 0 if value0 <= value1 else 1
        return min(value0, value1), np.array([x - 0.5]), x

    found = ascend(np.zeros(1), evaluate, AscentRule(rounds=50, stall=3),
                   goal=lambda _, __: 0.0)
    assert found is not None
    assert found.value == pytest.approx(0.0, abs=1e-9)
    assert found.lam[0] == pytest.approx(2.0, abs=1e-9)
