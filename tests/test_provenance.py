"""Provenance of a sweep: the machine, the code, and the calibration of the machine's speed."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pytest

from aar_opt.bench import provenance
from aar_opt.bench.store import Store


def test_machine_info_names_the_cpu_model_the_ram_and_python() -> None:
    info = json.loads(provenance.machine_info())
    cpuinfo = Path("/proc/cpuinfo")
    if cpuinfo.is_file():
        models = {line.split(":", 1)[1].strip() for line in cpuinfo.read_text().splitlines()
                  if line.startswith("model name")}
        assert info["processor"] in models
    meminfo = Path("/proc/meminfo").read_text().splitlines()
    (total,) = [int(line.split()[1]) for line in meminfo if line.startswith("MemTotal:")]
    assert info["ram_gib"] == pytest.approx(total / 2**20, abs=0.05)
    assert info["python"].count(".") == 2


def test_the_calibration_workload_is_the_same_work_every_time() -> None:
    assert provenance.calibration_workload() == provenance.calibration_workload()
    state = provenance.machine_state()
    assert len(state["calibration_s"]) == provenance.CALIBRATION_REPEATS
    assert all(t > 0 for t in state["calibration_s"]) and len(state["load"]) == 3


def test_source_commit_is_head_with_a_mark_for_changed_files() -> None:
    root = Path(provenance.__file__).resolve().parents[2]
    try:
        head = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], check=True,
                              capture_output=True, text=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        assert provenance.source_commit() == "unknown"
        return
    assert provenance.source_commit().removesuffix("+dirty") == head


def test_only_the_package_s_own_files_make_the_commit_dirty(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    # a checkout holding the package and a result store: the sweep writing into the store
    # leaves the commit clean; a change to the package's code marks it
    module = tmp_path / "aar_opt/bench/provenance.py"
    module.parent.mkdir(parents=True)
    module.write_text("# code\n")
    (tmp_path / "results").mkdir()
    (tmp_path / "results/runs.sqlite").write_text("rows\n")
    git = ["git", "-C", str(tmp_path), "-c", "user.name=t", "-c", "user.email=t@t"]
    subprocess.run([*git, "init", "-q"], check=True)
    subprocess.run([*git, "add", "."], check=True)
    subprocess.run([*git, "commit", "-q", "-m", "c"], check=True)
    head = subprocess.run([*git, "rev-parse", "HEAD"], check=True, capture_output=True,
                          text=True).stdout.strip()
    monkeypatch.setattr(provenance, "__file__", str(module))
    (tmp_path / "results/runs.sqlite").write_text("more rows\n")
    assert provenance.source_commit() == head
    module.write_text("# changed code\n")
    assert provenance.source_commit() == head + "+dirty"


def test_the_end_of_a_sweep_joins_its_provenance(tmp_path: Path) -> None:
    with Store(tmp_path / "runs.sqlite") as store:
        sweep_id = store.begin_sweep("2026-12-22T12:00", "aar-opt bench s.toml", "{}", "{}",
                                     {"commit": "abc", "start": {"load": [0.5, 0.4, 0.3]}})
        store.end_sweep(sweep_id, "2026-12-22T12:05",
                        {"planned": 2, "done": 2, "skipped": 0, "failed": 0, "lost": 0},
                        {"load": [1.5, 1.0, 0.5]})
        (row,) = store.sweeps()
    assert json.loads(row["provenance"]) == {"commit": "abc", "start": {"load": [0.5, 0.4, 0.3]},
                                             "end": {"load": [1.5, 1.0, 0.5]}}
    assert row["done"] == 2


def test_solver_versions_give_the_library_version_and_the_licence_kind() -> None:
    found = provenance.solver_versions(["highs", "scip"])
    assert found["highs"]["version"].count(".") == 2
    assert found["scip"]["version"].lower().startswith("scip ")
    assert "licence" not in found["highs"]
