"""Hand-worked rows of :mod:`aar_opt.model` that the mutation run showed unchecked
(results/mutation/README.md names each mutant these tests kill): the sequencing rows of every
order and form written out in full, names, coefficients and bounds.

The hand instance (:func:`tests.helpers.at_a`, see ``tests/test_model.py``): the pairs are R1
at A passes 0, 1 and R2, R3 at A passes 0, 1, 2, at tau = phi + pT (phi = AT_A_PHASE_S).
Slot time ranks count every slot time, A and B (B passes at T/2 + pT): A pass p has rank 2p.
With the classes (0, 1, unclassed) the class ranks are 0, 1, 2: two boundaries.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from aar_opt.geometry import racetracks
from aar_opt.instance_format import instance_from_dict
from aar_opt.model import build_model, chosen_pairs
from aar_opt.model.blocks import safe_names, time_ranks
from aar_opt.model.export import write_milp
from aar_opt.model.milp import MilpModel
from aar_opt.options import CapacityForm, Objective, Order, Sequencing, SolveOptions
from aar_opt.slots import build_problem
from tests.helpers import (
    AT_A_PHASE_S,
    AT_A_ROUTE_M,
    ELEVEN_KM_FROM_A,
    PERIOD_S,
    at_a,
    instance_dict,
    receiver,
)

A = [AT_A_PHASE_S + p * PERIOD_S for p in range(3)]  # tau of A passes 0, 1, 2
LAST_SLOT_S = AT_A_PHASE_S + PERIOD_S / 2 + 3 * PERIOD_S  # B pass 3, the latest of 4 passes
# classes (1, 0, unclassed) on the hand instance, R2 then R1 then R3: T_0 = {2, 4}, T_1 = {2}
# (see the two tests that expect them, with R2 released at 0 s and at 100 s)
CLASSES_1_0_ROWS = [
    ("cls_R1_before_b1_t2", {"x_R1_T1_A1": 1.0, "boundary_1_t2": -1.0}),
    ("cls_R2_before_b0_t2", {"x_R2_T1_A1": 1.0, "x_R2_T1_A2": 1.0, "boundary_0_t2": -1.0}),
    ("cls_R2_before_b0_t4", {"x_R2_T1_A2": 1.0, "boundary_0_t4": -1.0}),
    ("cls_mono_b0_t4", {"boundary_0_t4": 1.0, "boundary_0_t2": -1.0}),
    ("cls_b0_t2_before_R1", {"x_R1_T1_A1": -1.0, "boundary_0_t2": 1.0}),
    ("cls_b0_t4_before_R1", {"boundary_0_t4": 1.0}),
    ("cls_b1_t2_before_R3", {"x_R3_T1_A1": -1.0, "x_R3_T1_A2": -1.0, "boundary_1_t2": 1.0}),
]


def _sequence_rows(model: MilpModel) -> list[tuple[str, dict[str, float], float, float]]:
    """The sequence family: (name, {column name: coefficient}, lower, upper) per row."""
    (_, start, stop), = [b for b in model.blocks if b[0] == "sequence"]
    dense = model.A.toarray()
    return [(model.row_names[i],
             {model.col_names[j]: float(dense[i, j]) for j in np.flatnonzero(dense[i])},
             float(model.row_lower[i]), float(model.row_upper[i])) for i in range(start, stop)]


def _model(order: Order, form: Sequencing, classes: tuple[int | None, ...] = (None,) * 3
           ) -> MilpModel:
    return build_model(at_a(classes=classes),
                       SolveOptions(order=order, sequencing=form, capacity=False))


def _check(got: list[tuple[str, dict[str, float], float, float]],
           expected: list[tuple[str, dict[str, float]]]) -> None:
    """Rows ``expected`` (name, coefficients), each ``-inf <= . <= 0``."""
    assert [name for name, *_ in got] == [name for name, _ in expected]
    for (_, coefficients, lower, upper), (_, want) in zip(got, expected, strict=True):
        assert coefficients == pytest.approx(want)
        assert (lower, upper) == (-np.inf, 0.0)


def test_fixed_aggregated_rows() -> None:
    """Sequence R1, R2, R3: sum tau x of each receiver minus its successor's, <= 0."""
    _check(_sequence_rows(_model(Order.FIXED, Sequencing.AGGREGATED)), [
        ("seq_R1_R2", {"x_R1_T1_A0": A[0], "x_R1_T1_A1": A[1], "x_R2_T1_A0": -A[0],
                       "x_R2_T1_A1": -A[1], "x_R2_T1_A2": -A[2]}),
        ("seq_R2_R3", {"x_R2_T1_A0": A[0], "x_R2_T1_A1": A[1], "x_R2_T1_A2": A[2],
                       "x_R3_T1_A0": -A[0], "x_R3_T1_A1": -A[1], "x_R3_T1_A2": -A[2]}),
    ])


