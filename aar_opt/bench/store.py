"""The result store: one SQLite file in WAL mode, one row per run, keyed by run id.

Rows are written (and committed) by the harness as each run ends, with ``INSERT OR IGNORE``:
a run already stored is never written twice, so a sweep killed at any moment resumes with
every finished run kept and none redone. Table ``runs`` has the columns of
:class:`aar_opt.bench.record.RunRecord`; table ``sweeps`` one row per ``bench`` invocation
(command, sweep, machine, start time, the final counts, and the provenance of
:mod:`aar_opt.bench.provenance`). Table ``traces`` holds each run's
anytime trace (SPEC §11), one row per record: ``run_id``, ``t_s`` (seconds since the solve
started), ``incumbent`` and ``bound`` (objective units and sense, ``NULL`` for none), written
in the transaction of the run's row, so a run is stored with its whole trace or not at all.

Several ``bench`` processes may share one store (SQLite in WAL mode serialises their writes;
WAL needs a local disk, not a network file system). Each registers as an owner (host, pid,
heartbeat) in table ``owners`` and claims a run in table ``claims`` just before starting it:
a run stored, or claimed by a live owner, is left to that owner, so two processes split a
sweep instead of both doing it. An owner is dead when its heartbeat is older than
:data:`STALE_AFTER_S`, or, on this host, when its process is gone; its claims are then free.

:meth:`Store.runs_table` and :meth:`Store.traces_table` read the ``runs`` and ``traces``
tables as typed Arrow tables; :func:`export_csv` and :func:`export_parquet` write the
``runs`` table as flat files (``aar-opt report --store S --export-csv F --export-parquet F``).
"""

from __future__ import annotations

import contextlib
import csv
import json
import math
import os
import socket
import sqlite3
import time
import uuid
from collections import defaultdict
from collections.abc import Iterator, Sequence
from pathlib import Path
from types import TracebackType
from typing import TYPE_CHECKING, Any

from aar_opt.bench.record import COLUMN_FIELDS, COLUMNS, RunRecord, finite_or_none
from aar_opt.solvers.trace import TracePoint

if TYPE_CHECKING:
    import pyarrow as pa

SCHEMA_VERSION = "1"
OPEN_WAIT_S = 30.0  # how long opening waits for another process's lock on the file (s)
HEARTBEAT_S = 5.0  # how often a sweep refreshes its owner row (s)
STALE_AFTER_S = 60.0  # a heartbeat this old is a dead owner's (s): a dozen missed beats


RUN_ORDER = "instance_name, solver, started_at, run_id"
"""The order runs are read in (:meth:`Store.records`, :meth:`Store.runs_table`)."""
_TRACES_QUERY = "SELECT run_id, t_s, incumbent, bound FROM traces ORDER BY run_id, rowid"


def _base_type(annotation: str) -> str:
    """``int``, ``float``, ``str`` or ``bool``: a column's annotation without ``| None``."""
    return annotation.replace(" | None", "")


_BASE_TYPES = {f.name: _base_type(str(f.type)) for f in COLUMN_FIELDS}
_SQL_TYPES = {"int": "INTEGER", "float": "REAL", "str": "TEXT", "bool": "INTEGER"}
_COLUMN_TYPES = {name: _SQL_TYPES[base] for name, base in _BASE_TYPES.items()}
_RUN_COLUMNS = ", ".join(
    f"\"{name}\" {kind}" + (" PRIMARY KEY" if name == "run_id" else "")
    for name, kind in _COLUMN_TYPES.items()
)


def _switch_to_wal(db: sqlite3.Connection) -> None:
    """Put the file in WAL mode, retrying while another process holds it.

    While another connection holds a write lock on the file (another sweep setting up the
    same new store), SQLite refuses a journal-mode change with "database is locked" at once,
    without waiting out the busy timeout: two sweeps started together would see one fail."""
    deadline = time.monotonic() + OPEN_WAIT_S
    pause = 0.005
    while True:
        try:
            db.execute("PRAGMA journal_mode=WAL")
            return
        except sqlite3.OperationalError as error:
            if "locked" not in str(error) or time.monotonic() + pause > deadline:
                raise
        time.sleep(pause)
        pause = min(2 * pause, 0.5)


