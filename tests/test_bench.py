"""The benchmark harness: sweep files, isolated runs, kills, crashes, resume, Dask."""

from __future__ import annotations

import hashlib
import json
import os
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time
import uuid
from datetime import datetime
from pathlib import Path

import pytest

from aar_opt.bench.harness import run_sweep
from aar_opt.bench.plan import plan_sweep
from aar_opt.bench.record import instance_hash, run_id
from aar_opt.bench.store import Store
from aar_opt.bench.sweep import load_sweep, sweep_from_dict, sweep_text, sweeps_from_dict
from aar_opt.cli import main
from aar_opt.instance_format import instance_from_dict
from aar_opt.options import CapacityForm, Objective, SolveOptions
from aar_opt.solvers import registry
from tests.harness_solvers import GATE_ENV, HUNGRY_MIB
from tests.helpers import (
    REPO,
    agree,
    instance_dict,
    plugin_path,
    receiver,
    slack,
    three_receivers,
)
from tests.limits import latest_end_s

PLUGIN = "tests.harness_solvers:"


@pytest.fixture(autouse=True)
def _plugins_importable(monkeypatch: pytest.MonkeyPatch) -> None:
    """Run processes import the test-only solvers from this package."""
    monkeypatch.setenv("PYTHONPATH", plugin_path())