def test_fixed_time_indexed_rows() -> None:
    """X_a(t) <= X_b(t) at each pair time of a above b's first (rank 0): R1 -> R2 at rank 2
    (A pass 1); R2 -> R3 at ranks 2 and 4."""
    _check(_sequence_rows(_model(Order.FIXED, Sequencing.DISAGGREGATED)), [
        ("seq_R1_R2_t2", {"x_R1_T1_A1": 1.0, "x_R2_T1_A1": -1.0, "x_R2_T1_A2": -1.0}),
        ("seq_R2_R3_t2", {"x_R2_T1_A1": 1.0, "x_R2_T1_A2": 1.0, "x_R3_T1_A1": -1.0,
                          "x_R3_T1_A2": -1.0}),
        ("seq_R2_R3_t4", {"x_R2_T1_A2": 1.0, "x_R3_T1_A2": -1.0}),
    ])


def test_classes_aggregated_rows() -> None:
    """Boundaries b0 (class 0 | 1) and b1 (1 | unclassed), continuous, between the first
    and the last slot time: tau(R1) <= b0, tau(R2) <= b1, then b0 <= tau(R2), b1 <= tau(R3)."""
    model = _model(Order.CLASSES, Sequencing.AGGREGATED, (0, 1, None))
    r2 = {"x_R2_T1_A0": A[0], "x_R2_T1_A1": A[1], "x_R2_T1_A2": A[2]}
    _check(_sequence_rows(model), [
        ("cls_R1_before_b0", {"x_R1_T1_A0": A[0], "x_R1_T1_A1": A[1], "boundary_0": -1.0}),
        ("cls_R2_before_b1", {**r2, "boundary_1": -1.0}),
        ("cls_b0_before_R2", {**{k: -v for k, v in r2.items()}, "boundary_0": 1.0}),
        ("cls_b1_before_R3", {"x_R3_T1_A0": -A[0], "x_R3_T1_A1": -A[1], "x_R3_T1_A2": -A[2],
                              "boundary_1": 1.0}),
    ])
    assert model.col_names[model.n_pairs:] == ("boundary_0", "boundary_1")
    np.testing.assert_allclose(model.col_lower[model.n_pairs:], [A[0], A[0]])
    np.testing.assert_allclose(model.col_upper[model.n_pairs:], [LAST_SLOT_S] * 2)
    assert model.integer.dtype == np.bool_ and not model.integer[model.n_pairs:].any()


