"""The SQLite result store: WAL mode, insert-or-ignore, round trip, CSV and Parquet export."""

from __future__ import annotations

import csv
import dataclasses
import json
import math
import sqlite3
import threading
from pathlib import Path

import pytest

from aar_opt.bench.record import COLUMNS, RunRecord, RunSpec, make_record
from aar_opt.bench.store import Store
from aar_opt.cli import main
from aar_opt.options import SolveOptions
from aar_opt.solvers.trace import TracePoint


def _spec(name: str, solver: str = "highs") -> RunSpec:
    return RunSpec(
        run_id=f"{name}-{solver}", instance_sha="ab" * 32, instance_name=name,
        source=f"instances/{name}.json", family="paper", instance_set="small", n_receivers=11,
        n_tankers=1, solver=solver, exact=True, options=SolveOptions(time_limit_s=20.0),
        kill_after_s=30.0,
    )


def _record(name: str, solver: str = "highs", status: str = "optimal") -> RunRecord:
    result = None if status == "time_limit" else {
        "solver_version": "1.16", "objective": 3600.5, "bound": 3600.5, "gap": 0.0,
        "nodes": 7, "build_s": 0.01, "solve_s": 0.25, "prepare_s": 0.02, "n_pairs": 90,
        "valid": True, "objectives": {"total_time_s": 3600.5, "mean_fuel_kg": 1338.25,
                                      "min_fuel_kg": 1300.0, "makespan_s": 1900.0},
        "extra": {"model": {"rows": 12}},
        "trace": [[0.1, 4000.0, "nan"], [0.2, 3600.5, 3000.0], [0.25, 3600.5, 3600.5]],
    }
    return make_record(_spec(name, solver), status=status, wall_s=0.5,
                       started_at="2026-12-13T21:00:00+00:00", host="h", machine="{}",
                       packages='{"numpy": "2"}', message="", result=result)


def test_store_is_wal_and_inserts_each_run_once(tmp_path: Path) -> None:
    with Store(tmp_path / "r.sqlite") as store:
        assert store.journal_mode() == "wal"
        first = _record("paper-a")
        assert store.insert(first) is True
        assert store.insert(dataclasses.replace(first, status="error")) is False
        assert store.insert(_record("paper-b", status="time_limit")) is True
        assert store.done_ids() == {"paper-a-highs", "paper-b-highs"}
        owner = store.register_owner()
        assert not store.claim("paper-a-highs", owner)  # stored: nothing to claim
        assert store.claim("paper-c-highs", owner)
        store.insert(_record("paper-c"))  # storing a run drops its claim
        store.drop_owner(owner)
        records = store.records()
    assert records[0] == first  # round trip, booleans and None kept
    killed = records[1]
    assert killed.status == "time_limit" and killed.objective is None and killed.valid is None
    assert killed.failed and not first.failed
    with sqlite3.connect(tmp_path / "r.sqlite") as db:
        assert db.execute("SELECT COUNT(*) FROM claims").fetchone() == (0,)
        assert db.execute("SELECT status FROM runs WHERE run_id = 'paper-a-highs'").fetchone() == (
            "optimal",)


def test_a_store_opens_while_another_process_is_writing_the_new_file(tmp_path: Path) -> None:
    """A second sweep starting on a store another is still setting up waits, then opens."""
    path = tmp_path / "r.sqlite"
    other = sqlite3.connect(path, isolation_level=None, check_same_thread=False)
    other.execute("CREATE TABLE t (x INTEGER)")
    other.execute("BEGIN IMMEDIATE")  # SQLite refuses a journal-mode change at once meanwhile
    release = threading.Timer(0.3, lambda: other.execute("COMMIT"))
    release.start()
    try:
        with Store(path) as store:
            assert store.journal_mode() == "wal"
    finally:
        release.join()
        other.close()


def test_non_finite_numbers_are_stored_as_null(tmp_path: Path) -> None:
    record = make_record(_spec("x"), status="feasible", wall_s=1.0, started_at="t", host="h",
                         machine="{}", packages="{}", message="",
                         result={"objective": 5.0, "bound": float("nan"), "gap": float("inf")})
    with Store(tmp_path / "r.sqlite") as store:
        store.insert(record)
        (back,) = store.records()
    assert back.objective == 5.0 and back.bound is None and back.gap is None


def test_export_csv_and_parquet(tmp_path: Path) -> None:
    import pyarrow.parquet as pq

    path = tmp_path / "r.sqlite"
    with Store(path) as store:
        store.insert(_record("paper-a"))
        store.insert(_record("paper-b", status="time_limit"))
    assert main(["report", "--store", str(path), "--export-csv", str(tmp_path / "r.csv"),
                 "--export-parquet", str(tmp_path / "r.parquet")]) == 0
    with open(tmp_path / "r.csv", newline="") as handle:
        rows = list(csv.DictReader(handle))
    assert tuple(rows[0]) == COLUMNS
    assert [r["status"] for r in rows] == ["optimal", "time_limit"]
    assert rows[0]["objective"] == "3600.5" and rows[1]["objective"] == ""
    assert json.loads(rows[0]["extra"])["model"] == {"rows": 12}
    table = pq.read_table(tmp_path / "r.parquet")
    assert table.column_names == list(COLUMNS)
    assert table.column("objective").to_pylist() == [3600.5, None]
    assert table.column("capacity").to_pylist() == [True, True]


def test_store_with_another_schema_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "r.sqlite"
    Store(path).close()
    with sqlite3.connect(path) as db:
        db.execute("UPDATE meta SET value = '0' WHERE key = 'schema'")
    with pytest.raises(ValueError, match="schema '0'"):
        Store(path)