@pytest.fixture
def gate(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """The folder where the gated test solvers (``Gated``, ``Meeting``) meet the test."""
    folder = tmp_path / "gate"
    folder.mkdir()
    monkeypatch.setenv(GATE_ENV, str(folder))
    return folder


@pytest.fixture
def instances(tmp_path: Path) -> Path:
    """Two tiny one-tanker instances (3 and 2 receivers) in ``tmp_path/tiny/``."""
    folder = tmp_path / "tiny"
    folder.mkdir()
    a = three_receivers() | {"name": "tiny-a"}
    b = instance_dict([receiver("R1"), receiver("R2", position_m=[-40000.0, 10000.0],
                                                 fuel_kg=1480.0)], name="tiny-b")
    (folder / "a.json").write_text(json.dumps(a))
    (folder / "b.json").write_text(json.dumps(b))
    return folder


def _sweep_file(tmp_path: Path, instances: Path, solvers: list[str], **extra: object) -> Path:
    lines = [f'instances = ["{instances}/*.json"]',
             "solvers = [" + ", ".join(f'"{s}"' for s in solvers) + "]",
             "capacity = [false]"]
    settings = {"time_limit_s": 10, "grace_s": 2} | extra
    lines += [f"{key} = {json.dumps(value)}" for key, value in settings.items()]
    path = tmp_path / "sweep.toml"
    path.write_text("\n".join(lines) + "\n")
    return path


def _rows(store: Path) -> dict[str, dict[str, object]]:
    with Store(store) as s:
        return {r.run_id: r.to_row() for r in s.records()}


def test_sweep_with_two_solvers_writes_the_expected_rows(tmp_path: Path, instances: Path) -> None:
    sweep = _sweep_file(tmp_path, instances, ["highs", PLUGIN + "Earliest"],
                        objectives=["total_time", "mean_fuel"])
    store = tmp_path / "runs.sqlite"
    assert main(["bench", str(sweep), "--store", str(store), "--quiet", "--json"]) == 0
    rows = _rows(store)
    assert len(rows) == 2 * 2 * 2  # instances x solvers x objectives
    names = {"tiny-a": 3, "tiny-b": 2}
    for row in rows.values():
        assert row["instance_name"] in names and row["n_receivers"] == names[row["instance_name"]]
        assert row["family"] == "tiny" and row["instance_set"] == "tiny"
        instance = instance_from_dict(json.loads(Path(str(row["source"])).read_text()))
        options = SolveOptions(objective=Objective(str(row["objective_kind"])), capacity=False,
                               time_limit_s=10.0)
        assert row["run_id"] == run_id(instance_hash(instance), str(row["solver"]), options)
        assert row["valid"] is True and row["n_tankers"] == 1
        assert row["status"] == ("optimal" if row["solver"] == "highs" else "feasible")
        assert json.loads(str(row["packages"]))["numpy"]
        assert json.loads(str(row["machine"]))["cpu_count"] == os.cpu_count()
        assert datetime.fromisoformat(str(row["started_at"])).tzinfo is not None
        assert float(row["wall_s"]) > float(row["solve_s"]) >= 0.0  # type: ignore[arg-type]
        # the harness's own share: launch to build, end of solve to the row, inside the wall
        launch_s, store_s = float(row["launch_s"]), float(row["store_s"])  # type: ignore[arg-type]
        work_s = sum(float(row[k]) for k in ("prepare_s", "build_s", "solve_s"))  # type: ignore[arg-type]
        assert launch_s > 0.0 and store_s > 0.0
        assert launch_s + work_s < float(row["wall_s"]) + store_s  # type: ignore[arg-type]
        # the run process's peak memory: an interpreter with numpy, under the machine's RAM
        assert 30.0 < json.loads(str(row["extra"]))["peak_rss_mb"] < 24 * 1024
    # Fixed order without capacity: the earliest slot in sequence minimises total time, so
    # HiGHS's optimum equals it; for mean fuel HiGHS can only do better (larger).
    by_key = {(r["instance_name"], r["solver"], r["objective_kind"]): r for r in rows.values()}
    for name in names:
        exact, earliest = by_key[name, "highs", "total_time"], by_key[
            name, PLUGIN + "Earliest", "total_time"]
        assert agree(exact["objective"], earliest["objective"])  # type: ignore[arg-type]
        assert agree(exact["total_time_s"], exact["objective"])  # type: ignore[arg-type]
        fuel_exact = by_key[name, "highs", "mean_fuel"]["objective"]
        fuel_earliest = by_key[name, PLUGIN + "Earliest", "mean_fuel"]["objective"]
        assert fuel_exact >= fuel_earliest - slack(fuel_earliest)  # type: ignore[operator]
    with Store(store) as s:
        (sweep_row,) = s.sweeps()
    assert sweep_row["done"] == 8 and sweep_row["command"].startswith("aar-opt bench ")
    provenance = json.loads(sweep_row["provenance"])
    assert provenance["sweep_sha256"] == hashlib.sha256(sweep.read_bytes()).hexdigest()
    assert provenance["jobs"] == os.cpu_count()  # no --jobs: one run per CPU
    assert provenance["solvers"]["highs"]["version"] == registry.get_solver("highs").version()
    for moment in ("start", "end"):
        assert len(provenance[moment]["calibration_s"]) == 5
        assert len(provenance[moment]["load"]) == 3
    assert main(["report", "--store", str(store), "-o", str(tmp_path / "report")]) == 0
    text = (tmp_path / "report/report.md").read_text()
    assert "| highs | 4 |" in text.split("## Peak memory")[1]
    section = text.split("## Harness throughput")[1]
    (cells,) = [line for line in section.splitlines() if line.startswith("| 1 | 8 |")]
    elapsed_s, per_minute = (float(cell) for cell in cells.split("|")[3:5])
    assert per_minute == pytest.approx(60.0 * 8 / elapsed_s, rel=6e-3)  # 3 figures shown


def test_auto_in_a_sweep_keeps_its_choice_in_the_store(tmp_path: Path, instances: Path) -> None:
    sweep = _sweep_file(tmp_path, instances, ["auto", "dp"])
    store = tmp_path / "runs.sqlite"
    assert main(["bench", str(sweep), "--store", str(store), "--quiet"]) == 0
    rows = _rows(store)
    by_key = {(r["instance_name"], r["solver"]): r for r in rows.values()}
    assert len(by_key) == 4
    for name in ("tiny-a", "tiny-b"):
        chosen, direct = by_key[name, "auto"], by_key[name, "dp"]
        extra = json.loads(str(chosen["extra"]))
        # fixed order without capacity: dp, after results/special/report.md
        assert extra["chosen"] == "dp" and "results/special/report.md" in extra["reason"]
        assert chosen["exact"] is True and chosen["valid"] is True
        assert chosen["status"] == direct["status"] == "optimal"
        assert chosen["objective"] == direct["objective"]
        assert chosen["solver_version"] == direct["solver_version"]


def test_killed_crashed_and_mismatched_runs_are_recorded_and_the_sweep_goes_on(
    tmp_path: Path, instances: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    sweep = _sweep_file(tmp_path, instances, [PLUGIN + "Sleeper", PLUGIN + "Crasher",
                                              PLUGIN + "Miscounting", PLUGIN + "Earliest"],
                        time_limit_s=1, grace_s=1)
    kill_after_s = 2.0
    store = tmp_path / "runs.sqlite"
    assert main(["bench", str(sweep), "--store", str(store), "--quiet", "--json",
                 "--jobs", "2"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary == {"planned": 8, "done": 8, "skipped": 0, "failed": 6, "lost": 0,
                       "inapplicable": 0, "not_installed": 0, "unneeded": 0}
    by_solver: dict[str, list[dict[str, object]]] = {}
    for row in _rows(store).values():
        by_solver.setdefault(str(row["solver"]).removeprefix(PLUGIN), []).append(row)
    for row in by_solver["Sleeper"]:
        assert row["status"] == "time_limit" and row["objective"] is None
        # killed at its limit (1 s and 1 s grace), and then soon: a kill kept, not a speed
        wall_s = float(row["wall_s"])  # type: ignore[arg-type]
        assert kill_after_s <= wall_s <= latest_end_s(kill_after_s), wall_s
        assert "killed after" in str(row["message"])
    for row in by_solver["Crasher"]:
        assert row["status"] == "error"
        assert row["message"] == "run process killed by signal SIGKILL"
    for row in by_solver["Miscounting"]:
        assert row["status"] == "error" and "differs from the validator" in str(row["message"])
    assert all(row["status"] == "feasible" for row in by_solver["Earliest"])


def test_runs_of_a_solver_not_installed_are_left_out_not_stored(
    tmp_path: Path, instances: Path, monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str]
) -> None:
    """A registered solver whose package is missing is no failed run: its runs are left out
    and named, and the same command runs them once the solver is there."""
    greedy = registry.get_solver("greedy")
    monkeypatch.setattr(type(greedy), "is_available", lambda self: False)
    sweep = _sweep_file(tmp_path, instances, ["greedy", "random"])
    store = tmp_path / "runs.sqlite"
    assert main(["bench", str(sweep), "--store", str(store), "--quiet", "--json"]) == 0
    captured = capsys.readouterr()
    assert json.loads(captured.out) == {"planned": 2, "done": 2, "skipped": 0, "failed": 0,
                                        "lost": 0, "inapplicable": 0, "not_installed": 2,
                                        "unneeded": 0}
    assert "2 runs left out, their solvers not installed here: greedy (" in captured.err
    assert {row["solver"] for row in _rows(store).values()} == {"random"}
    monkeypatch.undo()
    assert main(["bench", str(sweep), "--store", str(store), "--quiet", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["done"] == 2
    assert sorted(row["solver"] for row in _rows(store).values()) == ["greedy"] * 2 + [
        "random"] * 2


def test_resume_after_kill_keeps_every_finished_run_and_redoes_none(
    tmp_path: Path, instances: Path, gate: Path
) -> None:
    # the fourth run waits at the gate: the sweep is killed after exactly three runs
    sweep = _sweep_file(tmp_path, instances, [PLUGIN + "Gated"], seeds=[0, 1, 2, 3])
    store = tmp_path / "runs.sqlite"
    command = [sys.executable, "-m", "aar_opt.cli", "bench", str(sweep), "--store",
               str(store), "--quiet", "--jobs", "1"]
    sweep_process = subprocess.Popen(command, stdout=subprocess.DEVNULL,
                                     stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            if store.exists() and _count(store) >= 3:
                break
            time.sleep(0.05)
    finally:
        sweep_process.send_signal(signal.SIGKILL)
        sweep_process.wait()
    first = _rows(store)
    assert len(first) == 3
    time.sleep(1.0)  # the sweep process alone writes: nothing more arrives once it is dead
    assert len(_rows(store)) == len(first)
    (gate / "open").touch()
    result = subprocess.run(command[:-3] + ["--json", "--quiet"], capture_output=True,
                            text=True, check=True, timeout=60)
    summary = json.loads(result.stdout)
    assert summary == {"planned": 8, "done": 8 - len(first), "skipped": len(first),
                       "failed": 0, "lost": 0, "inapplicable": 0,
        "not_installed": 0, "unneeded": 0}
    final = _rows(store)
    assert len(final) == 8
    assert all(final[key] == row for key, row in first.items())  # not redone
    with sqlite3.connect(store) as db:
        assert db.execute("SELECT COUNT(*), COUNT(DISTINCT run_id) FROM runs").fetchone() == (8, 8)


def test_two_sweeps_on_one_store_split_the_runs(tmp_path: Path, instances: Path,
                                                gate: Path) -> None:
    """Two bench processes at once: every run stored once, each run done by one of them
    (each one's first run waits until the other's has started, however far apart they
    start)."""
    sweep = _sweep_file(tmp_path, instances, [PLUGIN + "Meeting"], seeds=[0, 1, 2])
    store = tmp_path / "runs.sqlite"
    command = [sys.executable, "-m", "aar_opt.cli", "bench", str(sweep), "--store",
               str(store), "--quiet", "--json", "--jobs", "1"]
    both = [subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True) for _ in range(2)]
    outputs = [process.communicate(timeout=120) for process in both]
    assert [process.returncode for process in both] == [0, 0], [err for _, err in outputs]
    summaries = [json.loads(out) for out, _ in outputs]
    assert sum(s["done"] for s in summaries) == 6  # none done twice
    assert all(s["done"] > 0 and s["done"] + s["skipped"] == 6 and s["lost"] == 0
               for s in summaries)
    with sqlite3.connect(store) as db:
        assert db.execute("SELECT COUNT(*), COUNT(DISTINCT run_id) FROM runs").fetchone() == (6, 6)
        assert db.execute("SELECT COUNT(*) FROM claims").fetchone() == (0,)
        assert db.execute("SELECT COUNT(*) FROM owners").fetchone() == (0,)


def test_a_dead_owners_claims_are_taken_over(tmp_path: Path) -> None:
    path = tmp_path / "r.sqlite"
    with Store(path) as store, sqlite3.connect(path) as db:
        live, other = store.register_owner(), store.register_owner()
        assert store.claim("run-a", live) and store.claim("run-a", live)
        assert not store.claim("run-a", other)  # a live owner's run
        # a process that died long ago, on another machine
        db.execute("UPDATE owners SET host = 'elsewhere', heartbeat = 0 WHERE owner = ?",
                   (live,))
        db.commit()
        assert store.claim("run-a", other)
        # a dead process on this host, heartbeat fresh
        db.execute("UPDATE owners SET pid = ? WHERE owner = ?", (_dead_pid(), other))
        db.commit()
        assert store.claim("run-a", live)


def _dead_pid() -> int:
    process = subprocess.Popen([sys.executable, "-c", "pass"])
    process.wait()
    return process.pid


def _count(store: Path) -> int:
    with sqlite3.connect(store, timeout=5) as db:
        try:
            return int(db.execute("SELECT COUNT(*) FROM runs").fetchone()[0])
        except sqlite3.OperationalError:  # table not created yet
            return 0


def test_dask_local_cluster_gives_the_same_rows(tmp_path: Path, instances: Path) -> None:
    from distributed import LocalCluster

    sweep = load_sweep(_sweep_file(tmp_path, instances, [PLUGIN + "Earliest", PLUGIN + "Crasher"],
                                   objectives=["total_time", "min_fuel"]))
    plan = plan_sweep(sweep)
    with Store(tmp_path / "local.sqlite") as store:
        local = run_sweep(plan, store, jobs=2)
    with LocalCluster(n_workers=1, threads_per_worker=2, processes=True,
                      dashboard_address=":0") as cluster, Store(tmp_path / "dask.sqlite") as store:
        remote = run_sweep(plan, store, scheduler=cluster.scheduler_address)
    assert local == remote
    assert local.done == 8 and local.failed == 4
    fields = ("status", "objective", "valid", "min_fuel_kg", "total_time_s", "message",
              "solver_version", "instance_sha")
    a, b = _rows(tmp_path / "local.sqlite"), _rows(tmp_path / "dask.sqlite")
    assert a.keys() == b.keys()
    for key in a:
        assert {f: a[key][f] for f in fields} == {f: b[key][f] for f in fields}


def test_plan_skips_refused_combinations_and_duplicate_instances(
    tmp_path: Path, instances: Path
) -> None:
    (instances / "copy.json").write_text((instances / "a.json").read_text())
    sweep = sweep_from_dict({
        "instances": [f"{instances}/*.json"], "solvers": [PLUGIN + "FreeOnly"],
        "orders": ["fixed", "free"], "seeds": [0, 1], "time_limit_s": 5,
    })
    plan = plan_sweep(sweep)
    assert len(plan.instances) == 2  # copy.json has the content of a.json
    assert len(plan.runs) == 2 * 2 and plan.inapplicable == 2 * 2
    assert {r.options.order for r in plan.runs} == {"free"}
    assert {r.kill_after_s for r in plan.runs} == {15.0}


def test_a_runs_peak_memory_is_its_largest_process(tmp_path: Path, instances: Path) -> None:
    # the solver's child process holds HUNGRY_MIB at once; the run process itself far less
    sweep = _sweep_file(tmp_path, instances, [PLUGIN + "Hungry"])
    store = tmp_path / "runs.sqlite"
    assert main(["bench", str(sweep), "--store", str(store), "--quiet"]) == 0
    peaks = [json.loads(str(row["extra"]))["peak_rss_mb"] for row in _rows(store).values()]
    assert len(peaks) == 2 and all(HUNGRY_MIB <= peak < 2 * HUNGRY_MIB for peak in peaks)


def test_noise_seeds_repeat_only_the_runs_that_solved_and_come_last(
    tmp_path: Path, instances: Path
) -> None:
    sweep = _sweep_file(tmp_path, instances, ["highs", PLUGIN + "Crasher"],
                        noise_seeds=[1, 2])
    sweeps = load_sweep(sweep)
    plan = plan_sweep(sweeps)
    noise = [spec for spec in plan.runs if spec.repeat_of is not None]
    assert len(plan.runs) == 2 * 2 * 3 and len(noise) == 2 * 2 * 2
    first = {spec.run_id: spec for spec in plan.runs if spec.repeat_of is None}
    for spec in noise:
        held = first[spec.repeat_of]  # type: ignore[index]
        assert (held.solver, held.instance_sha, held.options.seed) == (
            spec.solver, spec.instance_sha, 0)
        assert spec.options.seed in (1, 2)
    store = tmp_path / "runs.sqlite"
    with Store(store) as s:
        summary = run_sweep(plan, s, jobs=2, sweep=sweep_text(sweeps))
    # highs proves both instances, so each is timed with seeds 1 and 2; the crash is not
    assert (summary.done, summary.failed, summary.unneeded) == (2 + 2 + 4, 2, 4)
    rows = _rows(store).values()
    seeds: dict[tuple[object, object], list[object]] = {}
    for row in sorted(rows, key=lambda r: int(r["seed"])):  # type: ignore[call-overload]
        seeds.setdefault((row["solver"], row["instance_name"]), []).append(row["seed"])
    assert seeds == {
        ("highs", "tiny-a"): [0, 1, 2], ("highs", "tiny-b"): [0, 1, 2],
        (PLUGIN + "Crasher", "tiny-a"): [0], (PLUGIN + "Crasher", "tiny-b"): [0]}
    with sqlite3.connect(store) as db:  # stored in order: every first seed, then the noise
        order = [seed for (seed,) in db.execute("SELECT seed FROM runs ORDER BY rowid")]
    assert order[:4] == [0] * 4 and sorted(order[4:]) == [1, 1, 2, 2]
    with Store(store) as s:  # resumed: nothing made again, the crash still not repeated
        again = run_sweep(plan, s, jobs=2, sweep=sweep_text(sweeps))
        last = json.loads(s.sweeps()[-1]["provenance"])
    assert (again.done, again.skipped, again.unneeded) == (0, 8, 4)
    assert "start" not in last and "end" not in last  # no run made: no calibration timed
    assert main(["report", "--store", str(store), "-o", str(tmp_path / "report")]) == 0
    text = (tmp_path / "report/report.md").read_text()
    assert "solver seeds 0, 1, 2" in text and "; noise seeds 1, 2 (" in text
    assert sweep_from_dict({"instances": ["x"], "solvers": ["highs"], "time_limit_s": 5,
                            "noise_seeds": []}).noise_seeds == ()  # a part turns them off
    with pytest.raises(ValueError, match=r"noise_seeds \[0\] are already in seeds"):
        sweep_from_dict({"instances": ["x"], "solvers": ["highs"], "time_limit_s": 5,
                         "noise_seeds": [0, 1]})


def test_parts_are_grids_of_their_own(tmp_path: Path, instances: Path) -> None:
    path = tmp_path / "parts.toml"
    path.write_text(f"""
instances = ["{instances}/*.json"]
time_limit_s = 5
solvers = ["{PLUGIN}Earliest"]
[[part]]
orders = ["fixed"]
capacity = [true, false]
[[part]]
solvers = ["{PLUGIN}FreeOnly", "{PLUGIN}Earliest"]
orders = ["free"]
[[part]]
capacity = [false]
""")
    sweeps = load_sweep(path)
    assert [s.orders for s in sweeps] == [("fixed",), ("free",), ("fixed",)]
    plan = plan_sweep(sweeps)
    # per instance: Earliest fixed on/off, FreeOnly and Earliest free; part 3 repeats one
    assert len(plan.runs) == 2 * 4 and plan.inapplicable == 0
    assert sorted(json.loads(sweep_text(sweeps))[1]["solvers"]) == [
        PLUGIN + "Earliest", PLUGIN + "FreeOnly"]
    with pytest.raises(TypeError, match="part"):
        sweeps_from_dict({"part": {"solvers": ["highs"]}, "time_limit_s": 1})


def test_generator_specs_become_instances() -> None:
    sweep = sweep_from_dict({
        "generate": [{"family": "paper", "receivers": [4, 5], "seeds": [0, 1], "set": "small"}],
        "solvers": ["highs"], "time_limit_s": 5,
    })
    plan = plan_sweep(sweep)
    assert sorted(i.name for i in plan.instances.values()) == [
        "paper-n4-k1-s0", "paper-n4-k1-s1", "paper-n5-k1-s0", "paper-n5-k1-s1"]
    assert {i.family for i in plan.instances.values()} == {"paper"}
    assert {i.instance_set for i in plan.instances.values()} == {"small"}
    assert {i.source for i in plan.instances.values()} >= {
        "generate:paper(receivers=4,tankers=1,seed=0)"}


@pytest.mark.parametrize(("data", "message"), [
    ({"solvers": ["highs"], "time_limit_s": 5}, "needs 'instances'"),
    ({"instances": ["x"], "solvers": ["nope"], "time_limit_s": 5}, "unknown solver 'nope'"),
    ({"instances": ["x"], "solvers": ["highs"], "time_limit_s": 5, "limit": 3},
     "unknown key.*limit"),
    ({"instances": ["x"], "solvers": ["highs"], "time_limit_s": 0}, "time_limit_s 0"),
    ({"instances": ["x"], "solvers": ["highs"], "time_limit_s": 5, "orders": ["any"]},
     "orders entry 'any'"),
    ({"instances": ["x"], "solvers": ["highs"]}, "missing key 'time_limit_s'"),
])
def test_bad_sweeps_are_rejected_naming_the_key(data: dict[str, object], message: str) -> None:
    with pytest.raises(ValueError, match=message):
        sweep_from_dict(data)


def test_bench_cli_bad_input_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "s.toml"
    path.write_text('instances = ["nothing/*.json"]\nsolvers = ["highs"]\ntime_limit_s = 1\n')
    assert main(["bench", str(path), "--store", str(tmp_path / "r.sqlite"), "--quiet"]) == 2
    assert "matches no file" in capsys.readouterr().err


def test_sweep_on_the_command_line_and_overrides(
    tmp_path: Path, instances: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    store = str(tmp_path / "r.sqlite")
    assert main(["bench", "--store", store, "--instances", f"{instances}/a.json",
                 "--solvers", f"{PLUGIN}Earliest", "--seeds", "0,1", "--capacity", "off",
                 "--time-limit", "5", "--quiet", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["done"] == 2
    sweep = _sweep_file(tmp_path, instances, ["highs"])
    assert main(["bench", str(sweep), "--store", store, "--solvers", f"{PLUGIN}Earliest",
                 "--seeds", "0,1", "--time-limit", "5", "--quiet", "--json"]) == 0
    # the file's two instances with the overriding solver and seeds: a.json's two are stored
    assert json.loads(capsys.readouterr().out) == {
        "planned": 4, "done": 2, "skipped": 2, "failed": 0, "lost": 0, "inapplicable": 0,
        "not_installed": 0, "unneeded": 0}
    assert {r["solver"] for r in _rows(Path(store)).values()} == {f"{PLUGIN}Earliest"}
    assert main(["bench", "--store", store, "--solvers", "highs", "--quiet"]) == 2
    assert "give a sweep file" in capsys.readouterr().err


def test_default_run_ids_are_those_of_stores_made_before_the_capacity_form() -> None:
    # the ids the run-id function gave before SolveOptions had a capacity form
    sha = "0" * 64
    assert run_id(sha, "highs", SolveOptions()) == "3010e1e1fcf221b18fef6100"
    assert run_id(sha, "cpsat", SolveOptions(order="free", time_limit_s=20)) == \
        "c884f2b1233261d518160783"
    cumulative = SolveOptions(capacity_form=CapacityForm.CUMULATIVE)
    assert SolveOptions().capacity_form is CapacityForm.INTERVAL
    assert run_id(sha, "highs", cumulative) != run_id(sha, "highs", SolveOptions())


def test_reference_store_resumes_with_nothing_to_redo(tmp_path: Path) -> None:
    # the published reference store holds every run its sweep plans today: running its
    # command again would redo none
    copy = tmp_path / "runs.sqlite"
    copy.write_bytes((REPO / "results/reference/runs.sqlite").read_bytes())
    plan = plan_sweep(load_sweep(REPO / "benchmarks/reference.toml"))
    with Store(copy) as store:
        done, measured = store.done_ids(), store.measured_ids()
        forms = {r.capacity_form for r in store.records()}
    missing = [spec for spec in plan.runs if spec.run_id not in done]
    # only the noise-seed runs of the runs that measured nothing, which are never made
    assert all(spec.repeat_of in done and spec.repeat_of not in measured for spec in missing)
    assert len(missing) < len(plan.runs) / 10
    assert forms == {"interval"}


def test_forms_a_solver_ignores_are_planned_once(tmp_path: Path, instances: Path) -> None:
    sweep = sweep_from_dict({
        "instances": [f"{instances}/a.json"], "solvers": ["highs", "cpsat", "highs-lp"],
        "orders": ["fixed", "free"], "capacity": [True, False],
        "sequencing": ["aggregated", "disaggregated"],
        "capacity_form": ["interval", "cumulative"], "time_limit_s": 5,
    })
    plan = plan_sweep(sweep)
    by_solver: dict[str, list[SolveOptions]] = {}
    for spec in plan.runs:
        by_solver.setdefault(spec.solver, []).append(spec.options)
    # MILP: fixed with capacity 2 x 2 forms, fixed without 2 sequencing forms, free with
    # capacity 2 capacity forms, free without 1; CP-SAT reads neither form: 4 runs
    assert len(by_solver["highs"]) == len(by_solver["highs-lp"]) == 4 + 2 + 2 + 1
    assert len(by_solver["cpsat"]) == 4
    assert {(o.sequencing, o.capacity_form) for o in by_solver["cpsat"]} == {
        (SolveOptions().sequencing, SolveOptions().capacity_form)}
    assert {s.relaxation for s in plan.runs if s.solver == "highs-lp"} == {True}
    assert not any(s.relaxation for s in plan.runs if s.solver != "highs-lp")
    assert plan.inapplicable == 0


def test_forked_runs_lead_their_own_groups_and_a_hung_one_dies_with_its_children(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    name = f"forked-{uuid.uuid4().hex}"
    folder = tmp_path / "one"
    folder.mkdir()
    (folder / "a.json").write_text(json.dumps(three_receivers() | {"name": name}))
    sweep = _sweep_file(tmp_path, folder, [PLUGIN + "Grouped", PLUGIN + "Spawner",
                                           PLUGIN + "Crasher"],
                        seeds=[0, 1, 2, 3], time_limit_s=1, grace_s=1)
    store = tmp_path / "runs.sqlite"
    pids_file = Path(tempfile.gettempdir()) / f"{name}.pids"
    try:
        assert main(["bench", str(sweep), "--store", str(store), "--quiet", "--json",
                     "--jobs", "2"]) == 0
        spawned = [int(line) for line in pids_file.read_text().split()]
    finally:
        pids_file.unlink(missing_ok=True)
    summary = json.loads(capsys.readouterr().out)
    assert summary["done"] == 12 and summary["failed"] == 8  # 4 hung (killed), 4 crashed
    rows = list(_rows(store).values())
    grouped = [json.loads(str(r["extra"])) for r in rows if r["solver"] == PLUGIN + "Grouped"]
    assert len(grouped) == 4
    for ids in grouped:
        assert ids["pid"] == ids["pgid"] == ids["sid"]  # own session and process group
        assert ids["parent"] != os.getpid() and ids["parent_threads"] == 1
    assert len({ids["pid"] for ids in grouped}) == 4  # a process per run
    assert len({ids["parent"] for ids in grouped}) == 1  # all forked from one server
    statuses = {str(r["solver"]).removeprefix(PLUGIN): set() for r in rows}
    for r in rows:
        statuses[str(r["solver"]).removeprefix(PLUGIN)].add(r["status"])
    assert statuses == {"Grouped": {"feasible"}, "Spawner": {"time_limit"},
                        "Crasher": {"error"}}
    assert len(spawned) == 4
    assert all(_dead(pid) for pid in spawned)  # the hard kill took each one's subprocess


def _dead(pid: int) -> bool:
    """The process is gone, or a zombie (killed, not yet reaped by init)."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except FileNotFoundError:
        return True
    return stat.rsplit(")", 1)[1].split()[0] == "Z"


def test_runs_solve_with_the_harness_s_code_whatever_the_working_directory(
        tmp_path: Path, instances: Path) -> None:
    """A sweep started from a folder holding another ``aar_opt`` (a decoy that fails on
    import): its runs import the package the harness runs from, whose commit the store
    records, not the decoy first on a ``-c`` or ``-m`` interpreter's path."""
    decoy = tmp_path / "other-checkout"
    (decoy / "aar_opt").mkdir(parents=True)
    (decoy / "aar_opt" / "__init__.py").write_text('raise RuntimeError("the decoy aar_opt")\n')
    store = tmp_path / "runs.sqlite"
    sweep = _sweep_file(tmp_path, instances, ["greedy"])
    command = [str(Path(sys.executable).with_name("aar-opt")), "bench", str(sweep), "--store",
               str(store), "--quiet", "--jobs", "1"]
    subprocess.run(command, cwd=decoy, check=True, capture_output=True, timeout=120)
    rows = _rows(store)
    assert len(rows) == 2 and {row["status"] for row in rows.values()} == {"feasible"}
