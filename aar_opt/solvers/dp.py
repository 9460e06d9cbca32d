"""Exact dynamic program for the fixed order without queue capacity, every objective.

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

Where instants are shared, two dominance rules keep the layers small (both keep an optimal
path): a state is dropped when a state at an earlier instant is no worse (from there the
next receiver can take any slot the later state allows), or when a state at the same instant
with a proper subset of its tankers is no worse. Each layer costs a few numpy calls on that
receiver's pairs, so 100,000 receivers take seconds.

Instants are slot times clustered within :data:`~aar_opt.slots.TIME_TOL_S` of the first
time of the cluster; the validator accepts any order within such a cluster.

For the time objectives with a single tanker this coincides with the earliest-slot rule
(each receiver takes its earliest allowed slot after its predecessor's), which minimises
every slot time at once; the DP does not rely on that.
"""

from __future__ import annotations

import logging
import time

import numpy as np
from numpy.typing import NDArray

from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.pair_objective import objective_of_pairs, pair_costs
from aar_opt.slots import TIME_TOL_S, Problem
from aar_opt.solvers.base import BuiltInSolver, Features, SolveResult, Status, no_schedule

logger = logging.getLogger(__name__)

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

BOTTLENECK = frozenset({Objective.MIN_FUEL, Objective.MAKESPAN})


def pair_index(problem: Problem, slot: IntArray) -> IntArray:
    """Index into ``problem.pairs`` of each receiver's pair (receiver i, ``slot[i]``).

    Raises ``ValueError`` naming the receiver when its slot is not an allowed pair.
    """
    pairs, n_slots = problem.pairs, len(problem.slots)
    key = pairs.receiver * n_slots + pairs.slot
    wanted = np.arange(len(slot), dtype=np.int64) * n_slots + slot
    found = np.minimum(np.searchsorted(key, wanted), len(key) - 1)
    bad = np.flatnonzero(key[found] != wanted) if len(key) else np.arange(len(slot))
    if bad.size:
        i = int(bad[0])
        raise ValueError(f"receiver {problem.instance.receivers.ids[i]}: slot {int(slot[i])} "
                         "is not an allowed pair")
    return found


def schedule_objective(problem: Problem, slot: IntArray, objective: Objective) -> float:
    """The value of ``objective`` (own units and sense) of one slot per receiver."""
    return objective_of_pairs(problem, objective, pair_index(problem, slot))


def slot_instants(problem: Problem) -> IntArray:
    """Instant id of every slot: slots within ``TIME_TOL_S`` of a cluster's first time share it."""
    times = problem.slots.time_s
    instant = np.zeros(len(times), dtype=np.int64)
    first = times[0] if len(times) else 0.0
    current = 0
    # slots are sorted by time; a new instant starts past the tolerance of the cluster's start
    gaps = np.flatnonzero(np.diff(times) > TIME_TOL_S) + 1
    if gaps.size == len(times) - 1:
        return np.arange(len(times), dtype=np.int64)
    for s in range(1, len(times)):
        if times[s] > first + TIME_TOL_S:
            current += 1
            first = times[s]
        instant[s] = current
    return instant


class _Layer:
    """States of one layer: pair index, tanker mask, instant, value, back-pointer."""

    __slots__ = ("pair", "mask", "instant", "value", "back")

    def __init__(self, pair: IntArray, mask: IntArray, instant: IntArray, value: FloatArray,
                 back: IntArray) -> None:
        self.pair, self.mask, self.instant, self.value, self.back = (
            pair, mask, instant, value, back)


def solve_fixed(problem: Problem, objective: Objective) -> tuple[IntArray | None, int, str]:
    """Optimal slot per receiver for the fixed order without capacity.

    Returns (slots or ``None`` when infeasible, number of states, reason when infeasible).
    """
    pairs, slots = problem.pairs, problem.slots
    cost = pair_costs(problem, objective)
    bottleneck = objective in BOTTLENECK
    instant_of_slot = slot_instants(problem)
    pair_instant = instant_of_slot[pairs.slot]
    pair_bit = np.left_shift(np.int64(1), slots.tanker[pairs.slot])
    shared = len(np.unique(instant_of_slot)) < len(instant_of_slot)
    layers: list[_Layer] = []
    states = 0
    prev: _Layer | None = None
    for position, i in enumerate(problem.sequence):
        lo, hi = int(pairs.start[i]), int(pairs.start[i + 1])
        p = np.arange(lo, hi, dtype=np.int64)
        c, g = cost[lo:hi], pair_instant[lo:hi]
        if prev is None:
            layer = _Layer(p, pair_bit[lo:hi], g, c.copy(), np.full(hi - lo, -1, np.int64))
        else:
            layer = _advance(prev, p, c, g, pair_bit[lo:hi], bottleneck, shared)
        if len(layer.pair) == 0:
            ids = problem.instance.receivers.ids
            if hi == lo:
                return None, states, f"receiver {ids[i]} has no allowed slot"
            before = ids[problem.sequence[position - 1]]
            return None, states, (
                f"receiver {ids[i]}: no allowed slot at or after any slot its predecessor "
                f"{before} can take in the sequence")
        states += len(layer.pair)
        layers.append(layer)
        prev = layer
    chosen = np.empty(problem.n_receivers, dtype=np.int64)
    if not layers:
        return chosen, states, ""
    k = int(np.argmin(layers[-1].value))
    for position in range(len(layers) - 1, -1, -1):
        layer = layers[position]
        chosen[problem.sequence[position]] = pairs.slot[layer.pair[k]]
        k = int(layer.back[k])
    return chosen, states, ""


