"""The restricted master of the class chain: its mix meets capacity, costs no less than any
Lagrangian bound of the ascent, and stops the ascent only where no multipliers prove the
incumbent."""

from __future__ import annotations

import numpy as np

from aar_opt.options import Objective
from aar_opt.solvers.bnb.capacity_lp import capacity_matrix
from aar_opt.solvers.bnb.plan import PARAMS
from aar_opt.solvers.bnb.restricted_master import FILL_TOLERANCE, restricted_master
from tests.helpers import root_ascent


def test_the_mix_meets_capacity_and_bounds_every_lagrangian_value_from_above() -> None:
    """wave-n100-k2-s0, mean_fuel: over the ascent's schedules and the incumbent, the mix's
    weights sum to 1, its fill is within capacity, and it costs at least the best bound."""
    search, found = root_ascent("wave/medium/wave-n100-k2-s0", Objective.MEAN_FUEL, False)
    assert search.best.pairs is not None
    schedules = [*found.schedules, list(search.best.pairs)]
    rows, m = capacity_matrix(search.problem)
    mix = restricted_master(search.tables, rows, m, schedules)
    assert mix.within
    assert np.all(mix.weights >= -1e-12) and abs(mix.weights.sum() - 1.0) < 1e-9
    fill = sum(w * (rows @ np.bincount(s, minlength=rows.shape[1]))
               for w, s in zip(mix.weights, schedules, strict=True))
    assert fill.max() <= m + FILL_TOLERANCE
    cost = sum(w * search.tables.cost_array[s].sum()
               for w, s in zip(mix.weights, schedules, strict=True))
    assert abs(mix.cost - cost) <= 1e-9 * abs(cost)
    assert mix.cost >= found.value - 1e-9 * abs(found.value)
    assert (mix.weights > 1e-9).sum() > 1  # a true mix: no single schedule meets capacity


def test_futility_stops_the_ascent_only_where_it_would_not_prove() -> None:
    """wave-n100-k2-s0, both sum objectives: with the futility test the ascent stops within a
    few steps, on a mix of its schedules below the prune level; run out without it, the
    ascent indeed never reaches the prune level."""
    for objective in (Objective.MEAN_FUEL, Objective.TOTAL_TIME):
        search, stopped = root_ascent("wave/medium/wave-n100-k2-s0", objective, True)
        level = search.best.prune_level()
        assert search.best.pairs is not None
        rows, m = capacity_matrix(search.problem)
        mix = restricted_master(search.tables, rows, m,
                                [*stopped.schedules, list(search.best.pairs)])
        assert mix.within and mix.cost < level
        assert len(stopped.schedules) < PARAMS.chain_ascent.rounds // 2
        _, full = root_ascent("wave/medium/wave-n100-k2-s0", objective, False)
        assert len(full.schedules) == PARAMS.chain_ascent.rounds and full.value < level