def test_a_store_made_before_the_overhead_columns_opens_and_takes_them(tmp_path: Path) -> None:
    path = tmp_path / "old.sqlite"
    with Store(path) as store:
        store.insert(_record("paper-a"))
    with sqlite3.connect(path) as db:  # the runs table as it was before launch_s and store_s
        columns = [c for c in COLUMNS if c not in ("launch_s", "store_s")]
        names = ", ".join(f'"{c}"' for c in columns)
        db.execute(f"CREATE TABLE old AS SELECT {names} FROM runs")
        db.execute("DROP TABLE runs")
        db.execute("ALTER TABLE old RENAME TO runs")
    new = dataclasses.replace(_record("paper-b"), launch_s=0.25, store_s=0.125)
    with Store(path) as store:
        assert store.insert(new) is True
        old, stored = store.records()
    assert old.launch_s is None and old.store_s is None and old.run_id == "paper-a-highs"
    assert stored == new


def test_overhead_is_measured_from_the_run_instants() -> None:
    result = {"solver_version": "1", "started_at_s": 1000.5, "solved_at_s": 1002.0}
    record = make_record(_spec("p"), status="feasible", wall_s=2.5, started_at="t", host="h",
                         machine="{}", packages="{}", message="", result=result,
                         launched_at=1000.0)
    assert record.launch_s == 0.5 and record.solved_at == 1002.0 and record.store_s is None
    stored = record.stored_now()
    assert stored.store_s is not None and stored.store_s > 0.0  # "now" is after 1002 s
    crashed = make_record(_spec("p"), status="error", wall_s=2.5, started_at="t", host="h",
                          machine="{}", packages="{}", message="", launched_at=1000.0)
    assert crashed.launch_s is None and crashed.stored_now().store_s is None


def test_a_run_is_stored_with_its_whole_trace_once(tmp_path: Path) -> None:
    path = tmp_path / "r.sqlite"
    with Store(path) as store:
        first = _record("paper-a")
        assert store.insert(first) is True
        assert store.insert(first) is False  # stored: its trace is not written again
        store.insert(_record("paper-b", status="time_limit"))  # died: no trace
        (stored, killed) = store.records()
        assert "paper-b-highs" not in store.traces()
    assert [p.t_s for p in stored.trace] == [0.1, 0.2, 0.25]
    assert [p.incumbent for p in stored.trace] == [4000.0, 3600.5, 3600.5]
    assert math.isnan(stored.trace[0].bound) and stored.trace[2].bound == 3600.5
    assert killed.trace == ()
    with sqlite3.connect(path) as db:
        rows = db.execute("SELECT run_id, t_s, incumbent, bound FROM traces").fetchall()
    assert rows[0] == ("paper-a-highs", 0.1, 4000.0, None) and len(rows) == 3


def test_a_failed_insert_leaves_neither_row_nor_trace(tmp_path: Path) -> None:
    path = tmp_path / "r.sqlite"
    with Store(path) as store:
        broken = dataclasses.replace(_record("paper-a"), trace=(TracePoint(0.1, 1.0, 0.5),))
        with sqlite3.connect(path) as db:  # a traces table that refuses every row
            db.execute("DROP TABLE traces")
            db.execute("CREATE TABLE traces (run_id TEXT, t_s REAL CHECK (t_s < 0), "
                       "incumbent REAL, bound REAL)")
        with pytest.raises(sqlite3.IntegrityError):
            store.insert(broken)
        assert store.done_ids() == set()


def test_a_store_made_before_traces_opens_and_takes_them(tmp_path: Path) -> None:
    path = tmp_path / "old.sqlite"
    with Store(path) as store:
        store.insert(dataclasses.replace(_record("paper-a"), trace=()))
    with sqlite3.connect(path) as db:
        db.execute("DROP TABLE traces")
    with Store(path) as store:
        assert store.insert(_record("paper-b")) is True
        old, new = store.records()
    assert old.trace == () and len(new.trace) == 3


def test_a_store_read_only_is_left_as_it_was(tmp_path: Path) -> None:
    """``report`` opens a store read-only: a store made before the traces table and the
    ``store_s`` column reads (no trace, ``store_s`` unset) and stays byte for byte, with no
    table added; a missing file or another SQLite file is refused by name."""
    path = tmp_path / "old.sqlite"
    with Store(path) as store:
        store.insert(_record("paper-a"))
    with sqlite3.connect(path) as db:
        db.execute("DROP TABLE traces")
        db.execute("ALTER TABLE runs DROP COLUMN store_s")
        db.execute("PRAGMA journal_mode=DELETE")
    before = path.read_bytes()
    with Store(path, read_only=True) as store:
        (record,) = store.records()
    assert record.instance_name == "paper-a" and record.trace == ()
    assert record.store_s is None or math.isnan(record.store_s)
    assert path.read_bytes() == before
    with sqlite3.connect(path) as db:
        assert "traces" not in {row[0] for row in db.execute(
            "SELECT name FROM sqlite_master WHERE type = 'table'")}
    with pytest.raises(FileNotFoundError, match="missing.sqlite"):
        Store(tmp_path / "missing.sqlite", read_only=True)
    other = tmp_path / "other.sqlite"
    with sqlite3.connect(other) as db:
        db.execute("CREATE TABLE t (a)")
    with pytest.raises(ValueError, match="not an aar-opt result store"):
        Store(other, read_only=True)
