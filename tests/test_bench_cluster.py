"""`aar-opt bench --scheduler` on a real Dask cluster that loses a worker or its scheduler.

Each test starts ``dask scheduler`` and two ``dask worker --no-nanny`` processes on 127.0.0.1
(ports picked free, one thread per worker), runs ``aar-opt bench`` as a subprocess and kills
cluster processes with SIGKILL while the sweep is under way. The runs are
``tests.harness_solvers:Napping`` (0.4 s each plus the run process's start), so the sweep
lasts long enough to be hit. Every process is killed by the fixture, whatever the outcome.
SPEC §10: a lost worker or scheduler is not a result, so no run may be stored as ``error``,
and the same command done again completes the sweep without redoing a stored run.
"""

from __future__ import annotations

import json
import os
import signal
import socket
import sqlite3
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from tests.helpers import instance_dict, plugin_path, receiver, three_receivers

PLUGIN = "tests.harness_solvers:Napping"
SEEDS = 4  # solver seeds per instance: 2 instances x 4 = 8 runs of about 1 s on 2 workers
START_TIMEOUT_S = 60.0  # a cluster on two busy cores starts in about 5 s
SWEEP_TIMEOUT_S = 90.0  # one bench invocation of the sweep; it takes about 10 s
ROWS_BEFORE_KILL = 2  # stored runs before a cluster process is killed: the sweep is under way


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port: int = probe.getsockname()[1]
    return port


class Cluster:
    """A scheduler and two workers as separate processes on 127.0.0.1."""

    def __init__(self, port: int, logs: Path, env: dict[str, str],
                 scheduler_env: dict[str, str] | None = None) -> None:
        self.address = f"tcp://127.0.0.1:{port}"
        logs.mkdir(parents=True, exist_ok=True)
        self.scheduler = self._start(logs / "scheduler.log", env | (scheduler_env or {}), [
            "distributed.cli.dask_scheduler", "--host", "127.0.0.1", "--port", str(port),
            "--no-dashboard"])
        self.workers = [self._start(logs / f"worker{i}.log", env, [
            "distributed.cli.dask_worker", self.address, "--host", "127.0.0.1", "--no-nanny",
            "--nthreads", "1", "--no-dashboard", "--death-timeout", "30"]) for i in (1, 2)]

    @staticmethod
    def _start(log: Path, env: dict[str, str], args: list[str]) -> subprocess.Popen[bytes]:
        with open(log, "ab") as handle:
            return subprocess.Popen([sys.executable, "-m", *args], stdout=handle,
                                    stderr=subprocess.STDOUT, env=env, start_new_session=True)

    def wait_ready(self) -> None:
        from distributed import Client

        with Client(self.address, timeout=START_TIMEOUT_S) as client:
            client.wait_for_workers(2, timeout=START_TIMEOUT_S)

    def processes(self) -> list[subprocess.Popen[bytes]]:
        return [self.scheduler, *self.workers]

    def stop(self) -> None:
        for process in self.processes():
            if process.poll() is None:
                process.send_signal(signal.SIGKILL)
            process.wait(timeout=10)


@pytest.fixture
def env(monkeypatch: pytest.MonkeyPatch) -> dict[str, str]:
    """Environment of the cluster and bench processes: the test plug-ins importable."""
    monkeypatch.setenv("PYTHONPATH", plugin_path())
    return dict(os.environ)


@pytest.fixture
def start_cluster(tmp_path: Path, env: dict[str, str]) -> Iterator[Callable[..., Cluster]]:
    """``start_cluster(port, scheduler_env=None)``: a ready cluster (its scheduler given
    ``scheduler_env`` too); all of them are killed after the test."""
    started: list[Cluster] = []

    def start(port: int, scheduler_env: dict[str, str] | None = None) -> Cluster:
        cluster = Cluster(port, tmp_path / f"cluster{len(started)}", env, scheduler_env)
        started.append(cluster)
        cluster.wait_ready()
        return cluster

    yield start
    for cluster in started:
        cluster.stop()


