"""A sweep whose solver raises, or returns a schedule the validator rejects: each such run is
a failed row naming why, the sweep goes on, and the same command does not redo it (SPEC §10:
a solver's own crash or invalid schedule is a result)."""

from __future__ import annotations

import json
import sqlite3
from pathlib import Path

import pytest

from aar_opt.bench.store import Store
from aar_opt.cli import main
from tests.harness_solvers import Raiser
from tests.helpers import instance_dict, plugin_path, receiver, three_receivers

PLUGIN = "tests.harness_solvers:"
SOLVERS = ("Raiser", "Doubler", "Earliest")


@pytest.fixture(autouse=True)
def _plugins_importable(monkeypatch: pytest.MonkeyPatch) -> None:
    """Run processes import the test-only solvers from this package."""
    monkeypatch.setenv("PYTHONPATH", plugin_path())


def _sweep(tmp_path: Path) -> Path:
    """Two tiny instances (3 and 2 receivers) x the failing solvers first, then Earliest."""
    folder = tmp_path / "tiny"
    folder.mkdir()
    (folder / "a.json").write_text(json.dumps(three_receivers() | {"name": "tiny-a"}))
    (folder / "b.json").write_text(json.dumps(instance_dict(
        [receiver("R1"), receiver("R2", position_m=[-40000.0, 10000.0], fuel_kg=1480.0)],
        name="tiny-b")))
    path = tmp_path / "sweep.toml"
    solvers = ", ".join(f'"{PLUGIN}{name}"' for name in SOLVERS)
    path.write_text(f'instances = ["{folder}/*.json"]\nsolvers = [{solvers}]\n'
                    "capacity = [false]\ntime_limit_s = 10\ngrace_s = 2\n")
    return path


def test_raised_and_rejected_runs_are_failed_rows_and_the_sweep_goes_on(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    sweep, store = _sweep(tmp_path), tmp_path / "runs.sqlite"
    # one job: the runs go in plan order, each failing run before the solver that works
    command = ["bench", str(sweep), "--store", str(store), "--quiet", "--json", "--jobs", "1"]
    assert main(command) == 0  # failed runs are results: the sweep did all it planned
    assert json.loads(capsys.readouterr().out) == {
        "planned": 6, "done": 6, "skipped": 0, "failed": 4, "lost": 0, "inapplicable": 0,
        "not_installed": 0, "unneeded": 0}
    with Store(store) as s:
        rows = [record.to_row() for record in s.records()]
    by_solver: dict[str, list[dict[str, object]]] = {}
    for row in rows:
        by_solver.setdefault(str(row["solver"]).removeprefix(PLUGIN), []).append(row)
    assert {name: len(found) for name, found in by_solver.items()} == dict.fromkeys(SOLVERS, 2)
    for row in by_solver["Raiser"]:
        # the solver's exception, caught in the run process: its type and text, no dead process
        assert row["status"] == "error" and row["objective"] is None
        assert row["message"] == f"RuntimeError: {Raiser.error}"
        assert "raise RuntimeError(self.error)" in json.loads(str(row["extra"]))["traceback"]
    for row in by_solver["Doubler"]:
        # a schedule with two receivers in one slot: the validator's verdict is the row's
        assert row["status"] == "error" and row["valid"] is False
        message = str(row["message"])
        assert message.startswith("validator rejects the schedule ("), message
        assert "serves 2 receivers" in message.split("): ", 1)[1], message
    for row in by_solver["Earliest"]:
        assert row["status"] == "feasible" and row["valid"] is True
    # the same command again: the failed rows are results, none is redone
    assert main(command) == 0
    again = json.loads(capsys.readouterr().out)
    assert (again["done"], again["skipped"]) == (0, 6)
    with Store(store) as s:
        provenance = json.loads(s.sweeps()[-1]["provenance"])
    assert "start" not in provenance  # nothing was pending: no run was even tried again
    with sqlite3.connect(store) as db:
        assert db.execute("SELECT COUNT(*), COUNT(DISTINCT run_id) FROM runs").fetchone() == (6, 6)
        assert db.execute("SELECT COUNT(*) FROM claims").fetchone() == (0,)
