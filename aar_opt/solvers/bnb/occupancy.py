"""The occupancy state along the search path: slots taken, holders per queue pass, banned
pairs, and the capacity bans that hold in every order.

The capacity look-ahead reads it: a pair whose holding would meet a queue pass already
holding ``m`` is out; occupancy only grows down the tree.
"""

from __future__ import annotations

import copy

import numpy as np
from numpy.typing import NDArray

from aar_opt.slots import TIME_TOL_S, Problem
from aar_opt.solvers.bnb.tables import INF, Tables

BAN_ROUNDS = 20  # fixed-point rounds of a ban rule: later rounds rarely ban anything more


class Occupancy:
    """Slots taken (``used``), holders per flat queue pass (``occ``, None without capacity)
    and pairs ruled out before the search (``banned``), as bytearrays."""

    def __init__(self, problem: Problem, tables: Tables, capacity: bool) -> None:
        self.tables = tables
        self.used = bytearray(tables.n_slots)
        self.occ = bytearray(tables.n_flat) if capacity else None
        self.capacity = tables.capacity
        self.banned = bytearray(len(tables.slot))
        if capacity:
            self._ban_by_counting(problem)

    def fits(self, e: int) -> bool:
        """True when pair ``e``'s slot is free and its holding fits the queue occupancy."""
        tb = self.tables
        if self.used[tb.slot[e]] or self.banned[e]:
            return False
        fa, fp = tb.fa[e], tb.fp[e]
        return self.occ is None or fa > fp or max(self.occ[fa:fp + 1]) < self.capacity

    def apply(self, e: int) -> None:
        """Take pair ``e``: its slot and the queue passes it holds through."""
        tb = self.tables
        self.used[tb.slot[e]] = 1
        if self.occ is not None:
            occ = self.occ
            for x in range(tb.fa[e], tb.fp[e] + 1):
                occ[x] += 1

    def undo(self, e: int) -> None:
        """Give back pair ``e`` (the last one applied and not undone)."""
        tb = self.tables
        self.used[tb.slot[e]] = 0
        if self.occ is not None:
            occ = self.occ
            for x in range(tb.fa[e], tb.fp[e] + 1):
                occ[x] -= 1

    def ban(self, alive: NDArray[np.bool_]) -> None:
        """Ban every pair that ``alive`` leaves out."""
        for e in np.flatnonzero(~alive).tolist():
            self.banned[e] = 1

    def with_bans(self, out: NDArray[np.bool_]) -> Occupancy:
        """A copy that bans the pairs ``out`` too; its slots and queue passes are this one's
        (for bounds at the root, where none is taken)."""
        banned = copy.copy(self)
        banned.banned = bytearray(self.banned)
        for e in np.flatnonzero(out).tolist():
            banned.banned[e] = 1
        return banned

    def alive(self) -> NDArray[np.bool_]:
        """Pairs not banned."""
        return np.frombuffer(self.banned, dtype=np.uint8) == 0

    def open_costs(self) -> NDArray[np.float64]:
        """The tables' pair costs, inf on the banned pairs."""
        return np.where(self.alive(), self.tables.cost_array, INF)

    def _ban_by_counting(self, problem: Problem) -> None:
        """Rule out pairs no schedule (any order) can use because of capacity.

        At a pair's time tau, the receivers whose latest no-hold arrival over their pairs is
        before tau and that no earlier slot serves are holding; at most as many as there are
        usable slots before tau can be served earlier, and no instant holds more than ``m``
        per queue. Pairs breaking this are banned, to a fixed point.
        """
        tb, p = self.tables, problem
        limit = tb.capacity * 2 * p.instance.n_tankers
        latest, tau, who = p.pairs.latest_s, p.pairs.time_s, p.pairs.receiver
        holds = (np.asarray(tb.fa) <= np.asarray(tb.fp)).astype(np.int64)
        before = np.searchsorted(p.slots.time_s, tau - TIME_TOL_S)  # slots before tau
        alive = self.alive()
        starts = p.pairs.start[:-1]
        for _ in range(BAN_ROUNDS):
            usable = np.zeros(len(p.slots) + 1, dtype=np.int64)  # slots some pair may take
            usable[1:][p.pairs.slot[alive]] = 1
            earlier = np.cumsum(usable)[before]
            arrival = np.maximum.reduceat(np.where(alive, latest, -INF), starts)
            ordered = np.sort(arrival)
            threshold = tau - 2 * TIME_TOL_S
            arrived = np.searchsorted(ordered, threshold) - (arrival[who] < threshold)
            over = alive & (arrived - earlier + holds > limit)
            if not over.any():
                break
            alive = alive & ~over
        self.ban(alive)