@pytest.fixture
def sweep(tmp_path: Path) -> Path:
    """Two tiny instances x :data:`SEEDS` seeds of the napping solver."""
    folder = tmp_path / "tiny"
    folder.mkdir()
    (folder / "a.json").write_text(json.dumps(three_receivers() | {"name": "tiny-a"}))
    (folder / "b.json").write_text(json.dumps(instance_dict(
        [receiver("R1"), receiver("R2", position_m=[-40000.0, 10000.0])], name="tiny-b")))
    path = tmp_path / "sweep.toml"
    path.write_text(f'instances = ["{folder}/*.json"]\nsolvers = ["{PLUGIN}"]\n'
                    f"capacity = [false]\nseeds = {list(range(SEEDS))}\n"
                    "time_limit_s = 10\ngrace_s = 2\n")
    return path


def _bench(sweep: Path, store: Path, address: str) -> list[str]:
    return [sys.executable, "-m", "aar_opt.cli", "bench", str(sweep), "--store", str(store),
            "--scheduler", address, "--quiet", "--json"]


def _rows(store: Path) -> dict[str, tuple[object, ...]]:
    with sqlite3.connect(store, timeout=10) as db:
        try:
            return {row[0]: row for row in db.execute("SELECT * FROM runs")}
        except sqlite3.OperationalError:  # table not created yet
            return {}


def _wait_for_rows(store: Path, count: int, process: subprocess.Popen[str]) -> int:
    deadline = time.monotonic() + SWEEP_TIMEOUT_S
    while time.monotonic() < deadline and process.poll() is None:
        if store.exists() and len(stored := _rows(store)) >= count:
            return len(stored)
        time.sleep(0.05)
    raise AssertionError(f"fewer than {count} rows in {store} (bench exit {process.poll()})")


def _bench_killing(command: list[str], env: dict[str, str], store: Path,
                   victim: subprocess.Popen[bytes]) -> tuple[int, str, str, int]:
    """Run ``command`` and SIGKILL ``victim`` once the sweep has stored
    :data:`ROWS_BEFORE_KILL` rows: (exit status, stdout, stderr, rows stored before)."""
    bench = subprocess.Popen(command, env=env, text=True, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE)
    try:
        before = _wait_for_rows(store, ROWS_BEFORE_KILL, bench)
        victim.send_signal(signal.SIGKILL)
        out, err = bench.communicate(timeout=SWEEP_TIMEOUT_S)
    finally:
        bench.kill()
    return bench.returncode, out, err, before


def test_killed_worker_loses_no_run(start_cluster: Callable[..., Cluster], sweep: Path,
                                    tmp_path: Path, env: dict[str, str]) -> None:
    cluster = start_cluster(_free_port())
    store = tmp_path / "runs.sqlite"
    status, out, err, before = _bench_killing(_bench(sweep, store, cluster.address), env,
                                              store, cluster.workers[0])
    assert before < 2 * SEEDS, "the sweep ended before the worker was killed"
    assert status == 0, err
    assert json.loads(out) == {"planned": 2 * SEEDS, "done": 2 * SEEDS, "skipped": 0,
                               "failed": 0, "lost": 0, "inapplicable": 0,
        "not_installed": 0, "unneeded": 0}
    with sqlite3.connect(store) as db:
        assert db.execute("SELECT COUNT(*), COUNT(DISTINCT run_id) FROM runs").fetchone() == (
            2 * SEEDS, 2 * SEEDS)
        assert db.execute("SELECT DISTINCT status FROM runs").fetchall() == [("feasible",)]


# a scheduler that lets no task fail: a task whose worker dies under it is lost at once
# (KilledWorker), where the default (3) reruns it on another worker
NO_RETRY = {"DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES": "0"}


