"""``aar-opt bench`` stopped by Ctrl-C (SIGINT) or SIGTERM: the runs under way are killed with
their process groups, the fork server goes, the claims are released, nothing half-done is
stored, and the same command resumes and completes.

The runs meet the test at a gate (``Recorded``, ticketed so that two runs starting together
are counted apart): the first three go through, the next two wait there, so the signal
always finds three rows stored and two runs under way.
"""

from __future__ import annotations

import json
import os
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time
import uuid
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest

from aar_opt.bench import runner
from aar_opt.bench.launcher import run_forked, start_launcher
from aar_opt.bench.plan import plan_sweep
from aar_opt.bench.record import RunSpec
from aar_opt.bench.runner import kill_running
from aar_opt.bench.sweep import sweep_from_dict
from tests.harness_solvers import GATE_ENV, Gated
from tests.helpers import plugin_path, three_receivers

SOLVER = "tests.harness_solvers:Recorded"
HELD = "tests.harness_solvers:Held"
RUNS = Gated.free_runs + 2  # three stored before the signal, two under way at it
# ``aar-opt`` as a terminal's foreground job has it, with Python's Ctrl-C handler: a shell
# starts a background job (the tests run with ``&``, say) with SIGINT ignored, which every
# child inherits and Python then leaves ignored
FOREGROUND = ("import signal, sys; signal.signal(signal.SIGINT, signal.default_int_handler); "
              "from aar_opt.cli import main; sys.exit(main())")
WAIT_S = 60.0  # at most this long for what the runs or the bench process are waited for (s)


