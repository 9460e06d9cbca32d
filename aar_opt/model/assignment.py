"""Pair variables x[i, s] (one binary per allowed pair) and the assignment rows C1 and C2.

Column p < E is ``x`` of pair p of ``problem.pairs``, in the pairs' order; a receiver with no
allowed pair keeps an empty C1 row ``1 <= 0 <= 1``, so the model is infeasible as it should be.
"""

from __future__ import annotations

import numpy as np

from aar_opt.model.blocks import ColumnBlock, RowBlock, receiver_labels, slot_labels
from aar_opt.slots import Problem


def pair_columns(problem: Problem) -> ColumnBlock:
    """One binary column per allowed pair, named ``x_<receiver>_<slot>``."""
    e = len(problem.pairs)

    def names() -> list[str]:
        receivers, slots = receiver_labels(problem), slot_labels(problem)
        p = problem.pairs
        return [f"x_{receivers[i]}_{slots[s]}"
                for i, s in zip(p.receiver.tolist(), p.slot.tolist(), strict=True)]

    return ColumnBlock(np.zeros(e), np.ones(e), np.ones(e, dtype=bool), names)


def each_receiver_once(problem: Problem) -> RowBlock:
    """C1: ``sum_s x[i, s] = 1`` for every receiver i (row i)."""
    n, p = problem.n_receivers, problem.pairs
    col = np.arange(len(p), dtype=np.int64)

    def names() -> list[str]:
        return [f"once_{label}" for label in receiver_labels(problem)]

    return RowBlock(p.receiver.astype(np.int64), col, np.ones(len(p)), np.ones(n), np.ones(n),
                    names)


def slot_at_most_once(problem: Problem) -> RowBlock:
    """C2: ``sum_i x[i, s] <= 1`` for every slot s that at least two pairs share."""
    p = problem.pairs
    counts = np.bincount(p.slot, minlength=len(problem.slots))
    shared = np.flatnonzero(counts >= 2)
    row_of_slot = np.full(len(problem.slots), -1, dtype=np.int64)
    row_of_slot[shared] = np.arange(len(shared))
    keep = np.flatnonzero(row_of_slot[p.slot] >= 0)
    rows = row_of_slot[p.slot[keep]]

    def names() -> list[str]:
        labels = slot_labels(problem)
        return [f"slot_{labels[s]}" for s in shared.tolist()]

    m = len(shared)
    return RowBlock(rows, keep.astype(np.int64), np.ones(len(keep)),
                    np.full(m, -np.inf), np.ones(m), names)
