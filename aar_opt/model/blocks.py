"""Pieces the model is assembled from: row blocks, column blocks and vectorised index helpers.

Each constraint family returns a :class:`RowBlock` (its nonzeros in coordinate form with local
row numbers, and its row bounds); each family that needs auxiliary variables returns a
:class:`ColumnBlock`. Names are produced only on demand (LP/MPS export), through callables.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from aar_opt.geometry import SIDES
from aar_opt.slots import TIME_TOL_S, Problem

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
Names = Callable[[], list[str]]

_UNSAFE = re.compile(r"[^A-Za-z0-9_.]")


@dataclass(frozen=True, slots=True)
class RowBlock:
    """Constraint rows ``lower <= A_block @ x <= upper``.

    ``row`` (local row number), ``col`` (global column) and ``val`` give the nonzeros;
    ``lower`` / ``upper`` have one entry per row; ``names`` builds the row names on demand.
    """

    row: IntArray
    col: IntArray
    val: FloatArray
    lower: FloatArray
    upper: FloatArray
    names: Names

    def __len__(self) -> int:
        return len(self.lower)


@dataclass(frozen=True, slots=True)
class ColumnBlock:
    """Auxiliary columns: bounds, integrality and names (on demand)."""

    lower: FloatArray
    upper: FloatArray
    integer: NDArray[np.bool_]
    names: Names

    def __len__(self) -> int:
        return len(self.lower)


def empty_rows() -> RowBlock:
    """A block with no rows."""
    none = np.empty(0, dtype=np.int64)
    return RowBlock(none, none, np.empty(0), np.empty(0), np.empty(0), list)


def empty_columns() -> ColumnBlock:
    """A block with no columns."""
    return ColumnBlock(np.empty(0), np.empty(0), np.empty(0, dtype=bool), list)


def ranges(start: IntArray, stop: IntArray) -> tuple[IntArray, IntArray]:
    """Concatenation of ``arange(start[g], stop[g])`` for every group g (empty where stop <= start).

    Returns ``(values, group)``: each value and the group it came from.
    """
    count = np.maximum(np.asarray(stop, dtype=np.int64) - start, 0)
    group = np.repeat(np.arange(len(count), dtype=np.int64), count)
    offsets = np.cumsum(count) - count
    values = np.arange(len(group), dtype=np.int64) - offsets[group] + np.asarray(start)[group]
    return values, group


def time_ranks(problem: Problem) -> IntArray:
    """Rank of each slot time among the distinct slot times (times within TIME_TOL_S tie).

    Slots are sorted by time, so ranks are non-decreasing in slot index; "tau_s >= t" for a
    slot time t becomes ``rank[s] >= rank(t)`` exactly, with no float comparison.
    """
    tau = problem.slots.time_s
    if len(tau) == 0:
        return np.empty(0, dtype=np.int64)
    steps = np.diff(tau) > TIME_TOL_S
    return np.concatenate(([0], np.cumsum(steps))).astype(np.int64)


def safe_names(labels: Sequence[str]) -> list[str]:
    """Labels with every character outside ``[A-Za-z0-9_.]`` replaced by ``_`` (LP/MPS safe)."""
    return [_UNSAFE.sub("_", label) for label in labels]


def receiver_labels(problem: Problem) -> list[str]:
    """Export-safe receiver ids."""
    return safe_names(problem.instance.receivers.ids)


def slot_labels(problem: Problem) -> list[str]:
    """Export-safe slot labels ``<tanker>_<side><pass>``, one per slot."""
    s = problem.slots
    tankers = safe_names(problem.instance.tankers.ids)
    return [f"{tankers[k]}_{SIDES[side]}{p}"
            for k, side, p in zip(s.tanker.tolist(), s.side.tolist(), s.passes.tolist(),
                                  strict=True)]