def _stat(pid: int) -> list[str] | None:
    """The fields of ``/proc/PID/stat`` after the command name (state, ppid, pgrp, ...);
    ``None`` when there is no such process."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except (FileNotFoundError, ProcessLookupError):
        return None
    return text.rsplit(")", 1)[1].split()


def _processes() -> dict[int, list[str]]:
    found = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit() and (fields := _stat(int(entry))) is not None:
            found[int(entry)] = fields
    return found


def _live(pids: set[int]) -> list[int]:
    """The processes still running (not zombies) among ``pids`` or in their process groups."""
    return sorted(pid for pid, fields in _processes().items()
                  if fields[0] != "Z" and (pid in pids or int(fields[2]) in pids))


def _until(ready: Callable[[], bool], what: str | Callable[[], str]) -> None:
    deadline = time.monotonic() + WAIT_S
    while not ready():
        if time.monotonic() > deadline:
            said = what if isinstance(what, str) else what()
            raise AssertionError(f"not within {WAIT_S:g} s: {said}")
        time.sleep(0.05)


def _count(store: Path, table: str) -> int:
    if not store.exists():
        return 0
    with sqlite3.connect(store, timeout=5) as db:
        try:
            return int(db.execute(f"SELECT COUNT(*) FROM {table}").fetchone()[0])
        except sqlite3.OperationalError:  # table not created yet
            return 0


@pytest.mark.parametrize(("signal_number", "status", "said"), [
    (signal.SIGINT, 130, "aar-opt: interrupted"),
    (signal.SIGTERM, 128 + signal.SIGTERM, "aar-opt: terminated"),
])
def test_a_stopped_bench_leaves_no_process_nor_claim_and_resumes(
    tmp_path: Path, signal_number: int, status: int, said: str
) -> None:
    gate, folder = tmp_path / "gate", tmp_path / "one"
    gate.mkdir()
    folder.mkdir()
    (folder / "a.json").write_text(json.dumps(three_receivers() | {"name": "tiny-a"}))
    sweep, store = tmp_path / "sweep.toml", tmp_path / "runs.sqlite"
    sweep.write_text(f'instances = ["{folder}/*.json"]\nsolvers = ["{SOLVER}"]\n'
                     f"capacity = [false]\nseeds = {list(range(RUNS))}\n"
                     "time_limit_s = 600\ngrace_s = 5\n")  # no hard kill ends a run here
    env = os.environ | {"PYTHONPATH": plugin_path(), GATE_ENV: str(gate)}
    command = [sys.executable, "-c", FOREGROUND, "bench", str(sweep), "--store", str(store),
               "--quiet", "--json", "--jobs", "2"]
    bench = subprocess.Popen(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True)
    try:
        _until(lambda: bench.poll() is not None or (
            _count(store, "runs") == Gated.free_runs and len(list(gate.glob("run-*"))) == RUNS),
            lambda: f"three runs stored, two waiting; {_count(store, 'runs')} stored, "
            f"gate {sorted(path.name for path in gate.iterdir())}")
        assert bench.poll() is None, bench.communicate()
        runs = {int(path.name.removeprefix("run-")) for path in gate.glob("run-*")}
        (server,) = {int(path.name.removeprefix("server-")) for path in gate.glob("server-*")}
        # the bench's own children: the fork server and multiprocessing's resource tracker
        children = {pid for pid, fields in _processes().items() if int(fields[1]) == bench.pid}
        assert server in children
        assert len(_live(runs)) == 2  # the two runs at the gate, each leading its group
        assert _count(store, "claims") == 2
        bench.send_signal(signal_number)
        _, err = bench.communicate(timeout=WAIT_S)
    finally:
        if bench.poll() is None:
            bench.kill()
            bench.communicate()
    assert bench.returncode == status, err
    assert err.strip().splitlines() == [said]  # one line, no traceback
    # the runs under way died with the bench; the fork server goes when its client has
    _until(lambda: not _live(runs | children), lambda: f"left: {_live(runs | children)}")
    # killed at the gate, not let through: neither solve returned
    assert len(list(gate.glob("solved-*"))) == Gated.free_runs
    # nothing of the two killed runs is stored (it was no result), and nothing stays claimed
    assert _count(store, "runs") == Gated.free_runs
    assert (_count(store, "claims"), _count(store, "owners")) == (0, 0)
    with sqlite3.connect(store) as db:
        (finished_at,) = db.execute("SELECT finished_at FROM sweeps").fetchone()
    assert finished_at is not None  # the sweep's end and counts recorded
    (gate / "open").touch()
    again = subprocess.run(command, env=env, capture_output=True, text=True, timeout=WAIT_S)
    assert again.returncode == 0, again.stderr
    assert json.loads(again.stdout) == {
        "planned": RUNS, "done": 2, "skipped": Gated.free_runs, "failed": 0, "lost": 0,
        "inapplicable": 0, "not_installed": 0, "unneeded": 0}
    with sqlite3.connect(store) as db:
        assert db.execute("SELECT COUNT(DISTINCT run_id), MIN(status), MAX(status) "
                          "FROM runs").fetchone() == (RUNS, "feasible", "feasible")
        assert db.execute("SELECT COUNT(*) FROM claims").fetchone() == (0,)



@dataclass(frozen=True)
class _HeldRun:
    """A run of ``Held`` on an instance of its own (``name``), to give to ``run_forked``."""

    name: str
    spec: RunSpec
    data: dict[str, Any]

    def exists(self, suffix: str) -> bool:
        return (Path(tempfile.gettempdir()) / f"{self.name}.{suffix}").exists()

    def touch(self, suffix: str) -> None:
        (Path(tempfile.gettempdir()) / f"{self.name}.{suffix}").touch()


@pytest.fixture
def held() -> Iterator[_HeldRun]:
    name = f"held-{uuid.uuid4().hex}"
    folder = Path(tempfile.gettempdir())  # Held's channel: its server's environment was
    source = folder / f"{name}.json"      # set before this test
    source.write_text(json.dumps(three_receivers() | {"name": name}))
    try:
        plan = plan_sweep(sweep_from_dict({"instances": [str(source)], "solvers": [HELD],
                                           "capacity": [False], "time_limit_s": 600}))
        (spec,) = plan.runs
        start_launcher([HELD])
        yield _HeldRun(name, spec, plan.instances[spec.instance_sha].data)
    finally:
        start_launcher([HELD])  # the launcher takes runs again, whatever the test did
        for suffix in (".json", ".started", ".open", ".solved"):
            (folder / f"{name}{suffix}").unlink(missing_ok=True)


def test_a_run_launched_as_its_sweep_is_interrupted_is_killed_at_once(held: _HeldRun) -> None:
    """A run whose thread starts it just after the interrupt killed the runs under way (the
    run not tracked yet) is killed at once, not left to its hard kill; the next sweep's
    launcher takes runs again."""
    kill_running()  # the interrupt; the run below is launched after it
    late = run_forked(held.spec, held.data)  # waits at its gate unless killed
    assert late.message == "run process killed by signal SIGKILL"
    assert late.status == "error" and not held.exists("solved")
    start_launcher([HELD])  # a new sweep
    held.touch("open")
    assert run_forked(held.spec, held.data).status == "feasible"


def test_a_run_the_interrupts_kill_missed_is_stopped_by_its_own_thread(
    held: _HeldRun, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A run that kill_running's killpg does not reach (just forked, it may not lead its
    group yet) is still stopped: its thread sees the interrupt and closes its lifeline."""
    with ThreadPoolExecutor(max_workers=1) as pool:
        under_way = pool.submit(run_forked, held.spec, held.data)
        _until(lambda: held.exists("started"), "the run started")
        with monkeypatch.context() as patch:
            patch.setattr(runner, "_kill_group", lambda pid: None)  # killpg finds no group
            kill_running()
            record = under_way.result(timeout=WAIT_S)
    assert record.message == "run process killed by signal SIGKILL"
    assert record.status == "error" and not held.exists("solved")
