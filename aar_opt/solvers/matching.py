"""Minimum-cost full matchings of receivers to slots, robust to SciPy's sparse solver hangs.

:func:`scipy.sparse.csgraph.min_weight_full_bipartite_matching` can loop forever on small
float-valued inputs (a 5 × 5 case with weighted times is in the tests). Matrices of up to
:data:`DENSE_LIMIT` cells therefore go to :func:`scipy.optimize.linear_sum_assignment` on a
dense matrix (forbidden pairs at +inf); larger ones to the sparse solver after a feasibility
check by maximum matching.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import linear_sum_assignment
from scipy.sparse import csr_array
from scipy.sparse.csgraph import maximum_bipartite_matching, min_weight_full_bipartite_matching

DENSE_LIMIT = 4_000_000

IntArray = NDArray[np.int64]
FloatArray = NDArray[np.float64]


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
