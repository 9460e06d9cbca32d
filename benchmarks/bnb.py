"""The custom branch-and-bound against the general solvers on the capacity-bound ``wave`` family.

Writes ``results/bnb/benchmark.md`` (and the raw rows, ``results/bnb/runs.json``). One run per
case, fixed order, capacity on, for each objective of ``--objectives`` (``total_time``,
``mean_fuel``, ``min_fuel``):

1. Time to proven optimum of ``bnb``, ``highs`` and ``cpsat`` on ``wave`` instances with 8
   tankers (100 and 200 receivers, seed 0) and, where capacity moves the optimum, with 2
   tankers (100 receivers, seeds 0 and 1; 200 receivers, seed 0), each as the ratio of the
   best general solver's time to ``bnb``'s. A solver that does not prove optimality within
   the limit counts as "more than the limit": the ratio is then a lower bound. Beside each
   instance, the optimum without capacity (``dp``) shows whether capacity binds.
2. The largest ``wave`` instance (200, 500, 1,000 receivers, 8 tankers) ``bnb`` proves optimal
   within the limit.

Every run goes through ``aar-opt solve --json`` in its own process with the time limit (and a
hard kill 30 s past it); its time is the solver's own ``build_s + solve_s`` (building the slots
and pairs, shared by all solvers, is not counted). Instances are generated on the fly with
:func:`aar_opt.generate.generate`.

Usage::

    python benchmarks/bnb.py [--time-limit 60] [--objectives total_time,mean_fuel,min_fuel]
                             [--out results/bnb] [--report-only]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import subprocess
import sys
import tempfile
import time
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from aar_opt.generate import generate
from aar_opt.instance import save_instance
from aar_opt.options import Objective
from aar_opt.slots import build_problem

ROOT = Path(__file__).resolve().parent.parent
GENERAL = ("highs", "cpsat")
TANKERS = 8
COMPARE_CASES = ((100, 8, 0), (200, 8, 0), (100, 2, 0), (100, 2, 1), (200, 2, 0))  # n, K, seed
SCALE_SIZES = (200, 500, 1000)
OBJECTIVES = ("total_time", "mean_fuel", "min_fuel")
GRACE_S = 30.0


def run_solver(path: Path, solver: str, time_limit_s: float, objective: str,
               capacity: bool = True, order: str = "fixed") -> dict[str, Any]:
    """One ``aar-opt solve --json`` run in its own process; a killed run is a time limit."""
    command = [sys.executable, "-m", "aar_opt.cli", "solve", str(path), "--solver", solver,
               "--objective", objective, "--order", order, "--time-limit", str(time_limit_s),
               "--json"]
    if not capacity:
        command.append("--no-capacity")
    started = time.perf_counter()
    try:
        done = subprocess.run(command, capture_output=True, text=True,
                              timeout=time_limit_s + GRACE_S, check=False)
    except subprocess.TimeoutExpired:
        return {"solver": solver, "objective_name": objective, "status": "killed",
                "wall_s": time.perf_counter() - started}
    wall = time.perf_counter() - started
    try:
        data = json.loads(done.stdout)
    except json.JSONDecodeError:
        return {"solver": solver, "objective_name": objective, "status": "error",
                "wall_s": wall,
                "message": (done.stderr.strip().splitlines() or [""])[-1][:200]}
    return {"solver": solver, "objective_name": objective, "status": data["status"],
            "objective": data["objective"],
            "bound": data["bound"], "gap": data["gap"], "build_s": data["build_s"],
            "solve_s": data["solve_s"], "nodes": data["nodes"], "wall_s": wall,
            "message": data.get("message", "")[:200]}


def seconds_to_optimum(row: dict[str, Any]) -> float:
    """build + solve seconds when the run proved optimality, inf otherwise."""
    if row["status"] != "optimal":
        return math.inf
    return float(row["build_s"]) + float(row["solve_s"])


def _number(value: Any, digits: int = 1) -> str:
    if value is None or (isinstance(value, float | int) and not math.isfinite(value)):
        return "–"
    if isinstance(value, str):
        return value
    return f"{value:,.{digits}f}"


def _time(row: dict[str, Any], limit: float) -> str:
    t = seconds_to_optimum(row)
    return f"{t:.2f}" if math.isfinite(t) else f"> {limit:g}"


def _ratio(bnb_row: dict[str, Any], general: list[dict[str, Any]], limit: float) -> str:
    ours = seconds_to_optimum(bnb_row)
    if not math.isfinite(ours):
        return "–"
    best = min(seconds_to_optimum(r) for r in general)
    if math.isfinite(best):
        return f"{best / ours:.1f}×"
    return f"> {limit / ours:.0f}×"


def instance_file(directory: Path, n: int, k: int = TANKERS, seed: int = 0,
                  ) -> tuple[Path, dict[str, int]]:
    """Generate ``wave`` with n receivers and k tankers; path and sizes."""
    instance = generate("wave", n, k, seed).instance
    path = directory / f"wave-n{n}-k{k}-s{seed}.json"
    save_instance(instance, path)
    problem = build_problem(instance)
    return path, {"n": n, "tankers": k, "seed": seed, "slots": len(problem.slots),
                  "pairs": len(problem.pairs)}


def with_free_optimum(row: dict[str, Any], path: Path, limit: float) -> dict[str, Any]:
    """``row`` with the optimum (``dp``) of the same instance and objective without capacity."""
    free = run_solver(path, "dp", limit, row["objective_name"], capacity=False)
    return {**row, "no_capacity_objective": free.get("objective"),
            "no_capacity_status": free["status"]}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--time-limit", type=float, default=60.0)
    parser.add_argument("--objectives", default=",".join(OBJECTIVES),
                        help="comma-separated objectives (default: %(default)s)")
    parser.add_argument("--out", type=Path, default=ROOT / "results" / "bnb")
    parser.add_argument("--report-only", action="store_true",
                        help="rewrite benchmark.md from the runs.json of an earlier run")
    args = parser.parse_args()
    if args.report_only:
        earlier = json.loads((args.out / "runs.json").read_text())
        (args.out / "benchmark.md").write_text(report(earlier, args.time_limit))
        return 0
    limit = args.time_limit
    objectives = [Objective(name).value for name in args.objectives.split(",")]
    args.out.mkdir(parents=True, exist_ok=True)
    rows: dict[str, Any] = {"started": f"{datetime.now(UTC):%Y-%m-%d %H:%M}",
                            "objectives": objectives, "compare": [], "scale": []}
    with tempfile.TemporaryDirectory(prefix="aar-bnb-") as tmp:
        for objective in objectives:
            for n, k, seed in COMPARE_CASES:
                path, sizes = instance_file(Path(tmp), n, k, seed)
                for solver in ("bnb", *GENERAL):
                    row = {**sizes, **run_solver(path, solver, limit, objective)}
                    if solver == "bnb":
                        row = with_free_optimum(row, path, limit)
                    print(json.dumps(row), flush=True)
                    rows["compare"].append(row)
            for n in SCALE_SIZES:
                path, sizes = instance_file(Path(tmp), n)
                row = with_free_optimum({**sizes, **run_solver(path, "bnb", limit, objective)},
                                        path, limit)
                print(json.dumps(row), flush=True)
                rows["scale"].append(row)
    (args.out / "runs.json").write_text(json.dumps(rows, indent=1) + "\n")
    (args.out / "benchmark.md").write_text(report(rows, limit))
    return 0


def report(rows: dict[str, Any], limit: float) -> str:
    """The Markdown report of one benchmark run."""
    objectives = rows.get("objectives", ["total_time"])
    lines = [
        "# Custom branch-and-bound (`bnb`) on the `wave` family",
        "",
        f"Run {rows['started']} UTC on {platform.machine()} with "
        f"{os.cpu_count()} cores (shared), Python {platform.python_version()}; one run per "
        f"case, time limit {limit:g} s, each run in its own process "
        "(`aar-opt solve --json`). Command: `python benchmarks/bnb.py`.",
        "",
        "Fixed order, capacity on. Time is the solver's own build + solve seconds to a proven "
        "optimum (gap 1e-6); `> limit` when it did not prove one. Speed-up is the best general "
        "solver's time over `bnb`'s (a lower bound when no general solver finished). "
        "Objective and bound are in the objective's units: seconds for `total_time`, kg for "
        "the fuel objectives (maximised: the bound is an upper bound).",
        "",
        "## Time to proven optimum against the general solvers",
        "",
    ]
    for objective in objectives:
        lines += [
            f"### `{objective}`",
            "",
            "| receivers | tankers | seed | slots | pairs | solver | status | objective "
            "| bound | time (s) | nodes | speed-up of bnb | optimum without capacity |",
            "|---:|---:|---:|---:|---:|---|---|---:|---:|---:|---:|---:|---:|",
        ]
        for n, k, seed in COMPARE_CASES:
            group = [r for r in rows["compare"]
                     if (r["n"], r["tankers"], r.get("seed", 0)) == (n, k, seed)
                     and r.get("objective_name", "total_time") == objective]
            ours = next(r for r in group if r["solver"] == "bnb")
            general = [r for r in group if r["solver"] in GENERAL]
            for r in group:
                mine = r["solver"] == "bnb"
                lines.append(
                    f"| {r['n']} | {r['tankers']} | {r.get('seed', 0)} | {r['slots']} "
                    f"| {r['pairs']} | {r['solver']} | {r['status']} "
                    f"| {_number(r.get('objective'), 3)} | {_number(r.get('bound'), 3)} "
                    f"| {_time(r, limit)} | {r.get('nodes', '–')} "
                    f"| {_ratio(ours, general, limit) if mine else ''} "
                    f"| {_number(r.get('no_capacity_objective'), 3) if mine else ''} |")
        lines.append("")
    lines += [
        f"## Largest `wave` instance proven optimal within {limit:g} s ({TANKERS} tankers)",
        "",
        "| objective | receivers | slots | pairs | status | objective value | bound "
        "| time (s) | nodes | optimum without capacity |",
        "|---|---:|---:|---:|---|---:|---:|---:|---:|---:|",
    ]
    for r in rows["scale"]:
        lines.append(
            f"| {r.get('objective_name', 'total_time')} | {r['n']} | {r['slots']} "
            f"| {r['pairs']} | {r['status']} "
            f"| {_number(r.get('objective'), 3)} | {_number(r.get('bound'), 3)} "
            f"| {_time(r, limit)} | {r.get('nodes', '–')} "
            f"| {_number(r.get('no_capacity_objective'), 3)} ({r.get('no_capacity_status')}) |")
    lines.append("")
    for objective in objectives:
        proven = [r["n"] for r in rows["scale"] if r["status"] == "optimal"
                  and r.get("objective_name", "total_time") == objective]
        lines.append(f"- `{objective}`: largest proven optimal "
                     f"{max(proven) if proven else 'none'} receivers, {TANKERS} tankers.")
    lines += [
        "",
        "The column without capacity is `dp`'s optimum of the same instance and objective "
        "with `--no-capacity`: where it equals the objective with capacity, capacity does not "
        "move the optimum on that instance, and the root bound of `bnb` (for `total_time` its "
        "earliest sweep with a slot matching per instant, for `mean_fuel` the exact "
        "cost-to-go, both exact without capacity) already meets the incumbent: the search "
        "then only confirms it. Where it differs, capacity binds.", ""]
    return "\n".join(lines)


if __name__ == "__main__":
    raise SystemExit(main())
