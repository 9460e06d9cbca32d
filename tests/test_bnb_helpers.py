"""The shared helpers of ``bnb``: the bisection of a bottleneck threshold, the fixed point of
a ban rule, the step of the earliest sweep."""

from __future__ import annotations

import numpy as np

from aar_opt.solvers.bnb.bans import fixed_point
from aar_opt.solvers.bnb.earliest_sweep import join
from aar_opt.solvers.bnb.matching_kernels import least_value


def test_least_value_bisects_from_the_known_bound() -> None:
    """Values 1, 2, 4, 8, 16 and a probe passing from 8 on: from the bound 2 the least
    passing value is 8, with the probe's result; it never probes below the bound, and a
    probe that never passes, or a bound past the last value, gives None."""
    probed: list[float] = []

    def probe(value: float) -> str | None:
        probed.append(value)
        return f"at {value:g}" if value >= 8 else None

    assert least_value([1.0, 2.0, 4.0, 8.0, 16.0], 2.0, probe) == (8.0, "at 8")
    assert min(probed) == 2.0
    assert least_value(np.array([1.0, 2.0]), 0.0, lambda _: None) is None
    assert least_value([1.0, 2.0], 3.0, probe) is None


def test_fixed_point_bans_until_nothing_more_is_banned() -> None:
    """A rule that bans the last pair still allowed while more than two are: from five
    pairs it stops at two, round by round."""

    def over(alive: np.ndarray) -> np.ndarray:
        out = np.zeros_like(alive)
        if alive.sum() > 2:
            out[np.flatnonzero(alive)[-1]] = True
        return out

    left = fixed_point(np.ones(5, dtype=bool), over)
    assert left.tolist() == [True, True, False, False, False]
    assert fixed_point(np.ones(5, dtype=bool), over, rounds=1).sum() == 4


def test_join_places_a_receiver_at_the_current_bucket_only_while_slots_match() -> None:
    """Bucket 3 holds a receiver on slot bit 1; one that may take bits 1 or 2 joins it (the
    matching moves neither or both), one that may take only bit 1 cannot, and at a later
    bucket a receiver opens it alone."""
    members, owner = [0b01], {0b01: 0}
    assert join(3, 0b11, 3, members, owner) == ([0b01, 0b11], {0b01: 0, 0b10: 1})
    assert join(3, 0b01, 3, [0b01], {0b01: 0}) is None
    assert join(5, 0b100, 3, [0b01], {0b01: 0}) == ([0b100], {0b100: 0})