class Store:
    """An open result store (created when missing). Use as a context manager or :meth:`close`.

    ``read_only``: open an existing store without changing it (``report``): a store written
    before the traces table or a column existed reads as if it were empty or ``NULL``."""

    def __init__(self, path: str | Path, read_only: bool = False) -> None:
        self.path = Path(path)
        self._claims_ready = False
        if read_only:
            if not self.path.is_file():
                raise FileNotFoundError(f"{self.path}: no such store")
            self._db = sqlite3.connect(f"{self.path.resolve().as_uri()}?mode=ro", uri=True,
                                       timeout=OPEN_WAIT_S)
            self._db.row_factory = sqlite3.Row
            self._check_schema()
            return
        self._db = sqlite3.connect(self.path, timeout=OPEN_WAIT_S)
        self._db.row_factory = sqlite3.Row
        _switch_to_wal(self._db)
        self._db.execute("PRAGMA synchronous=NORMAL")
        with self._db:
            self._db.execute(f"CREATE TABLE IF NOT EXISTS runs ({_RUN_COLUMNS})")
            self._add_missing_columns()
            self._db.execute(
                "CREATE TABLE IF NOT EXISTS sweeps (id INTEGER PRIMARY KEY AUTOINCREMENT, "
                "started_at TEXT, command TEXT, sweep TEXT, machine TEXT, planned INTEGER, "
                "done INTEGER, skipped INTEGER, failed INTEGER, finished_at TEXT)")
            self._db.execute("CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT)")
            self._db.execute("CREATE TABLE IF NOT EXISTS traces (run_id TEXT, t_s REAL, "
                             "incumbent REAL, bound REAL)")
            self._db.execute("CREATE INDEX IF NOT EXISTS traces_run ON traces (run_id)")
            self._db.execute("INSERT OR IGNORE INTO meta VALUES ('schema', ?)", (SCHEMA_VERSION,))
        self._check_schema()

    def _tables(self) -> set[str]:
        return {row[0] for row in self._db.execute(
            "SELECT name FROM sqlite_master WHERE type = 'table'")}

    def _check_schema(self) -> None:
        """``ValueError`` unless the file is a store of this schema."""
        if not {"runs", "meta"} <= self._tables():
            raise ValueError(f"{self.path}: not an aar-opt result store")
        row = self._db.execute("SELECT value FROM meta WHERE key = 'schema'").fetchone()
        schema = row[0] if row else None
        if schema != SCHEMA_VERSION:
            raise ValueError(f"{self.path}: store schema {schema!r}, expected {SCHEMA_VERSION!r}")

    def _add_missing_columns(self) -> None:
        """Give a store written before a column existed that column (``NULL`` in its rows)."""
        present = {row["name"] for row in self._db.execute("PRAGMA table_info(runs)")}
        for name, kind in _COLUMN_TYPES.items():
            if name not in present:
                self._db.execute(f'ALTER TABLE runs ADD COLUMN "{name}" {kind}')

    def __enter__(self) -> Store:
        return self

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None,
                 trace: TracebackType | None) -> None:
        self.close()

    def close(self) -> None:
        """Close the connection."""
        self._db.close()

    def journal_mode(self) -> str:
        """SQLite journal mode of the open file (``wal``)."""
        mode: str = self._db.execute("PRAGMA journal_mode").fetchone()[0]
        return mode

    def done_ids(self) -> set[str]:
        """Run ids already stored (finished runs, failed or not)."""
        return {row[0] for row in self._db.execute("SELECT run_id FROM runs")}

    def insert(self, record: RunRecord) -> bool:
        """Write one run with its trace (and drop its claim) in one transaction and commit;
        ``False`` when its run id is stored."""
        row = record.to_row()
        marks = ", ".join("?" for _ in COLUMNS)
        names = ", ".join(f'"{c}"' for c in COLUMNS)
        with self._db:
            cursor = self._db.execute(
                f"INSERT OR IGNORE INTO runs ({names}) VALUES ({marks})",
                [row[c] for c in COLUMNS])
            if cursor.rowcount == 1 and record.trace:
                self._db.executemany("INSERT INTO traces VALUES (?, ?, ?, ?)", [
                    (record.run_id, p.t_s, finite_or_none(p.incumbent), finite_or_none(p.bound))
                    for p in record.trace])
            if self._claims_ready:
                self._db.execute("DELETE FROM claims WHERE run_id = ?", (record.run_id,))
        return cursor.rowcount == 1

    @contextlib.contextmanager
    def _immediate(self) -> Iterator[None]:
        """A write transaction taken at once, so a read inside it cannot go stale."""
        self._db.execute("BEGIN IMMEDIATE")
        try:
            yield
        except BaseException:
            self._db.rollback()
            raise
        self._db.commit()

    def _ensure_claim_tables(self) -> None:
        with self._db:
            self._db.execute("CREATE TABLE IF NOT EXISTS owners (owner TEXT PRIMARY KEY, "
                             "host TEXT, pid INTEGER, heartbeat REAL)")
            self._db.execute("CREATE TABLE IF NOT EXISTS claims (run_id TEXT PRIMARY KEY, "
                             "owner TEXT)")
        self._claims_ready = True

    def register_owner(self) -> str:
        """Enter this process as an owner of claims; returns its owner id."""
        self._ensure_claim_tables()
        owner = uuid.uuid4().hex
        with self._db:
            self._db.execute("INSERT INTO owners VALUES (?, ?, ?, ?)",
                             (owner, socket.gethostname(), os.getpid(), time.time()))
        return owner

    def heartbeat(self, owner: str) -> None:
        """Mark ``owner`` alive now."""
        with self._db:
            self._db.execute("UPDATE owners SET heartbeat = ? WHERE owner = ?",
                             (time.time(), owner))

    def _alive(self, owner: str) -> bool:
        row = self._db.execute("SELECT host, pid, heartbeat FROM owners WHERE owner = ?",
                               (owner,)).fetchone()
        if row is None or time.time() - row["heartbeat"] > STALE_AFTER_S:
            return False
        if row["host"] != socket.gethostname():
            return True
        try:
            os.kill(row["pid"], 0)
        except ProcessLookupError:
            return False
        except PermissionError:  # another user's process: alive
            return True
        return True

    def claim(self, run_id: str, owner: str) -> bool:
        """Take run ``run_id`` for ``owner``; ``False`` when it is stored or a live owner has it."""
        with self._immediate():
            if self._db.execute("SELECT 1 FROM runs WHERE run_id = ?", (run_id,)).fetchone():
                return False
            row = self._db.execute("SELECT owner FROM claims WHERE run_id = ?",
                                   (run_id,)).fetchone()
            if row is not None and row["owner"] != owner and self._alive(row["owner"]):
                return False
            self._db.execute("INSERT OR REPLACE INTO claims VALUES (?, ?)", (run_id, owner))
        return True

    def release(self, run_id: str, owner: str) -> None:
        """Give up ``owner``'s claim on ``run_id`` (the run was lost, not stored)."""
        with self._db:
            self._db.execute("DELETE FROM claims WHERE run_id = ? AND owner = ?",
                             (run_id, owner))

    def drop_owner(self, owner: str) -> None:
        """Release every claim of ``owner`` and remove it (the end of its sweep)."""
        with self._db:
            self._db.execute("DELETE FROM claims WHERE owner = ?", (owner,))
            self._db.execute("DELETE FROM owners WHERE owner = ?", (owner,))

    def records(self, with_traces: bool = True) -> list[RunRecord]:
        """Every stored run, with its trace unless ``with_traces`` is off, ordered by instance
        name, solver and start time: the rows of :meth:`runs_table` (the one way runs are
        read, for the report and for the frames alike)."""
        traces = self.traces() if with_traces else {}
        return [RunRecord.from_row(row, traces.get(row["run_id"], ()))
                for row in self.runs_table().to_pylist()]

    def measured_ids(self) -> set[str]:
        """Run ids of the stored runs whose time is a measurement (:attr:`RunRecord.measured`:
        solved, or a relaxation's bound)."""
        return {record.run_id for record in self.records(with_traces=False)
                if record.measured}

    def traces(self) -> dict[str, tuple[TracePoint, ...]]:
        """The stored trace of each run (the rows of :meth:`traces_table`), records in the
        order written (of time); ``NULL`` read as NaN."""
        table = self.traces_table()
        found: dict[str, list[TracePoint]] = defaultdict(list)
        columns = (table.column(name).to_pylist() for name in ("run_id", "t_s", "incumbent",
                                                               "bound"))
        for run, t_s, incumbent, bound in zip(*columns, strict=True):
            found[run].append(TracePoint(t_s, _nan(incumbent), _nan(bound)))
        return {run: tuple(points) for run, points in found.items()}

    def runs_table(self) -> pa.Table:
        """Every stored run as an Arrow table, in the order of :meth:`records`: one column
        per column of ``runs``, typed by its :class:`RunRecord` field (:func:`runs_schema`),
        ``NULL`` read as null; a column the store is older than is all null."""
        import pyarrow as pa

        present = {row["name"] for row in self._db.execute("PRAGMA table_info(runs)")}
        names = [name for name in COLUMNS if name in present]
        quoted = ", ".join(f'"{name}"' for name in names)
        rows = self._db.execute(f"SELECT {quoted} FROM runs ORDER BY {RUN_ORDER}").fetchall()
        values = dict(zip(names, zip(*rows, strict=True), strict=True)) if rows else {}
        schema = runs_schema()
        return pa.Table.from_arrays(
            [_arrow_column(values.get(f.name, (None,) * len(rows)), f.type) for f in schema],
            schema=schema)

    def traces_table(self) -> pa.Table:
        """Every stored trace record as an Arrow table (``run_id`` string; ``t_s``,
        ``incumbent``, ``bound`` float64, ``NULL`` read as null), in the order of
        :meth:`traces`; empty for a store written before traces were kept."""
        import pyarrow as pa

        schema = pa.schema([("run_id", pa.string()), ("t_s", pa.float64()),
                            ("incumbent", pa.float64()), ("bound", pa.float64())])
        rows = self._db.execute(_TRACES_QUERY).fetchall() if "traces" in self._tables() else []
        columns = list(zip(*rows, strict=True)) if rows else [()] * len(schema)
        return pa.Table.from_arrays(
            [pa.array(column, f.type) for column, f in zip(columns, schema, strict=True)],
            schema=schema)

    def begin_sweep(self, started_at: str, command: str, sweep: str, machine: str,
                    provenance: dict[str, Any] | None = None) -> int:
        """Record the start of a ``bench`` invocation, with its ``provenance``
        (:mod:`aar_opt.bench.provenance`); returns its id."""
        columns = {row["name"] for row in self._db.execute("PRAGMA table_info(sweeps)")}
        with self._db:
            for name in ("lost", "provenance"):  # columns of stores written before them
                if name not in columns:
                    kind = "INTEGER" if name == "lost" else "TEXT"
                    self._db.execute(f"ALTER TABLE sweeps ADD COLUMN {name} {kind}")
            cursor = self._db.execute(
                "INSERT INTO sweeps (started_at, command, sweep, machine, provenance) "
                "VALUES (?, ?, ?, ?, ?)",
                (started_at, command, sweep, machine, json.dumps(provenance or {})))
        assert cursor.lastrowid is not None
        return cursor.lastrowid

    def end_sweep(self, sweep_id: int, finished_at: str, counts: dict[str, int],
                  end: dict[str, Any] | None = None) -> None:
        """Record the final counts of a ``bench`` invocation and, under the provenance's
        ``end`` key, the machine's state after its last run."""
        with self._db:
            row = self._db.execute("SELECT provenance FROM sweeps WHERE id = ?",
                                   (sweep_id,)).fetchone()
            provenance = json.loads(row["provenance"] or "{}") if row else {}
            if end is not None:
                provenance["end"] = end
            self._db.execute(
                "UPDATE sweeps SET planned = ?, done = ?, skipped = ?, failed = ?, lost = ?, "
                "finished_at = ?, provenance = ? WHERE id = ?",
                (counts["planned"], counts["done"], counts["skipped"], counts["failed"],
                 counts["lost"], finished_at, json.dumps(provenance), sweep_id))

    def sweeps(self) -> list[dict[str, Any]]:
        """Every recorded ``bench`` invocation, oldest first."""
        if "sweeps" not in self._tables():
            return []
        return [dict(row) for row in self._db.execute("SELECT * FROM sweeps ORDER BY id")]


