"""The occupancy state along the search path: slots taken, holders per queue pass, banned
pairs (the capacity bans are :mod:`.bans`).

The capacity look-ahead reads it: a pair whose holding would meet a queue pass already
holding ``m`` is out; occupancy only grows down the tree.
"""

from __future__ import annotations

import copy

import numpy as np
from numpy.typing import NDArray

from aar_opt.solvers.bnb.tables import INF, Tables


class Occupancy:
    """Slots taken (``used``), holders per flat queue pass (``occ``, None without capacity)
    and pairs ruled out before the search (``banned``), as bytearrays."""

    def __init__(self, tables: Tables, capacity: bool) -> None:
        self.tables = tables
        self.used = bytearray(tables.n_slots)
        self.occ = bytearray(tables.n_flat) if capacity else None
        self.capacity = tables.capacity
        self.banned = bytearray(len(tables.slot))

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
