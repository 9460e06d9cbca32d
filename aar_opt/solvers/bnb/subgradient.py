"""The projected subgradient ascent of Lagrange multipliers that every Lagrangian bound of
``bnb`` runs: the fixed order's bucket relaxation (:mod:`.bucket_lagrangian`) and priced
sequence DP (:mod:`.sequence_lagrangian`), the ascent over the exact class chain
(:mod:`.chain_ascent`) and the proof of a bottleneck incumbent (:mod:`.open_root`).

Each step evaluates the dual at the multipliers ``lam >= 0`` (its value, a subgradient, and
what the bound keeps of it), keeps the best value, and steps along the subgradient: a Polyak
step ``theta * (goal - value) / |g|^2`` towards a goal (an incumbent), or a unit step
``theta / |g|``; ``theta`` is halved after a number of steps without a better bound. What
differs between the bounds is their :class:`AscentRule`.

References:

- B. T. Polyak (1969), Minimization of unsmooth functionals, USSR Comput. Math. Math. Phys.
  9(3), 14-29: the step towards a goal value.
- M. Held, P. Wolfe, H. P. Crowder (1974), Validation of subgradient optimization, Math.
  Programming 6, 62-88: the projected ascent and halving the step factor after steps without a
  better bound.
- M. L. Fisher (1981), The Lagrangian relaxation method for solving integer programming
  problems, Management Sci. 27(1), 1-18.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Generic, TypeVar

import numpy as np

from aar_opt.solvers.bnb.tables import FloatArray

T = TypeVar("T")


@dataclass(frozen=True, slots=True)
class AscentRule:
    """The rule of one ascent: at most ``rounds`` evaluations; the first step factor
    ``first_step``, halved after ``stall`` steps without a better bound (None: never) and
    stopping the ascent once below ``least_step``; a Polyak step at least ``least_gap`` from
    its goal; a rise counts as a better bound above ``better_rtol`` of it; with ``patience``,
    the ascent stops after that many steps that raised the bound by no more than
    ``patience_rtol`` of it. Each default is a plain ascent's; each bound's rule, with its
    reasons, is in :class:`~aar_opt.solvers.bnb.plan.Params`."""

    rounds: int
    first_step: float = 1.0
    stall: int | None = None
    least_step: float = 0.0
    least_gap: float = 0.0
    better_rtol: float = 0.0
    patience: int | None = None
    patience_rtol: float = 0.0


@dataclass(frozen=True, slots=True)
class Best(Generic[T]):
    """The best dual value an ascent met, its multipliers ``lam``, what the bound kept of that
    evaluation (``kept``) and the evaluation's number (0 for the first)."""

    value: float
    lam: FloatArray
    kept: T
    step: int


Point = tuple[float, FloatArray, T]  # a dual value, a subgradient there, what the bound keeps


def ascend(lam: FloatArray, evaluate: Callable[[FloatArray], Point[T] | None],
           rule: AscentRule, stop: float = math.inf,
           goal: Callable[[float, float], float] | None = None,
           done: Callable[[Best[T]], bool] | None = None) -> Best[T] | None:
    """Ascend from the multipliers ``lam`` under ``rule`` until ``stop`` (perf_counter s):
    ``evaluate`` gives the dual value, a subgradient and what to keep at given multipliers
    (None: stop, e.g. out of time); ``goal(best value, value)`` the target of a Polyak step
    (None: unit steps); ``done(best)`` True once nothing more is needed (the incumbent
    proven). The best point, None when the first evaluation gave none."""
    theta, stall, waited = rule.first_step, 0, 0
    best: Best[T] | None = None
    for step in range(rule.rounds):
        point = evaluate(lam)
        if point is None:
            break
        value, grad, kept = point
        if best is None or value > best.value + rule.better_rtol * max(1.0, abs(best.value)):
            gained = best is None or value - best.value > rule.patience_rtol * max(
                1.0, abs(best.value))
            waited = 0 if gained else waited + 1
            best, stall = Best(value, lam, kept, step), 0
        else:
            waited += 1
            stall += 1
            if stall == rule.stall:
                theta, stall = theta / 2, 0
        if (time.perf_counter() > stop or theta < rule.least_step
                or (rule.patience is not None and waited >= rule.patience)
                or (done is not None and done(best))):
            break
        norm = float(grad @ grad)
        if norm == 0.0:
            break
        if goal is None:  # a unit step
            length = theta / math.sqrt(norm)
        else:
            length = theta * max(goal(best.value, value) - value, rule.least_gap) / norm
        lam = np.maximum(0.0, lam + length * grad)
    return best
