"""The sequence dynamic program over (instant, tankers used at it), forwards and backwards.

With the order fixed and no capacity (C4 off) the only coupling between receivers is C3
(slot times non-decreasing along the sequence) and C2 (a slot serves one receiver). Slots of
one tanker never share an instant, but slots of different tankers may; several consecutive
receivers can then share one instant t on distinct slots. A schedule is thus a sequence of
blocks of consecutive receivers, each block at one instant, instants strictly increasing, and
within a block distinct tankers.

The DP walks the sequence one receiver (layer) at a time. A state of layer j is
``(instant g, mask W)``: receiver j refuels at instant g, and ``W`` is the bitmask of
tankers used at g by the block j belongs to (j's own tanker included); the future depends on
nothing else, so of the states with equal (g, W) only the best is kept (with the pair that
reached it, for the way back). From layer j to receiver j+1 at pair p':

- a new instant, g(p') > g: the best state of layer j at any earlier instant (a prefix
  minimum over the states sorted by instant), ``W' = {tanker(p')}``;
- the same instant, g(p') == g and tanker(p') not in W: ``W' = W | {tanker(p')}``.

The value combines per-pair costs by sum (``total_time``, ``weighted_time``, ``mean_fuel``)
or by max (``min_fuel``, ``makespan``, bottleneck objectives); both are minimised (fuel costs
negated). Since every feasible schedule is a path through these states and every path is a
feasible schedule, the DP is exact; an empty layer proves the instance infeasible for the
fixed order.

Two dominance rules keep the layers small (both keep an optimal path): a state is dropped
when a state at an earlier instant is no worse (from there the next receiver can take any
slot the later state allows), or when a state at the same instant with a subset of its
tankers is no worse. A layer then holds a few states, so the walk is a merge of the previous
layer's states with the receiver's pairs (both sorted by instant) in plain Python: linear in
the allowed pairs, about a second for 100,000 receivers and a million pairs.

Instants are slot times clustered within :data:`~aar_opt.slots.TIME_TOL_S` of the first
time of the cluster; the validator accepts any order within such a cluster.

Run backwards (the last receiver first, time reversed), the same walk gives the least cost of
every suffix of the sequence after a given instant and set of tankers: :class:`CostToGo`, the
bound of the branch-and-bound for ``mean_fuel``. Masks are Python integers, so any number of
tankers fits.

The ``dp`` solver (:mod:`aar_opt.solvers.dp`) is the forward walk along the sequence.

References:

- R. Bellman (1957), Dynamic Programming, Princeton University Press.
- M. Held, R. M. Karp (1962), J. SIAM 10(1), 196-210: states that hold a subset (here the
  tankers used at an instant).
"""

from __future__ import annotations

import math
import operator
import time
from bisect import bisect_left
from collections.abc import Callable
from itertools import accumulate

from aar_opt.pair_index import PairTable


class _Layer:
    """States of one layer, sorted by instant: instant, tanker mask, value, pair, back-pointer.

    Plain lists: a layer holds a handful of states, far too few for numpy calls to pay.
    """

    __slots__ = ("instant", "mask", "value", "pair", "back")

    def __init__(self) -> None:
        self.instant: list[int] = []
        self.mask: list[int] = []
        self.value: list[float] = []
        self.pair: list[int] = []
        self.back: list[int] = []

    def add(self, instant: int, mask: int, value: float, pair: int, back: int) -> None:
        """Append one state (states come sorted by instant)."""
        self.instant.append(instant)
        self.mask.append(mask)
        self.value.append(value)
        self.pair.append(pair)
        self.back.append(back)


def trace_back(layers: list[_Layer]) -> list[int]:
    """Pairs of a best path, from the last walked layer's best state back to the first."""
    last = layers[-1].value
    k = last.index(min(last))
    chosen = []
    for layer in reversed(layers[1:]):  # layers[0] is the origin
        chosen.append(layer.pair[k])
        k = layer.back[k]
    return chosen


def walk(table: PairTable, order: list[int], backward: bool = False,
         deadline: float = math.inf) -> list[_Layer]:
    """The DP's layers along ``order`` (receiver ids), after an origin layer.

    ``backward`` walks with time reversed (instants negated; a state's value is then the cost
    of the receivers from it to the end of ``order``). Stops after the first empty layer, or
    past ``deadline`` (``time.perf_counter`` s).
    """
    combine: Callable[[float, float], float] = max if table.bottleneck else operator.add
    instant = [-g for g in table.instant] if backward else table.instant
    start = table.start
    origin = _Layer()  # before the first receiver: every instant open, no tanker used
    origin.add(-(1 << 62) if backward else -1, 0, -math.inf if table.bottleneck else 0.0, -1, -1)
    layers = [origin]
    for i in order:
        pairs = (range(start[i + 1] - 1, start[i] - 1, -1) if backward
                 else range(start[i], start[i + 1]))
        layer = _advance(layers[-1], pairs, table.cost, instant, table.bit, combine)
        layers.append(layer)
        if not layer.value or time.perf_counter() > deadline:
            break
    return layers


