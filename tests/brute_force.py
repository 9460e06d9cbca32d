"""Exact brute force for tiny instances (n <= 7), written apart from the solvers and validator.

It computes nothing with the stages that build the solvers' allowed pairs (:mod:`aar_opt.slots`,
:mod:`aar_opt.travel`, :mod:`aar_opt.geometry`): of the problem it is given it reads only the
instance and the horizon (the instance's, or the one the slots derive where it gives none).
From the validator's own SPEC computations it takes the racetrack periods, phases and loiter
radius (:func:`aar_opt.checks.racetrack.gates`) and the route lengths ``d(i, P)``
(:func:`aar_opt.checks.flight.routes`), both checked against the model's in
``tests/test_validate_independence.py``. Everything else it rebuilds from the definitions of
SPEC §3–5: slot times,
``e = r + d / v_max``, ``ebar = r + d / v_min``, the hold in whole loiter circles (the wait
``tau - ebar``, or the shortest hold N circles can fly when they cannot last exactly the wait),
fuel ``phi = f - d / k - w hold``, the allowed pairs (flyable: ``tau - hold >= e``), the
refuelling sequence of Eq. 12, the sequencing C3 and the capacity C4.

Every assignment of receivers to allowed slots with distinct slots (C1, C2) is enumerated,
receiver by receiver, as a table with one row per partial assignment (the only pruning is C2).
C3 and C4 are then checked on every row, and each objective's optimum taken over the rows left.
:meth:`BruteForce.accepts` judges any assignment, allowed or not, as the validator must.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from aar_opt.checks.flight import routes
from aar_opt.checks.racetrack import gates
from aar_opt.options import Objective, Order
from aar_opt.schedule import Schedule, make_schedule
from aar_opt.slots import Problem

TOL_S = 1e-6  # times closer than this are simultaneous (as in SPEC §5, non-strict C3)
TOL_KG = 1e-6  # fuel this far below the reserve still meets it
MAX_ROWS = 3_000_000  # assignments enumerated at most; more raises ValueError
CHUNK = 100_000

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


def assignment_count(problem: Problem) -> int:
    """Product of the allowed-slot counts of the receivers (an upper bound of the rows)."""
    return BruteForce(problem, count_only=True).upper_rows


@dataclass
class BruteForce:
    """All C1/C2-feasible assignments of one problem and the optimum of each objective.

    ``optimum(objective, order, capacity)`` is the best objective value (SPEC §5 units and
    sense) over the assignments meeting C3 of ``order`` and, when ``capacity``, C4; ``None``
    when none does.
    """

    problem: Problem
    count_only: bool = False

    def __post_init__(self) -> None:
        instance = self.problem.instance
        r = instance.receivers
        tracks = gates(instance)
        h = self.problem.slots.horizon_passes
        k = len(tracks.period_s)
        # slot list of our own: (tanker, side, pass) with tau = phase + side T/2 + p T
        tanker, side, passes = (a.ravel() for a in np.meshgrid(
            np.arange(k), np.arange(2), np.arange(h), indexing="ij"))
        self.slot_time = tracks.phase_s[tanker] + side * tracks.period_s[tanker] / 2 + (
            passes * tracks.period_s[tanker])
        self.slot_point = 2 * tanker + side
        self.distance = routes(instance, tracks).distance_m
        d = self.distance[:, self.slot_point]  # (n, S)
        self.earliest = r.release_s[:, None] + d / r.speed_max_m_s[:, None]
        self.latest = r.release_s[:, None] + d / r.speed_min_m_s[:, None]
        circle = 2 * np.pi * tracks.loiter_radius_m
        fastest, slowest = circle / r.speed_max_m_s[:, None], circle / r.speed_min_m_s[:, None]
        wait = self.slot_time[None, :] - self.latest
        circles = np.maximum(1, np.ceil(wait / slowest - 1e-12))  # fewest that can last it
        hold = np.where(wait > TOL_S, np.maximum(wait, circles * fastest), 0.0)
        self.fuel = (r.fuel_kg[:, None] - d / r.range_m_per_kg[:, None]
                     - r.loiter_burn_kg_s[:, None] * hold)
        self.allowed_pair = ((self.earliest <= self.slot_time[None, :] - hold + TOL_S)
                             & (self.fuel >= r.reserve_kg[:, None] - TOL_KG))
        self.allowed = [np.flatnonzero(row) for row in self.allowed_pair]
        self.upper_rows = int(np.prod([len(a) for a in self.allowed], dtype=object))
        self.sequence = self._sequence()
        if self.count_only:
            return
        if self.upper_rows > MAX_ROWS:
            raise ValueError(f"instance {instance.name}: up to {self.upper_rows} assignments, "
                             f"above the brute-force limit {MAX_ROWS}")
        self.rows = self._enumerate()

    def _sequence(self) -> list[int]:
        """Refuelling order of Eq. 12: class (unclassed last), fuel left at the nearest A, id."""
        r = self.problem.instance.receivers
        to_a = self.distance[:, 0::2].min(axis=1)
        fuel_at_a = r.fuel_kg - to_a / r.range_m_per_kg
        key = [(np.inf if np.isnan(c) else float(c), float(f), rid)
               for c, f, rid in zip(r.priority_class, fuel_at_a, r.ids, strict=True)]
        return sorted(range(len(key)), key=key.__getitem__)

    def _enumerate(self) -> IntArray:
        rows = np.zeros((1, 0), dtype=np.int64)
        for choices in self.allowed:
            if len(rows) == 0 or len(choices) == 0:
                return np.zeros((0, len(self.allowed)), dtype=np.int64)
            extended = np.concatenate([
                np.repeat(rows, len(choices), axis=0),
                np.tile(choices, len(rows))[:, None]], axis=1)
            distinct = ~np.any(extended[:, :-1] == extended[:, -1:], axis=1)
            rows = extended[distinct]
        return rows

    def feasible(self, rows: IntArray, order: Order, capacity: bool) -> NDArray[np.bool_]:
        """Which assignment rows (slot index per receiver) meet C3 of ``order`` and, when
        ``capacity``, C4."""
        n = rows.shape[1]
        receivers = np.arange(n)
        tau = self.slot_time[rows]
        ok = np.ones(len(rows), dtype=bool)
        if order is Order.FIXED:
            for a, b in zip(self.sequence[:-1], self.sequence[1:], strict=True):
                ok &= tau[:, a] <= tau[:, b] + TOL_S
        elif order is Order.CLASSES:
            classes = self.problem.instance.receivers.priority_class
            key = np.where(np.isnan(classes), np.inf, classes)
            levels = np.unique(key)
            for lower, upper in zip(levels[:-1], levels[1:], strict=True):
                ok &= (tau[:, key == lower].max(axis=1)
                       <= tau[:, key == upper].min(axis=1) + TOL_S)
        if capacity:
            m = self.problem.instance.queue_points_per_side
            point = self.slot_point[rows]
            arrive = self.latest[receivers[None, :], rows]
            # just before the departure time tau_j of every assignment j, count the receivers
            # of the same queue that arrived earlier and are still there
            same = point[:, :, None] == point[:, None, :]
            here = arrive[:, :, None] < tau[:, None, :] - TOL_S
            stay = tau[:, :, None] >= tau[:, None, :] - TOL_S
            holding = (same & here & stay).sum(axis=1)
            ok &= holding.max(axis=1) <= m
        return ok

    def accepts(self, rows: IntArray, order: Order, capacity: bool) -> NDArray[np.bool_]:
        """Which assignments (one slot index per receiver, any slot of the horizon) are
        schedules: every pair allowed (window and fuel), no slot shared (C2), C3 of ``order``
        and, when ``capacity``, C4."""
        receivers = np.arange(rows.shape[1])
        allowed = self.allowed_pair[receivers[None, :], rows].all(axis=1)
        ordered = np.sort(rows, axis=1)
        distinct = ~np.any(ordered[:, 1:] == ordered[:, :-1], axis=1)
        return allowed & distinct & self.feasible(rows, Order(order), capacity)

    def schedule(self, row: IntArray) -> Schedule:
        """The schedule of one assignment row (receiver i in slot ``row[i]``)."""
        h = self.problem.slots.horizon_passes
        tanker, rest = np.divmod(row, 2 * h)
        side, passes = np.divmod(rest, h)
        return make_schedule(np.arange(len(row)), tanker, side, passes)

    def pair_index(self, rows: IntArray) -> IntArray:
        """The index in the problem's allowed pairs (``problem.pairs``) of each receiver's
        slot in each assignment row (rows x n); ValueError where the model lists no such
        pair."""
        s, pairs = self.problem.slots, self.problem.pairs
        h = s.horizon_passes
        ours = s.tanker[pairs.slot] * 2 * h + s.side[pairs.slot] * h + s.passes[pairs.slot]
        table = np.full((rows.shape[1], len(self.slot_time)), -1, dtype=np.int64)
        table[pairs.receiver, ours] = np.arange(len(pairs.receiver))
        found = table[np.arange(rows.shape[1])[None, :], rows]
        if np.any(found < 0):
            raise ValueError(f"instance {self.problem.instance.name}: an assignment uses a "
                             "pair the model does not allow")
        return found

    def objectives(self, rows: IntArray) -> dict[Objective, FloatArray]:
        """Every objective of each row, from the definitions of SPEC §5."""
        r = self.problem.instance.receivers
        receivers = np.arange(rows.shape[1])
        tau = self.slot_time[rows]
        fuel = self.fuel[receivers[None, :], rows]
        wait = tau - r.release_s[None, :]
        return {
            Objective.TOTAL_TIME: wait.sum(axis=1),
            Objective.MEAN_FUEL: fuel.mean(axis=1),
            Objective.MIN_FUEL: fuel.min(axis=1),
            Objective.MAKESPAN: tau.max(axis=1),
            Objective.WEIGHTED_TIME: (r.weight[None, :] * wait).sum(axis=1),
        }

    def optima(self, order: Order, capacity: bool) -> dict[Objective, float | None]:
        """The optimum of every objective under (order, capacity); ``None`` when infeasible."""
        best: dict[Objective, float | None] = dict.fromkeys(Objective)
        for lo in range(0, len(self.rows), CHUNK):
            rows = self.rows[lo:lo + CHUNK]
            rows = rows[self.feasible(rows, Order(order), capacity)]
            if len(rows) == 0:
                continue
            for objective, values in self.objectives(rows).items():
                value = float(values.max() if objective.maximise else values.min())
                current = best[objective]
                if current is None or objective.better(value, current):
                    best[objective] = value
        return best

    def optimum(self, objective: Objective, order: Order, capacity: bool) -> float | None:
        """The optimum of one objective (see :meth:`optima`)."""
        return self.optima(order, capacity)[Objective(objective)]


def fixed_order(problem: Problem) -> BruteForce:
    """The brute force of ``problem`` over the assignments that meet the fixed order: every
    C1/C2-feasible assignment enumerated receiver by receiver along the refuelling sequence
    of Eq. 12, a receiver's slot no earlier than the one before it (C3 of the fixed order,
    within the same tolerance). Far fewer rows than every assignment (12,376 on the paper's
    11 receivers and one tanker, of 1.5e13 combinations of allowed slots), so
    :meth:`BruteForce.optima` of the fixed order reaches the paper's scenario; those of the
    other orders are meaningless on it."""
    brute = BruteForce(problem, count_only=True)
    n = len(brute.allowed)
    rows = np.zeros((1, 0), dtype=np.int64)
    for i in brute.sequence:
        choices = brute.allowed[i]
        if len(rows) == 0 or len(choices) == 0:
            rows = np.zeros((0, len(brute.sequence)), dtype=np.int64)
            break
        extended = np.concatenate([
            np.repeat(rows, len(choices), axis=0),
            np.tile(choices, len(rows))[:, None]], axis=1)
        keep = ~np.any(extended[:, :-1] == extended[:, -1:], axis=1)
        if extended.shape[1] > 1:
            keep &= (brute.slot_time[extended[:, -2]]
                     <= brute.slot_time[extended[:, -1]] + TOL_S)
        rows = extended[keep]
        if len(rows) > MAX_ROWS:
            raise ValueError(f"instance {problem.instance.name}: more than {MAX_ROWS} "
                             "assignments in the fixed order")
    brute.rows = np.zeros((len(rows), n), dtype=np.int64)
    brute.rows[:, brute.sequence] = rows
    brute.count_only = False
    return brute
