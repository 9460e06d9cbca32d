"""A constructive pass over the refuelling sequence, shared by the greedy and random solvers.

Each receiver in sequence order takes the pair a rule chooses (:data:`Choose`), kept on a
free slot that fits its queue (:class:`SlotPicker`, :class:`QueueOccupancy`); a receiver the
rule leaves without one is repaired, and a dead end makes the receivers before it redo their
choice (:func:`construct`). :class:`QueueBook` keeps the paper's queue bookkeeping, for each
receiver's queue point; :func:`sequence_result` turns the outcome into a result.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

import aar_opt
from aar_opt.options import SolveOptions
from aar_opt.pair_objective import schedule_objective
from aar_opt.slots import TIME_TOL_S, Problem
from aar_opt.solvers.base import SolveResult, Status, no_schedule

IntArray = NDArray[np.int64]


class QueueOccupancy:
    """Receivers holding at each queue just before each of its passes, for capacity (C4).

    A receiver at slot (queue q, pass p) holding since ``ebar`` counts at every pass of q with
    time in ``(ebar, tau_p]`` (the validator's rule); a queue fits a newcomer when none of
    those passes already counts ``m`` receivers.
    """

    def __init__(self, problem: Problem) -> None:
        tracks, h = problem.tracks, problem.slots.horizon_passes
        k = len(tracks.period_s)
        tanker = np.repeat(np.arange(k), 2)
        side = np.tile(np.arange(2), k)
        passes = np.arange(h)
        self.times = tracks.pass_time_s(tanker[:, None], side[:, None], passes[None, :])
        self.count = np.zeros((2 * k, h), dtype=np.int64)
        self.points = problem.instance.queue_points_per_side

    def copy(self) -> QueueOccupancy:
        """An independent copy."""
        other = object.__new__(QueueOccupancy)
        other.times, other.count, other.points = self.times, self.count.copy(), self.points
        return other

    def span(self, queue: int, passes: int, latest_s: float, time_s: float) -> slice | None:
        """Passes of ``queue`` during which the receiver holds; ``None`` when it does not hold."""
        if time_s <= latest_s + TIME_TOL_S:
            return None
        lo = int(np.searchsorted(self.times[queue], latest_s + TIME_TOL_S, side="right"))
        return slice(lo, passes + 1)

    def fits(self, queue: int, passes: int, latest_s: float, time_s: float) -> bool:
        """True when the queue has room at every pass the receiver would hold through."""
        span = self.span(queue, passes, latest_s, time_s)
        return span is None or int(self.count[queue, span].max(initial=0)) < self.points

    def add(self, queue: int, passes: int, latest_s: float, time_s: float) -> None:
        """Record a receiver holding at ``queue`` until its pass."""
        span = self.span(queue, passes, latest_s, time_s)
        if span is not None:
            self.count[queue, span] += 1


class QueueBook:
    """The paper's queue bookkeeping: members of each queue, heads that have left (numA/numB)."""

    def __init__(self, n_queues: int) -> None:
        self.leave: list[list[float]] = [[] for _ in range(n_queues)]
        self.arrive: list[list[float]] = [[] for _ in range(n_queues)]

    def copy(self) -> QueueBook:
        """An independent copy."""
        other = object.__new__(QueueBook)
        other.leave = [list(x) for x in self.leave]
        other.arrive = [list(x) for x in self.arrive]
        return other

    def join(self, queue: int, arrive_s: float, time_s: float) -> int:
        """Queue point of a receiver arriving at ``arrive_s`` and served at ``time_s``.

        0 when it does not hold; else 1 + the members still holding at its arrival: members
        served after it arrives (the heads served before have left, ``num``) and already there.
        """
        leave, arrive = self.leave[queue], self.arrive[queue]
        point = 0
        if time_s > arrive_s + TIME_TOL_S:
            left = int(np.searchsorted(leave, arrive_s, side="right"))  # numA / numB
            waiting = sum(1 for a, t in zip(arrive[left:], leave[left:], strict=True)
                          if a <= arrive_s and t > a + TIME_TOL_S)
            point = 1 + waiting
        leave.append(time_s)
        arrive.append(min(arrive_s, time_s))
        return point


@dataclass(frozen=True, slots=True)
class SequenceOutcome:
    """Result of a constructive pass in sequence order.

    ``slot`` per receiver (``None`` when it stopped), ``queue_point`` per receiver (-1 for
    unassigned), ``message`` why it stopped, ``proven`` whether that proves the instance
    infeasible, ``rules`` how many receivers took each branch.
    """

    slot: IntArray | None
    queue_point: IntArray
    message: str
    proven: bool
    rules: dict[str, int]


class SlotPicker:
    """Shared state of a constructive pass: used slots, queue occupancy, bookkeeping."""

    def __init__(self, problem: Problem, capacity: bool) -> None:
        self.problem = problem
        self.capacity = capacity
        self.used = np.zeros(len(problem.slots), dtype=bool)
        self.occupancy = QueueOccupancy(problem)
        self.book = QueueBook(2 * problem.instance.n_tankers)

    def copy(self) -> SlotPicker:
        """An independent copy of the state."""
        other = object.__new__(SlotPicker)
        other.problem, other.capacity = self.problem, self.capacity
        other.used = self.used.copy()
        other.occupancy, other.book = self.occupancy.copy(), self.book.copy()
        return other

    def allowed(self, i: int, lo_time: float) -> IntArray:
        """Pair indices of receiver i from ``lo_time`` on, free slots that fit, in time order."""
        pairs = self.problem.pairs
        lo, hi = int(pairs.start[i]), int(pairs.start[i + 1])
        first = lo + int(np.searchsorted(pairs.time_s[lo:hi], lo_time - TIME_TOL_S))
        candidates = np.arange(first, hi)
        candidates = candidates[~self.used[pairs.slot[candidates]]]
        if self.capacity:
            candidates = np.array([p for p in candidates if self.fits(int(p))], dtype=np.int64)
        return candidates

    def fits(self, pair: int) -> bool:
        """True when the pair's queue has room for the receiver (always true without C4)."""
        pairs, slots = self.problem.pairs, self.problem.slots
        s = int(pairs.slot[pair])
        return not self.capacity or self.occupancy.fits(
            int(slots.queue[s]), int(slots.passes[s]), float(pairs.latest_s[pair]),
            float(pairs.time_s[pair]))

    def pair_of(self, i: int, slot: int) -> int:
        """Pair index of (i, slot); -1 when not allowed."""
        pairs = self.problem.pairs
        lo, hi = int(pairs.start[i]), int(pairs.start[i + 1])
        k = lo + int(np.searchsorted(pairs.slot[lo:hi], slot))
        return k if k < hi and pairs.slot[k] == slot else -1

    def take(self, pair: int) -> int:
        """Assign a pair; returns the receiver's queue point at arrival."""
        pairs, slots = self.problem.pairs, self.problem.slots
        s = int(pairs.slot[pair])
        q, p = int(slots.queue[s]), int(slots.passes[s])
        latest, tau = float(pairs.latest_s[pair]), float(pairs.time_s[pair])
        self.used[s] = True
        self.occupancy.add(q, p, latest, tau)
        return self.book.join(q, latest, tau)

    def failure(self, position: int, previous_time: float) -> tuple[str, bool]:
        """Message for a receiver left without a slot, and whether that proves infeasibility.

        Only a receiver without any allowed slot is a proof; a dead end of the pass is not.
        """
        problem = self.problem
        i = int(problem.sequence[position])
        rid = problem.instance.receivers.ids[i]
        if problem.pairs.start[i] == problem.pairs.start[i + 1]:
            return f"receiver {rid} has no allowed slot (window or fuel deadline)", True
        before = problem.instance.receivers.ids[int(problem.sequence[position - 1])]
        room = " with room in its queue" if self.capacity else ""
        return (f"receiver {rid}: no free allowed slot{room} at or after its predecessor "
                f"{before}'s refuel start {previous_time:.1f} s"), False


Choose = Callable[["SlotPicker", int, int, int], tuple[int, str]]


def construct(problem: Problem, capacity: bool, choose: Choose) -> SequenceOutcome:
    """A schedule in sequence order: ``choose`` picks each receiver's pair, repaired if needed.

    ``choose(picker, position, receiver, previous_pair)`` returns a pair index and the name of
    the rule that chose it, or -1 (``previous_pair`` is -1 for the first receiver). Repairs:
    a receiver ``choose`` leaves without a pair takes its earliest allowed free fitting slot
    after its predecessor ("repaired"); a receiver left without any such slot (a dead end,
    possible with capacity or with ties between tankers) makes the last 1, 2, 4, ... receivers
    before it redo their choice by that earliest rule ("backtracked") until it gets a slot.
    """
    pairs, sequence = problem.pairs, problem.sequence.tolist()
    n = len(sequence)
    taken = [-1] * n
    rule = [""] * n
    points = np.full(n, -1, dtype=np.int64)
    picker = SlotPicker(problem, capacity)
    position = 0
    while position < n:
        i = sequence[position]
        previous = taken[position - 1] if position else -1
        tau_p = float(pairs.time_s[previous]) if position else -math.inf
        pick, name = choose(picker, position, i, previous)
        if pick < 0:
            fallback = picker.allowed(i, tau_p)
            pick, name = (int(fallback[0]), "repaired") if len(fallback) else (-1, "")
        if pick < 0:
            restart = _backtrack(problem, picker, taken, rule, points, position)
            if restart is None:
                message, proven = picker.failure(position, tau_p)
                return SequenceOutcome(None, points, message, proven, dict(Counter(rule)))
            picker = restart
            position += 1
            continue
        taken[position], rule[position] = pick, name
        points[i] = picker.take(pick)
        position += 1
    chosen = np.empty(n, dtype=np.int64)
    chosen[sequence] = pairs.slot[taken]
    return SequenceOutcome(chosen, points, "", False, dict(Counter(rule)))


BACKTRACK_DEPTH = 3
BACKTRACK_NODES = 500


def _backtrack(problem: Problem, picker: SlotPicker, taken: list[int], rule: list[str],
               points: IntArray, position: int) -> SlotPicker | None:
    """Change receivers before ``position`` until ``position`` gets a slot.

    First a depth-first search over the other allowed slots of the last
    :data:`BACKTRACK_DEPTH` receivers (at most :data:`BACKTRACK_NODES` trials); then the last
    1, 2, 4, ... receivers redo their choice by the earliest rule. Updates ``taken``, ``rule``
    and ``points`` through ``position`` and returns the picker, or ``None`` when even redoing
    the whole prefix leaves the receiver without a slot.
    """
    sequence = problem.sequence
    budget = [BACKTRACK_NODES]

    def search(state: SlotPicker, p: int, redo: list[int]) -> list[int] | None:
        previous = redo[-1] if redo else (taken[p - 1] if p else -1)
        tau_p = float(problem.pairs.time_s[previous]) if p else -math.inf
        options = state.allowed(int(sequence[p]), tau_p)
        for pair in options.tolist() if p < position else options[:1].tolist():
            if budget[0] <= 0:
                return None
            budget[0] -= 1
            trial = state.copy()
            trial.take(pair)
            found = [*redo, pair] if p == position else search(trial, p + 1, [*redo, pair])
            if found is not None:
                return found
        return None

    for depth in range(1, min(BACKTRACK_DEPTH, position) + 1):
        start = position - depth
        base = _replay(problem, picker.capacity, taken[:start])
        found = search(base, start, [])
        if found is not None:
            return _commit(problem, picker.capacity, taken, rule, points, start, found)
    back = 1
    while True:
        start = max(0, position - back)
        trial = _replay(problem, picker.capacity, taken[:start])
        redo: list[int] = []
        for p in range(start, position + 1):
            previous = redo[-1] if redo else (taken[p - 1] if p else -1)
            tau_p = float(problem.pairs.time_s[previous]) if p else -math.inf
            options = trial.allowed(int(sequence[p]), tau_p)
            if len(options) == 0:
                break
            redo.append(int(options[0]))
            trial.take(redo[-1])
        if len(redo) == position + 1 - start:
            return _commit(problem, picker.capacity, taken, rule, points, start, redo)
        if start == 0:
            return None
        back *= 2


def _replay(problem: Problem, capacity: bool, prefix: list[int]) -> SlotPicker:
    picker = SlotPicker(problem, capacity)
    for pair in prefix:
        picker.take(pair)
    return picker


def _commit(problem: Problem, capacity: bool, taken: list[int], rule: list[str],
            points: IntArray, start: int, redo: list[int]) -> SlotPicker:
    """Write the redone pairs from ``start`` on; return the picker with the whole prefix."""
    taken[start:start + len(redo)] = redo
    rule[start:start + len(redo)] = ["backtracked"] * len(redo)
    picker = SlotPicker(problem, capacity)
    for p, pair in enumerate(taken[:start + len(redo)]):
        points[problem.sequence[p]] = picker.take(pair)
    return picker


def sequence_result(name: str, problem: Problem, options: SolveOptions,
                    outcome: SequenceOutcome, elapsed: float) -> SolveResult:
    """The SolveResult of a constructive pass (heuristic: ``feasible``, no bound)."""
    version = aar_opt.__version__
    extra = {"rules": outcome.rules}
    if outcome.slot is None:
        status = Status.INFEASIBLE if outcome.proven else Status.ERROR
        return no_schedule(name, version, status, options, outcome.message, solve_s=elapsed,
                           extra=extra)
    extra["queue_point"] = outcome.queue_point.tolist()
    value = schedule_objective(problem, outcome.slot, options.objective)
    return SolveResult(solver=name, solver_version=version, status=Status.FEASIBLE,
                       options=options, objective=value, solve_s=elapsed,
                       slot=outcome.slot, extra=extra)
