"""Lagrangian dynamic-programming bound for the fixed order.

Relaxation. Receivers in sequence order each take a time bucket (slot times within
``TIME_TOL_S``) at or after the previous one, a bucket taking at most as many receivers as it
has slots (which slot is not tracked). Without capacity this is a shortest path over
(position, bucket, receivers already in the bucket); its cost-to-go ``V[j, t, c]`` is the least
cost of positions ``j+1..`` after position j took bucket t as the c-th receiver there.

Capacity C4 (at most ``m`` holders on any pass of a queue) is moved into the cost with
multipliers ``lam >= 0`` per queue pass: a pair pays ``lam`` on every pass it holds through
and the bound subtracts ``m * sum(lam)``. Any ``lam`` gives a valid bound; a projected
subgradient ascent (:mod:`.subgradient`, Polyak steps towards an incumbent value) raises it
towards the LP bound.

A node of the search that fixed positions ``0..d-1`` (penalised cost ``P``), the last in
bucket t as the c-th there, is then bounded in O(1) by ``P + V[d-1, t, c] - m * sum(lam)``.
For ``makespan`` and ``min_fuel`` (max objectives) the same recursion runs with max in place
of sum and no multipliers.

References:

- N. Christofides, A. Mingozzi, P. Toth (1981), State-space relaxation procedures for the
  computation of bounds to routing problems, Networks 11(2), 145-164: a DP over a coarser state
  (here which slot of a bucket is not kept), with penalties.
- J. P. Sousa, L. A. Wolsey (1992), A time indexed formulation of non-preemptive single machine
  scheduling problems, Math. Programming 54, 353-367: the time-indexed view.
- M. L. Fisher (1981), Management Sci. 27(1), 1-18: the Lagrangian relaxation of the side
  constraints (C4).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from aar_opt.solvers.bnb.plan import PARAMS
from aar_opt.solvers.bnb.subgradient import AscentRule, Point, ascend

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

INF = math.inf
GOAL_RAISE = 0.05  # Polyak goal without an incumbent: this share above the bound, plus 1


@dataclass(frozen=True, slots=True)
class Lagrangian:
    """Multipliers and the cost-to-go they give.

    ``value`` is the bound of the root; ``pair_cost`` the penalised cost of every pair;
    ``offset`` the constant ``m * sum(lam)`` to subtract; ``cost_to_go`` has shape (n, B, C).
    """

    value: float
    pair_cost: FloatArray
    offset: float
    cost_to_go: FloatArray
    iterations: int


class FixedOrderDP:
    """The bucket shortest path of the fixed order, for given pair costs.

    Parameters
    ----------
    position : (E,) sequence position of each pair's receiver.
    bucket : (E,) time bucket of each pair; pairs sorted by receiver, then time.
    fa, fp : (E,) flat queue-pass interval a pair holds through (``fa > fp``: none).
    bucket_slots : (B,) slots per bucket.
    n, n_flat : receivers and flat queue passes.
    is_max : max objective (recursion with max, no multipliers).
    """

    def __init__(self, position: IntArray, bucket: IntArray, fa: IntArray, fp: IntArray,
                 bucket_slots: IntArray, n: int, n_flat: int, is_max: bool) -> None:
        self.n, self.n_flat, self.is_max = n, n_flat, is_max
        self.fa, self.fp = fa, fp
        self.holds = fa <= fp
        self.caps = bucket_slots
        self.n_buckets = len(bucket_slots)
        self.width = int(bucket_slots.max()) + 1
        change = np.ones(len(position), dtype=bool)
        change[1:] = (position[1:] != position[:-1]) | (bucket[1:] != bucket[:-1])
        self.group_start = np.flatnonzero(change)
        self.group_end = np.r_[self.group_start[1:], len(position)]
        self.group_position = position[self.group_start]
        self.group_bucket = bucket[self.group_start]
        self.group_of = np.full((n, self.n_buckets), -1, dtype=np.int64)
        self.group_of[self.group_position, self.group_bucket] = np.arange(len(self.group_start))
        # stay[t, c]: bucket t, holding c receivers, may take one more
        self.stay_ok = np.arange(self.width - 1)[None, :] < self.caps[:, None]

    def _agg(self, a: FloatArray, b: FloatArray) -> FloatArray:
        return np.maximum(a, b) if self.is_max else a + b

    def cost_to_go(self, pair_cost: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Cost-to-go (n, B, C) and the least cost per (position, bucket), (n, B)."""
        n, nb, w = self.n, self.n_buckets, self.width
        least = np.full((n, nb), INF)
        least[self.group_position, self.group_bucket] = np.minimum.reduceat(
            pair_cost, self.group_start)
        value = np.empty((n, nb, w))
        value[n - 1] = -INF if self.is_max else 0.0
        for j in range(n - 2, -1, -1):
            g = least[j + 1]
            nxt = value[j + 1]
            move = self._agg(g, nxt[:, 1])
            later = np.minimum.accumulate(move[::-1])[::-1]
            later = np.r_[later[1:], INF]
            stay = np.where(self.stay_ok, self._agg(g[:, None], nxt[:, 1:]), INF)
            row = value[j]
            row[:] = later[:, None]
            np.minimum(row[:, :w - 1], stay, out=row[:, :w - 1])
        return value, least

    def root(self, value: FloatArray, least: FloatArray) -> float:
        """Bound of the empty schedule."""
        return float(self._agg(least[0], value[0][:, 1]).min())

    def path(self, value: FloatArray, least: FloatArray, pair_cost: FloatArray) -> IntArray:
        """Pairs (one per position) of an optimal path of the relaxation (-1 when none)."""
        n = self.n
        chosen = np.full(n, -1, dtype=np.int64)
        move = self._agg(least[0], value[0][:, 1])
        t = int(np.argmin(move))
        if not np.isfinite(move[t]):
            return chosen
        c = 1
        buckets = [t]
        for j in range(1, n):
            g = least[j]
            move = self._agg(g, value[j][:, 1])
            move[:t + 1] = INF
            u = int(np.argmin(move))
            best = move[u]
            if c < self.caps[t]:
                stay = self._agg(g[t], value[j][t, c + 1])
                if stay <= best:
                    u, best = t, stay
            if not np.isfinite(best):
                return chosen
            c = c + 1 if u == t else 1
            t = u
            buckets.append(t)
        for j, u in enumerate(buckets):
            group = self.group_of[j, u]
            lo, hi = self.group_start[group], self.group_end[group]
            chosen[j] = lo + int(np.argmin(pair_cost[lo:hi]))
        return chosen

    def occupancy(self, chosen: IntArray) -> FloatArray:
        """Holders per flat queue pass of the chosen pairs."""
        hold = chosen[self.holds[chosen]]
        diff = np.zeros(self.n_flat + 1)
        np.add.at(diff, self.fa[hold], 1.0)
        np.add.at(diff, self.fp[hold] + 1, -1.0)
        return np.cumsum(diff[:-1])

    def penalties(self, lam: FloatArray) -> FloatArray:
        """Sum of multipliers over each pair's holding passes."""
        prefix = np.r_[0.0, np.cumsum(lam)]
        return np.where(self.holds, prefix[np.minimum(self.fp + 1, self.n_flat)]
                        - prefix[np.minimum(self.fa, self.n_flat)], 0.0)