def test_classes_time_indexed_rows() -> None:
    """T_0 = R1's pair times above R2's first (rank 0): {2}; T_1 = R2's above R3's first:
    {2, 4}. So y[0, 2], y[1, 2], y[1, 4] in [0, 1]; a rows X_R1(2) <= y[0, 2],
    X_R2(2) <= y[1, 2], X_R2(4) <= y[1, 4]; y[1, 4] <= y[1, 2]; b rows at the first time of
    T_c after each pair time of the next class's receiver: y[0, 2] <= X_R2(2) (after rank 0),
    y[1, 2] <= X_R3(2) (after 0) and y[1, 4] <= X_R3(4) (after 2); none after rank 4."""
    model = _model(Order.CLASSES, Sequencing.DISAGGREGATED, (0, 1, None))
    _check(_sequence_rows(model), [
        ("cls_R1_before_b0_t2", {"x_R1_T1_A1": 1.0, "boundary_0_t2": -1.0}),
        ("cls_R2_before_b1_t2", {"x_R2_T1_A1": 1.0, "x_R2_T1_A2": 1.0, "boundary_1_t2": -1.0}),
        ("cls_R2_before_b1_t4", {"x_R2_T1_A2": 1.0, "boundary_1_t4": -1.0}),
        ("cls_mono_b1_t4", {"boundary_1_t4": 1.0, "boundary_1_t2": -1.0}),
        ("cls_b0_t2_before_R2", {"x_R2_T1_A1": -1.0, "x_R2_T1_A2": -1.0, "boundary_0_t2": 1.0}),
        ("cls_b1_t2_before_R3", {"x_R3_T1_A1": -1.0, "x_R3_T1_A2": -1.0, "boundary_1_t2": 1.0}),
        ("cls_b1_t4_before_R3", {"x_R3_T1_A2": -1.0, "boundary_1_t4": 1.0}),
    ])
    assert model.col_names[model.n_pairs:] == ("boundary_0_t2", "boundary_1_t2",
                                               "boundary_1_t4")
    assert model.col_lower[model.n_pairs:].tolist() == [0.0] * 3
    assert model.col_upper[model.n_pairs:].tolist() == [1.0] * 3
    assert model.integer.dtype == np.bool_ and not model.integer[model.n_pairs:].any()


def test_classes_time_indexed_rows_with_the_last_boundary_at_one_time() -> None:
    """Classes (1, 0, unclassed): R2 first, then R1, then R3. T_0 = R2's pair times above
    R1's first: {2, 4}; T_1 = R1's above R3's first: {2}, the last y alone in its class.
    b rows: after R1's rank 0, y[0, 2] <= X_R1(2); after R1's last pair (rank 2) the next
    time of T_0 is 4, where R1 has no pair: y[0, 4] <= 0; after R3's rank 0,
    y[1, 2] <= X_R3(2)."""
    model = _model(Order.CLASSES, Sequencing.DISAGGREGATED, (1, 0, None))
    _check(_sequence_rows(model), CLASSES_1_0_ROWS)
    assert model.col_names[model.n_pairs:] == ("boundary_0_t2", "boundary_0_t4",
                                               "boundary_1_t2")


def test_export_names_are_made_safe_and_unique() -> None:
    """Every character outside [A-Za-z0-9_.] becomes "_"; receivers "R-1" and "R 1" then
    share the label R_1, so every column and row name gets its index appended."""
    assert safe_names(["R-1", "T 2/a", "ok_1.5"]) == ["R_1", "T_2_a", "ok_1.5"]
    data = instance_dict([receiver("R-1"), receiver("R 1", position_m=[-50000.0, -30000.0])])
    model = build_model(build_problem(instance_from_dict(data)), SolveOptions())
    names = model.col_names
    assert len(set(names)) == len(names) == model.n_cols
    assert all(name.endswith(f"_{k}") for k, name in enumerate(names))
    assert names[0].startswith("x_R_1_T1_")


def test_export_to_an_unknown_format(tmp_path: Path) -> None:
    """Only MPS and LP files are written; the error names the format asked for."""
    model = _model(Order.FREE, Sequencing.AGGREGATED)
    with pytest.raises(ValueError, match=r"^format 'xml' must be one of mps, lp$"):
        write_milp(model, tmp_path / "model.xml", "xml")


