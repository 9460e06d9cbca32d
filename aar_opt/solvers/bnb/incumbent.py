"""Incumbent heuristics: one pair per receiver in sequence order (a schedule in sequence
order meets every order mode's constraint).

The greedy gives each receiver its earliest pair that fits; a relaxation's optimum that meets
every constraint is offered as it is (:func:`offer`; in the free order the assignment of an
LP's priced costs, :func:`offer_assignment`); ``classes`` and ``free`` follow an LP
solution where one is known (:func:`take_guided`), and start from the ``fixed`` search's best
schedule (:func:`warm_start`).
"""

from __future__ import annotations

import dataclasses
import time
from bisect import bisect_left
from collections.abc import Callable
from typing import Protocol

import numpy as np

from aar_opt.options import Order, SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.open_order import ClassLayout
from aar_opt.solvers.bnb.tables import FloatArray, Tables
from aar_opt.solvers.bnb.tree import Incumbent
from aar_opt.solvers.matching import matched_edges, min_cost_full_matching

WARM_START_SHARE = 0.25  # of the time left, for the fixed-order search of a warm start
WARM_START_S = 10.0  # most seconds of a warm start: past it the own search pays more
CLASSES_WARM_SHARE = 0.4  # of the time left, uncapped, for the warm start of the classes
# order with capacity: there the fixed order's optimum is often the classes optimum, which
# the root's bound then proves


def take(tables: Tables, state: Occupancy, sequence: list[int], best: Incumbent,
         choose: Callable[[int, int, int], int]) -> None:
    """Offer one pair per receiver in ``sequence`` order to ``best``.

    ``choose(position, receiver, bucket of the previous pair)`` gives a pair that fits, or
    -1 (then nothing is offered). ``state`` is as before on return."""
    tb = tables
    path: list[int] = []
    t, cost = 0, tb.empty
    for d, i in enumerate(sequence):
        e = choose(d, i, t)
        if e < 0:
            break
        state.apply(e)
        path.append(e)
        t = tb.bucket[e]
        cost = tb.combine(cost, tb.cost[e])
    if len(path) == tb.n:
        best.offer(cost, list(path))
    for e in reversed(path):
        state.undo(e)


def greedy(problem: Problem, tables: Tables, state: Occupancy, best: Incumbent) -> None:
    """Each receiver in sequence order takes its earliest pair that fits (slot, capacity)."""
    tb = tables

    def earliest(_: int, i: int, t: int) -> int:
        hi = tb.start[i + 1]
        return next((e for e in range(bisect_left(tb.bucket, t, tb.start[i], hi), hi)
                     if state.fits(e)), -1)

    take(tables, state, problem.sequence.tolist(), best, earliest)


def offer(tables: Tables, state: Occupancy, best: Incumbent, pairs: list[int]) -> None:
    """Offer ``pairs`` (one per receiver, an order constraint already met) if all fit."""
    take(tables, state, list(range(len(pairs))), best,
         lambda d, _, __: pairs[d] if state.fits(pairs[d]) else -1)


def offer_assignment(problem: Problem, tables: Tables, state: Occupancy, best: Incumbent,
                     pair_cost: FloatArray) -> None:
    """Offer the least-``pair_cost`` assignment of the receivers to distinct slots over the
    pairs not banned, if it meets capacity (a schedule of the free order only). On the LP's
    priced costs it is an optimum of the free order with capacity whenever it meets it."""
    alive = np.flatnonzero(state.alive())
    receiver = problem.pairs.receiver[alive]
    slots, column = np.unique(problem.pairs.slot[alive], return_inverse=True)
    matched = min_cost_full_matching(receiver, column, pair_cost[alive],
                                     (problem.n_receivers, len(slots)))
    if matched is None:
        return
    chosen = alive[matched_edges(receiver, column, matched, len(slots))]
    offer(tables, state, best, chosen.tolist())


def take_guided(tables: Tables, state: Occupancy, layout: ClassLayout, best: Incumbent,
                preferred: list[int], rank: list[float]) -> None:
    """Offer a schedule of the ``classes`` / ``free`` orders: each receiver in branching
    order takes its ``preferred`` pair if it fits, else its fitting pair of least ``rank``;
    in the classes order no earlier than the last bucket of the earlier classes."""
    tb = tables
    path: list[int] = []
    cost = tb.empty
    floor = top = 0
    current = -1
    for i in layout.order:
        if layout.class_of[i] != current:
            current, floor = layout.class_of[i], top
        hi = tb.start[i + 1]
        lo = bisect_left(tb.bucket, floor, tb.start[i], hi)
        e = preferred[i]
        if not (lo <= e < hi and state.fits(e)):
            fitting = [f for f in range(lo, hi) if state.fits(f)]
            if not fitting:
                break
            e = min(fitting, key=rank.__getitem__)
        state.apply(e)
        path.append(e)
        top = max(top, tb.bucket[e])
        cost = tb.combine(cost, tb.cost[e])
    if len(path) == tb.n:
        best.offer(cost, list(path))
    for e in reversed(path):
        state.undo(e)


class Run(Protocol):
    """A search that runs to a deadline and keeps its incumbent and node count."""

    best: Incumbent

    @property
    def nodes(self) -> int:
        """Nodes explored."""
        ...

    def run(self, deadline: float) -> float:
        """Search until done or past ``deadline`` (perf_counter s); the root bound."""
        ...


def warm_start(problem: Problem, options: SolveOptions, deadline: float, best: Incumbent,
               search: Callable[[Problem, SolveOptions], Run], share: float = WARM_START_SHARE,
               most_s: float = WARM_START_S) -> int:
    """Offer the best schedule of a fixed-order ``search`` (built and run within a ``share``
    of the time left, at most ``most_s`` seconds); its node count."""
    now = time.perf_counter()
    fixed = search(problem, dataclasses.replace(options, order=Order.FIXED))
    fixed.run(now + min(share * (deadline - now), most_s))
    if fixed.best.pairs is not None:
        best.offer(fixed.best.value, fixed.best.pairs)
    return fixed.nodes
