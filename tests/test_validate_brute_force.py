"""The validator's accept / reject decision against brute force over every assignment.

On tiny instances (2–4 receivers, 1–2 tankers) every assignment of each receiver to a slot of
the horizon, ``(2 K h)**n`` of them, those that break a window, a fuel reserve, C2, the order
or the queue capacity included, is judged by :func:`aar_opt.validate.validate` and by the
brute force's own reading of SPEC §3–5 (:meth:`tests.brute_force.BruteForce.accepts`, which
computes nothing with the slots and takes only the tanker periods and route lengths from the
validator): for every order mode, capacity on and off, both accept exactly the same
assignments. The instances are the hand fixtures and random ones drawn around the
queue gates, so that waits shorter than a loiter circle, spent reserves, shared slots,
broken orders and full queues all occur (checked by the last test).
"""

from __future__ import annotations

import itertools
from functools import cache
from typing import NamedTuple

import numpy as np
import pytest

from aar_opt.checks.racetrack import gates
from aar_opt.instance_format import instance_from_dict
from aar_opt.options import Order
from aar_opt.slots import build_problem
from aar_opt.validate import validate
from tests.brute_force import BruteForce
from tests.helpers import TANKER, fixture_path, instance_dict, problem_of, receiver

FIXTURES = ("single_queue", "single_queue_m1", "two_sides", "infeasible")
# (receivers, tankers, passes, seed) of the random instances, (2 K h)**n assignments each:
# seeds whose fixed order with capacity accepts some assignment
RANDOM = ((4, 1, 3, 17), (3, 2, 2, 0), (3, 2, 2, 17), (2, 2, 3, 1), (2, 2, 3, 2),
          (3, 1, 3, 2), (3, 1, 3, 9))
REJECTIONS = {"window", "fuel", "slot", "order", "capacity"}


def _random_instance(n: int, k: int, passes: int, seed: int) -> BruteForce:
    """Receivers up to 12 km from a random queue's gate, released over the first 500 s, with
    60–250 kg of fuel above their reserve: some slots out of reach, some past the fuel. Their
    speed ranges are narrow at times (minimum 60–105 m/s, maximum 110), so that a wait no
    whole number of loiter circles lasts can leave no time to fly them."""
    rng = np.random.default_rng(seed)
    tankers = [dict(TANKER, id=f"T{j + 1}", center_m=[0.0, 60000.0 * j],
                    heading_rad=float(rng.uniform(0, 2 * np.pi)),
                    phase_s=float(rng.uniform(0, 400))) for j in range(k)]
    data = instance_dict(tankers=tankers, horizon_passes=passes,
                         name=f"random-n{n}-k{k}-h{passes}-s{seed}")
    data["queue"]["points_per_side"] = int(rng.integers(1, 3))
    gate = gates(instance_from_dict(data)).gate_m
    classed = rng.random() < 0.5
    away = rng.uniform(-12e3, 12e3, (n, 2))
    data["receivers"] = [
        receiver(f"R{i + 1}", release_s=float(rng.uniform(0, 500)),
                 position_m=(gate[rng.integers(0, 2 * k)] + away[i]).tolist(),
                 heading_rad=float(rng.uniform(0, 2 * np.pi)),
                 speed_min_m_s=float(rng.uniform(60, 105)),
                 turn_radius_m=float(rng.uniform(400, 900)), loiter_burn_kg_s=float(
                     rng.uniform(0.05, 0.2)), reserve_kg=1500.0 - float(rng.uniform(60, 250)),
                 priority_class=int(rng.integers(1, 3)) if classed else None)
        for i in range(n)]
    return BruteForce(build_problem(instance_from_dict(data)), count_only=True)


CASES = {name: name for name in FIXTURES} | {
    f"random-n{n}-k{k}-h{h}-s{seed}": (n, k, h, seed) for n, k, h, seed in RANDOM}


class Judged(NamedTuple):
    """Every assignment of a case under one (order, capacity), and how each side judged it."""

    rows: np.ndarray  # (A, n) slot index of each receiver
    expected: np.ndarray  # (A,) accepted by the brute force
    valid: np.ndarray  # (A,) accepted by the validator
    kinds: set[str]  # violation kinds the validator reported
    holds_too_long: bool  # some window missed for the whole loiter circles, not the arrival


@cache
def _judged(case: str) -> dict[tuple[Order, bool], Judged]:
    spec = CASES[case]
    brute = (BruteForce(problem_of(str(fixture_path(spec))), count_only=True)
             if isinstance(spec, str) else _random_instance(*spec))
    instance = brute.problem.instance
    rows = np.array(list(itertools.product(range(len(brute.slot_time)),
                                           repeat=instance.n_receivers)), dtype=np.int64)
    found = {}
    for order, capacity in itertools.product(Order, (True, False)):
        verdicts = [validate(instance, brute.schedule(row), order, capacity) for row in rows]
        violations = [x for v in verdicts for x in v.violations]
        found[order, capacity] = Judged(
            rows, brute.accepts(rows, order, capacity), np.array([v.valid for v in verdicts]),
            {x.kind for x in violations}, any("must hold" in x.message for x in violations))
    return found


@pytest.mark.parametrize("case", list(CASES))
def test_validator_accepts_exactly_the_brute_force_schedules(case: str) -> None:
    for (order, capacity), judged in _judged(case).items():
        wrong = np.flatnonzero(judged.expected != judged.valid)
        assert not len(wrong), (
            f"{order} capacity={capacity}: {len(wrong)} of {len(judged.rows)} assignments "
            f"judged otherwise, e.g. slots {judged.rows[wrong[0]].tolist()}: brute force "
            f"{'accepts' if judged.expected[wrong[0]] else 'rejects'}")


def test_every_kind_of_rejection_and_acceptance_is_met() -> None:
    """The cases above reject for each reason and accept some assignments in every mode."""
    every = [judged for case in CASES for judged in _judged(case).values()]
    assert set().union(*(judged.kinds for judged in every)) >= REJECTIONS
    assert any(judged.holds_too_long for judged in every)
    for mode in itertools.product(Order, (True, False)):
        assert sum(int(_judged(case)[mode].valid.sum()) for case in CASES) > 0, mode
