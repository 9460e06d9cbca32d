"""Sweeps, stores and reports through the public names: a two-run sweep from a dict and from
a TOML file, resume, the runs and traces as Arrow tables (and pandas frames) against the
store's own rows, a report from the store, and bad input raising :class:`aar_opt.InputError`."""

from __future__ import annotations

import re
import shutil
import sqlite3
from pathlib import Path
from typing import Any

import pyarrow as pa
import pytest

import aar_opt
from aar_opt import InputError

# one generated paper instance of four receivers, two solvers: two runs of well under a second
SWEEP: dict[str, Any] = {
    "name": "two-runs", "generate": [{"family": "paper", "receivers": 4}],
    "solvers": ["highs", "greedy"], "time_limit_s": 20,
}
SWEEP_TOML = """name = "two-runs"
solvers = ["highs", "greedy"]
time_limit_s = 20

[[generate]]
family = "paper"
receivers = 4
"""
SQLITE_TYPES = {"INTEGER": pa.int64(), "REAL": pa.float64(), "TEXT": pa.string()}
BOOLEAN_COLUMNS = {"exact", "capacity", "valid"}


@pytest.fixture(scope="module")
def swept(tmp_path_factory: pytest.TempPathFactory) -> aar_opt.SweepSummary:
    store = tmp_path_factory.mktemp("sweep") / "store" / "runs.sqlite"  # the folder is made
    return aar_opt.bench_sweep(SWEEP, store, jobs=2)


def _rows(store: Path, query: str) -> list[dict[str, Any]]:
    with sqlite3.connect(store) as db:
        db.row_factory = sqlite3.Row
        return [dict(row) for row in db.execute(query)]


def test_a_two_run_sweep_from_a_dict_fills_the_store(swept: aar_opt.SweepSummary) -> None:
    counts = swept.counts
    assert (counts.planned, counts.done, counts.skipped, counts.failed, counts.lost) == (
        2, 2, 0, 0, 0)
    assert swept.missing == {} and swept.store.is_file()
    rows = _rows(swept.store, "SELECT solver, status, valid FROM runs ORDER BY solver")
    assert rows == [{"solver": "greedy", "status": "feasible", "valid": 1},
                    {"solver": "highs", "status": "optimal", "valid": 1}]
    (sweep,) = _rows(swept.store, "SELECT command FROM sweeps")
    assert sweep["command"].startswith("aar_opt.bench_sweep({'name': 'two-runs'")


def test_the_same_sweep_again_runs_nothing(swept: aar_opt.SweepSummary, tmp_path: Path) -> None:
    store = tmp_path / "runs.sqlite"
    shutil.copy(swept.store, store)
    again = aar_opt.bench_sweep(SWEEP, store)
    assert (again.counts.planned, again.counts.done, again.counts.skipped) == (2, 0, 2)
    assert len(_rows(store, "SELECT run_id FROM runs")) == 2


