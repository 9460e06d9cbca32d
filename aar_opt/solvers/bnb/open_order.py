"""The ``classes`` and ``free`` orders: branching order, class floors, and children from an
ordered list of node bounds.

Depth d fixes a pair for the receiver at branching position d: class by class for
``classes`` (one class for ``free``) and, within a class, by earliest allowed slot time.
A node is bounded by each :class:`NodeBound` in turn; the first that reaches the prune level
stops the others. A new bound plugs in as one more object in that list
(:func:`aar_opt.solvers.bnb.search.open_order_bounds`).
"""

from __future__ import annotations

import time
from bisect import bisect_left
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, Protocol, TypeVar

import numpy as np
from numpy.typing import NDArray

from aar_opt.options import Order, SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.tables import INF, Tables
from aar_opt.solvers.bnb.tree import Incumbent

if TYPE_CHECKING:
    from aar_opt.solvers.bnb.plan import Root

IntArray = NDArray[np.int64]


class ClassLayout:
    """The branching order (``order``: receivers by position), the class of each receiver
    (``classes`` / ``class_of``; every receiver in class 0 for ``free``) and of each pair
    (``pair_class``)."""

    def __init__(self, problem: Problem, options: SolveOptions, tables: Tables) -> None:
        p = problem
        self.tables = tables
        self.ordered = options.order is Order.CLASSES
        first_time = p.pairs.time_s[np.minimum(p.pairs.start[:-1], len(p.pairs) - 1)]
        ranks = p.class_rank if self.ordered else np.zeros_like(p.rank)
        self.order: list[int] = np.lexsort((p.rank, first_time, ranks)).tolist()
        self.classes = (p.class_rank if self.ordered
                        else np.zeros(tables.n, dtype=np.int64))
        self.class_of: list[int] = self.classes.tolist()
        self.pair_class = self.classes[p.pairs.receiver]
        self.members: list[list[int]] = [
            np.flatnonzero(self.classes == c).tolist() for c in range(int(self.classes.max()) + 1)]

    def current(self, d: int, path: list[int]) -> tuple[int, int, list[int]]:
        """For the class of position d: the latest bucket fixed in earlier classes, the latest
        fixed in this class or later, and this class's receivers not yet fixed."""
        current = self.class_of[self.order[d]]
        below = above = 0
        for k, e in enumerate(path):
            if self.class_of[self.order[k]] < current:
                below = max(below, self.tables.bucket[e])
            else:
                above = max(above, self.tables.bucket[e])
        return below, above, [i for i in self.order[d:] if self.class_of[i] == current]

    def floors(self, path: list[int]) -> IntArray:
        """Least bucket each receiver may take given the class order and what is fixed."""
        tb = self.tables
        floor = np.zeros(tb.n, dtype=np.int64)
        if not self.ordered or not path:
            return floor
        current = self.class_of[self.order[len(path)]] if len(path) < tb.n else 0
        below = above = 0
        for d, e in enumerate(path):
            c = self.class_of[self.order[d]]
            if c < current:
                below = max(below, tb.bucket[e])
            else:
                above = max(above, tb.bucket[e])
        floor[self.classes == current] = below
        floor[self.classes > current] = max(below, above)
        return floor


CHAIN_CLOCK_EVERY = 16  # chain states between clock reads (a state costs a few assignments)


class OutOfTime(Exception):
    """A node bound passed its deadline (it then bounds nothing: -inf)."""


State = TypeVar("State", bound=tuple[Any, ...])  # a chain state; its first item is the class
Move = TypeVar("Move", bound=tuple[Any, ...])  # a class's move; its first item is the cost


def chain_over_classes(start: State, n_classes: int, tables: Tables,
                       moves: Callable[[State], list[Move]],
                       after: Callable[[State, Move], State], memo: dict[State, float],
                       deadline: float) -> float:
    """Least cost of the classes from state ``start``: a DP over classes, each of a state's
    ``moves`` (cost first) leading to the state ``after`` it of the next class. Memoised in
    ``memo``; an explicit stack, as deep as the classes; :class:`OutOfTime` past
    ``deadline`` (perf_counter s)."""
    pending: dict[State, tuple[list[Move], list[State]]] = {}
    stack = [start]
    steps = 0
    while stack:
        steps += 1
        if steps % CHAIN_CLOCK_EVERY == 0 and time.perf_counter() > deadline:
            raise OutOfTime
        key = stack[-1]
        if key in memo:
            stack.pop()
            continue
        if key[0] == n_classes:
            memo[key] = tables.empty
            stack.pop()
            continue
        found = pending.get(key)
        if found is None:
            options = moves(key)
            found = pending[key] = (options, [after(key, move) for move in options])
        options, nexts = found
        waiting = [k for k in nexts if k not in memo]
        if waiting:
            stack.extend(waiting)
            continue
        best = INF
        for move, k in zip(options, nexts, strict=True):
            best = min(best, tables.combine(move[0], memo[k]))
        memo[key] = best
        del pending[key]
        stack.pop()
    return memo[start]


class NodeBound(Protocol):
    """A lower bound of a node in the ``classes`` / ``free`` search. ``deadline``
    (perf_counter s): past it a bound that can be slow gives none (-inf); the run sets it
    to its end; a bound quick at every node keeps it and ignores it."""

    deadline: float

    def lower_bound(self, depth: int, cost: float, path: list[int], level: float) -> float:
        """Least cost of any completion of ``path`` (depths 0..depth-1, cost ``cost``).

        ``level`` is the prune level: a bound may stop refining once it reaches it."""
        ...


class OpenOrder:
    """The :class:`~aar_opt.solvers.bnb.tree.Brancher` of ``classes`` and ``free``."""

    def __init__(self, tables: Tables, state: Occupancy, best: Incumbent, layout: ClassLayout,
                 bounds: list[NodeBound]) -> None:
        self.tables, self.state, self.best = tables, state, best
        self.layout, self.bounds = layout, bounds
        self.pair_penalty: list[float] = []
        self.floor = -INF  # a bound of every node, known before the search
        self.rank: list[float] = tables.cost  # children are tried in this order of their pair

    @property
    def root_bound(self) -> float:
        """The bound known before the search (``floor``)."""
        return self.floor

    def use(self, root: Root) -> None:
        """Take the phases' results from ``root``: its floor, child ranking and node bounds."""
        self.floor = root.floor
        self.rank = root.found.rank if root.found.rank is not None else self.tables.cost
        self.bounds = root.bounds

    def children(self, depth: int, cost: float, path: list[int], penalty: float,
                 inherited: float) -> list[tuple[float, int]]:
        """Children of the node at ``depth``, least ``rank`` first; each carries the node's
        bound (at least the ``inherited`` one and the ``floor``). ``penalty`` is unused."""
        tb, best = self.tables, self.best
        i = self.layout.order[depth]
        level = best.prune_level()
        node = max(inherited, self.floor)
        for bound in self.bounds:
            if node >= level:  # the floor alone may prune: the root's, once proven
                break
            node = max(node, bound.lower_bound(depth, cost, path, level))
        if node >= level:
            best.note_pruned(node)
            return []
        floor = int(self.layout.floors(path)[i]) if path else 0
        children: list[tuple[float, int]] = []
        lo, hi = tb.start[i], tb.start[i + 1]
        fits = self.state.fits
        for e in range(bisect_left(tb.bucket, floor, lo, hi), hi):
            if fits(e):
                children.append((node, e))
        rank = self.rank
        children.sort(key=lambda child: rank[child[1]])
        return children
