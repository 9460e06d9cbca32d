"""Start-up costs: the command line and the harness, against ``python -c "import numpy"``.

Writes ``results/startup/report.md`` and the stores of its two sweeps. In one run:

1. ``aar-opt --help``, ``aar-opt info INSTANCE`` and ``python -c "import numpy"``, each
   :data:`REPEATS` times, interleaved (so that the machine's load hits all three alike);
   medians and minima of the wall time.
2. ``aar-opt bench benchmarks/startup_40.toml --jobs 2`` and the 400-run version, each into a
   fresh store: wall time of the whole command per run, and the harness's own figures from
   its rows (``launch_s``, ``store_s``) and its sweep (elapsed time, runs per minute).

Usage::

    python benchmarks/startup.py [--repeats 15] [--out results/startup]
"""

from __future__ import annotations

import argparse
import json
import shlex
import statistics
import subprocess
import sys
import time
from datetime import datetime
from pathlib import Path

from aar_opt.bench.plan import plan_sweep
from aar_opt.bench.store import Store
from aar_opt.bench.sweep import load_sweep
from aar_opt.report.document import number, table

REPO = Path(__file__).resolve().parent.parent
REPEATS = 15  # timings per command: enough for a stable median on a loaded 2-core machine
SWEEPS = ("startup_40", "startup_400")
JOBS = 2
GOAL_RATIO = 1.5  # --help and info within this factor of the numpy import (issue 14)


def _wall(command: list[str]) -> float:
    start = time.perf_counter()
    subprocess.run(command, stdout=subprocess.DEVNULL, check=True, cwd=REPO)
    return time.perf_counter() - start


def _startup_rows(aar_opt: str, instance: Path, repeats: int) -> list[list[object]]:
    commands = {
        'python -c "import numpy"': [sys.executable, "-c", "import numpy"],
        "aar-opt --help": [aar_opt, "--help"],
        f"aar-opt info {instance.name}": [aar_opt, "info", str(instance)],
    }
    times: dict[str, list[float]] = {name: [] for name in commands}
    for _ in range(repeats):
        for name, command in commands.items():
            times[name].append(_wall(command))
    numpy_s = statistics.median(times['python -c "import numpy"'])
    return [[name, number(statistics.median(t), 3), number(min(t), 3),
             number(statistics.median(t) / numpy_s, 3)] for name, t in times.items()]


def _sweep_row(aar_opt: str, name: str, out: Path, numpy_s: float) -> list[object]:
    sweep = REPO / "benchmarks" / f"{name}.toml"
    store = out / f"{name}.sqlite"
    for path in out.glob(f"{name}.sqlite*"):
        path.unlink()
    runs = len(plan_sweep(load_sweep(sweep)).runs)
    wall_s = _wall([aar_opt, "bench", str(sweep), "--store", str(store), "--jobs", str(JOBS),
                    "--quiet"])
    with Store(store) as s:
        records, (sweep_row,) = s.records(), s.sweeps()
    elapsed_s = (_instant(sweep_row["finished_at"]) - _instant(sweep_row["started_at"]))
    overhead_s = statistics.mean((r.launch_s or 0.0) + (r.store_s or 0.0) for r in records)
    work_s = statistics.mean((r.prepare_s or 0.0) + (r.build_s or 0.0) + (r.solve_s or 0.0)
                             for r in records)
    failed = sum(r.failed for r in records)
    return [name, runs, failed, number(wall_s, 3), number(wall_s / runs, 3),
            number(60.0 * runs / elapsed_s, 4),
            number(statistics.median(r.launch_s or 0.0 for r in records), 3),
            number(statistics.median(r.store_s or 0.0 for r in records), 3),
            number(overhead_s, 3), number(overhead_s / numpy_s, 3), number(work_s, 3)]


def _instant(text: str) -> float:
    return datetime.fromisoformat(text).timestamp()


def main() -> int:
    """Measure and write the report."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=REPEATS)
    parser.add_argument("--out", default=str(REPO / "results/startup"))
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    aar_opt = str(Path(sys.executable).parent / "aar-opt")
    plan = plan_sweep(load_sweep(REPO / "benchmarks/startup_40.toml"))
    (item,) = plan.instances.values()
    instance = out / f"{item.name}.json"
    instance.write_text(json.dumps(item.data, indent=1) + "\n")
    startup = _startup_rows(aar_opt, instance, args.repeats)
    numpy_s = float(startup[0][1])  # type: ignore[arg-type]
    sweeps = [_sweep_row(aar_opt, name, out, numpy_s) for name in SWEEPS]
    command = shlex.join(["python", "benchmarks/startup.py", *sys.argv[1:]])
    lines = [
        "# Start-up of the command line and of the harness", "",
        "Regenerate (from the repository root, about two minutes):", "",
        "```", command, "```", "",
        "It runs, in one go, the commands below and writes this file (the stores beside it):",
        "", "```", f"aar-opt --help; aar-opt info {instance.relative_to(REPO)}; "
        'python -c "import numpy"   # each ' + f"{args.repeats} times, interleaved",
        *(f"aar-opt bench benchmarks/{name}.toml --store results/startup/{name}.sqlite "
          f"--jobs {JOBS} --quiet" for name in SWEEPS), "```", "",
        "Timings on a busy machine (2 cores shared with other work, a benchmark running): "
        "noisy, so every figure is set against the numpy import measured in the same run.",
        "",
        "## Commands against the numpy import", "",
        f"Wall seconds over {args.repeats} runs each; goal: within {GOAL_RATIO:g}x of the "
        "numpy import.", "",
        table(["command", "median (s)", "min (s)", "median / numpy"], startup), "",
        "## Sweeps", "",
        f"Greedy and random on the five-receiver instance, `--jobs {JOBS}`. *wall* is the "
        "whole `aar-opt bench` command (start-up and planning included); *runs/min* over "
        "the sweep's own elapsed time; *launch* is from the launch of a run's process to the "
        "start of its build, *store* from the end of its solve to its stored row; "
        "*overhead* their mean sum per run; *work* the mean prepare + build + solve seconds "
        "per run. Goal: overhead per run below the numpy import.", "",
        table(["sweep", "runs", "failed", "wall (s)", "wall per run (s)", "runs/min",
               "median launch (s)", "median store (s)", "overhead per run (s)",
               "overhead / numpy", "work per run (s)"], sweeps), "",
    ]
    report = out / "report.md"
    report.write_text("\n".join(lines))
    print(f"wrote {report}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
