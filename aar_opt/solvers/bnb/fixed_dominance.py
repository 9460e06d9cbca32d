"""Dominance of partial schedules in the fixed order.

Two partial schedules at the same depth with the same last bucket, the same slots taken in
it and the same occupancy on every queue pass a later receiver could hold through have the
same completions; only the cheaper is expanded.

References:

- T. Ibaraki (1977), The power of dominance relations in branch-and-bound algorithms, J. ACM
  24(2), 264-279.
"""

from __future__ import annotations

import numpy as np

from aar_opt.slots import Problem
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.tables import MEMO_LIMIT, Tables


class FixedDominance:
    """States reached so far in the fixed order (``order``: receivers by position), with the
    least cost of each."""

    def __init__(self, problem: Problem, tables: Tables, state: Occupancy,
                 order: list[int]) -> None:
        tb = tables
        self.tables, self.state = tables, state
        # earliest queue pass any receiver at position >= d could hold through, per queue
        h = problem.slots.horizon_passes
        n_queues = tb.n_flat // h if h else 0
        first = np.full((tb.n + 1, n_queues), h, dtype=np.int64)
        fa, fp = np.asarray(tb.fa), np.asarray(tb.fp)
        for d in range(tb.n - 1, -1, -1):
            i = order[d]
            lo, hi = tb.start[i], tb.start[i + 1]
            holding = fa[lo:hi] <= fp[lo:hi]
            row = first[d + 1].copy()
            if holding.any():
                q, a = np.divmod(fa[lo:hi][holding], h)
                np.minimum.at(row, q, a)
            first[d] = row
        self.relevant_from = first
        self.horizon = h
        self.seen: dict[tuple[int, int, bytes], float] = {}

    def dominated(self, depth: int, pair: int, cost: float, path: list[int]) -> bool:
        """Record the state reached at ``depth`` (last pair ``pair``); True when an equal
        state was no more expensive."""
        tb = self.tables
        t = tb.bucket[pair]
        taken = tuple(sorted(tb.slot[e] for e in path[-tb.bucket_slots[t]:]
                             if tb.bucket[e] == t))
        parts = [repr(taken).encode()]
        occ = self.state.occ
        if occ is not None:
            h, rel = self.horizon, self.relevant_from[depth]
            for q in range(len(rel)):
                a = int(rel[q])
                if a < h:
                    parts.append(bytes(occ[q * h + a:(q + 1) * h]))
                parts.append(b"|")
        key = (depth, t, b"".join(parts))
        seen = self.seen.get(key)
        if seen is not None and seen <= cost:
            return True
        if len(self.seen) > MEMO_LIMIT:
            self.seen.clear()
        self.seen[key] = cost
        return False
