"""Matchings of receivers to slots: minimum-cost full ones, robust to SciPy's sparse solver
hangs, and the covering matchings and threshold search of the bottleneck objectives.

:func:`scipy.sparse.csgraph.min_weight_full_bipartite_matching` can loop forever on small
float-valued inputs (a 5 × 5 case with weighted times is in the tests). Matrices of up to
:data:`DENSE_LIMIT` cells therefore go to :func:`scipy.optimize.linear_sum_assignment` on a
dense matrix (forbidden pairs at +inf); larger ones to the sparse solver after a feasibility
check by maximum matching.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TypeVar

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import linear_sum_assignment
from scipy.sparse import csr_array
from scipy.sparse.csgraph import maximum_bipartite_matching, min_weight_full_bipartite_matching

DENSE_LIMIT = 4_000_000

IntArray = NDArray[np.int64]
FloatArray = NDArray[np.float64]
T = TypeVar("T")


def covering_matching(row: IntArray, col: IntArray, shape: tuple[int, int]) -> IntArray | None:
    """Column matched to each row by a matching that covers every row, or None.

    ``row``, ``col`` list the allowed edges with ``row`` sorted: they are the CSR rows as
    they are (no conversion).
    """
    rows = shape[0]
    indptr = np.zeros(rows + 1, dtype=np.int64)
    np.cumsum(np.bincount(row, minlength=rows), out=indptr[1:])
    graph = csr_array((np.ones(len(row), dtype=np.int8), col, indptr), shape=shape)
    match = maximum_bipartite_matching(graph, perm_type="column")
    return match.astype(np.int64) if np.all(match >= 0) else None


def least_passing(lo: int, hi: int, probe: Callable[[int], T | None]) -> tuple[int, T] | None:
    """The least index in [lo, hi] whose ``probe`` passes (not None), with its result.

    ``probe`` must be monotone: passing at an index, it passes at every later one. It is
    tried at ``lo`` first (often the answer), then at ``hi`` (None when even that fails),
    then by bisection.
    """
    found = probe(lo)
    if found is not None:
        return lo, found
    best = probe(hi) if hi > lo else None
    if best is None:
        return None
    lo += 1
    while lo < hi:
        mid = (lo + hi) // 2
        result = probe(mid)
        if result is None:
            lo = mid + 1
        else:
            best, hi = result, mid
    return hi, best


def min_cost_full_matching(
    row: IntArray, col: IntArray, cost: FloatArray, shape: tuple[int, int]
) -> IntArray | None:
    """Column matched to each row in a minimum-cost matching that covers every row.

    ``row``, ``col``, ``cost`` list the allowed edges (no duplicates); ``shape`` is
    (rows, columns) with rows <= columns. Returns ``None`` when no matching covers every row.
    """
    rows, cols = shape
    if rows == 0:
        return np.empty(0, dtype=np.int64)
    if rows * cols <= DENSE_LIMIT:
        dense = np.full(shape, np.inf)
        dense[row, col] = cost
        try:
            r, c = linear_sum_assignment(dense)
        except ValueError:  # no full matching
            return None
        if len(r) < rows or np.isinf(dense[r, c]).any():
            return None
        matched = np.empty(rows, dtype=np.int64)
        matched[r] = c
        return matched
    pattern = csr_array((np.ones(len(row), dtype=np.int8), (row, col)), shape=shape)
    if np.any(maximum_bipartite_matching(pattern, perm_type="column") < 0):
        return None
    shifted = cost - cost.min() + 1.0  # no zero weights: the sparse solver drops them
    r, c = min_weight_full_bipartite_matching(csr_array((shifted, (row, col)), shape=shape))
    matched = np.empty(rows, dtype=np.int64)
    matched[r] = c
    return matched


def matched_edges(row: IntArray, col: IntArray, matched: IntArray, cols: int) -> IntArray:
    """Index into the edge lists ``row``, ``col`` (no duplicates) of each row's matched edge,
    ``matched`` giving each row's column (as :func:`min_cost_full_matching` returns it) and
    ``cols`` the number of columns."""
    key = row * cols + col
    order = np.argsort(key)
    return order[np.searchsorted(key[order], np.arange(len(matched)) * cols + matched)]
