"""The brute force against optima derived by hand on the tiny fixtures.

Every fixture has one tanker with the paper's racetrack: v_t = 150 m/s, K_T = 1.5,
t_refuel = 200 s, t_operation = 120 s, margin 1.1, so the leg takes 352 s, the turn radius is
R = 150**2 / g, the half circle pi R / 150 s and the period P = 2 (352 + pi R / 150) ≈ 800.106 s.
Receivers have a 1 m turn radius (loiter radius r = 1 m, queue spacing l = 302 m) and sit on
the entry line of their point, heading inbound, so their route to it is straight along the
line and the quarter circle: ``D = (m+1) l - r + pi r / 2`` for the gate of m points, and the
fixtures place them ``D_F`` from their point (D_F of m = 2, 906.571 m, for single_queue and
single_queue_m1, whose receivers sit 302 m beyond their gate; D of m = 1, 604.571 m, for
two_sides). Each fixture's fuel is raised by ``D_F / 400`` kg and its tanker's phase is
``F = D_F / 60`` s, so a receiver released at t reaches its point without holding at
``ebar = t + F`` with the fuel stated below, and slots are A at F, F + P, ...; B at
F + P/2, ...: every wait, fuel and allowed slot is as if the receiver sat on the point
(distance 0), and every slot time is F later. The earliest arrival ``t + F - D_F (1/60 -
1/v_max)`` is less than 10 s before ebar, so no receiver released 10 s after a slot reaches
it. Reaching the other point costs about 132.8 kg of cruise fuel more.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from aar_opt.options import Objective, Order
from aar_opt.schedule import make_schedule
from aar_opt.validate import validate
from tests.brute_force import BruteForce, assignment_count
from tests.helpers import approx, fixture_path, problem_of

G = 9.80665
P = 2 * (320 * 1.1 + math.pi * (150.0**2 / G) / 150.0)
F_SINGLE = (3 * 302.0 - 1.0 + math.pi / 2) / 60.0  # 15.110 s
F_TWO = (2 * 302.0 - 1.0 + math.pi / 2) / 60.0  # 10.076 s

T, MF, NF, MS, WT = (Objective.TOTAL_TIME, Objective.MEAN_FUEL, Objective.MIN_FUEL,
                     Objective.MAKESPAN, Objective.WEIGHTED_TIME)

# single_queue: R1, R2, R3 on A released at 0, 10, 20 s, fuel 1000, 1020, 980 kg, reserve
# 900 kg, loiter burn 0.05 kg/s, weights 1, 2, 3; horizon 4 passes; m = 2. B costs 132.8 kg,
# more than any spare fuel, so only A serves them. Fuel deadlines (hold <= spare / 0.05 s):
# R1 {A0, A1, A2}, R2 {A1, A2, A3}, R3 {A1, A2}. Sequence by fuel: R3, R1, R2.
# - fixed: R3 <= R1 <= R2 in time forces R3 = A1, R1 = A2, R2 = A3 (the only schedule).
#   total (P-20) + 2P + (3P-10) = 6P - 30; makespan 3P; fuels 981 - 0.05P, 1000 - 0.1P,
#   1020.5 - 0.15P, so min 1020.5 - 0.15P, mean (3001.5 - 0.3P)/3; weighted
#   1*2P + 2*(3P-10) + 3*(P-20) = 11P - 80. With capacity: just before A1 all three hold
#   (arrived before P, leave at or after P): 3 > m = 2, infeasible.
# - free (and classes, none given): R1 = A0 (no holding, fuel 1000), R3 = A1, R2 = A2:
#   total 0 + (P-20) + (2P-10) = 3P - 30; makespan 2P; min fuel R2's 1020 - 0.05(2P-10) =
#   1020.5 - 0.1P (swapping R2 and R3 gives R3 981 - 0.1P, lower); mean (3001.5 - 0.15P)/3
#   (the total holding time is the same either way); weighted 3(P-20) + 2(2P-10) = 7P - 80.
#   With capacity, R2 and R3 hold before A1 in every schedule, so R1 must leave at A0: the
#   optimum above meets that, so capacity on and off agree.
# Slot times are F later (module docstring): total time + 3F, makespan + F, weighted + 6F.
SINGLE_FIXED = {T: 6 * P - 30 + 3 * F_SINGLE, MS: 3 * P + F_SINGLE, NF: 1020.5 - 0.15 * P,
                MF: (3001.5 - 0.3 * P) / 3, WT: 11 * P - 80 + 6 * F_SINGLE}
SINGLE_FREE = {T: 3 * P - 30 + 3 * F_SINGLE, MS: 2 * P + F_SINGLE, NF: 1020.5 - 0.1 * P,
               MF: (3001.5 - 0.15 * P) / 3, WT: 7 * P - 80 + 6 * F_SINGLE}
NONE = dict.fromkeys(Objective)

# two_sides: R1 on A released at 10 s (v_max 150 m/s, so B0 at P/2 is reachable), class 1;
# R2 on B released at 0, class 2; fuel 1000, reserve 700, burn 0.1 kg/s; horizon 2; m = 1.
# R1: B0 (867.2 kg, no holding), A1 (1000 - 0.1(P-10)), B1 (lower than both);
# R2: B0 (1000 - 0.1 P/2), A1 (867.2 kg), B1 (1000 - 0.15P). Each queue never holds two.
# - free: (R1, R2) = (A1, B0) or (B0, A1): total 1.5P - 10 both; makespan P; (A1, B0) gives
#   min fuel 1001 - 0.1P and mean (2001 - 0.15P)/2.
# - fixed and classes (R1 first): (B0, A1) total 1.5P - 10, makespan P, fuel 867.2 each;
#   (A1, B1) fuel 1001 - 0.1P and 1000 - 0.15P: min 1000 - 0.15P = 879.98 > 867.2, mean
#   (2001 - 0.25P)/2.
# Slot times are F later: total and weighted time + 2F, makespan + F.
TWO_FREE = {T: 1.5 * P - 10 + 2 * F_TWO, MS: P + F_TWO, NF: 1001 - 0.1 * P,
            MF: (2001 - 0.15 * P) / 2, WT: 1.5 * P - 10 + 2 * F_TWO}
TWO_ORDERED = {T: 1.5 * P - 10 + 2 * F_TWO, MS: P + F_TWO, NF: 1000 - 0.15 * P,
               MF: (2001 - 0.25 * P) / 2, WT: 1.5 * P - 10 + 2 * F_TWO}

# infeasible: three receivers on A released at 10, 20, 30 s, spare fuel 100 kg (B unreachable),
# burn 0.05 kg/s: each may take only A1 or A2 (A0 precedes release): no schedule (C2).
HAND = [
    ("single_queue", Order.FIXED, False, SINGLE_FIXED),
    ("single_queue", Order.FIXED, True, NONE),
    ("single_queue", Order.FREE, False, SINGLE_FREE),
    ("single_queue", Order.FREE, True, SINGLE_FREE),
    ("single_queue", Order.CLASSES, True, SINGLE_FREE),
    # with one queue point, R2 and R3 hold together before A1 in every schedule
    ("single_queue_m1", Order.FREE, True, NONE),
    ("single_queue_m1", Order.FREE, False, SINGLE_FREE),
    ("two_sides", Order.FREE, True, TWO_FREE),
    ("two_sides", Order.FREE, False, TWO_FREE),
    ("two_sides", Order.FIXED, True, TWO_ORDERED),
    ("two_sides", Order.CLASSES, False, TWO_ORDERED),
    ("infeasible", Order.FREE, False, NONE),
    ("infeasible", Order.FIXED, True, NONE),
]


@pytest.mark.parametrize(("name", "order", "capacity", "expected"), HAND,
                         ids=[f"{h[0]}-{h[1]}-{'cap' if h[2] else 'nocap'}" for h in HAND])
def test_brute_force_matches_hand_optimum(
    name: str, order: Order, capacity: bool, expected: dict[Objective, float | None]
) -> None:
    optima = BruteForce(problem_of(str(fixture_path(name)))).optima(order, capacity)
    for objective in Objective:
        want, got = expected[objective], optima[objective]
        if want is None:
            assert got is None, f"{objective}: expected infeasible, got {got}"
        else:
            assert got == approx(want), objective


def test_enumeration_counts_every_distinct_assignment() -> None:
    # single_queue slots (A0, A1, A2, A3 as 0..3): R1 {0,1,2}, R2 {1,2,3}, R3 {1,2}.
    # R3 = A1: R1 in {A0, A2}, R2 in {A2, A3}, minus R1 = R2 = A2: 3; R3 = A2 likewise: 3.
    brute = BruteForce(problem_of(str(fixture_path("single_queue"))))
    assert len(brute.rows) == 6
    assert len({tuple(row) for row in brute.rows.tolist()}) == 6
    assert assignment_count(brute.problem) == 3 * 3 * 2


def test_sequence_matches_the_foundation() -> None:
    for name in ("single_queue", "two_sides", "two_tankers"):
        problem = problem_of(str(fixture_path(name)))
        assert BruteForce(problem, count_only=True).sequence == problem.sequence.tolist()


def test_brute_force_optimum_is_valid_for_the_validator() -> None:
    """The best row found independently is a schedule the validator accepts, same objective."""
    brute = BruteForce(problem_of(str(fixture_path("two_tankers"))))
    problem = brute.problem
    for order in Order:
        rows = brute.rows[brute.feasible(brute.rows, order, True)]
        assert len(rows) > 0
        values = brute.objectives(rows)[Objective.TOTAL_TIME]
        row = rows[int(np.argmin(values))]
        h = problem.slots.horizon_passes
        tanker, rest = np.divmod(row, 2 * h)
        side, passes = np.divmod(rest, h)
        schedule = make_schedule(np.arange(len(row)), tanker, side, passes,
                                 brute.slot_time[row])
        verdict = validate(problem.instance, schedule, order, True)
        assert verdict.valid, [v.message for v in verdict.violations]
        assert verdict.objectives is not None
        assert verdict.objectives.total_time_s == approx(values.min())


def test_capacity_and_order_bind_on_two_tankers() -> None:
    brute = BruteForce(problem_of(str(fixture_path("two_tankers"))))
    fixed_cap = brute.optimum(T, Order.FIXED, True)
    fixed_free = brute.optimum(T, Order.FIXED, False)
    free = brute.optimum(T, Order.FREE, False)
    assert fixed_cap is not None and fixed_free is not None and free is not None
    assert fixed_cap > fixed_free + 1.0  # capacity binds
    assert fixed_free > free + 1.0  # the order binds


def test_too_many_assignments_is_refused(monkeypatch: pytest.MonkeyPatch) -> None:
    from tests import brute_force

    problem = problem_of(str(fixture_path("two_tankers")))
    monkeypatch.setattr(brute_force, "MAX_ROWS", 1000)
    with pytest.raises(ValueError, match="two-tankers: up to 225792 assignments"):
        BruteForce(problem)
