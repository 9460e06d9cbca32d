"""Anytime measures of one run's trace (SPEC §11): Berthold's gap, primal and primal-dual
integrals, the time to the first incumbent and to a 1 % gap.

A trace is a step function: record i holds from its ``t_s`` until the next record's; before
the first record there is no incumbent and no bound, and the last record holds until the time
limit (a run that ended early keeps its end state). Records after the limit are not counted.

Berthold's gap function (Berthold 2013) of two values a and b is 0 when a = b, 1 when either
is missing (NaN) or their signs differ, and |a - b| / max(|a|, |b|) otherwise: always in
[0, 1]. The **primal integral** over [0, T] integrates the gap of the incumbent against the
best known objective of the problem; the **primal-dual integral** the gap of the incumbent
against the bound. Both are in seconds (T at worst).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from aar_opt.solvers.trace import TracePoint

FloatArray = NDArray[np.float64]

TARGET_GAP = 0.01
"""The gap of :func:`time_to_gap` by default: the report's "time to a 1 % gap"."""


def berthold_gap(a: float, b: float) -> float:
    """Berthold's gap function of ``a`` and ``b`` in [0, 1] (see the module docstring)."""
    if math.isnan(a) or math.isnan(b) or math.isinf(a) or math.isinf(b):
        return 1.0
    if a == b:
        return 0.0
    if a * b < 0:
        return 1.0
    return abs(a - b) / max(abs(a), abs(b))


def _check_limit(limit_s: float) -> None:
    if not math.isfinite(limit_s) or limit_s <= 0:
        raise ValueError(f"time limit {limit_s!r} s must be finite and > 0")


def _integral(trace: Sequence[TracePoint], limit_s: float, gaps: Sequence[float]) -> float:
    """Integral over [0, limit_s] of the step function taking ``gaps[i]`` from record i on
    (1 before the first record)."""
    _check_limit(limit_s)
    total, held_since, held = 0.0, 0.0, 1.0
    for point, gap in sorted(zip(trace, gaps, strict=True), key=lambda pair: pair[0].t_s):
        t = min(max(point.t_s, 0.0), limit_s)
        total += held * (t - held_since)
        held_since, held = t, gap
    return total + held * (limit_s - held_since)


def primal_integral(trace: Sequence[TracePoint], best: float, limit_s: float) -> float:
    """Integral (s) over [0, ``limit_s``] of the gap between the incumbent and ``best`` (the
    best known objective of the problem; NaN when none is known: every gap is then 1)."""
    return _integral(trace, limit_s, [berthold_gap(p.incumbent, best) for p in trace])


def primal_dual_integral(trace: Sequence[TracePoint], limit_s: float) -> float:
    """Integral (s) over [0, ``limit_s``] of the gap between the incumbent and the bound."""
    return _integral(trace, limit_s, [berthold_gap(p.incumbent, p.bound) for p in trace])


def time_to_first(trace: Sequence[TracePoint]) -> float | None:
    """Seconds to the first incumbent; ``None`` when the run never had one."""
    return next((p.t_s for p in trace if math.isfinite(p.incumbent)), None)


def time_to_bound(trace: Sequence[TracePoint]) -> float | None:
    """Seconds to the first bound; ``None`` when the run never had one."""
    return next((p.t_s for p in trace if math.isfinite(p.bound)), None)


def time_to_gap_report(trace: Sequence[TracePoint]) -> float | None:
    """Seconds until the run held both an incumbent and a bound (from then on, a run stopped
    is still a gap report); ``None`` when never."""
    return next((p.t_s for p in trace if math.isfinite(p.incumbent) and math.isfinite(p.bound)),
                None)


def time_to_gap(trace: Sequence[TracePoint], gap: float = TARGET_GAP) -> float | None:
    """Seconds until the incumbent and the bound are within ``gap`` of each other
    (Berthold's gap function); ``None`` when never."""
    return next((p.t_s for p in trace if berthold_gap(p.incumbent, p.bound) <= gap), None)


def primal_gap_curve(trace: Sequence[TracePoint], best: float, times_s: ArrayLike) -> FloatArray:
    """The gap between the incumbent held at each of ``times_s`` and ``best`` (1 before the
    first incumbent), for plots of the gap over time."""
    times = np.asarray(times_s, dtype=np.float64)
    ordered = sorted(trace, key=lambda p: p.t_s)
    starts = np.array([p.t_s for p in ordered], dtype=np.float64)
    gaps = np.array([1.0, *(berthold_gap(p.incumbent, best) for p in ordered)])
    return np.asarray(gaps[np.searchsorted(starts, times, side="right")], dtype=np.float64)