def runs_schema() -> pa.Schema:
    """The Arrow schema of the ``runs`` table: each :class:`RunRecord` column typed by its
    annotation (``int64``, ``float64``, ``string``, ``bool``), nullable."""
    import pyarrow as pa

    types = {"int": pa.int64(), "float": pa.float64(), "str": pa.string(), "bool": pa.bool_()}
    return pa.schema([(name, types[base]) for name, base in _BASE_TYPES.items()])


def _arrow_column(values: Sequence[Any], kind: pa.DataType) -> pa.Array:
    """An Arrow array of stored values: SQLite's 0 and 1 of a boolean column made booleans
    (in Python: an Arrow cast would load its compute kernels, a third of a second)."""
    import pyarrow as pa

    if kind == pa.bool_():
        values = [None if value is None else bool(value) for value in values]
    return pa.array(values, kind)


def _nan(value: float | None) -> float:
    """A stored value read back: NaN for ``NULL``."""
    return math.nan if value is None else float(value)


def export_csv(store: Store, path: str | Path) -> int:
    """Write every run as one CSV row (header = column names); returns the row count."""
    records = store.records()
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(COLUMNS)
        for record in records:
            writer.writerow(["" if v is None else v for v in record.to_row().values()])
    return len(records)


def export_parquet(store: Store, path: str | Path) -> int:
    """Write every run to a Parquet file (:meth:`Store.runs_table`); returns the row count."""
    import pyarrow.parquet as pq

    table = store.runs_table()
    pq.write_table(table, path)
    return int(table.num_rows)
