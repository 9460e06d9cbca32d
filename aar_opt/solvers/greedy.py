"""The paper's greedy assignment (Algorithm 1 with Eq. 13), mapped onto tanker slots.

The paper assigns queue points (A1..Am, B1..Bm) in refuelling order; this project's model
assigns slots (tanker, side, pass) and derives the queue points from the schedule. The
greedy below makes the paper's choice of side for each receiver, turns it into the pass the
paper implies (the tanker's next pass over that side after the predecessor's refuel start),
and keeps the paper's queue bookkeeping to report each receiver's queue point.

Reading of the paper, line by line (Sec. IV.B–C, Algorithm 1; ``p`` is receiver i's
predecessor in the sequence, ``tau_p`` its refuel start, ``T`` the tanker period):

- Sec. III "the receiver of the first order rendezvous with the tanker directly at point A":
  the first receiver takes its earliest allowed pass over A (several tankers: the earliest
  over all tankers, ties to the nearest point A).
- Eq. 13, ``dt = t(2, B1) - t(1, A)`` against ``T/2``: the second receiver goes to B when it
  can be at B before the tanker, which reaches B half a period after serving R1 at A; else
  to A on the next pass. ``t(2, B1)`` is read as the earliest arrival ``e(i, B)`` at the
  rendezvous point (the model's window is measured there; the queue point follows from the
  schedule) and ``t(1, A)`` as R1's refuel start.
- Lines 2–10 (``i - 1`` in C, i.e. at A): ``dt = e(i, B) - tau_p``; the printed
  ``j = max(D)`` and ``k = min(D) + numB`` mix receiver and point indices: ``j`` is read as
  the last occupied point of queue B and ``k`` as the receiver at its head (the first member
  not yet served, ``numB`` counting the heads that have left — the queue moves forward, Fig.
  6). If ``dt < T/2`` receiver i takes B on the tanker's pass right after ``tau_p``; the
  queue-head comparison ``t(i, Bj)`` against the head's refuel start decides whether the
  queue has moved before i arrives, i.e. its point ``B_j`` or ``B_{j+1}``.
- Lines 11–18 (``dt > T/2``): i stays in the predecessor's queue A, on the pass one period
  after ``tau_p``, at point ``A_{l+1}`` or ``A_l`` by the same head comparison (line 17
  prints ``t_{i,Ak}``; read ``t_{i,Al}``).
- Fig. 7 (velocity limit): the head may not move for a pass and then move two; a receiver
  two places back moves up two. The bookkeeping therefore counts every head that has left by
  the arrival (``numA``/``numB`` may grow by more than one between two arrivals), not just
  one: the point is 1 + the receivers of the queue still holding when i arrives.

Extensions where the paper is silent (documented choices):

- Symmetric branch: the predecessor at B is handled as the printed A case with A and B
  swapped (other side A on the next pass, half a period after ``tau_p``; else B one period
  after).
- Several tankers: for the predecessor's tanker the rule above gives a candidate; for every
  other tanker the candidate is the first pass over either of its points at or after both
  ``tau_p`` and the receiver's earliest arrival there (the ``dt`` test applied to each side).
  The receiver takes the earliest candidate, ties to the nearest point.
- Repair: a candidate that is not an allowed pair (window or fuel deadline), is taken, lies
  past the horizon or overflows the queue (C4, when capacity is on) is replaced by the
  receiver's earliest allowed free slot at or after ``tau_p`` that fits the queue.
- Dead end (no such slot, possible with capacity or with tankers sharing an instant): the
  receivers just before it change their slots (:func:`construct`: a small depth-first search
  over the last three, then the earliest rule over the last 1, 2, 4, ... receivers). Redoing
  the whole sequence by the earliest rule is the generator's witness construction, so a
  generated instance never ends here. A receiver still without a slot is reported
  (``infeasible`` when it has no allowed slot at all, ``error`` otherwise: a greedy dead end
  is no proof).

Arrival at a queue point is at ``ebar(i, X)`` (latest no-hold arrival), as in the model.
With one tanker, no capacity and a first receiver whose earliest allowed slot is at A, the
choices coincide with the earliest-slot rule, which is optimal for the time objectives.
"""

from __future__ import annotations