class CostToGo:
    """Least cost without capacity of the receivers from position d of a fixed order on.

    The receivers before d are summed up by the instant g of the last of them and the tankers
    ``W`` its block uses at g (see the module docstring); the rest may take any allowed pair
    (cost ``inf``: never) at a later instant, or at g on another tanker. The value is exact
    for that relaxation, so a branch-and-bound node's cost combined with it is a bound, and the
    bound of the empty schedule is the optimum without capacity.

    The DP runs backwards (the last receiver first). Its layers are far larger than the
    forward DP's when many tankers share instants (a state per instant and set of tankers:
    300,000 states for 100 receivers on 8 tankers in phase, against 7,000 forwards), hence
    :meth:`build` with a deadline.
    """

    def __init__(self, layers: list[_Layer] | None, n: int, bottleneck: bool) -> None:
        """``layers``: the backward walk's, origin first; None when no schedule keeps the
        order."""
        self.n = n
        self.bottleneck = bottleneck
        self.feasible = layers is not None
        self._walked = layers or []
        self._layers = self._walked[::-1]  # position d's states at index d
        self._best_before = [list(accumulate(layer.value, min, initial=math.inf))
                             for layer in self._layers]

    @classmethod
    def build(cls, table: PairTable, order: list[int],
              deadline: float = math.inf) -> CostToGo | None:
        """The cost-to-go along ``order``; None when it is not done by ``deadline``."""
        layers = walk(table, order[::-1], backward=True, deadline=deadline)
        if not layers[-1].value:  # an empty layer: no schedule keeps the order
            return cls(None, len(order), table.bottleneck)
        if len(layers) < len(order) + 1:
            return None
        return cls(layers, len(order), table.bottleneck)

    def value(self, d: int, instant: int, mask: int) -> float:
        """Least cost of positions d.. after the block ``mask`` at ``instant`` (inf: none)."""
        if d == self.n:
            return -math.inf if self.bottleneck else 0.0
        if not self.feasible:
            return math.inf
        layer = self._layers[d]
        negated = layer.instant  # sorted ascending: real instants descending
        k = bisect_left(negated, -instant)
        best = self._best_before[d][k]
        while k < len(negated) and negated[k] == -instant:
            if not layer.mask[k] & mask and layer.value[k] < best:
                best = layer.value[k]
            k += 1
        return best

    def root(self) -> float:
        """The optimum without capacity (inf when no schedule keeps the order)."""
        return self.value(0, -1, 0)

    def path(self) -> list[int] | None:
        """Pairs, in position order, of an optimal schedule without capacity; None if none."""
        if not self.feasible:
            return None
        return trace_back(self._walked)  # walked last receiver first: back in position order


def _advance(prev: _Layer, receiver_pairs: range, cost: list[float], instant: list[int],
             bit: list[int], combine: Callable[[float, float], float]) -> _Layer:
    """States of the next receiver from ``prev``; its pairs come sorted by instant."""
    p_instant, p_mask, p_value = prev.instant, prev.mask, prev.value
    n_prev = len(p_instant)
    layer = _Layer()
    floor = math.inf  # best value kept at an instant before the current one
    group: list[tuple[float, int, int, int]] = []  # (value, mask, pair, back) at group_instant
    group_instant = -1
    ptr, best, best_k = 0, math.inf, -1  # best state of prev at instants before g
    for p in receiver_pairs:
        g = instant[p]
        if g != group_instant:
            if group:
                floor = _keep_undominated(layer, group_instant, group, floor)
                group = []
            group_instant = g
        while ptr < n_prev and p_instant[ptr] < g:
            if p_value[ptr] < best:
                best, best_k = p_value[ptr], ptr
            ptr += 1
        b, c = bit[p], cost[p]
        if best_k >= 0:  # a new instant after the predecessor's
            group.append((combine(best, c), b, p, best_k))
        q = ptr
        while q < n_prev and p_instant[q] == g:  # the predecessor's instant, another tanker
            if not p_mask[q] & b:
                group.append((combine(p_value[q], c), p_mask[q] | b, p, q))
            q += 1
    if group:
        _keep_undominated(layer, group_instant, group, floor)
    return layer


_SCAN_FIRST = 8  # kept states compared one by one before marking pays
_MARK_LIMIT = 1 << 10  # most supersets a kept state marks as dominated


def _keep_undominated(layer: _Layer, g: int, group: list[tuple[float, int, int, int]],
                      floor: float) -> float:
    """Append the candidates at instant ``g`` that no other state dominates; the new floor.

    A candidate is dropped when a state at an earlier instant is no worse (``value >=
    floor``: from there the next receiver may take any slot this one allows) or when a
    candidate at ``g`` with a subset of its tankers is no worse. Candidates come by value:
    the first ``_SCAN_FIRST`` kept states are compared one by one, each later one marks the
    tanker sets it dominates (its supersets among the group's tankers, when there are at
    most ``_MARK_LIMIT``; otherwise it is compared one by one too).
    """
    if len(group) == 1:
        value, mask, pair, back = group[0]
        if value < floor:
            layer.add(g, mask, value, pair, back)
        return min(floor, value)
    group.sort()  # by value, then mask: of equal values a proper subset comes first
    universe = -1  # the group's tankers, once marking starts
    covered: set[int] = set()
    scanned: list[int] = []
    for value, mask, pair, back in group:
        if value >= floor:
            break
        if mask in covered:
            continue
        others = ~mask
        for m in scanned:
            if not m & others:
                break
        else:
            layer.add(g, mask, value, pair, back)
            if len(scanned) < _SCAN_FIRST:
                scanned.append(mask)
                continue
            if universe < 0:
                universe = 0
                for candidate in group:
                    universe |= candidate[1]
            free = universe & others
            if 1 << free.bit_count() > _MARK_LIMIT:
                scanned.append(mask)
                continue
            sub = free
            while True:  # every superset of mask within the universe
                covered.add(mask | sub)
                if not sub:
                    break
                sub = (sub - 1) & free
    return min(floor, group[0][0])

