"""Benchmark statistics: shifted geometric means, Dolan–Moré profiles, primal gaps.

Conventions (the report states them too):

- a run's **counted time** is its build plus solve seconds when it is solved, capped at its
  time limit, and the time limit when it is not (timeouts, errors, kills);
- the **shifted geometric mean** of times ``t`` with shift ``s`` is
  ``exp(mean(log(t + s))) - s`` (shift 10 s by default);
- the **performance profile** (Dolan and Moré 2002) of solver j is
  ``rho_j(tau) = |{p : r_pj <= tau}| / P`` with ratios ``r_pj = t_pj / min_j t_pj`` and
  ``t_pj = inf`` when solver j did not solve problem p;
- the **primal gap** of a value against the best known is ``|v - best| / max(|best|, 1e-9)``
  (Berthold's gap function, for the anytime integrals, is in :mod:`aar_opt.report.integrals`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]

DEFAULT_SHIFT_S = 10.0
MIN_TIME_S = 1e-3


def shifted_geomean(times_s: ArrayLike, shift_s: float = DEFAULT_SHIFT_S) -> float:
    """Shifted geometric mean ``exp(mean(log(t + shift))) - shift`` (s); NaN for no times."""
    t = np.asarray(times_s, dtype=np.float64)
    if t.size == 0:
        return math.nan
    if np.any(t < 0) or not np.all(np.isfinite(t)):
        raise ValueError(f"times must be finite and >= 0, got {t[~(np.isfinite(t) & (t >= 0))]}")
    return float(np.exp(np.mean(np.log(t + shift_s))) - shift_s)


def counted_time_s(solved: bool, time_s: float | None, time_limit_s: float | None) -> float:
    """The time a run counts for: its time (capped at the limit) if solved, else the limit.

    Without a time limit an unsolved run counts as ``inf``.
    """
    limit = math.inf if time_limit_s is None else float(time_limit_s)
    if solved and time_s is not None:
        return min(float(time_s), limit)
    return limit


@dataclass(frozen=True, slots=True)
class Profile:
    """A performance profile: ``ratios`` (P, S), and ``rho`` (T, S) at the sorted ``taus`` (T,)."""

    ratios: FloatArray
    taus: FloatArray
    rho: FloatArray

    def at(self, tau: float) -> FloatArray:
        """Fraction of problems each solver solves within ``tau`` times the best (S,);
        ``tau = inf`` gives the fraction solved at all."""
        reached = np.isfinite(self.ratios) & (self.ratios <= tau)
        return np.asarray(reached.mean(axis=0), dtype=np.float64)


def performance_profile(times_s: ArrayLike) -> Profile:
    """Dolan–Moré profile of a (problems × solvers) time matrix; ``inf`` marks unsolved.

    Times below :data:`MIN_TIME_S` count as that (a zero time would make every ratio
    infinite). Problems no solver solved count in the denominator and are never reached.
    """
    t = np.maximum(np.asarray(times_s, dtype=np.float64), MIN_TIME_S)
    if t.ndim != 2:
        raise ValueError(f"times must be a (problems, solvers) matrix, got shape {t.shape}")
    best = t.min(axis=1, keepdims=True) if t.size else np.zeros((0, 1))
    with np.errstate(invalid="ignore"):
        ratios = np.where(np.isfinite(best), t / best, np.inf)
    finite = ratios[np.isfinite(ratios)]
    taus = np.unique(np.concatenate([[1.0], finite]))
    rho = (ratios[None, :, :] <= taus[:, None, None]).mean(axis=1) if len(t) else np.zeros(
        (len(taus), t.shape[1]))
    return Profile(ratios=ratios, taus=taus, rho=np.asarray(rho, dtype=np.float64))


def primal_gap(value: float | None, best: float | None) -> float | None:
    """``|value - best| / max(|best|, 1e-9)``; ``None`` when either is missing."""
    if value is None or best is None or not (math.isfinite(value) and math.isfinite(best)):
        return None
    return abs(value - best) / max(abs(best), 1e-9)