import logging
import math
import time

import numpy as np

from aar_opt.options import SolveOptions
from aar_opt.slots import TIME_TOL_S, Problem
from aar_opt.solvers.base import BuiltInSolver, Features, SolveResult
from aar_opt.solvers.sequence_pass import (
    Choose,
    SequenceOutcome,
    SlotPicker,
    construct,
    sequence_result,
)

logger = logging.getLogger(__name__)



def _next_pass(first_s: float, period_s: float, at_s: float) -> int:
    """First pass index whose time ``first_s + p * period_s`` is at or after ``at_s``."""
    return max(0, math.ceil((at_s - TIME_TOL_S - first_s) / period_s))


def greedy_choice(problem: Problem) -> Choose:
    """Algorithm 1's choice for one receiver (see the module docstring), as a ``Choose``."""
    pairs, slots, tracks = problem.pairs, problem.slots, problem.tracks
    k_count = problem.instance.n_tankers
    period, phase = tracks.period_s, tracks.phase_s

    def choose(picker: SlotPicker, position: int, i: int, previous: int) -> tuple[int, str]:
        candidates: list[tuple[float, float, int, str]] = []  # (time, distance, slot, rule)
        if previous < 0:
            lo, hi = int(pairs.start[i]), int(pairs.start[i + 1])
            for p in range(lo, hi):
                s = int(pairs.slot[p])
                if slots.side[s] == 0:
                    candidates.append((float(pairs.time_s[p]), float(
                        problem.distance_m[i, 2 * int(slots.tanker[s])]), s, "first at A"))
        else:
            s_p = int(pairs.slot[previous])
            k_p, x_p, n_p = int(slots.tanker[s_p]), int(slots.side[s_p]), int(slots.passes[s_p])
            tau_p = float(pairs.time_s[previous])
            y = 1 - x_p
            dt = problem.earliest_s[i, 2 * k_p + y] - tau_p  # Eq. 13
            if dt <= period[k_p] / 2 + TIME_TOL_S:
                other_pass = n_p if x_p == 0 else n_p + 1
                candidates.append(_candidate(problem, k_p, y, other_pass, i, "other side"))
            else:
                candidates.append(_candidate(problem, k_p, x_p, n_p + 1, i, "same side"))
            for k in range(k_count):
                if k == k_p:
                    continue
                for side in (0, 1):
                    first_s = phase[k] + side * period[k] / 2
                    at = max(tau_p, problem.earliest_s[i, 2 * k + side])
                    candidates.append(_candidate(problem, k, side, _next_pass(
                        first_s, period[k], at), i, "other tanker"))
        for _, _, s, name in sorted(candidates):
            pair = picker.pair_of(i, s) if s >= 0 else -1
            if pair >= 0 and not picker.used[s] and picker.fits(pair):
                return pair, name
        return -1, ""

    return choose


def greedy_sequence(problem: Problem, capacity: bool) -> SequenceOutcome:
    """Algorithm 1 over the refuelling sequence, with the repairs of :func:`construct`."""
    return construct(problem, capacity, greedy_choice(problem))


def _candidate(problem: Problem, tanker: int, side: int, passes: int, i: int,
               rule: str) -> tuple[float, float, int, str]:
    """(time, distance, slot index or -1 past the horizon, rule) of one candidate pass."""
    slots = problem.slots
    s = int(slots.index(np.array([tanker]), np.array([side]), np.array([passes]))[0])
    when = float(problem.tracks.pass_time_s(np.array([tanker]), np.array([side]),
                                            np.array([passes]))[0])
    return when, float(problem.distance_m[i, 2 * tanker + side]), s, rule


class Greedy(BuiltInSolver):
    """The paper's Algorithm 1 (heuristic; every order mode gets a sequence-order schedule)."""

    name = "greedy"
    features = Features(exact=False)

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        """Run Algorithm 1; ``feasible`` with the schedule, or the receiver it stopped at."""
        started = time.perf_counter()
        outcome = greedy_sequence(problem, options.capacity)
        elapsed = time.perf_counter() - started
        logger.debug("greedy: %s in %.3f s", outcome.rules, elapsed)
        return sequence_result(self.name, problem, options, outcome, elapsed)
