"""Anytime measures on small step-function traces, each integrated by hand in a comment."""

from __future__ import annotations

import math

import numpy as np
import pytest

from aar_opt.report.integrals import (
    berthold_gap,
    primal_dual_integral,
    primal_gap_curve,
    primal_integral,
    time_to_bound,
    time_to_first,
    time_to_gap,
    time_to_gap_report,
)
from aar_opt.solvers.trace import TracePoint

NAN = math.nan
# minimised, best known 100, limit 10 s: 120 found at 1 s, 100 with bound 80 at 3 s, proved at 6 s
CLOSING = (TracePoint(1.0, 120.0, NAN), TracePoint(3.0, 100.0, 80.0), TracePoint(6.0, 100.0, 100.0))


def test_berthold_gap_function() -> None:
    assert berthold_gap(100.0, 100.0) == 0.0
    assert berthold_gap(0.0, 0.0) == 0.0
    assert berthold_gap(120.0, 100.0) == pytest.approx(20 / 120)
    assert berthold_gap(100.0, 120.0) == pytest.approx(20 / 120)  # symmetric
    assert berthold_gap(0.0, 3.0) == 1.0
    assert berthold_gap(-4.0, 5.0) == 1.0  # signs differ
    assert berthold_gap(NAN, 5.0) == 1.0 and berthold_gap(5.0, NAN) == 1.0
    assert berthold_gap(math.inf, 5.0) == 1.0


def test_integrals_of_a_closing_trace() -> None:
    # primal: gap 1 on [0, 1), 20/120 on [1, 3), 0 on [3, 10]: 1 + 2/6 = 4/3
    assert primal_integral(CLOSING, 100.0, 10.0) == pytest.approx(4 / 3)
    # primal-dual: 1 on [0, 1), 1 on [1, 3) (no bound), 20/100 on [3, 6), 0 after: 3 + 0.6
    assert primal_dual_integral(CLOSING, 10.0) == pytest.approx(3.6)
    assert time_to_first(CLOSING) == 1.0
    assert time_to_gap(CLOSING) == 6.0
    assert time_to_gap(CLOSING, gap=0.25) == 3.0
    # the first bound, and so a gap report, at 3 s (the incumbent came at 1 s)
    assert time_to_bound(CLOSING) == 3.0 and time_to_gap_report(CLOSING) == 3.0


def test_a_run_without_any_incumbent_scores_the_whole_limit() -> None:
    only_bound = (TracePoint(2.0, NAN, 50.0),)
    assert primal_integral(only_bound, 100.0, 10.0) == 10.0
    assert primal_dual_integral(only_bound, 10.0) == 10.0
    assert primal_integral((), 100.0, 10.0) == 10.0  # a run killed before it reported
    assert time_to_first(only_bound) is None and time_to_gap(only_bound) is None
    # a bound at 2 s, an incumbent at 5 s: a gap report from 5 s
    assert time_to_bound(only_bound) == 2.0 and time_to_gap_report(only_bound) is None
    assert time_to_gap_report((*only_bound, TracePoint(5.0, 90.0, 50.0))) == 5.0


def test_incumbents_of_the_opposite_sign_to_the_reference() -> None:
    # best known -5; incumbent 5 on [0, 4): signs differ, gap 1 (4 s); -4 from 4 s:
    # |-4 - -5| / 5 = 0.2 for 6 s (1.2 s): 5.2
    trace = (TracePoint(0.0, 5.0, NAN), TracePoint(4.0, -4.0, -6.0))
    assert primal_integral(trace, -5.0, 10.0) == pytest.approx(5.2)
    # primal-dual: 1 on [0, 4) (no bound), |-4 - -6| / 6 = 1/3 for 6 s: 4 + 2
    assert primal_dual_integral(trace, 10.0) == pytest.approx(6.0)


def test_records_past_the_limit_do_not_count_and_no_best_known_is_gap_one() -> None:
    # 120 held from 1 s to the 10 s limit (the proof at 12 s comes too late): 1 + 9/6
    late = (TracePoint(1.0, 120.0, NAN), TracePoint(12.0, 100.0, 100.0))
    assert primal_integral(late, 100.0, 10.0) == pytest.approx(2.5)
    assert primal_integral(CLOSING, NAN, 10.0) == 10.0
    with pytest.raises(ValueError, match="time limit inf s must be finite"):
        primal_integral(CLOSING, 100.0, math.inf)


def test_gap_curve_samples_the_step_function() -> None:
    curve = primal_gap_curve(CLOSING, 100.0, [0.5, 1.0, 2.0, 3.0, 9.0])
    assert np.allclose(curve, [1.0, 1 / 6, 1 / 6, 0.0, 0.0])


def test_a_maximised_objective_uses_the_same_gap() -> None:
    # fuel, best known 1000 kg: 900 kg held from 0 s has gap 0.1 over the 5 s limit
    assert primal_integral((TracePoint(0.0, 900.0, 1100.0),), 1000.0, 5.0) == pytest.approx(0.5)
    # incumbent 900 against the bound 1100: 200/1100 for 5 s
    assert primal_dual_integral((TracePoint(0.0, 900.0, 1100.0),), 5.0) == \
        pytest.approx(5 * 200 / 1100)
