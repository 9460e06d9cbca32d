"""Benchmark the MILP front ends on the medium sets: build and solve times against ``highs``.

    python benchmarks/milp.py [INSTANCE ...] [--solvers NAME ...] [--time-limit S] [--out DIR]

Every registered MILP front end that is installed (``highs``, ``pulp-*``, ``cvxpy-*``,
``ortools-*``), and ``highs/aggregated`` (highs on the aggregated sequencing form), solves
every instance (default ``instances/*/medium/*.json``) with the default options (total_time,
fixed order, capacity on, time-indexed sequencing), one run per fresh process (``spawn``),
killed past twice its time limit plus 30 s; each process first solves a 5-receiver instance
with the same solver, untimed, so that library imports and first-call costs are not counted
as build time. Build and solve seconds are reported as ratios against ``highs`` on the same
instance in the same run, and ``highs``'s build as a fraction of its solve. For each instance
the LP relaxation of both sequencing forms is compared with the optimum: ``closed`` is the
share of the gap between the aggregated LP and the optimum that the time-indexed LP closes.

Writes ``DIR/benchmark.json`` (every run) and ``DIR/benchmark.md`` (tables), default
``results/milp``; ``--from-json FILE`` only rewrites the tables from an earlier JSON. Runs
one process at a time: the timings are meant to be compared.
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing as mp
import os
import platform
import statistics
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
MILP_PREFIXES = ("highs", "pulp-", "cvxpy-", "ortools-")
REFERENCE = "highs"
AGGREGATED = "highs/aggregated"  # highs on the aggregated sequencing form
BUILD_REPEATS = 5
WARMUP = ROOT / "instances" / "paper" / "small" / "paper-n5-k1-s0.json"


def _run_solver(path: str, solver: str, time_limit_s: float, out: Any) -> None:
    """Child process: solve one instance with one solver, send the flat result row."""
    from aar_opt.instance import load_instance
    from aar_opt.options import Sequencing, SolveOptions
    from aar_opt.slots import build_problem
    from aar_opt.solvers.run import solve

    name, _, form = solver.partition("/")
    options = SolveOptions(time_limit_s=time_limit_s,
                           sequencing=Sequencing(form or Sequencing.DISAGGREGATED))
    solve(build_problem(load_instance(WARMUP)), name, SolveOptions())  # imports, first calls
    problem = build_problem(load_instance(path))
    run = solve(problem, name, options)
    r = run.result
    out.send({
        "status": str(r.status), "objective": _finite(r.objective), "bound": _finite(r.bound),
        "build_s": r.build_s, "solve_s": r.solve_s, "nodes": r.nodes,
        "version": r.solver_version, "message": r.message[:300],
        "model_s": r.extra.get("model_s"), "model": r.extra.get("model"),
    })


def _run_lp(path: str, out: Any) -> None:
    """Child process: LP relaxation of both sequencing forms, with model sizes."""
    from aar_opt.instance import load_instance
    from aar_opt.model import build_model
    from aar_opt.options import Sequencing, SolveOptions
    from aar_opt.slots import build_problem
    from aar_opt.solvers.highs import new_highs, pass_model, solve_lp_relaxation

    problem = build_problem(load_instance(path))
    row: dict[str, Any] = {"n": problem.n_receivers, "pairs": len(problem.pairs)}
    repeats = []
    for _ in range(BUILD_REPEATS):  # the default model built and handed to HiGHS
        started = time.perf_counter()
        pass_model(new_highs(), build_model(problem, SolveOptions()))
        repeats.append(time.perf_counter() - started)
    row["highs_build_best_s"] = min(repeats)
    for form in Sequencing:
        started = time.perf_counter()
        model = build_model(problem, SolveOptions(sequencing=form))
        built = time.perf_counter() - started
        lp = solve_lp_relaxation(model)
        row[str(form)] = {"lp": _finite(lp.objective), "lp_s": lp.seconds, "build_s": built,
                          "rows": model.n_rows, "nonzeros": int(model.A.nnz)}
    out.send(row)


def _finite(value: float) -> float | None:
    return value if math.isfinite(value) else None


def isolated(target: Any, args: tuple[Any, ...], kill_after_s: float) -> dict[str, Any]:
    """Run ``target(*args, pipe)`` in a fresh spawned process; a row with the outcome."""
    context = mp.get_context("spawn")
    receive, send = context.Pipe(duplex=False)
    process = context.Process(target=target, args=(*args, send))
    started = time.perf_counter()
    process.start()
    send.close()
    row: dict[str, Any] | None = None
    if receive.poll(kill_after_s):
        try:
            row = receive.recv()
        except EOFError:
            row = None
    if process.is_alive():
        process.join(5)
    if process.is_alive():
        process.kill()
        process.join()
    wall = time.perf_counter() - started
    if row is None:
        killed = wall >= kill_after_s
        row = {"status": "killed" if killed else "crashed",
               "message": f"exit code {process.exitcode} after {wall:.1f} s"}
    row["wall_s"] = wall
    return row


def milp_solvers(requested: list[str] | None) -> list[str]:
    """Installed MILP front ends of the registry (or the requested ones), highs first."""
    from aar_opt.solvers.registry import SOLVERS, get_solver

    names = requested or [*(n for n in SOLVERS if n.startswith(MILP_PREFIXES)), AGGREGATED]
    unknown = [n for n in names if n.partition("/")[0] not in SOLVERS]
    if unknown:
        raise SystemExit(f"unknown solvers {unknown}; registered: {list(SOLVERS)}")
    available = [n for n in names if get_solver(n.partition("/")[0]).is_available()]
    for name in set(names) - set(available):
        print(f"skipping {name}: not installed "
              f"({get_solver(name.partition('/')[0]).install_hint})", file=sys.stderr)
    return sorted(available, key=lambda n: n != REFERENCE)


def _ratio(a: float | None, b: float | None) -> float | None:
    if a is None or b is None or b <= 0:
        return None
    return a / b


def _geomean(values: list[float]) -> float | None:
    positive = [v for v in values if v is not None and v > 0]
    return math.exp(statistics.fmean(math.log(v) for v in positive)) if positive else None


def _fmt(value: float | None, digits: int = 3) -> str:
    return "-" if value is None else f"{value:.{digits}g}"


def report(data: dict[str, Any]) -> str:
    """Markdown tables of one benchmark run."""
    solvers, runs, lps = data["solvers"], data["runs"], data["lp"]
    names = list(lps)
    lines = [
        "# MILP front ends on the medium sets",
        "",
        f"Command: `{data['command']}`  ",
        f"Machine: {data['machine']}, load average at start "
        f"{', '.join(f'{v:.1f}' for v in data['load_average'])} (shared); {data['started']}; "
        f"time limit {data['time_limit_s']} s "
        "per run, one run at a time, each in a fresh process. Options: total_time, fixed "
        "order, capacity on, time-indexed sequencing.",
        "",
        "## Summary",
        "",
        *summary(data),
        "",
        "## Times against highs",
        "",
        "Build = model building and hand-over to the solver (for the file-based CBC of PuLP, "
        "writing the file); solve = the solver's run. Ratios are solver / highs on the same "
        "instance; `status` `optimal` unless shown.",
        "",
        "| instance | n | pairs | " + " | ".join(solvers) + " |",
        "|---|---|---|" + "---|" * len(solvers),
    ]
    for name in names:
        cells = []
        ref = runs[name].get(REFERENCE, {})
        for solver in solvers:
            row = runs[name].get(solver, {})
            status = row.get("status", "-")
            if solver == REFERENCE:
                cell = f"build {_fmt(row.get('build_s'))} s, solve {_fmt(row.get('solve_s'))} s"
            else:
                cell = (f"build x{_fmt(_ratio(row.get('build_s'), ref.get('build_s')))}, "
                        f"solve x{_fmt(_ratio(row.get('solve_s'), ref.get('solve_s')))}")
            if status != "optimal":
                cell += f" ({status})"
            cells.append(cell)
        lines.append(f"| {name} | {lps[name]['n']} | {lps[name]['pairs']} | "
                     + " | ".join(cells) + " |")
    spreads = []
    for name in names:
        values = [r["objective"] for r in runs[name].values()
                  if r.get("status") == "optimal" and r.get("objective") is not None]
        if len(values) > 1:
            spreads.append((max(values) - min(values)) / max(abs(min(values)), 1e-9))
    if spreads:
        lines += ["", f"Agreement: on every instance the optima of all solvers that proved one "
                  f"differ by at most {max(spreads):.1e} (relative)."]
    lines += ["", "Geometric means of the ratios over the instances both solved to optimality:",
              "", "| solver | build / highs build | solve / highs solve | optimal runs |",
              "|---|---|---|---|"]
    for solver in solvers:
        builds, solves, optimal = [], [], 0
        for name in names:
            row, ref = runs[name].get(solver, {}), runs[name].get(REFERENCE, {})
            if row.get("status") == "optimal":
                optimal += 1
                if ref.get("status") == "optimal":
                    builds.append(_ratio(row["build_s"], ref["build_s"]))
                    solves.append(_ratio(row["solve_s"], ref["solve_s"]))
        lines.append(f"| {solver} | {_fmt(_geomean(builds))} | {_fmt(_geomean(solves))} | "
                     f"{optimal}/{len(names)} |")
    fractions = [_ratio(runs[n][REFERENCE].get("build_s"), runs[n][REFERENCE].get("solve_s"))
                 for n in names if REFERENCE in runs[n]]
    shares = [f for f in fractions if f is not None]
    fractions = []
    lines += [
        "", "## highs: build as a share of solve", "",
        "Goal: under 10 % on the medium sets. `model` = building the sparse model (numpy/scipy), "
        "`build` = model plus `passModel`, both in the timed run; `best build` = the fastest of "
        f"{BUILD_REPEATS} repeated builds in another process (the machine is shared, so single "
        "millisecond timings are noisy).", "",
        "| instance | rows | nonzeros | model (s) | build (s) | best build (s) | solve (s) | "
        "build / solve | best build / solve |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for name in names:
        ref = runs[name].get(REFERENCE, {})
        size = ref.get("model") or {}
        share = _ratio(ref.get("build_s"), ref.get("solve_s"))
        best = lps[name].get("highs_build_best_s")
        best_share = _ratio(best, ref.get("solve_s"))
        lines.append(
            f"| {name} | {size.get('rows', '-')} | {size.get('nonzeros', '-')} | "
            f"{_fmt(ref.get('model_s'))} | {_fmt(ref.get('build_s'))} | {_fmt(best)} | "
            f"{_fmt(ref.get('solve_s'))} | {_fmt(None if share is None else 100 * share, 2)} % | "
            f"{_fmt(None if best_share is None else 100 * best_share, 2)} % |")
        if best_share is not None:
            fractions.append(best_share)
    if shares and fractions:
        lines.append("")
        lines.append(f"Build / solve in the timed runs: largest {100 * max(shares):.2f} %, "
                     f"median {100 * statistics.median(shares):.2f} %; best build / solve: "
                     f"largest {100 * max(fractions):.2f} %, median "
                     f"{100 * statistics.median(fractions):.2f} %.")
    if AGGREGATED in solvers:
        lines += [
            "", "## highs on each sequencing form", "",
            "| instance | time-indexed: status | solve (s) | nodes | aggregated: status | "
            "solve (s) | nodes |",
            "|---|---|---|---|---|---|---|",
        ]
        for name in names:
            ti, agg = runs[name].get(REFERENCE, {}), runs[name].get(AGGREGATED, {})
            lines.append(
                f"| {name} | {ti.get('status', '-')} | {_fmt(ti.get('solve_s'))} | "
                f"{ti.get('nodes', '-')} | {agg.get('status', '-')} | "
                f"{_fmt(agg.get('solve_s'))} | {agg.get('nodes', '-')} |")
    lines += [
        "", "## LP relaxation of the two sequencing forms", "",
        "`optimum`: best proven optimum of the run (else best incumbent, marked *); gaps are "
        "(optimum - LP) / optimum; `closed` = share of the aggregated form's gap closed by the "
        "time-indexed form.", "",
        "| instance | optimum | LP aggregated | gap | LP time-indexed | gap | closed | "
        "rows agg / ti |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for name in names:
        lp = lps[name]
        optimum, proven = best_known(runs[name])
        agg, ti = lp["aggregated"]["lp"], lp["disaggregated"]["lp"]
        gap_a = _ratio(None if optimum is None or agg is None else optimum - agg, optimum)
        gap_t = _ratio(None if optimum is None or ti is None else optimum - ti, optimum)
        closed = None if gap_a in (None, 0) or gap_t is None else 1 - gap_t / gap_a
        mark = "" if proven else "*"
        lines.append(
            f"| {name} | {_fmt(optimum, 8)}{mark} | {_fmt(agg, 8)} | {_fmt(gap_a)} | "
            f"{_fmt(ti, 8)} | {_fmt(gap_t)} | {_fmt(closed)} | "
            f"{lp['aggregated']['rows']} / {lp['disaggregated']['rows']} |")
    return "\n".join(lines) + "\n"


def summary(data: dict[str, Any]) -> list[str]:
    """Bullet points: the build-share goal, the LP gap closed, agreement of the optima."""
    runs, lps = data["runs"], data["lp"]
    shares, best_shares, closed = [], [], []
    for name, lp in lps.items():
        ref = runs[name].get(REFERENCE, {})
        if ref.get("status") in ("optimal", "feasible") and ref.get("solve_s"):
            shares.append(ref["build_s"] / ref["solve_s"])
            if lp.get("highs_build_best_s") is not None:
                best_shares.append(lp["highs_build_best_s"] / ref["solve_s"])
        optimum, proven = best_known(runs[name])
        agg, ti = lp["aggregated"]["lp"], lp["disaggregated"]["lp"]
        if proven and optimum and agg is not None and ti is not None and optimum != agg:
            closed.append((ti - agg) / (optimum - agg))
    lines = []
    if shares:
        met = sum(share < 0.1 for share in shares)
        lines.append(f"- highs build under 10 % of its solve: {met}/{len(shares)} timed runs "
                     f"(median {100 * statistics.median(shares):.1f} %)"
                     + (f", {sum(b < 0.1 for b in best_shares)}/{len(best_shares)} with the "
                        f"best of {BUILD_REPEATS} builds (largest "
                        f"{100 * max(best_shares):.1f} %)." if best_shares else "."))
    if closed:
        lines.append(f"- The time-indexed LP closes {100 * min(closed):.0f}-"
                     f"{100 * max(closed):.0f} % (median {100 * statistics.median(closed):.0f} "
                     "%) of the gap between the aggregated LP and the optimum, on the "
                     f"{len(closed)} instances with a proven optimum.")
    return lines


def best_known(runs: dict[str, dict[str, Any]]) -> tuple[float | None, bool]:
    """Best optimum among the runs (minimisation), else the best incumbent; and if proven."""
    optimal = [r["objective"] for r in runs.values()
               if r.get("status") == "optimal" and r.get("objective") is not None]
    if optimal:
        return min(optimal), True
    found = [r["objective"] for r in runs.values() if r.get("objective") is not None]
    return (min(found), False) if found else (None, False)


def main(argv: list[str] | None = None) -> int:
    """Run the benchmark and write the JSON and Markdown results."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("instances", nargs="*", help="instance files (default: medium sets)")
    parser.add_argument("--solvers", nargs="*", help="solver names (default: every MILP one)")
    parser.add_argument("--time-limit", type=float, default=60.0, metavar="S")
    parser.add_argument("--out", default=str(ROOT / "results" / "milp"))
    parser.add_argument("--from-json", metavar="FILE",
                        help="only rewrite benchmark.md from an earlier benchmark.json")
    args = parser.parse_args(argv)
    out = Path(args.out)
    if args.from_json:
        data = json.loads(Path(args.from_json).read_text())
        (out / "benchmark.md").write_text(report(data))
        print(f"wrote {out / 'benchmark.md'}")
        return 0
    paths = [Path(p) for p in args.instances] or sorted(ROOT.glob("instances/*/medium/*.json"))
    solvers = milp_solvers(args.solvers)
    kill_after = 2 * args.time_limit + 30
    data: dict[str, Any] = {
        "command": "python benchmarks/milp.py " + " ".join(sys.argv[1:] if argv is None
                                                           else argv),
        "machine": f"{platform.processor() or platform.machine()}, {mp.cpu_count()} cores, "
                   f"Python {platform.python_version()}",
        "started": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "load_average": os.getloadavg(),
        "time_limit_s": args.time_limit, "solvers": solvers, "runs": {}, "lp": {},
    }
    for path in paths:
        name = path.stem
        data["lp"][name] = isolated(_run_lp, (str(path),), kill_after)
        data["runs"][name] = {}
        for solver in solvers:
            row = isolated(_run_solver, (str(path), solver, args.time_limit), kill_after)
            data["runs"][name][solver] = row
            print(f"{name} {solver}: {row['status']} build {_fmt(row.get('build_s'))} s "
                  f"solve {_fmt(row.get('solve_s'))} s", flush=True)
    out.mkdir(parents=True, exist_ok=True)
    (out / "benchmark.json").write_text(json.dumps(data, indent=1) + "\n")
    (out / "benchmark.md").write_text(report(data))
    print(f"wrote {out / 'benchmark.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
