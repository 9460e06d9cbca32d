"""Report sections on the model's forms: relaxation bounds apart, the two capacity forms."""

from __future__ import annotations

from pathlib import Path

from aar_opt.bench.record import RunRecord, RunSpec, make_record
from aar_opt.bench.store import Store
from aar_opt.options import CapacityForm, SolveOptions
from aar_opt.report.analysis import analyse
from aar_opt.report.build import write_report
from aar_opt.report.forms import capacity_form_section, relaxation_section


def _record(solver: str, form: CapacityForm, *, status: str = "optimal",
            objective: float | None = 100.0, bound: float = 100.0, time_s: float = 1.0,
            rows: int = 10, nonzeros: int = 100, relaxation: bool = False,
            seed: int = 0) -> RunRecord:
    options = SolveOptions(capacity_form=form, time_limit_s=20.0, seed=seed)
    spec = RunSpec(run_id=f"{solver}-{form}-{seed}", instance_sha="p1", instance_name="p1",
                   source="", family="wave", instance_set="medium", n_receivers=50,
                   n_tankers=1, solver=solver, exact=not relaxation, options=options,
                   kill_after_s=30.0, relaxation=relaxation)
    has_schedule = objective is not None
    result = {
        "solver_version": "1", "objective": objective, "bound": bound, "nodes": 1,
        "build_s": 0.0, "solve_s": time_s, "valid": True if has_schedule else None,
        "objectives": {"total_time_s": objective, "mean_fuel_kg": 1200.0,
                       "min_fuel_kg": 1000.0, "makespan_s": 50.0} if has_schedule else None,
        "extra": {"model": {"rows": rows, "nonzeros": nonzeros}},
    }
    return make_record(spec, status=status, wall_s=time_s, started_at="2026-12-13T21:00:00",
                       host="h", machine="{}", packages="{}", message="", result=result)


def _example() -> list[RunRecord]:
    return [
        _record("highs", CapacityForm.INTERVAL, time_s=2.0),
        _record("highs", CapacityForm.CUMULATIVE, time_s=1.0, nonzeros=60),
        _record("highs-lp", CapacityForm.INTERVAL, status="bound", objective=None, bound=90.0,
                time_s=0.1, relaxation=True),
        _record("highs-lp", CapacityForm.CUMULATIVE, status="bound", objective=None,
                bound=90.0, time_s=0.1, nonzeros=60, relaxation=True),
    ]


def test_relaxation_runs_are_left_out_of_the_solver_statistics() -> None:
    records = _example()
    assert [r.capacity_form for r in records] == ["interval", "cumulative"] * 2
    assert [r.relaxation for r in records] == [False, False, True, True]
    assert not any(r.failed for r in records)
    runs = analyse(records)
    assert sorted(run.method for run in runs) == ["highs", "highs (cumulative)"]


def test_capacity_form_section_compares_the_forms_per_case() -> None:
    records = _example()
    text = "\n".join(capacity_form_section(records, analyse(records)))
    # rows, nonzeros, LP bound, time, ratio of cumulative over interval
    assert "| p1 | total_time | fixed | highs | 0 | 10 / 10 | 100 / 60 | 90 / 90 | 2 / 1 | 0.5 |" \
        in text
    # per family: rows ratio 1, nonzeros ratio 0.6, shifted geomeans 2 s and 1 s, the LP
    # bounds equal, both proved
    assert "| wave | highs | 1 | 1 | 0.6 | 2 | 1 | 1 / 1 | 1 / 1 |" in text
    assert capacity_form_section(records[:1] + records[2:3], analyse(records[:1])) == []


def test_relaxation_bounds_have_their_own_section(tmp_path: Path) -> None:
    records = _example()
    text = "\n".join(relaxation_section(records))
    # LP bound 90 against the best known 100: gap 0.1
    assert "| p1 | total_time | fixed | on | disaggregated | interval | highs-lp | bound | 90 " \
        "| 100 | 0.1 |" in text
    assert relaxation_section(records[:2]) == []
    store = tmp_path / "runs.sqlite"
    with Store(store) as s:
        for record in records:
            s.insert(record)
    report = write_report(store, tmp_path / "out").read_text()
    assert "## LP relaxation bounds" in report and "## Capacity forms" in report
    assert "## Failed runs\n\nNone." in report
    sections = report.split("\n## ", 1)[1]  # after the header, which lists every library
    assert "highs-lp" not in sections.split("## Capacity forms")[0]


def test_relaxation_times_are_medians_over_seeds_and_repeated_as_measured() -> None:
    lp = [_record("highs-lp", CapacityForm.INTERVAL, status="bound", objective=None,
                  bound=90.0, time_s=t, relaxation=True, seed=k)
          for k, t in enumerate((0.1, 0.3, 0.2))]
    text = "\n".join(relaxation_section([_record("highs", CapacityForm.INTERVAL), *lp]))
    # one row over the three seeds: median 0.2 s, range 0.1-0.3, 3 runs
    assert "| highs-lp | bound | 90 | 100 | 0.1 | 0.2 | 0.1–0.3 | 3 |" in text
    # a relaxation's bound is a measurement that noise seeds repeat; a failed one is not,
    # nor an exact run stopped at its limit
    failed = _record("highs-lp", CapacityForm.INTERVAL, status="error", objective=None,
                     bound=float("nan"), relaxation=True)
    stopped = _record("highs", CapacityForm.INTERVAL, status="feasible", time_s=20.0)
    assert lp[0].measured and not lp[0].solved
    assert not failed.measured and not stopped.measured
    assert _record("highs", CapacityForm.INTERVAL).measured
