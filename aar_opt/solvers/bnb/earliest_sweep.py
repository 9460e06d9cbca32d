"""The earliest sweep: a lower bound on every later receiver's time, memoised.

Positions k, k+1, ... each have a row: the buckets it may take, per bucket the slots it could
take there (bits) and its bound term there. In turn every position takes the earliest bucket
at or after the previous one where it and the positions already in that bucket can still be
given distinct slots (a small matching over the bucket's slots). Every completion of a node
is feasible for this relaxation, and the sweep minimises every position's time at once in it
(exchange argument: the positions the sweep puts in a bucket before position j are a subset
of those any completion puts there, and a subset of a matchable set is matchable), so each
sweep time bounds that position's time from below. The sweep from (position, bucket,
positions in it) depends on nothing else and is memoised.

The fixed order's rows are its receivers (:mod:`.fixed_order`); the classes order's are virtual
receivers, one per class member, allowed any pair of the class (:mod:`.virtual_sweep`). Each
step of every sweep, memoised or against the slots and occupancy of a node (the fixed order's
look-ahead, the virtual sweep's current class), tries a receiver's buckets in turn with
:func:`join`.

References:

- P. Hall (1935), On representatives of subsets, J. London Math. Soc. 10, 26-30: which sets of
  positions a bucket's slots can serve.
"""

from __future__ import annotations

from bisect import bisect_left

from aar_opt.solvers.bnb.matching_kernels import augment
from aar_opt.solvers.bnb.tables import INF, MEMO_LIMIT, Tables

Bucket = tuple[list[int], dict[int, int]]  # the slot masks of a bucket's receivers, matched
# to slots (bit -> receiver)


def join(b: int, mask: int, t: int, members: list[int], owner: dict[int, int]
         ) -> Bucket | None:
    """A receiver that may take the slots ``mask`` (bits) of bucket ``b``, at or after the
    current bucket ``t``, in the sweep: at a later bucket it opens it alone; at ``t`` it
    joins when it and the receivers already there (``members``, matched by ``owner``, both
    grown in place) can still be given distinct slots (Kuhn). The bucket's receivers and
    matching then; None when it cannot join."""
    if b != t:
        return [mask], {mask & -mask: 0}
    members.append(mask)
    if augment(members, owner, len(members) - 1):
        return members, owner
    members.pop()
    return None


class Sweep:
    """Memoised earliest sweep over rows: ``buckets[k]`` (sorted), ``masks[k]`` (slot bits per
    bucket), ``terms[k]`` (bound term per bucket), one row per position."""

    def __init__(self, tables: Tables, buckets: list[list[int]], masks: list[list[int]],
                 terms: list[list[float]]) -> None:
        self.tables = tables
        self.buckets, self.masks, self.terms = buckets, masks, terms
        self.memo: dict[int, float] = {}
        self.stride = max(tables.bucket_slots) + 1
        self.n_buckets = len(tables.bucket_slots)

    def mask_at(self, k: int, t: int) -> int:
        """Slots of bucket t that position k could take (as bits)."""
        buckets = self.buckets[k]
        idx = bisect_left(buckets, t)
        return self.masks[k][idx] if idx < len(buckets) and buckets[idx] == t else 0

    def tail(self, k: int, t: int, c: int) -> float:
        """Memoised sweep of positions k.. ; bucket t holds positions k-c..k-1.

        A position joins the current bucket when it and the bucket's other members can still
        be given distinct slots there (a matching), otherwise it takes its next bucket.
        """
        n = self.tables.n
        memo, stride, nb = self.memo, self.stride, self.n_buckets
        is_max = self.tables.is_max
        caps = self.tables.bucket_slots
        trail: list[tuple[int, float]] = []
        value = -INF if is_max else 0.0
        members: list[int] | None = None  # masks of positions k-c..k-1 at t, once needed
        owner: dict[int, int] = {}
        while k < n:
            key = (k * nb + t) * stride + c
            found = memo.get(key)
            if found is not None:
                value = found
                break
            buckets, masks = self.buckets[k], self.masks[k]
            idx = bisect_left(buckets, t)
            if idx < len(buckets) and buckets[idx] == t:
                if c >= caps[t]:
                    idx += 1
                elif members is None:
                    members = [self.mask_at(j, t) for j in range(k - c, k)]
                    owner = {}
                    for j in range(c):
                        augment(members, owner, j)
            joined = None
            while idx < len(buckets) and (joined := join(buckets[idx], masks[idx], t,
                                                         members or [], owner)) is None:
                idx += 1
            if joined is None:
                memo[key] = INF
                value = INF
                break
            members, owner = joined
            trail.append((key, self.terms[k][idx]))
            u = buckets[idx]
            c = c + 1 if u == t else 1
            t = u
            k += 1
        for key, term in reversed(trail):
            value = (term if term > value else value) if is_max else term + value
            memo[key] = value
        if len(memo) > MEMO_LIMIT:
            memo.clear()
        return value