def _released(release_s: tuple[float, float, float], order: Order = Order.FIXED,
              form: Sequencing = Sequencing.AGGREGATED,
              classes: tuple[int | None, ...] = (None,) * 3) -> MilpModel:
    """:func:`tests.helpers.at_a` with the receivers released at ``release_s``: released at
    r, a receiver reaches A at r + phi and holds from there."""
    data = instance_dict([receiver("R1", turn_radius_m=1.0)], horizon_passes=4)
    data["queue"]["points_per_side"] = 2
    data["tankers"][0]["phase_s"] = AT_A_PHASE_S
    tracks = racetracks(instance_from_dict(data))
    position = (tracks.gate_m[0, 0]
                + (AT_A_ROUTE_M - tracks.procedure_m) * tracks.outboard[0, 0]).tolist()
    data["receivers"] = [
        receiver(f"R{i + 1}", position_m=position, heading_rad=float(tracks.gate_heading_rad[0, 0]),
                 turn_radius_m=1.0, fuel_kg=fuel + AT_A_ROUTE_M / 40.0, loiter_burn_kg_s=0.5,
                 range_m_per_kg=40.0, reserve_kg=600.0, release_s=release_s[i],
                 priority_class=classes[i])
        for i, fuel in enumerate((1300.0, 1500.0, 1700.0))]
    return build_model(build_problem(instance_from_dict(data)),
                       SolveOptions(order=order, sequencing=form, capacity=False))


def test_fixed_aggregated_rows_with_a_link_that_cannot_bind() -> None:
    """R2 released at 1,000 s misses A passes 0 and 1 and takes pass 2 (holding 600 s,
    1,200 kg left) or 3 (800 kg): R1's last pair (pass 1) is before R2's first, so the link
    R1 -> R2 holds whatever is chosen and has no row; R2 -> R3 has one."""
    rows = _sequence_rows(_released((0.0, 1000.0, 0.0)))
    _check(rows, [
        ("seq_R2_R3", {"x_R2_T1_A2": A[2], "x_R2_T1_A3": A[2] + PERIOD_S, "x_R3_T1_A0": -A[0],
                       "x_R3_T1_A1": -A[1], "x_R3_T1_A2": -A[2]}),
    ])


def test_fixed_aggregated_rows_where_only_the_second_link_shows_it_binds() -> None:
    """R3 released at 100 s misses pass 0 and takes passes 1 or 2 (1,350 or 950 kg left):
    R1's last pair (pass 1) is not after R3's first, yet R2's (pass 2) is, so both links
    have a row."""
    rows = _sequence_rows(_released((0.0, 0.0, 100.0)))
    assert [name for name, *_ in rows] == ["seq_R1_R2", "seq_R2_R3"]
    assert rows[1][1] == pytest.approx({"x_R2_T1_A0": A[0], "x_R2_T1_A1": A[1],
                                        "x_R2_T1_A2": A[2], "x_R3_T1_A1": -A[1],
                                        "x_R3_T1_A2": -A[2]})


def test_time_indexed_rows_where_one_receiver_starts_at_the_time_the_last_ends() -> None:
    """R2 released at 100 s misses pass 0: R1 takes passes 0, 1 (ranks 0, 2), R2 passes 1, 2
    (2, 4), R3 passes 0, 1, 2; R2's first pair is at the rank of R1's last, so only its
    receiver tells where each group of pairs starts and ends.

    Fixed: R1 -> R2 has no pair time of R1 above R2's first (2); R2 -> R3 rows at 2 and 4.
    Classes (1, 0, unclassed), so R2, then R1, then R3: T_0 = R2's times above R1's first
    (0) = {2, 4}, T_1 = R1's above R3's first = {2}; after R1's last pair (rank 2) the next
    time of T_0 is 4, where R1 has no pair: y[0, 4] <= 0."""
    _check(_sequence_rows(_released((0.0, 100.0, 0.0), form=Sequencing.DISAGGREGATED)), [
        ("seq_R2_R3_t2", {"x_R2_T1_A1": 1.0, "x_R2_T1_A2": 1.0, "x_R3_T1_A1": -1.0,
                          "x_R3_T1_A2": -1.0}),
        ("seq_R2_R3_t4", {"x_R2_T1_A2": 1.0, "x_R3_T1_A2": -1.0}),
    ])
    model = _released((0.0, 100.0, 0.0), Order.CLASSES, Sequencing.DISAGGREGATED, (1, 0, None))
    _check(_sequence_rows(model), CLASSES_1_0_ROWS)