def test_run_lost_with_its_worker_is_no_result_and_the_same_command_makes_it(
    start_cluster: Callable[..., Cluster], sweep: Path, tmp_path: Path, env: dict[str, str]
) -> None:
    """SPEC §10: a run its cluster loses (its worker killed, no retry allowed) is not stored,
    neither as the solver's error nor at all, its claim is released, the command says so and
    exits 1; the same command then makes exactly the lost runs."""
    cluster = start_cluster(_free_port(), NO_RETRY)
    store = tmp_path / "runs.sqlite"
    command = _bench(sweep, store, cluster.address)
    status, out, err, _ = _bench_killing(command, env, store, cluster.workers[0])
    assert status == 1, err
    summary = json.loads(out)
    first = _rows(store)
    lost = summary["lost"]
    # the killed worker held a run and one queued behind it (a window of 2 per thread)
    assert 1 <= lost <= 2, summary
    assert summary == {"planned": 2 * SEEDS, "done": 2 * SEEDS - lost, "skipped": 0,
                       "failed": 0, "lost": lost, "inapplicable": 0, "not_installed": 0,
                       "unneeded": 0}
    assert len(first) == 2 * SEEDS - lost
    assert f"aar-opt: error: {lost} runs lost on the cluster (not stored)" in err
    with sqlite3.connect(store) as db:
        assert db.execute("SELECT DISTINCT status FROM runs").fetchall() == [("feasible",)]
        assert db.execute("SELECT COUNT(*) FROM claims").fetchone() == (0,)
        assert db.execute("SELECT lost FROM sweeps").fetchall() == [(lost,)]

    again = subprocess.run(command, env=env, capture_output=True, text=True,
                           timeout=SWEEP_TIMEOUT_S)
    assert again.returncode == 0, again.stderr
    assert json.loads(again.stdout) == {
        "planned": 2 * SEEDS, "done": lost, "skipped": 2 * SEEDS - lost, "failed": 0,
        "lost": 0, "inapplicable": 0, "not_installed": 0, "unneeded": 0}
    final = _rows(store)
    assert len(final) == 2 * SEEDS
    assert all(final[key] == row for key, row in first.items())  # stored runs not redone


def test_lost_scheduler_stops_the_sweep_and_a_new_one_completes_it(
    start_cluster: Callable[..., Cluster], sweep: Path, tmp_path: Path, env: dict[str, str]
) -> None:
    port = _free_port()
    cluster = start_cluster(port)
    store = tmp_path / "runs.sqlite"
    command = _bench(sweep, store, cluster.address)
    status, out, err, _ = _bench_killing(command, env, store, cluster.scheduler)
    assert status == 1 and out == ""
    (line,) = err.strip().splitlines()
    assert line.startswith(f"aar-opt: error: dask scheduler {cluster.address} went away")
    first = _rows(store)
    assert ROWS_BEFORE_KILL <= len(first) < 2 * SEEDS
    assert f"{len(first)} of {2 * SEEDS} runs stored" in line
    cluster.stop()

    start_cluster(port)  # the same address: the very same command
    again = subprocess.run(command, env=env, capture_output=True, text=True,
                           timeout=SWEEP_TIMEOUT_S)
    assert again.returncode == 0, again.stderr
    assert json.loads(again.stdout) == {
        "planned": 2 * SEEDS, "done": 2 * SEEDS - len(first), "skipped": len(first),
        "failed": 0, "lost": 0, "inapplicable": 0,
        "not_installed": 0, "unneeded": 0}
    final = _rows(store)
    assert len(final) == 2 * SEEDS
    assert all(final[key] == row for key, row in first.items())  # stored runs not redone
    with sqlite3.connect(store) as db:
        assert db.execute("SELECT COUNT(*), COUNT(DISTINCT run_id), SUM(status = 'error') "
                          "FROM runs").fetchone() == (2 * SEEDS, 2 * SEEDS, 0)
        assert db.execute("SELECT COUNT(*) FROM claims").fetchone() == (0,)
