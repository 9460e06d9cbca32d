"""Random assignment in sequence order: the baseline of the paper's Fig. 9, seeded.

Each receiver, in refuelling order, picks uniformly at random (``numpy`` generator seeded by
``options.seed``) a random waiting point: a random queue (tanker and side) and a random place
in it. In slot terms it draws among, for every queue, the first ``m`` (queue points per side)
allowed free passes at or after its predecessor's refuel start — place j of a queue is the
j-th pass the receiver would wait for. Two repairs keep the draw feasible:

- look-ahead: a backward sweep gives, for each place in the sequence, the latest time from
  which the rest of the sequence can still reach allowed slots (queue capacity and slot
  conflicts aside); draws later than that are excluded;
- capacity (C4 on): slots whose queue would overflow are excluded.

When nothing is left the receiver takes its earliest allowed free fitting slot after the
predecessor, and a dead end makes the receivers before it redo their choice by that earliest
rule (:func:`aar_opt.solvers.greedy.construct`). A run that still fails reports the receiver
(``infeasible`` when it has no allowed slot at all, or the look-ahead proves the fixed order
cannot be served; ``error`` otherwise).
"""

from __future__ import annotations

import logging
import time

import numpy as np
from numpy.typing import NDArray

from aar_opt.options import Order, SolveOptions
from aar_opt.slots import TIME_TOL_S, Problem
from aar_opt.solvers.base import BuiltInSolver, Features, SolveResult
from aar_opt.solvers.sequence_pass import SequenceOutcome, SlotPicker, construct, sequence_result

logger = logging.getLogger(__name__)

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


def latest_starts(problem: Problem) -> tuple[FloatArray, int]:
    """Latest slot time per place in the sequence from which the rest stays reachable.

    Capacity and slot conflicts are ignored, except that with one tanker consecutive
    receivers need distinct instants. Returns (times, -1) or (partial, receiver index) when
    some receiver has no allowed slot early enough: then no fixed-order schedule exists.
    """
    pairs, sequence = problem.pairs, problem.sequence
    strict = problem.instance.n_tankers == 1
    latest = np.full(len(sequence), np.inf)
    limit = np.inf
    for position in range(len(sequence) - 1, -1, -1):
        i = int(sequence[position])
        times = pairs.time_s[pairs.start[i]:pairs.start[i + 1]]
        cap = limit - TIME_TOL_S if strict else limit + TIME_TOL_S
        k = int(np.searchsorted(times, cap, side="left" if strict else "right"))
        if k == 0:
            return latest, i
        limit = latest[position] = float(times[k - 1])
    return latest, -1


def first_per_queue(candidates: IntArray, queue: IntArray, places: int) -> IntArray:
    """The first ``places`` of ``candidates`` (in time order) of each queue, in time order."""
    order = np.argsort(queue, kind="stable")
    sorted_queue = queue[order]
    first = np.searchsorted(sorted_queue, sorted_queue, side="left")
    keep = np.zeros(len(candidates), dtype=bool)
    keep[order] = np.arange(len(candidates)) - first < places
    return candidates[keep]


def random_sequence(
    problem: Problem, capacity: bool, seed: int, order: Order = Order.FIXED
) -> SequenceOutcome:
    """One seeded random assignment in sequence order (see the module docstring).

    ``order`` only decides whether a failed look-ahead proves infeasibility (fixed order).
    """
    pairs, queue = problem.pairs, problem.slots.queue
    places = problem.instance.queue_points_per_side
    rng = np.random.default_rng(seed)
    latest, blocked = latest_starts(problem)
    if blocked >= 0:
        rid = problem.instance.receivers.ids[blocked]
        return SequenceOutcome(None, np.full(problem.n_receivers, -1, dtype=np.int64), (
            f"receiver {rid}: no allowed slot late enough to follow its predecessors and early "
            "enough for its successors in the sequence"), order is Order.FIXED, {})

    def choose(picker: SlotPicker, position: int, i: int, previous: int) -> tuple[int, str]:
        tau_p = float(pairs.time_s[previous]) if previous >= 0 else -np.inf
        candidates = picker.allowed(i, tau_p)
        within = candidates[pairs.time_s[candidates] <= latest[position] + TIME_TOL_S]
        within = first_per_queue(within, queue[pairs.slot[within]], places)
        return (int(rng.choice(within)), "random") if len(within) else (-1, "")

    return construct(problem, capacity, choose)


class RandomAssignment(BuiltInSolver):
    """Seeded random slots in sequence order, repaired to feasibility (heuristic)."""

    name = "random"
    features = Features(exact=False)

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        """One random assignment with ``options.seed``; ``feasible`` or the reason it stopped."""
        started = time.perf_counter()
        outcome = random_sequence(problem, options.capacity, options.seed, options.order)
        elapsed = time.perf_counter() - started
        logger.debug("random: %s in %.3f s", outcome.rules, elapsed)
        return sequence_result(self.name, problem, options, outcome, elapsed)
