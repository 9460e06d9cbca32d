"""Incumbent heuristics: one pair per receiver in sequence order (a schedule in sequence
order meets every order mode's constraint).

The greedy gives each receiver its earliest pair that fits; a relaxation's optimum that meets
every constraint is offered as it is (:func:`offer`), and in the ``classes`` and ``free``
orders one that overfills a queue is mended by moving holders (:func:`repair`; in the free
order the assignment of an LP's priced costs, :func:`offer_assignment`); ``classes`` and
``free`` follow an LP solution where one is known (:func:`take_guided`), and start from the
``fixed`` search's best schedule (:func:`warm_start`).
"""

from __future__ import annotations

import dataclasses
import time
from bisect import bisect_left, bisect_right
from collections.abc import Callable
from typing import Protocol

import numpy as np

from aar_opt.options import Order, SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.open_order import ClassLayout
from aar_opt.solvers.bnb.tables import INF, FloatArray, Tables
from aar_opt.solvers.bnb.tree import Incumbent
from aar_opt.solvers.matching import matched_edges, min_cost_full_matching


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


def offer_assignment(problem: Problem, tables: Tables, state: Occupancy, layout: ClassLayout,
                     best: Incumbent, pair_cost: FloatArray, stop: float = INF) -> None:
    """Offer the least-``pair_cost`` assignment of the receivers to distinct slots over the
    pairs not banned, with capacity mended by ``stop`` (perf_counter s; :func:`repair`; a
    schedule of the free order only). On the LP's priced costs it is an optimum of the free
    order with capacity whenever it meets it."""
    alive = np.flatnonzero(state.alive())
    receiver = problem.pairs.receiver[alive]
    slots, column = np.unique(problem.pairs.slot[alive], return_inverse=True)
    matched = min_cost_full_matching(receiver, column, pair_cost[alive],
                                     (problem.n_receivers, len(slots)))
    if matched is None:
        return
    chosen = alive[matched_edges(receiver, column, matched, len(slots))]
    repair(tables, state, layout, best, chosen.tolist(), stop)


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


def repair(tables: Tables, state: Occupancy, layout: ClassLayout, best: Incumbent,
           pairs: list[int], stop: float = INF) -> None:
    """Offer ``pairs`` (one per receiver on distinct slots, keeping the order of ``layout``)
    with queue capacity mended by moves.

    While a queue pass holds more than ``m``, the move of least cost that takes one of its
    holders off it is made: the holder to a pair that fits with every other receiver in
    place (a free slot, no pass it holds through at ``m``), or to the slot of another
    receiver, which then moves to a pair that fits. Each moved receiver keeps the classes
    order (a bucket from the last of the class before to the first of the class after). A
    move lowers the overfill and adds none; nothing is offered when a pass cannot be mended,
    or not by ``stop`` (perf_counter s: a move scans every holder's pairs and those of the
    receivers on their slots, and 5,000 x 32 can need minutes of them).
    """
    tb = tables
    chosen = {bisect_right(tb.start, e) - 1: e for e in pairs}
    for e in pairs:
        state.apply(e)
    mended = True
    while mended and (over := _overfilled(state)) >= 0:
        moves = (_cheapest_moves(tb, state, layout, chosen, over)
                 if time.perf_counter() < stop else None)
        mended = moves is not None
        for i, f in moves or ():
            state.undo(chosen[i])
            chosen[i] = f
        for _, f in moves or ():
            state.apply(f)
    for e in chosen.values():
        state.undo(e)
    if mended:
        offer(tables, state, best, list(chosen.values()))


def _overfilled(state: Occupancy) -> int:
    """The first flat queue pass holding more than ``m`` (-1: none, or capacity off)."""
    if state.occ is None:
        return -1
    return next((q for q, held in enumerate(state.occ) if held > state.capacity), -1)


def _in_order(tables: Tables, layout: ClassLayout, chosen: dict[int, int], i: int) -> bool:
    """True when receiver ``i``'s pair keeps the classes order with the classes next to its
    own (a bucket from the last of the class before to the first of the class after)."""
    if not layout.ordered:
        return True
    bucket, c, members = tables.bucket, layout.class_of[i], layout.members
    b = bucket[chosen[i]]
    return ((c == 0 or all(bucket[chosen[j]] <= b for j in members[c - 1]))
            and (c + 1 == len(members) or all(bucket[chosen[j]] >= b for j in members[c + 1])))


def _cheapest_moves(tables: Tables, state: Occupancy, layout: ClassLayout,
                    chosen: dict[int, int], over: int) -> list[tuple[int, int]] | None:
    """The (receiver, new pair) moves of least cost increase that take a holder of flat queue
    pass ``over`` off it (see :func:`repair`); None when there are none. ``state`` and
    ``chosen`` are as before on return."""
    tb = tables
    owner = {tb.slot[e]: i for i, e in chosen.items()}
    found: tuple[float, list[tuple[int, int]]] | None = None

    def consider(delta: float, moves: list[tuple[int, int]]) -> None:
        nonlocal found
        if found is None or delta < found[0]:
            found = (delta, moves)

    for i, e in list(chosen.items()):
        if not tb.fa[e] <= over <= tb.fp[e]:
            continue
        state.undo(e)
        for f in range(tb.start[i], tb.start[i + 1]):
            chosen[i] = f
            if f == e or state.banned[f] or not _in_order(tb, layout, chosen, i):
                continue
            j = owner.get(tb.slot[f], -1)
            if j < 0:
                if state.fits(f):
                    consider(tb.cost[f] - tb.cost[e], [(i, f)])
                continue
            g0 = chosen[j]
            state.undo(g0)
            if state.fits(f):
                state.apply(f)
                for g in range(tb.start[j], tb.start[j + 1]):
                    chosen[j] = g
                    if (g != g0 and state.fits(g) and _in_order(tb, layout, chosen, j)
                            and _in_order(tb, layout, chosen, i)):
                        consider(tb.cost[f] - tb.cost[e] + tb.cost[g] - tb.cost[g0],
                                 [(i, f), (j, g)])
                chosen[j] = g0
                state.undo(f)
            state.apply(g0)
        chosen[i] = e
        state.apply(e)
    return None if found is None else found[1]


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


def warm_start(problem: Problem, options: SolveOptions, stop: float, best: Incumbent,
               search: Callable[[Problem, SolveOptions], Run]) -> int:
    """Offer the best schedule of a fixed-order ``search``, built and run until ``stop``
    (perf_counter s); its node count."""
    fixed = search(problem, dataclasses.replace(options, order=Order.FIXED))
    fixed.run(stop)
    if fixed.best.pairs is not None:
        best.offer(fixed.best.value, fixed.best.pairs)
    return fixed.nodes
