"""Allowed pairs as indices and per-pair tables: a receiver's pair index, tanker bits, and
the table of costs, instants and tanker bits the sequence DPs read.

Shared by every solver that walks pairs in plain Python lists (``dp``, ``bnb``, ``greedy``,
``assignment``); the pair terms themselves are :mod:`aar_opt.pair_objective`'s.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from aar_opt.slots import Problem, slot_instants

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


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


def pair_tanker_bits(problem: Problem) -> list[int]:
    """Each pair's tanker as one bit (Python ints: any number of tankers)."""
    slot_bit = [1 << k for k in problem.slots.tanker.tolist()]
    return [slot_bit[s] for s in problem.pairs.slot.tolist()]


@dataclass(frozen=True, slots=True)
class PairTable:
    """What a sequence DP reads of each allowed pair, as lists: cost (minimised), instant,
    tanker bit.

    ``start[i]:start[i + 1]`` are receiver i's pairs, sorted by instant. A pair of cost
    ``inf`` is never taken. ``bottleneck``: costs combine by max, not by sum.
    """

    start: list[int]
    cost: list[float]
    instant: list[int]
    bit: list[int]
    bottleneck: bool

    @classmethod
    def of(cls, problem: Problem, cost: FloatArray, bottleneck: bool) -> PairTable:
        """The table of ``problem``'s pairs with the given pair costs."""
        pairs = problem.pairs
        return cls(start=pairs.start.tolist(), cost=cost.tolist(),
                   instant=slot_instants(problem)[pairs.slot].tolist(),
                   bit=pair_tanker_bits(problem), bottleneck=bottleneck)
