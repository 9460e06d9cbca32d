"""The canonical MILP: its rows and columns on a hand-made instance, and its optima.

The hand instance (:func:`tests.helpers.at_a`): one tanker (period T = 2 (352 + pi R / 150) s with
R = 150**2 / g, about 800.106 s) and three receivers parked on its point A, released at 0,
burning 0.5 kg/s while holding, reserve 600 kg. At A the cruise costs nothing and ebar = 0,
so receiver i can take slot A pass p (tau = pT) while ``f_i - 0.5 pT >= 600``:

- R1, f = 1300 kg: tau <= 1400 s, passes 0 and 1;
- R2, f = 1500 kg: tau <= 1800 s, passes 0, 1, 2;
- R3, f = 1700 kg: tau <= 2200 s, passes 0, 1, 2.

Point B is about 53 km away: 1325 kg of cruise at 40 m/kg, more than any spare fuel, so no
B slot is allowed: 8 pairs, and the three receivers use exactly the slots 0, T, 2T.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse

from aar_opt.model import (
    build_model,
    chosen_pairs,
    decode,
    reported_objective,
)
from aar_opt.options import Objective, Order, Sequencing, SolveOptions
from aar_opt.pair_objective import objective_of_pairs
from tests.helpers import PERIOD_S, at_a


def test_hand_instance_pairs_and_period() -> None:
    problem = at_a()
    assert problem.tracks.period_s[0] == pytest.approx(PERIOD_S)
    assert np.diff(problem.pairs.start).tolist() == [2, 3, 3]
    assert set(problem.slots.side[problem.pairs.slot].tolist()) == {0}


def test_rows_of_each_family() -> None:
    # C1: 3 rows. C2: slots A0 and A1 (3 pairs each) and A2 (R2, R3): 3 rows.
    # C4: just before slot T the pairs at T and 2T hold (3 receivers, 2 slots), just before
    # 2T the pairs at 2T (2 receivers, 1 slot). With m = 2 neither can exceed m: no row; with
    # m = 1 only the row at T can (the one at 2T is capped at 1 by C2).
    model = build_model(at_a(points_per_side=2), SolveOptions())
    sizes = model.summary()["rows_by_family"]
    assert sizes["once"] == 3 and sizes["slot"] == 3 and sizes["capacity"] == 0
    tight = build_model(at_a(points_per_side=1), SolveOptions()).summary()["rows_by_family"]
    assert tight["capacity"] == 1
    assert model.n_pairs == 8 and model.n_cols == 8 and bool(model.integer.all())
    assert isinstance(model.A, scipy.sparse.csr_array) and model.A.shape == (model.n_rows, 8)


def test_fixed_sequence_rows() -> None:
    # sequence R1, R2, R3 (least fuel first). Aggregated: one row per link that can bind
    # (R1's latest T > R2's earliest 0; R2's 2T > R3's 0): 2 rows.
    # Time-indexed: for R1 -> R2 the distinct pair times of R1 above R2's first (0): T;
    # for R2 -> R3: T and 2T: 3 rows.
    problem = at_a()
    aggregated = build_model(problem, SolveOptions(sequencing=Sequencing.AGGREGATED))
    indexed = build_model(problem, SolveOptions(sequencing=Sequencing.DISAGGREGATED))
    assert aggregated.summary()["rows_by_family"]["sequence"] == 2
    assert indexed.summary()["rows_by_family"]["sequence"] == 3


def test_names_are_unique_and_cover_every_row_and_column() -> None:
    problem = at_a(points_per_side=1, classes=(0, 1, 1))
    for order in Order:
        for objective in (Objective.MIN_FUEL, Objective.MAKESPAN):
            model = build_model(problem, SolveOptions(order=order, objective=objective))
            assert len(set(model.row_names)) == model.n_rows
            assert len(set(model.col_names)) == model.n_cols
    assert build_model(problem, SolveOptions()).col_names[0] == "x_R1_T1_A0"


def test_objective_costs_and_sense() -> None:
    # total_time: c = tau - r = tau; mean_fuel: c = -phi / 3, sense -1.
    problem = at_a()
    total = build_model(problem, SolveOptions(objective=Objective.TOTAL_TIME))
    assert total.sense == 1.0
    np.testing.assert_allclose(total.c, problem.pairs.time_s)
    mean = build_model(problem, SolveOptions(objective=Objective.MEAN_FUEL))
    assert mean.sense == -1.0
    np.testing.assert_allclose(mean.c, -problem.pairs.fuel_kg / 3)
    for objective, extra in ((Objective.MIN_FUEL, 1), (Objective.MAKESPAN, 1),
                             (Objective.WEIGHTED_TIME, 0)):
        model = build_model(problem, SolveOptions(objective=objective))
        assert model.n_cols == 8 + extra


def test_decode_and_reported_objective() -> None:
    # R1 at 0, R2 at T, R3 at 2T: pairs 0 (R1 A0), 3 (R2 A1), 7 (R3 A2).
    problem = at_a()
    model = build_model(problem, SolveOptions(objective=Objective.MEAN_FUEL))
    x = np.zeros(model.n_cols)
    x[[0, 3, 7]] = 1.0
    slots = decode(problem, model, x)
    assert problem.slots.passes[slots].tolist() == [0, 1, 2]
    # mean fuel (1300 + 1500 + 1700) / 3 - 0.5 (0 + T + 2T) / 3 = 1500 - 0.5 T
    assert reported_objective(model, x) == pytest.approx(1500 - 0.5 * PERIOD_S)
    assert objective_of_pairs(problem, Objective.MIN_FUEL, chosen_pairs(problem, model, x)) \
        == pytest.approx(1700 - PERIOD_S)
    x[1] = 1.0  # R1 twice
    with pytest.raises(ValueError, match="receiver R1 2 slots"):
        decode(problem, model, x)
    with pytest.raises(ValueError, match="3 values"):
        decode(problem, model, np.ones(3))


def test_model_arrays_are_read_only() -> None:
    model = build_model(at_a(), SolveOptions())
    with pytest.raises(ValueError, match="read-only"):
        model.c[0] = 1.0
