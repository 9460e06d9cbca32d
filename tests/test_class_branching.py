"""Branching on class boundaries: every schedule of the classes order is in one of a split's
children, a split cuts the master's mix from both, and a mix that no split cuts from both is
left unsplit."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest

from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.pair_index import pair_index
from aar_opt.slots import Problem
from aar_opt.solvers.bnb import class_branching
from aar_opt.solvers.bnb.capacity_lp import capacity_matrix
from aar_opt.solvers.bnb.chain_ascent import Ascent
from aar_opt.solvers.bnb.class_branching import BranchNode, ClassBranching, split_bans
from aar_opt.solvers.bnb.exact_chain import ClassSetChain
from aar_opt.solvers.bnb.restricted_master import Mix, restricted_master
from aar_opt.solvers.bnb.search import Search
from aar_opt.solvers.run import solve
from tests.helpers import root_ascent

OPTIONS = SolveOptions(objective=Objective.MEAN_FUEL, order=Order.CLASSES)


def _root(name: str) -> tuple[Problem, Search, ClassBranching, Ascent]:
    """The search of ``name`` (classes, mean_fuel, capacity), its branching, and the root's
    ascent from zero multipliers."""
    search, ascent = root_ascent(name)
    problem, root = search.problem, search.open_root
    rows, m = capacity_matrix(problem)
    branching = ClassBranching(problem, search.tables, search.state, root.layout, search.best,
                               root.ascent, rows, m)
    return problem, search, branching, ascent


def _ends(branching: ClassBranching, pairs: list[int]) -> tuple[np.ndarray, np.ndarray]:
    """First and last bucket of each class in the schedule ``pairs``."""
    n = len(branching.layout.members)
    bucket = branching.tables.pair_bucket[pairs]
    first, last = np.full(n, np.iinfo(np.int64).max), np.full(n, -1)
    np.minimum.at(first, branching.pair_class[pairs], bucket)
    np.maximum.at(last, branching.pair_class[pairs], bucket)
    return first, last


def test_every_classes_schedule_keeps_clear_of_one_child() -> None:
    """wave-n50-k1-s0: for every class, bucket and kind of split, each schedule of the
    classes order (the ascent's chains, HiGHS's optimum) avoids the bans of at least one
    child, and some split cuts each of them from one child."""
    problem, _, branching, ascent = _root("wave/medium/wave-n50-k1-s0")
    optimum = solve(problem, "highs", OPTIONS).result
    schedules = [*ascent.schedules, pair_index(problem, optimum.slot).tolist()]
    cut = 0
    buckets = np.unique(branching.tables.pair_bucket).tolist()
    for c in range(len(branching.layout.members)):
        for b in buckets:
            for by_end in (True, False):
                bans = split_bans(branching.pair_class, branching.tables.pair_bucket, c, b,
                                  by_end)
                for pairs in schedules:
                    hit = [bool(out[pairs].any()) for out in bans]
                    assert not all(hit), (c, b, by_end)
                    cut += any(hit)
    assert cut > 0


def test_a_split_cuts_the_mix_from_both_children(monkeypatch: pytest.MonkeyPatch) -> None:
    """wave-n100-k2-s0: a node mixing evenly the chain's optimum without capacity, where a
    class ends in the bucket the next one starts in, and the chain's optimum with that class
    held after the bucket: the split bans one of them in each child."""
    _, search, branching, ascent = _root("wave/medium/wave-n100-k2-s0")
    tb, layout = search.tables, branching.layout
    blind = ascent.schedules[0]  # the chain at zero multipliers: capacity left out
    first, last = _ends(branching, blind)
    shared = np.flatnonzero(first[1:] == last[:-1])
    assert len(shared)
    c = int(shared[0])
    b = int(last[c])
    held = search.state.with_bans((branching.pair_class == c) & (tb.pair_bucket <= b))
    chain = ClassSetChain(tb, held, layout)
    chain.deadline = math.inf
    _, later = chain.root()
    assert later is not None and _ends(branching, later)[1][c] > b
    node = BranchNode(np.zeros(len(tb.cost), dtype=bool), search.state,
                 Ascent(ascent.value, ascent.bound, ascent.chain, ascent.lam, [blind, later]))
    search.best.pairs = None  # the node's two schedules alone
    monkeypatch.setattr(class_branching, "restricted_master", lambda tables, rows, m, found:
                        Mix(np.full(len(found), 0.5), 0.0, True))
    split = branching._split(node)
    assert split is not None
    hits = [[bool(out[pairs].any()) for out in split] for pairs in (blind, later)]
    assert sorted(hits) == [[False, True], [True, False]]


def test_a_mix_no_split_cuts_from_both_children_is_left_unsplit() -> None:
    """wave-n100-k2-s0: every split of every class at every bucket keeps all of the
    master's mix of the ascent's schedules in one child or the other (they differ within the
    classes' windows, or where one child holds both): the branching bounds no node and
    returns the root's bound."""
    _, search, branching, ascent = _root("wave/medium/wave-n100-k2-s0")
    assert search.best.pairs is not None
    schedules = [*ascent.schedules, list(search.best.pairs)]
    weights = restricted_master(branching.tables, branching.rows, branching.m, schedules).weights
    mix = [pairs for pairs, w in zip(schedules, weights, strict=True) if w > 1e-9]
    assert len(mix) > 1
    for c in range(len(branching.layout.members)):
        for b in np.unique(branching.tables.pair_bucket).tolist():
            for by_end in (True, False):
                bans = split_bans(branching.pair_class, branching.tables.pair_bucket, c, b,
                                  by_end)
                assert any(not any(out[pairs].any() for pairs in mix) for out in bans)
    value = branching.run(ascent, time.perf_counter() + 10)
    assert branching.nodes == 0 and value == ascent.value and math.isfinite(value)


def test_a_child_without_any_schedule_has_an_infinite_bound() -> None:
    """wave-n50-k1-s0: a child that bans every pair of one receiver holds no schedule: its
    bound is infinite (it is pruned), not a chain out of time."""
    problem, search, branching, ascent = _root("wave/medium/wave-n50-k1-s0")
    root = BranchNode(np.zeros(len(search.tables.cost), dtype=bool), search.state, ascent)
    out = problem.pairs.receiver == 0
    child = branching._child(root, out, time.perf_counter() + 30)
    assert child is not None and child.ascent.value == math.inf
