"""Benchmark: a result store of 10,000 runs read into a frame.

Makes a synthetic store (10,000 runs, 4 trace records each, inserted one run a transaction
through :class:`aar_opt.bench.store.Store` as the harness does), then times
``aar_opt.runs_table`` (to an Arrow table), its ``.to_pandas()`` and
``aar_opt.traces_table``, each over a few repeats in this process after one untimed call
(warm: pyarrow and pandas imported), and ``runs_table`` then ``.to_pandas()`` in a fresh
interpreter each repeat (cold: the imports of aar_opt, pyarrow and pandas included, the
interpreter's start not).
Writes ``results/frames/README.md``.

    python benchmarks/frames_10k.py [--runs 10000] [--repeats 5] [--store PATH]
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import aar_opt
from aar_opt.bench.record import RunRecord
from aar_opt.bench.store import Store
from aar_opt.solvers.trace import TracePoint

TARGET_S = 1.0
SOLVERS = ("highs", "cpsat", "bnb", "scip", "greedy")
TRACE_POINTS = 4
OUT = Path(__file__).resolve().parent.parent / "results" / "frames" / "README.md"
COLD = """
import sys, time
start = time.perf_counter()
import aar_opt
table = aar_opt.runs_table(sys.argv[1])
arrow_s = time.perf_counter() - start
frame = table.to_pandas()
print(arrow_s, time.perf_counter() - start, len(frame))
"""


def _record(index: int) -> RunRecord:
    """A plausible run: instance ``index // 10``, one of five solvers, two seeds."""
    solver = SOLVERS[index % len(SOLVERS)]
    solved = index % 7 != 0
    objective = 1000.0 + index % 97 if solved else None
    n = 100 * (1 + index % 40)
    return RunRecord(
        run_id=f"{index:024x}", instance_sha=f"{index // 10:064x}",
        instance_name=f"wave-n{n}-k2-s{index // 10}", source="generate:wave", family="wave",
        instance_set="synthetic", n_receivers=n, n_tankers=2, n_pairs=12 * n, solver=solver,
        solver_version="1.0", exact=solver != "greedy", objective_kind="mean_fuel",
        order="classes", capacity=True, sequencing="disaggregated", time_limit_s=40.0,
        threads=1, seed=index // 5 % 2, gap_target=1e-6,
        status="optimal" if solved else "time_limit_no_solution", objective=objective,
        bound=None if objective is None else objective + 0.5,
        gap=None if objective is None else 0.5 / objective, nodes=index % 1000,
        valid=True if solved else None, total_time_s=None if not solved else 5e4 + index,
        mean_fuel_kg=objective, min_fuel_kg=None if objective is None else objective - 200.0,
        makespan_s=None if not solved else 2e4 + index, prepare_s=0.05, build_s=0.1,
        solve_s=0.001 * (index % 4000), wall_s=1.0 + 0.001 * (index % 4000),
        started_at=f"2026-01-01T00:00:{index % 60:02d}+00:00", host="synthetic",
        machine='{"cpu": "synthetic"}', packages='{"aar-opt": "0.1.0"}', message="",
        extra='{"capacity_form": "interval"}', launch_s=0.02, store_s=0.001,
        trace=tuple(TracePoint(0.1 * (k + 1), 900.0 + 25.0 * k, 1200.0 - 25.0 * k)
                    for k in range(TRACE_POINTS)))


def make_store(path: Path, runs: int) -> float:
    """Insert ``runs`` records into a new store at ``path``; returns the seconds it took."""
    start = time.perf_counter()
    with Store(path) as store:
        for index in range(runs):
            store.insert(_record(index))
    return time.perf_counter() - start


def _times(call: Callable[[], object], repeats: int) -> list[float]:
    call()  # untimed: the first call loads what the later ones reuse
    found = []
    for _ in range(repeats):
        start = time.perf_counter()
        call()
        found.append(time.perf_counter() - start)
    return found


def _cold_times(path: Path, repeats: int, runs: int) -> tuple[list[float], list[float]]:
    """Seconds to the Arrow table and to the pandas frame, in a fresh interpreter each."""
    arrow, frame = [], []
    for _ in range(repeats):
        done = subprocess.run([sys.executable, "-c", COLD, str(path)], capture_output=True,
                              text=True, check=True)
        arrow_s, frame_s, rows = done.stdout.split()
        assert int(rows) == runs
        arrow.append(float(arrow_s))
        frame.append(float(frame_s))
    return arrow, frame


def _row(what: str, times: list[float]) -> str:
    return (f"| {what} | {statistics.median(times):.3f} | {min(times):.3f} – "
            f"{max(times):.3f} |")


def main() -> int:
    """Run the benchmark, print and write the report; exit 1 if a read misses the target."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=10_000)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--store", type=Path, help="keep the synthetic store here (new file)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        path = args.store or Path(folder) / "runs.sqlite"
        insert_s = make_store(path, args.runs)
        load_before = Path("/proc/loadavg").read_text().split()[:3]
        warm = _times(lambda: aar_opt.runs_table(path), args.repeats)
        table = aar_opt.runs_table(path)
        frame = _times(table.to_pandas, args.repeats)
        traces = _times(lambda: aar_opt.traces_table(path), args.repeats)
        cold, cold_frame = _cold_times(path, args.repeats, args.runs)
        load_after = Path("/proc/loadavg").read_text().split()[:3]
        size_mb = path.stat().st_size / 2**20
        trace_rows = aar_opt.traces_table(path).num_rows
    import pandas
    import pyarrow

    ok = max(cold_frame) < TARGET_S
    lines = [
        f"# A store of {args.runs:,} runs read into a frame",
        "",
        f"Command: `python benchmarks/frames_10k.py --runs {args.runs} --repeats "
        f"{args.repeats}`. A synthetic store of {args.runs:,} runs ({size_mb:.1f} MiB, "
        f"{trace_rows:,} trace records) made through `Store.insert` in {insert_s:.1f} s, "
        "then each read timed; seconds, median and range of the repeats.",
        "",
        f"Machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores "
        f"(shared), Python {platform.python_version()}, pyarrow {pyarrow.__version__}, pandas "
        f"{pandas.__version__}; load average (1, 5, 15 min) {', '.join(load_before)} before the "
        f"reads, {', '.join(load_after)} after.",
        "",
        "| read | median (s) | range (s) |",
        "|---|---:|---:|",
        _row("`aar_opt.runs_table(store)`, cold: a fresh interpreter, imports included", cold),
        _row("the same and `.to_pandas()`, cold", cold_frame),
        _row("`aar_opt.runs_table(store)`, warm", warm),
        _row("`.to_pandas()` of that table", frame),
        _row(f"`aar_opt.traces_table(store)` ({trace_rows:,} rows), warm", traces),
        "",
        f"Target: {args.runs:,} runs into a pandas frame in under {TARGET_S:.0f} s: "
        f"**{'met' if ok else 'missed'}** (slowest cold read {max(cold_frame):.3f} s, "
        "imports included). A cold read is mostly imports: pyarrow loads pandas on its first "
        "conversion when pandas is installed.",
        "",
    ]
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text("\n".join(lines))
    print("\n".join(lines))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