def test_a_sweep_file_runs_the_runs_of_its_dict(swept: aar_opt.SweepSummary, tmp_path: Path,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "two.toml"
    path.write_text(SWEEP_TOML)
    store = tmp_path / "runs.sqlite"
    done = aar_opt.bench_sweep(path, store, jobs=2, progress=True)
    assert (done.counts.done, done.counts.failed) == (2, 0)
    assert re.search(r"bench .* 2/2 0 failed", capsys.readouterr().err)  # the rich bar
    ids = "SELECT run_id FROM runs ORDER BY run_id"
    assert _rows(store, ids) == _rows(swept.store, ids)
    assert aar_opt.bench_sweep(path, swept.store).counts.done == 0  # same runs: stored


def test_runs_table_types_and_values_are_the_stores_rows(swept: aar_opt.SweepSummary) -> None:
    runs = aar_opt.runs_table(swept.store)
    with sqlite3.connect(swept.store) as db:
        declared = {name: kind for _, name, kind, *_ in db.execute("PRAGMA table_info(runs)")}
    assert runs.column_names == list(declared)
    for field in runs.schema:
        assert field.type == (pa.bool_() if field.name in BOOLEAN_COLUMNS
                              else SQLITE_TYPES[declared[field.name]]), field.name
    stored = _rows(swept.store, "SELECT * FROM runs ORDER BY instance_name, solver, "
                                "started_at, run_id")
    for name in BOOLEAN_COLUMNS:
        for row in stored:
            row[name] = None if row[name] is None else bool(row[name])
    assert runs.to_pylist() == stored
    assert runs.column("gap").to_pylist()[runs.column("solver").to_pylist().index("greedy")] \
        is None  # a heuristic has no bound: null, as NULL in the store


def test_traces_table_is_the_stores_traces(swept: aar_opt.SweepSummary) -> None:
    traces = aar_opt.traces_table(swept.store)
    assert traces.schema == pa.schema([("run_id", pa.string()), ("t_s", pa.float64()),
                                       ("incumbent", pa.float64()), ("bound", pa.float64())])
    stored = _rows(swept.store, "SELECT * FROM traces ORDER BY run_id, rowid")
    assert stored and traces.to_pylist() == stored
    run_ids = set(aar_opt.runs_table(swept.store).column("run_id").to_pylist())
    assert set(traces.column("run_id").to_pylist()) == run_ids  # every run left a trace


def test_the_tables_become_typed_pandas_frames(swept: aar_opt.SweepSummary) -> None:
    runs = aar_opt.runs_table(swept.store).to_pandas()
    assert len(runs) == 2
    assert str(runs["capacity"].dtype) == "bool" and str(runs["n_receivers"].dtype) == "int64"
    assert str(runs["solve_s"].dtype) == "float64" and (runs["solve_s"] >= 0).all()
    traces = aar_opt.traces_table(swept.store).to_pandas()
    joined = traces.merge(runs[["run_id", "solver"]], on="run_id")
    assert set(joined["solver"]) == {"highs", "greedy"}


def test_every_column_is_documented_with_its_type(swept: aar_opt.SweepSummary) -> None:
    lines = (aar_opt.runs_table.__doc__ or "").splitlines()
    borders = [i for i, line in enumerate(lines) if line.strip().startswith("====")]
    assert len(borders) == 3  # the column table: above and below its header, at its end
    indent = len(lines[borders[0]]) - len(lines[borders[0]].lstrip())
    documented = [line.split()[:2] for line in lines[borders[1] + 1:borders[2]]
                  if line[indent:indent + 1].strip()]  # a row's first line, not its second
    schema = aar_opt.runs_table(swept.store).schema
    assert [name for name, _ in documented] == schema.names
    assert [pa.type_for_alias(kind) for _, kind in documented] == schema.types


def test_write_report_from_the_store(swept: aar_opt.SweepSummary, tmp_path: Path) -> None:
    path = aar_opt.write_report(swept.store, tmp_path / "report")
    assert path == tmp_path / "report" / "report.md"
    text = path.read_text()
    assert "aar_opt.bench_sweep(" in text and "aar_opt.write_report(" in text  # the commands
    assert "highs" in text and "greedy" in text
    assert (tmp_path / "report" / "anytime.csv").is_file()
    html = aar_opt.write_report(swept.store, tmp_path / "html", "html")
    assert html.name == "report.html"


@pytest.mark.parametrize(("sweep", "options", "message"), [
    ({"solvers": ["highs"], "generate": []}, {}, "missing key 'time_limit_s'"),
    (SWEEP | {"solvers": ["nope"]}, {}, "unknown solver 'nope'"),
    (SWEEP, {"jobs": 0}, "jobs 0 must be an integer >= 1"),
    (SWEEP, {"overrides": {"orders": ["sideways"]}}, "orders entry 'sideways'"),
    ({"instances": ["nothing/*.json"], "solvers": ["highs"], "time_limit_s": 1}, {},
     "matches no file"),
    (42, {}, "must be a path or a dict"),
])
def test_bad_sweeps_raise_input_errors(sweep: Any, options: dict[str, Any], message: str,
                                       tmp_path: Path) -> None:
    with pytest.raises(InputError, match=re.escape(message)):
        aar_opt.bench_sweep(sweep, tmp_path / "runs.sqlite", **options)


def test_reading_what_is_not_a_store_raises_input_errors(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="no such store"):
        aar_opt.runs_table(tmp_path / "none.sqlite")
    (tmp_path / "other.sqlite").write_bytes(b"")
    with pytest.raises(InputError, match="not an aar-opt result store"):
        aar_opt.traces_table(tmp_path / "other.sqlite")
    with pytest.raises(InputError, match="no such store"):
        aar_opt.write_report(tmp_path / "none.sqlite", tmp_path / "out")
