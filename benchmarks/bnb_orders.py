"""The custom branch-and-bound in the ``classes`` and ``free`` orders, against the general solvers.

Writes ``results/bnb/orders.md`` (and the raw rows, ``results/bnb/orders.json``). One run per
case: ``bnb``, ``highs`` and ``cpsat`` on the paper scenario (seed 0) and the medium sets of
every family, capacity on, for each order of ``--orders`` and objective of ``--objectives``;
time to proven optimum as the ratio of the best general solver's time to ``bnb``'s (a lower
bound when no general solver proved it). Runs go through ``aar-opt solve --json`` in their own
process, as in ``benchmarks/bnb.py``.

Usage::

    python benchmarks/bnb_orders.py [--time-limit 20] [--orders classes,free]
                                    [--objectives total_time,mean_fuel] [--out results/bnb]
                                    [--report-only]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from bnb import GENERAL, ROOT, run_solver, seconds_to_optimum

from aar_opt.instance import load_instance
from aar_opt.options import Objective, Order
from aar_opt.slots import build_problem

FAMILIES = ("wave", "stream", "tight")


def instance_paths() -> list[Path]:
    """The paper scenario (seed 0) and every family's medium set."""
    paths = [ROOT / "instances" / "paper" / "paper-n11-k1-s0.json"]
    for family in FAMILIES:
        paths += sorted((ROOT / "instances" / family / "medium").glob("*.json"))
    return paths


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--time-limit", type=float, default=20.0)
    parser.add_argument("--orders", default="classes,free")
    parser.add_argument("--objectives", default="total_time,mean_fuel")
    parser.add_argument("--out", type=Path, default=ROOT / "results" / "bnb")
    parser.add_argument("--report-only", action="store_true",
                        help="rewrite orders.md from the orders.json of an earlier run")
    args = parser.parse_args()
    if args.report_only:
        earlier = json.loads((args.out / "orders.json").read_text())
        (args.out / "orders.md").write_text(report(earlier["rows"], earlier["started"],
                                                   args.time_limit))
        return 0
    orders = [Order(name).value for name in args.orders.split(",")]
    objectives = [Objective(name).value for name in args.objectives.split(",")]
    rows: list[dict[str, Any]] = []
    started = f"{datetime.now(UTC):%Y-%m-%d %H:%M}"
    for path in instance_paths():
        problem = build_problem(load_instance(path))
        sizes = {"instance": path.stem, "n": problem.n_receivers,
                 "tankers": problem.instance.n_tankers, "pairs": len(problem.pairs),
                 "classes": int(problem.class_rank.max()) + 1}
        for order in orders:
            for objective in objectives:
                for solver in ("bnb", *GENERAL):
                    row = {**sizes, "order": order,
                           **run_solver(path, solver, args.time_limit, objective,
                                        order=order)}
                    print(json.dumps(row), flush=True)
                    rows.append(row)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "orders.json").write_text(
        json.dumps({"started": started, "rows": rows}, indent=1) + "\n")
    (args.out / "orders.md").write_text(report(rows, started, args.time_limit))
    return 0


def _cell(row: dict[str, Any], limit: float) -> str:
    seconds = seconds_to_optimum(row)
    return f"{seconds:.2f}" if math.isfinite(seconds) else f"{row['status']} (> {limit:g})"


def report(rows: list[dict[str, Any]], started: str, limit: float) -> str:
    """The Markdown report of one run."""
    lines = [
        "# `bnb` in the `classes` and `free` orders",
        "",
        f"Run {started} UTC on {platform.machine()} with {os.cpu_count()} cores (shared), "
        f"Python {platform.python_version()}; one run per case, time limit {limit:g} s, each "
        "in its own process. Command: `python benchmarks/bnb_orders.py`. Capacity on. Times "
        "are the solver's own build + solve seconds to a proven optimum (gap 1e-6); ratio = "
        "best general solver's time / `bnb`'s (`>`: a lower bound, no general solver proved "
        "it; `<`: `bnb` did not prove it). `agree`: `bnb`'s optimum equals every proven "
        "general optimum (rel. 1e-5).",
        "",
        "| instance | n | K | classes | order | objective | bnb s | highs s | cpsat s | ratio "
        "| agree |",
        "|---|---:|---:|---:|---|---|---:|---:|---:|---:|:---:|",
    ]
    ratios: list[float] = []
    unproven = 0
    keys = list(dict.fromkeys((r["instance"], r["order"], r["objective_name"]) for r in rows))
    for instance, order, objective in keys:
        group = {r["solver"]: r for r in rows if (r["instance"], r["order"],
                                                   r["objective_name"]) == (instance, order,
                                                                            objective)}
        ours = group["bnb"]
        general = [group[s] for s in GENERAL if s in group]
        mine, best = seconds_to_optimum(ours), min(seconds_to_optimum(r) for r in general)
        if math.isfinite(mine) and math.isfinite(best):
            ratio = f"{best / mine:.2g}×"
            ratios.append(best / mine)
        elif math.isfinite(mine):
            ratio = f"> {limit / mine:.0f}×"
        elif math.isfinite(best):
            ratio = f"< {best / limit:.2g}×"
            unproven += 1
        else:
            ratio = "–"
            unproven += 1
        proven = [r["objective"] for r in general if r["status"] == "optimal"]
        agree = ("–" if ours["status"] != "optimal" or not proven else
                 "yes" if all(math.isclose(ours["objective"], v, rel_tol=1e-5)
                              for v in proven) else "NO")
        lines.append(
            f"| {instance} | {ours['n']} | {ours['tankers']} | {ours['classes']} | {order} "
            f"| {objective} | {_cell(ours, limit)} | {_cell(group['highs'], limit)} "
            f"| {_cell(group['cpsat'], limit)} | {ratio} | {agree} |")
    if ratios:
        ratios.sort()
        median = ratios[len(ratios) // 2]
        lines += ["", f"Summary: {len(keys)} cases; `bnb` proved the optimum in "
                  f"{len(keys) - unproven}; where both `bnb` and a general solver proved it "
                  f"({len(ratios)}), the ratio's median is {median:.1f}× and its range "
                  f"{ratios[0]:.2g}×–{ratios[-1]:.2g}×."]
    lines += ["", "In these orders `bnb`'s bounds are matchings of the remaining receivers and, "
              "for `classes`, the DP over where each class ends; capacity enters them only "
              "through the queue passes the fixed receivers occupy, while the LP relaxation "
              "HiGHS starts from holds it for every pass. Where capacity binds, and for "
              "`mean_fuel`, HiGHS is the faster exact method here; without capacity the free "
              "order is `lap`'s (milliseconds, `results/special/`)."]
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    raise SystemExit(main())
