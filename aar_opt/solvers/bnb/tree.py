"""The tree search, generic over the order mode: depth-first over a stack of children lists.

Each node fixes one allowed pair for the receiver at the next depth. A :class:`Brancher`
gives a node's children, each with a lower bound on its completions, best first; children
keep at least their parent's bound. The loop takes the next child below the prune level
(the incumbent less the gap tolerance), steps into it, and backtracks when a list is spent.
An optional :class:`Dominance` cuts a node whose state an equal or cheaper node reached.

On the deadline the search stops with the bound of the root and of the open nodes
(:meth:`TreeSearch.open_bound`); otherwise the incumbent is optimal within the gap.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Protocol

from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.tables import INF, Tables
from aar_opt.solvers.trace import BOUND_SAMPLE_S

CLOCK_EVERY = 64  # most loop steps between clock reads: a read per step costs more than a step
SLOW_STRIDE_S = 0.05  # a stride of steps slower than this reads the clock at every step
GAP_SCALE_FLOOR = 1e-9  # the gap of an incumbent near zero is measured against this
PRUNE_RTOL = 1e-12  # relative slack: bounds equal to the incumbent up to rounding are pruned


class Incumbent:
    """Best schedule so far (``value``, ``pairs``) and the least bound pruned within the gap
    (``gap_floor``): what the bounds prune against and the result reports; ``improvements``
    counts the new values. ``on_improve``, when set, is told each, for the trace."""

    def __init__(self, gap: float) -> None:
        self.gap = gap
        self.value = INF
        self.pairs: list[int] | None = None
        self.gap_floor = INF
        self.improvements = 0
        self.on_improve: Callable[[float], None] | None = None

    def offer(self, value: float, pairs: list[int]) -> None:
        """Keep ``pairs`` (one per receiver) when they are cheaper."""
        if value < self.value:
            self.value, self.pairs = value, pairs
            self.improvements += 1
            if self.on_improve is not None:
                self.on_improve(value)

    def prune_level(self) -> float:
        """Bounds at or above this value cannot improve the incumbent beyond the gap."""
        inc = self.value
        if inc == INF:
            return INF
        return (inc - self.gap * max(abs(inc), GAP_SCALE_FLOOR)
                - PRUNE_RTOL * max(abs(inc), 1.0))

    def note_pruned(self, bound: float) -> None:
        """Record the bound of a node pruned within the gap (it bounds the optimum)."""
        if bound < self.value and bound < self.gap_floor:
            self.gap_floor = bound


class Brancher(Protocol):
    """The bounds of one order mode, as the tree reads them.

    ``pair_penalty``: a per-pair cost (for example Lagrangian) the tree sums along the path
    and hands to :meth:`children` as ``penalty``; empty when the mode has none.
    ``root_bound``: a bound of the root known before the search (``-inf``: none).
    """

    pair_penalty: list[float]

    @property
    def root_bound(self) -> float:
        """Bound of the root from the mode's own relaxation."""
        ...

    def children(self, depth: int, cost: float, path: list[int], penalty: float,
                 inherited: float) -> list[tuple[float, int]]:
        """(bound, pair) of the node's children below the prune level, best first.

        ``path``: the pairs of depths 0..depth-1, of cost ``cost``; ``inherited`` the node's
        own bound, which every child keeps at least."""
        ...


class Dominance(Protocol):
    """A cut of nodes whose state a cheaper node already reached."""

    def dominated(self, depth: int, pair: int, cost: float, path: list[int]) -> bool:
        """Record the node that ``pair`` closes at ``depth``; True when it is dominated."""
        ...


class TreeSearch:
    """Depth-first branch-and-bound over the pairs of ``tables``.

    ``on_bound``, when set, is told the proven bound (the root's or the open nodes', the
    larger) at most every :data:`BOUND_SAMPLE_S` seconds while the loop runs, for the trace.
    """

    def __init__(self, tables: Tables, state: Occupancy, best: Incumbent, brancher: Brancher,
                 dominance: Dominance | None = None) -> None:
        self.tables, self.state, self.best = tables, state, best
        self.brancher, self.dominance = brancher, dominance
        self.nodes = 0
        self.timed_out = False
        self._stack: list[list[tuple[float, int]]] = []
        self._pointer: list[int] = []
        self._expanded = False  # the root's children are known: the stack holds every open node
        self.on_bound: Callable[[float], None] | None = None

    def run(self, deadline: float) -> float:
        """Search until done or past ``deadline`` (perf_counter s); returns the root bound.
        The root is expanded even past the deadline (one node: where the build and the
        phases took the time, its bound is still the run's)."""
        tb, state, best = self.tables, self.state, self.best
        children, dominance = self.brancher.children, self.dominance
        n = tb.n
        pc = self.brancher.pair_penalty
        path: list[int] = []
        costs = [tb.empty]
        lsums = [0.0]
        stack = [children(0, costs[0], path, 0.0, -INF)]
        pointer = [0]
        root_bound = min(stack[0][0][0] if stack[0] else INF, best.gap_floor, best.value)
        root_bound = max(root_bound, min(self.brancher.root_bound, best.value))
        self.nodes += 1
        # the clock is read every ``every`` steps: from every step, doubling while strides
        # stay fast, back to every step once one is slow
        steps, every, read = 0, 1, time.perf_counter()
        self._stack, self._pointer = stack, pointer
        self._expanded = True
        on_bound, sampled = self.on_bound, read
        if on_bound is not None:
            on_bound(root_bound)
        while stack:
            steps += 1
            if steps % every == 0:
                now = time.perf_counter()
                if now > deadline:
                    self.timed_out = True
                    return root_bound
                if now - read > SLOW_STRIDE_S:
                    every = 1
                elif every < CLOCK_EVERY:
                    every *= 2
                read = now
                if on_bound is not None and now - sampled >= BOUND_SAMPLE_S:
                    sampled = now
                    on_bound(max(root_bound, self.open_bound()))
            level = best.prune_level()
            top, k = stack[-1], pointer[-1]
            if k == len(top) or top[k][0] >= level:
                if k < len(top):
                    best.note_pruned(top[k][0])
                stack.pop()
                pointer.pop()
                if path:
                    state.undo(path.pop())
                    costs.pop()
                    lsums.pop()
                continue
            pointer[-1] = k + 1
            inherited, e = top[k]
            d = len(path)
            cost = tb.combine(costs[-1], tb.cost[e])
            self.nodes += 1
            if d + 1 == n:
                best.offer(cost, [*path, e])
                continue
            lsum = lsums[-1] + pc[e] if pc else 0.0
            state.apply(e)
            path.append(e)
            costs.append(cost)
            lsums.append(lsum)
            if dominance is not None and dominance.dominated(d + 1, e, cost, path):
                kids: list[tuple[float, int]] = []
            else:
                kids = children(d + 1, cost, path, lsum, inherited)
            stack.append(kids)
            pointer.append(0)
        return root_bound

    def open_bound(self) -> float:
        """Least bound over unexplored nodes, pruned-within-gap nodes and the incumbent (-inf
        before the root is expanded: the root itself is then the one open node)."""
        if not self._expanded:
            return -INF
        bound = min(self.best.value, self.best.gap_floor)
        for top, k in zip(self._stack, self._pointer, strict=True):  # unexplored siblings
            if k < len(top):
                bound = min(bound, top[k][0])
        return bound