def _advance(prev: _Layer, p: IntArray, c: FloatArray, g: IntArray, bit: IntArray,
             bottleneck: bool, shared: bool) -> _Layer:
    """States of the next receiver (pairs ``p``, costs ``c``, instants ``g``) from ``prev``."""
    v = prev.value  # prev states are sorted by instant
    running = np.minimum.accumulate(v)
    arg = np.maximum.accumulate(np.where(v <= running, np.arange(len(v)), 0))
    k = np.searchsorted(prev.instant, g, side="left") - 1
    ok = k >= 0
    kk = k[ok]
    best = running[kk]
    value = np.maximum(best, c[ok]) if bottleneck else best + c[ok]
    layer = _Layer(p[ok], bit[ok], g[ok], value, arg[kk])
    if not shared:  # one state per instant: nothing to merge, pruning would not pay
        return layer
    left = np.searchsorted(prev.instant, g, side="left")
    right = np.searchsorted(prev.instant, g, side="right")
    count = right - left
    if not count.any():
        return _prune_later(layer)
    cur = np.repeat(np.arange(len(p)), count)
    src = np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count) + left[cur]
    free = (prev.mask[src] & bit[cur]) == 0
    cur, src = cur[free], src[free]
    value2 = np.maximum(v[src], c[cur]) if bottleneck else v[src] + c[cur]
    pair = np.concatenate([layer.pair, p[cur]])
    mask = np.concatenate([layer.mask, prev.mask[src] | bit[cur]])
    instant = np.concatenate([layer.instant, g[cur]])
    value = np.concatenate([layer.value, value2])
    back = np.concatenate([layer.back, src])
    order = np.lexsort((value, mask, instant))
    instant, mask = instant[order], mask[order]
    keep = np.ones(len(order), dtype=bool)
    keep[1:] = (instant[1:] != instant[:-1]) | (mask[1:] != mask[:-1])
    order = order[keep]
    layer = _Layer(pair[order], mask[keep], instant[keep], value[order], back[order])
    return _prune_supersets(_prune_later(layer))


def _prune_later(layer: _Layer) -> _Layer:
    """Drop states no better than some state at an earlier instant.

    From (g', W', v') with g' < g the next receiver may take any slot at g or later, so it
    dominates (g, W, v) whenever v' <= v.
    """
    v, g = layer.value, layer.instant
    if len(v) < 2:
        return layer
    running = np.minimum.accumulate(v)
    first = np.searchsorted(g, g, side="left")
    keep = v < np.where(first > 0, running[np.maximum(first - 1, 0)], np.inf)
    if keep.all():
        return layer
    return _Layer(layer.pair[keep], layer.mask[keep], g[keep], v[keep], layer.back[keep])


SUBSET_CHECK_LIMIT = 1 << 22


def _prune_supersets(layer: _Layer) -> _Layer:
    """Drop (g, W, v) when a state (g, W', v') with W' a proper subset of W has v' <= v."""
    g, mask = layer.instant, layer.mask
    if len(g) < 2 or not (mask & (mask - 1)).any():  # single tankers only: no proper subsets
        return layer
    start = np.flatnonzero(np.concatenate(([True], g[1:] != g[:-1])))
    count = np.diff(np.append(start, len(g)))
    if int((count.astype(np.int64) ** 2).sum()) > SUBSET_CHECK_LIMIT:
        return layer
    per_state = np.repeat(count, count)
    a = np.repeat(np.arange(len(g)), per_state)
    group_start = np.repeat(start, count)
    offset = np.arange(len(a)) - np.repeat(np.cumsum(per_state) - per_state, per_state)
    b = np.repeat(group_start, per_state) + offset
    v = layer.value
    dominates = (a != b) & ((mask[a] & ~mask[b]) == 0) & (v[a] <= v[b])
    dominated = np.zeros(len(g), dtype=bool)
    dominated[b[dominates]] = True
    if not dominated.any():
        return layer
    keep = ~dominated
    return _Layer(layer.pair[keep], mask[keep], g[keep], v[keep], layer.back[keep])


class DynamicProgram(BuiltInSolver):
    """Exact DP over (receiver, slot, tankers used at the instant) for fixed order, no capacity."""

    name = "dp"
    features = Features(exact=True, orders=frozenset({Order.FIXED}),
                        capacity=frozenset({False}))

    def supports(self, problem: Problem, options: SolveOptions) -> str | None:
        """At most 62 tankers (the DP's bitmask of tankers used at an instant)."""
        if problem.instance.n_tankers > 62:
            return f"{problem.instance.n_tankers} tankers; the DP's tanker mask holds 62"
        return None

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        """Solve exactly; ``infeasible`` with the receiver that cannot follow when none exists."""
        started = time.perf_counter()
        slot, states, reason = solve_fixed(problem, options.objective)
        elapsed = time.perf_counter() - started
        version = self.version()
        if slot is None:
            return no_schedule(self.name, version, Status.INFEASIBLE, options, reason,
                               bound=options.objective.worst, solve_s=elapsed, nodes=states)
        value = schedule_objective(problem, slot, options.objective)
        logger.debug("dp: %d states, objective %g in %.3f s", states, value, elapsed)
        return SolveResult(solver=self.name, solver_version=version, status=Status.OPTIMAL,
                           options=options, objective=value, bound=value, solve_s=elapsed,
                           nodes=states, slot=slot)
