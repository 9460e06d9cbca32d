"""Small matching kernels of the search: Kuhn augmenting paths on slot bitmasks and slot
lists, a bottleneck threshold by bisection, and a dense min-cost assignment.

A *member* is a receiver (or a placeholder) with its candidate slots; these run on the few
members of one bucket or one class, where Python loops beat array set-up.

References:

- H. W. Kuhn (1955), Naval Res. Logist. Quart. 2, 83-97: augmenting paths.
- R. S. Garfinkel (1971), An improved algorithm for the bottleneck assignment problem, Oper.
  Res. 19(7), 1747-1751: the threshold by bisection over sorted costs.
"""

from __future__ import annotations

from bisect import bisect_left
from collections.abc import Callable, Sequence
from typing import TypeVar

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import linear_sum_assignment

from aar_opt.slots import Problem
from aar_opt.solvers.bnb.tables import INF
from aar_opt.solvers.matching import least_passing

IntArray = NDArray[np.int64]
FloatArray = NDArray[np.float64]
T = TypeVar("T")

FORBIDDEN = 1e18  # cost of a cell no member may take in the dense matrix: above any real total


def augment(masks: list[int], owner: dict[int, int], member: int) -> bool:
    """Give ``member`` a slot (bit of its mask), moving others along an augmenting path.

    ``owner`` maps each taken bit to its member and is changed only on success (Kuhn)."""

    def place(who: int, seen: int) -> tuple[bool, int]:
        while free := masks[who] & ~seen:
            low = free & -free
            seen |= low
            holder = owner.get(low)
            if holder is None:
                owner[low] = who
                return True, seen
            placed, seen = place(holder, seen)
            if placed:
                owner[low] = who
                return True, seen
        return False, seen

    return place(member, 0)[0]


def slot_bits(problem: Problem, slot_bucket: IntArray) -> list[int]:
    """Each pair's slot as one bit among the slots of its bucket (Python ints: any width)."""
    local = np.arange(len(slot_bucket)) - np.searchsorted(slot_bucket, slot_bucket)
    return [1 << b for b in local[problem.pairs.slot].tolist()]


def or_by_group(bits: list[int], group: list[int], size: int) -> list[int]:
    """Bitwise OR of ``bits`` per group index."""
    masks = [0] * size
    for g, b in zip(group, bits, strict=True):
        masks[g] |= b
    return masks


def most_matched(candidates: list[list[int]]) -> int:
    """Most members that get distinct slots from their candidate lists (Kuhn)."""
    owner: dict[int, int] = {}

    def place(who: int, seen: set[int]) -> bool:
        for slot in candidates[who]:
            if slot in seen:
                continue
            seen.add(slot)
            holder = owner.get(slot)
            if holder is None or place(holder, seen):
                owner[slot] = who
                return True
        return False

    return sum(place(who, set()) for who in range(len(candidates)))


def perfect(candidates: list[list[int]]) -> bool:
    """True when each member gets a distinct slot from its candidate list."""
    return most_matched(candidates) == len(candidates)


def least_value(values: Sequence[float] | FloatArray, lowest: float,
                probe: Callable[[float], T | None]) -> tuple[float, T] | None:
    """The least of the sorted distinct ``values`` at or above ``lowest`` (a known bound) at
    which ``probe`` passes (not None), with its result; None when none does: the bisection of
    every bottleneck threshold of ``bnb``. ``probe`` must be monotone (passing at a value, it
    passes at every larger one); it is tried at the first value (often the answer), then at
    the last, then by bisection (:func:`~aar_opt.solvers.matching.least_passing`)."""
    start = bisect_left(values, lowest)
    if start == len(values):
        return None
    found = least_passing(start, len(values) - 1, lambda index: probe(float(values[index])))
    return None if found is None else (float(values[found[0]]), found[1])


def least_threshold(members: list[tuple[list[int], list[float]]]) -> float:
    """Least value v such that every member has a distinct slot among its (slot, value)
    pairs with value <= v; inf when there is none (a bottleneck matching, by bisection)."""
    values = sorted({v for _, vs in members for v in vs})
    if not values:
        return INF
    lo = max(min(vs) if vs else INF for _, vs in members)
    if lo == INF:
        return INF

    def fits(limit: float) -> bool | None:  # None: no matching within the limit
        return True if perfect([[s for s, v in zip(slots, vs, strict=True) if v <= limit]
                                 for slots, vs in members]) else None

    found = least_value(values, lo, fits)
    return INF if found is None else found[0]


def block_cost(members: list[tuple[list[int], list[float]]]) -> tuple[float, list[int]]:
    """Least total value of distinct slots for the members (min-cost assignment), and the
    slot of each member in it (inf and [] when there is none)."""
    columns = sorted({s for slots, _ in members for s in slots})
    if len(columns) < len(members):
        return INF, []
    where = {s: j for j, s in enumerate(columns)}
    matrix = np.full((len(members), len(columns)), FORBIDDEN)
    for row, (slots, vs) in enumerate(members):
        for slot, v in zip(slots, vs, strict=True):
            j = where[slot]
            matrix[row, j] = min(matrix[row, j], v)
    rows, cols = linear_sum_assignment(matrix)
    total = matrix[rows, cols]
    if np.any(total >= FORBIDDEN):
        return INF, []
    return float(total.sum()), [columns[j] for j in cols.tolist()]


Rows = list[tuple[list[int], list[float], list[float]]]  # per member: slots, costs, buckets


def within(rows: Rows, ceiling: float) -> list[tuple[list[int], list[float]]]:
    """Each member's (slots, costs) in buckets up to ``ceiling``."""
    return [([s for s, b in zip(slots, bs, strict=True) if b <= ceiling],
             [v for v, b in zip(vs, bs, strict=True) if b <= ceiling]) for slots, vs, bs in rows]


def unplaced_before(rows: Rows, last: float) -> int:
    """Members that cannot be placed before bucket ``last`` (placeholders sit before any)."""
    return len(rows) - most_matched([[s for s, b in zip(slots, bs, strict=True) if b < last]
                                      for slots, _, bs in rows])
