"""Anytime traces (SPEC §11): how a solve's incumbent and bound move over time.

A solver makes one :class:`TraceRecorder` when its solve starts (model build excluded) and
tells it each new incumbent and, throttled, its bound; the result carries the records as
``SolveResult.trace``. A record holds the best incumbent and bound known at that instant, so
one record alone says where the solve stood. Callbacks call the recorder from inside a
solver library: :meth:`TraceRecorder.guarded` wraps such a callback so that an exception in it
is logged and counted, never raised into the library, and the seconds spent in callbacks are
measured.
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, TypeVar, cast

logger = logging.getLogger(__name__)

BOUND_SAMPLE_S = 0.05
"""Least seconds between two bound-only records: finer samples add rows, not information."""

_sinks: list[Callable[[TracePoint], None]] = []
"""Where every record of this process also goes as it is made (:func:`stream_records`)."""

F = TypeVar("F", bound=Callable[..., Any])


@dataclass(frozen=True, slots=True)
class TracePoint:
    """The best incumbent and bound at ``t_s`` seconds after the solve started.

    Both in the objective's own units and sense; NaN when there is none yet.
    """

    t_s: float
    incumbent: float = math.nan
    bound: float = math.nan

    def to_list(self) -> list[float | str]:
        """``[t_s, incumbent, bound]`` as JSON-ready numbers (non-finite as strings)."""
        return [self.t_s, *(v if math.isfinite(v) else str(v)
                            for v in (self.incumbent, self.bound))]

    @classmethod
    def from_list(cls, data: list[Any]) -> TracePoint:
        """Inverse of :meth:`to_list`."""
        return cls(float(data[0]), float(data[1]), float(data[2]))


class TraceRecorder:
    """Collects one record per new incumbent and bound samples, on one clock.

    ``maximise`` is the objective's sense: an incumbent that is not better than the last is
    ignored, and so is a bound that is not tighter (solvers report both out of order).
    """

    def __init__(self, maximise: bool, clock: Callable[[], float] = time.perf_counter):
        self._maximise = maximise
        self._clock = clock
        self._start = clock()
        self._points: list[TracePoint] = []
        self._incumbent = math.nan
        self._bound = math.nan
        self._last_bound_t = -math.inf
        self.callback_s = 0.0
        """Seconds spent inside guarded callbacks."""
        self.callback_errors = 0
        """Exceptions raised (and swallowed) inside guarded callbacks."""

    def elapsed(self) -> float:
        """Seconds since the recorder was made (the start of the solve)."""
        return self._clock() - self._start

    def _better(self, new: float, old: float, maximise: bool) -> bool:
        if math.isnan(new):
            return False
        if math.isnan(old):
            return True
        return new > old if maximise else new < old

    def incumbent(self, value: float, bound: float = math.nan) -> None:
        """A new incumbent of objective ``value`` (and the bound then, if known)."""
        improved = self._better(value, self._incumbent, self._maximise)
        tightened = self._better(bound, self._bound, not self._maximise)
        if not (improved or tightened):
            return
        if improved:
            self._incumbent = value
        if tightened:
            self._bound = bound
        self._append(self.elapsed())

    def bound(self, value: float, force: bool = False) -> None:
        """The solver's bound now; recorded when tighter, at most every
        :data:`BOUND_SAMPLE_S` seconds unless ``force``."""
        if not self._better(value, self._bound, not self._maximise):
            return
        now = self.elapsed()
        self._bound = value
        if force or now - self._last_bound_t >= BOUND_SAMPLE_S:
            self._last_bound_t = now
            self._append(now)

    def _append(self, now: float) -> None:
        point = TracePoint(now, self._incumbent, self._bound)
        self._points.append(point)
        for sink in _sinks:
            sink(point)

    def finish(self, incumbent: float, bound: float, t_s: float | None = None) -> \
            tuple[TracePoint, ...]:
        """The records, closed by one at the solver's end state (``incumbent`` and ``bound``
        as the result reports them, NaN or infinite when none) at ``t_s`` (now by default).

        A record later than a given ``t_s`` (a log's rounded seconds) is moved to it."""
        end = _end_point(self.elapsed() if t_s is None else t_s, incumbent, bound)
        points = self._points
        if t_s is not None:
            points = [p if p.t_s <= t_s else TracePoint(t_s, p.incumbent, p.bound)
                      for p in points]
        if points:
            end = TracePoint(max(end.t_s, points[-1].t_s), end.incumbent, end.bound)
        return (*points, end)

    def extra(self) -> dict[str, float | int]:
        """What a result keeps in ``extra`` about the callbacks: ``trace_callback_s`` (s) and
        ``trace_callback_errors`` (count)."""
        return {"trace_callback_s": self.callback_s, "trace_callback_errors": self.callback_errors}

    def guarded(self, callback: F) -> F:
        """``callback`` wrapped so that its time is counted and an exception in it is logged
        and swallowed (a trace never aborts a solve)."""

        def wrapper(*args: Any, **kwargs: Any) -> Any:
            started = self._clock()
            try:
                return callback(*args, **kwargs)
            except Exception:  # a failing trace callback must not abort the solve
                self.callback_errors += 1
                logger.debug("trace callback raised", exc_info=True)
                return None
            finally:
                self.callback_s += self._clock() - started

        return cast(F, wrapper)


def stream_records(sink: Callable[[TracePoint], None]) -> None:
    """Send every record any recorder of this process makes from now on to ``sink`` too, as
    it is made (a watchdog's child sends them to its parent:
    :mod:`aar_opt.solvers.watchdog`)."""
    _sinks.append(sink)


def end_trace(solve_s: float, incumbent: float, bound: float) -> tuple[TracePoint, ...]:
    """The one-record trace of a method without intermediate results: its end state."""
    return (_end_point(solve_s, incumbent, bound),)


def _end_point(t_s: float, incumbent: float, bound: float) -> TracePoint:
    """The record of a solver's end state at ``t_s``: a value that is not finite (a result's
    worst objective, its NaN bound) is NaN, none."""
    return TracePoint(t_s, incumbent if math.isfinite(incumbent) else math.nan,
                      bound if math.isfinite(bound) else math.nan)