def lagrangian(dp: FixedOrderDP, cost: FloatArray, slot: IntArray, n_slots: int,
               capacity: int | None, target: float, stop: float,
               rule: AscentRule = PARAMS.bucket_ascent) -> Lagrangian:
    """Best multipliers found by projected subgradient ascent (:func:`.ascend` under
    ``rule``) until ``stop`` (perf_counter s).

    Two families are dualised: ``lam`` (one per queue pass, C4 with ``m = capacity``) and
    ``mu`` (one per slot, C2: the buckets bound only the number of receivers of an instant,
    not which tanker serves each). ``capacity`` ``None`` drops C4. ``target`` is an
    incumbent's cost (inf when none) for the Polyak step; without one the goal is a
    ``GOAL_RAISE`` share above the bound, plus 1. Max objectives get the DP alone.
    """
    n_mu = n_slots

    def evaluate(multipliers: FloatArray) -> Point[Lagrangian]:
        mu, lam = multipliers[:n_mu], multipliers[n_mu:]
        penalised, offset = cost + mu[slot], float(mu.sum())
        if capacity is not None:
            penalised = penalised + dp.penalties(lam)
            offset += capacity * float(lam.sum())
        value, least = dp.cost_to_go(penalised)
        bound = dp.root(value, least) - offset
        chosen = dp.path(value, least, penalised)
        grad = np.zeros(len(multipliers))
        if not np.any(chosen < 0):
            use = grad[:n_mu]
            use[:] = np.bincount(slot[chosen], minlength=n_slots) - 1.0
            use[(mu <= 0) & (use < 0)] = 0.0
            if capacity is not None:
                over = grad[n_mu:]
                over[:] = dp.occupancy(chosen) - capacity
                over[(lam <= 0) & (over < 0)] = 0.0
        return bound, grad, Lagrangian(bound, penalised, offset, value, 0)

    def goal(_: float, bound: float) -> float:
        return target if np.isfinite(target) else bound + GOAL_RAISE * abs(bound) + 1.0

    start = np.zeros(n_slots + (dp.n_flat if capacity is not None else 0))
    found = ascend(start, evaluate, dataclasses.replace(rule, rounds=1) if dp.is_max else rule,
                   stop, goal, done=lambda top: not np.isfinite(top.value) or top.value >= target)
    assert found is not None  # the first evaluation always gives a point
    return dataclasses.replace(found.kept, iterations=found.step)
