"""The cost of traces: callback shares and the solve-time ratio of traced to untraced pairs."""

from __future__ import annotations

import pytest

from aar_opt.bench.record import RunRecord, RunSpec, make_record, run_id
from aar_opt.options import SolveOptions
from aar_opt.report.trace_cost import callback_share, trace_cost_section, traced_ratios


def _record(solver: str, solve_s: float, *, trace: bool = True, callback_s: float = 0.0,
            instance: str = "p1") -> RunRecord:
    options = SolveOptions(time_limit_s=20.0, trace=trace)
    spec = RunSpec(run_id=run_id(instance, solver, options), instance_sha=instance,
                   instance_name=instance, source="", family="wave", instance_set="s",
                   n_receivers=10, n_tankers=1, solver=solver, exact=True, options=options,
                   kill_after_s=30.0)
    extra = {"trace_callback_s": callback_s} if trace else {}
    return make_record(spec, status="optimal", wall_s=solve_s + 0.5, started_at="t", host="h",
                       machine="{}", packages="{}", message="", result={
                           "solver_version": "1", "objective": 1.0, "bound": 1.0,
                           "solve_s": solve_s, "build_s": 0.0, "valid": True, "extra": extra})


def test_the_trace_option_enters_the_run_id_only_when_off() -> None:
    on, off = SolveOptions(), SolveOptions(trace=False)
    # off is a run of its own; on keeps the ids of runs stored before the option existed
    # (pinned in tests/test_bench.py::test_default_run_ids_are_those_of_stores_made_before_*)
    assert run_id("x", "highs", on) != run_id("x", "highs", off)
    assert _record("highs", 1.0).traced and not _record("highs", 1.0, trace=False).traced


def test_shares_and_ratios_by_hand() -> None:
    records = [
        _record("highs", 2.0, callback_s=0.05), _record("highs", 1.6, trace=False),  # 2 / 1.6
        _record("highs", 1.0, callback_s=0.10, instance="p2"),  # no pair: share only
        _record("bnb", 0.5, callback_s=0.001), _record("bnb", 0.5, trace=False),  # ratio 1
        _record("cpsat", 0.0005, callback_s=0.0001),  # too fast to measure
        _record("cpsat", 0.05, callback_s=0.001, instance="p3"),  # share 0.02; its pair is
        _record("cpsat", 0.04, trace=False, instance="p3"),  # too fast for a time ratio
    ]
    assert callback_share(records[0]) == pytest.approx(0.025)
    assert callback_share(records[1]) is None and callback_share(records[5]) is None
    assert traced_ratios(records) == {"highs": [pytest.approx(1.25)], "bnb": [1.0]}
    text = "\n".join(trace_cost_section(records))
    # highs: shares 0.025 and 0.1 (median 0.0625, one over 5 %), one pair, ratio 1.25
    assert "| highs | 2 | 0.0625 | 0.1 | 1 | 1 | 1.25 |" in text
    assert "| bnb | 1 | 0.002 | 0.002 | 0 | 1 | 1 |" in text
    assert "| cpsat | 1 | 0.02 | 0.02 | 0 | 0 | - |" in text
    assert trace_cost_section(records[1:2]) == []  # nothing measured: no section