def test_time_ranks_and_the_summary() -> None:
    """The hand instance's 8 slots (A and B, 4 passes) are at 8 distinct times, in order:
    ranks 0..7. The fixed time-indexed model (the default): 8 pair binaries, rows 3 (C1) +
    3 (C2: slots A0, A1, A2 are each shared) + 3 (:func:`test_fixed_time_indexed_rows`),
    nonzeros 8 + 8 + 9."""
    problem = at_a()
    assert time_ranks(problem).tolist() == list(range(8))
    assert time_ranks(problem).dtype == np.int64
    assert build_model(problem, SolveOptions(capacity=False)).summary() == {
        "rows": 9, "cols": 8, "binaries": 8, "nonzeros": 25,
        "rows_by_family": {"once": 3, "slot": 3, "sequence": 3, "objective": 0},
        "nonzeros_by_family": {"once": 8, "slot": 8, "sequence": 9, "objective": 0},
    }


def test_chosen_pairs_with_a_receiver_left_out() -> None:
    """x choosing R1's and R2's first pairs only: R3, the last receiver, has no slot."""
    problem = at_a()
    model = build_model(problem, SolveOptions())
    x = np.zeros(model.n_cols)
    x[[0, 2]] = 1.0
    with pytest.raises(ValueError, match="^solution gives receiver R3 0 slots, not one$"):
        chosen_pairs(problem, model, x)


@pytest.mark.parametrize("form", list(CapacityForm))
def test_integrality_flags_are_booleans_in_every_form(form: CapacityForm) -> None:
    """Pair binaries are integer, every auxiliary column (class boundaries, occupancies,
    the objective's z) is continuous, and the flags are a bool array."""
    problem = at_a(points_per_side=1, classes=(0, 1, None))
    for sequencing in Sequencing:
        model = build_model(problem, SolveOptions(
            order=Order.CLASSES, sequencing=sequencing, capacity=True, capacity_form=form,
            objective=Objective.MIN_FUEL))
        assert model.integer.dtype == np.bool_
        assert model.integer.tolist() == [True] * model.n_pairs + [False] * (
            model.n_cols - model.n_pairs)


@pytest.mark.parametrize("order", list(Order))
@pytest.mark.parametrize("sequencing", list(Sequencing))
def test_a_problem_without_pairs_builds_an_infeasible_model(order: Order,
                                                           sequencing: Sequencing) -> None:
    """Reserve 1,480 kg: the 27.5 kg cruise to A already leaves less, and B is farther, so
    neither receiver has a pair; the model keeps their empty C1 rows 1 <= 0 <= 1."""
    data = instance_dict([receiver(f"R{i}", position_m=ELEVEN_KM_FROM_A, reserve_kg=1480.0,
                                   priority_class=c) for i, c in ((1, None), (2, 0))])
    problem = build_problem(instance_from_dict(data))
    assert len(problem.pairs) == 0
    model = build_model(problem, SolveOptions(order=order, sequencing=sequencing))
    assert model.n_pairs == 0
    assert model.summary()["rows_by_family"]["once"] == 2
    assert model.row_lower[:2].tolist() == model.row_upper[:2].tolist() == [1.0, 1.0]


def test_two_receivers_are_sequenced() -> None:
    """R2 (1,400 kg) before R1 (1,500 kg), both at A passes 1 on (e = 100 s): R2's last pass
    is after R1's first, so the fixed order has the one row seq_R2_R1."""
    data = instance_dict([receiver("R1", position_m=ELEVEN_KM_FROM_A),
                          receiver("R2", position_m=ELEVEN_KM_FROM_A, fuel_kg=1400.0)])
    model = build_model(build_problem(instance_from_dict(data)),
                        SolveOptions(order=Order.FIXED, sequencing=Sequencing.AGGREGATED))
    assert [name for name, *_ in _sequence_rows(model)] == ["seq_R2_R1"]
