"""The free order with capacity, sum objectives: a branch-and-bound on the root's LP
(:class:`~aar_opt.solvers.bnb.capacity_lp.PairLP`), over the pairs its reduced costs left.

Each node is the LP with some pairs forced to one and some banned, re-solved from the last
basis. A node branches on its fractional pair of largest LP value: one child forces it, the
other bans it. The search plunges: the forcing child is solved next, the banning one waits,
until the plunge ends (integral, infeasible or pruned) and the open node of least bound
comes next (the deeper first on ties). An integral LP solution is a schedule of the free
order with capacity (the LP's rows are the model's), offered as an incumbent; a node whose
LP reaches the prune level is pruned. Plunges find the incumbents that prove the LP bound,
which best bound first alone does not: at 1,000 x 8 wave s5 ``mean_fuel`` the LP is within
1e-6 of the optimum, and the root's incumbent 5e-5 off it.

The free order's LP is integral or nearly so. Where it is not, the depth-first search over
receivers (:mod:`.tree`), with the LP's multipliers fixed, cannot close the last millionths:
at 1,000 x 8 wave s1 ``mean_fuel`` nine of the 1,000 receivers are fractional, yet 927 keep
more than one pair within the optimum's gap of the LP.

References:

- A. H. Land, A. G. Doig (1960), An automatic method of solving discrete programming problems,
  Econometrica 28(3), 497-520.
- T. Achterberg (2007), Constraint Integer Programming, PhD thesis, TU Berlin, ch. 6:
  best-bound node selection with plunging.
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Callable

import numpy as np

from aar_opt.solvers.bnb.capacity_lp import PairLP
from aar_opt.solvers.bnb.heuristics import offer
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.tables import INF, BoolArray, FloatArray, Tables
from aar_opt.solvers.bnb.tree import Incumbent
from aar_opt.solvers.trace import BOUND_SAMPLE_S

Node = tuple[float, int, int, tuple[int, ...], tuple[int, ...]]  # bound, -depth, number,
# forced pairs, banned pairs

INTEGRAL_TOL = 1e-6  # an LP value within this of 0 or 1 is integral (HiGHS's feasibility
# tolerance is 1e-7)
VALUE_RTOL = 1e-6  # relative difference allowed between an integral LP optimum and the cost
# of its schedule (HiGHS's optimality tolerance is 1e-7 per reduced cost)


class LpTree:
    """Best-first LP branch-and-bound (see the module docstring), with the interface of
    :class:`~aar_opt.solvers.bnb.tree.TreeSearch` that the run reads. ``floor``: the root's
    bound known before the search; ``within``: the pairs the search may use (all when
    None)."""

    def __init__(self, tables: Tables, state: Occupancy, best: Incumbent, lp: PairLP,
                 floor: float, within: BoolArray | None = None) -> None:
        self.tables, self.state, self.best, self.lp = tables, state, best, lp
        self.floor = floor
        self.upper = np.ones(lp.n) if within is None else within.astype(np.float64)
        self.nodes = 0
        self.timed_out = False
        self.on_bound: Callable[[float], None] | None = None
        # open nodes: (bound, -depth, number, forced pairs, banned pairs)
        self._open: list[Node] = []
        self._plunge: Node | None = None  # the node in hand, off the heap
        self._expanded = False

    def run(self, deadline: float) -> float:
        """Search until done or past ``deadline`` (perf_counter s); returns the root bound."""
        best = self.best
        self.lp.drop(~self.state.alive())  # the bans made so far hold
        numbered = 0
        root_bound = min(self.floor, best.value)
        self._plunge = (self.floor, 0, numbered, (), ())
        sampled = time.perf_counter()
        while self._plunge is not None or self._open:
            now = time.perf_counter()
            if now > deadline:
                self.timed_out = True
                return root_bound
            if self.on_bound is not None and now - sampled >= BOUND_SAMPLE_S:
                sampled = now
                self.on_bound(max(root_bound, self.open_bound()))
            if self._plunge is None:
                self._plunge = heapq.heappop(self._open)
            bound, depth, _, forced, banned = self._plunge
            level = best.prune_level()
            if bound >= level:
                best.note_pruned(bound)
                self._plunge = None
                continue
            try:
                x = self._solve(forced, banned, deadline - now)
            except TimeoutError:
                self.timed_out = True
                return root_bound
            self._plunge = None
            self.nodes += 1
            value = self.lp.value if x is not None else INF
            if not self._expanded:
                self._expanded = True
                root_bound = max(root_bound, min(value, best.gap_floor, best.value))
            if x is None:
                continue
            if value >= level:
                best.note_pruned(value)
                continue
            fractional = np.flatnonzero((x > INTEGRAL_TOL) & (x < 1.0 - INTEGRAL_TOL))
            if not len(fractional):
                self._offer(x, value)
                continue
            e = int(fractional[x[fractional].argmax()])
            numbered += 2
            heapq.heappush(self._open, (value, depth - 1, numbered, forced, (*banned, e)))
            self._plunge = (value, depth - 1, numbered + 1, (*forced, e), banned)
        return root_bound

    def _solve(self, forced: tuple[int, ...], banned: tuple[int, ...], seconds: float
               ) -> FloatArray | None:
        """The LP's solution on the pairs with ``forced`` at one and ``banned`` at zero;
        None when infeasible."""
        n = self.lp.n
        lower, upper = np.zeros(n), self.upper.copy()
        lower[list(forced)] = 1.0
        upper[list(banned)] = 0.0
        return self.lp.x if self.lp.solve(lower, upper, seconds) else None

    def _offer(self, x: FloatArray, value: float) -> None:
        """Offer the integral LP solution ``x`` of value ``value`` as an incumbent; it must
        meet what the search checks (slots, capacity), as the LP's rows do."""
        pairs = np.flatnonzero(x > 0.5).tolist()
        offer(self.tables, self.state, self.best, pairs)
        if self.best.value > value + VALUE_RTOL * max(abs(value), 1.0):
            raise RuntimeError("an integral LP solution of the free order with capacity "
                               "fails the search's slot or capacity check")

    def open_bound(self) -> float:
        """Least bound over the open nodes, the nodes pruned within the gap and the
        incumbent (-inf before the root's LP is solved)."""
        if not self._expanded:
            return -INF
        bound = min(self.best.value, self.best.gap_floor)
        if self._open:
            bound = min(bound, self._open[0][0])
        if self._plunge is not None:
            bound = min(bound, self._plunge[0])
        return bound
