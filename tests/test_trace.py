"""The trace recorder: records only improvements, throttles bounds, closes with the end state,
and a failing callback never raises into the solver."""

import math

import pytest

from aar_opt.solvers.trace import BOUND_SAMPLE_S, TracePoint, TraceRecorder, end_trace


class FakeClock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def test_minimise_keeps_only_improvements_on_the_solve_clock():
    clock = FakeClock()
    recorder = TraceRecorder(maximise=False, clock=clock)
    clock.now = 101.0
    recorder.incumbent(50.0)
    clock.now = 102.0
    recorder.incumbent(60.0)  # worse: ignored
    recorder.incumbent(40.0, bound=10.0)
    trace = recorder.finish(40.0, 35.0)
    assert [p.t_s for p in trace] == [1.0, 2.0, 2.0]
    assert [p.incumbent for p in trace] == [50.0, 40.0, 40.0]
    assert math.isnan(trace[0].bound)
    assert [p.bound for p in trace[1:]] == [10.0, 35.0]


def test_maximise_bounds_are_throttled_unless_forced():
    clock = FakeClock()
    recorder = TraceRecorder(maximise=True, clock=clock)
    recorder.bound(900.0)
    clock.now += BOUND_SAMPLE_S / 2
    recorder.bound(800.0)  # tighter but too soon: held, not recorded
    recorder.bound(850.0)  # looser than the held 800: ignored
    clock.now += BOUND_SAMPLE_S
    recorder.bound(700.0)
    recorder.bound(650.0, force=True)
    trace = recorder.finish(-math.inf, 650.0)
    assert [p.bound for p in trace] == [900.0, 700.0, 650.0, 650.0]
    assert all(math.isnan(p.incumbent) for p in trace)


def test_guarded_callback_swallows_and_counts_errors():
    clock = FakeClock()
    recorder = TraceRecorder(maximise=False, clock=clock)

    def failing(x: int) -> int:
        clock.now += 0.5
        raise RuntimeError("boom")

    assert recorder.guarded(failing)(3) is None
    assert recorder.callback_errors == 1
    assert recorder.callback_s == pytest.approx(0.5)


def test_json_round_trip_and_end_trace():
    point = TracePoint(1.5, 10.0, math.nan)
    assert point.to_list() == [1.5, 10.0, "nan"]
    back = TracePoint.from_list(point.to_list())
    assert back.t_s == 1.5 and back.incumbent == 10.0 and math.isnan(back.bound)
    (only,) = end_trace(0.2, math.inf, 3.0)
    assert only.t_s == 0.2 and math.isnan(only.incumbent) and only.bound == 3.0


def test_records_past_a_given_end_move_to_it():
    clock = FakeClock()
    recorder = TraceRecorder(maximise=False, clock=clock)
    clock.now += 5.8  # a log's "5.8s" for a solve measured at 5.79 s
    recorder.incumbent(10.0)
    trace = recorder.finish(10.0, 9.0, t_s=5.79)
    assert [p.t_s for p in trace] == [5.79, 5.79]
