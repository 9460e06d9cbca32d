"""Simulation wall time and agreement with the plan, up to 1,000 receivers and 8 tankers.

Run from the repository root::

    python benchmarks/sim.py [--step 0.5] [-o results/sim/benchmark.md]

Plans: the paper scenario with the mean-fuel optimum (HiGHS), a 200-receiver wave instance
with the greedy Algorithm 1 (4 tankers) and ``wave`` 1,000 receivers, 8 tankers, seed 3 with
the fixed-order total-time optimum (bnb). Each simulation is timed end to end (engine,
levels, separation) on one core; also one run of the paper scenario with a forced docking
failure and re-plan. Writes a Markdown note.
"""

from __future__ import annotations

import argparse
import math
import platform
import time
from pathlib import Path

import numpy as np

from aar_opt.generate import generate
from aar_opt.options import SolveOptions
from aar_opt.sim import FUEL_TOL_KG, parse_failure, simulate
from aar_opt.slots import build_problem
from aar_opt.solvers.run import solve


def _plan(family: str, n: int, k: int, solver: str, options: SolveOptions, seed: int = 0):
    instance = generate(family, n, k, seed=seed).instance
    problem = build_problem(instance)
    run = solve(problem, solver, options)
    if not run.result.status.has_schedule:
        raise SystemExit(f"{instance.name}: {solver} {run.result.status} {run.result.message}")
    return instance, run.result.schedule(problem)


def _row(label: str, instance, schedule, step: float, failures=()) -> dict:
    started = time.perf_counter()
    result = simulate(instance, schedule, step_s=step, failures=failures)
    wall = time.perf_counter() - started
    errors = np.array([r.fuel_error_kg for r in result.receivers if r.met_slot])
    moves = {1: 0, 2: 0}
    for e in result.log:
        if e.event == "move_up":
            end = next(x for x in result.log if x.receiver == e.receiver
                       and x.time_s >= e.time_s and x.event == "reach_point")
            moves[round(math.dist(e.position_m, end.position_m) /
                        result.tracks.queue_spacing_m)] += 1
    return {
        "case": label, "receivers": instance.n_receivers, "tankers": instance.n_tankers,
        "simulated_s": float(result.times_s[-1]), "samples": len(result.times_s),
        "events": len(result.log), "wall_s": wall,
        "met": sum(r.met_slot for r in result.receivers),
        "refuelled": sum(r.refuelled for r in result.receivers),
        "fuel_err_max_kg": float(np.abs(errors).max()) if errors.size else float("nan"),
        "fuel_err_median_kg": float(np.median(np.abs(errors))) if errors.size else float("nan"),
        "within_tol": int((np.abs(errors) <= FUEL_TOL_KG).sum()),
        "sep_m": result.separation.distance_m, "offset_m": instance.queue_offset_m,
        "area_sep_m": result.area_separation.distance_m,
        "levels": int(result.levels.level.max(initial=0)), "resolved": len(result.levels.resolved),
        "replans": len(result.replans), "moves": moves,
        "circles": sum(r.circles for r in result.receivers),
        "warnings": len(result.warnings),
    }


def main() -> None:
    """Time the simulations and write the note."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--step", type=float, default=0.5, help="sampling step (s)")
    parser.add_argument("-o", "--out", default="results/sim/benchmark.md")
    args = parser.parse_args()
    paper, paper_plan = _plan("paper", 11, 1, "highs", SolveOptions(objective="mean_fuel"))
    wave, wave_plan = _plan("wave", 200, 4, "greedy", SolveOptions())
    big, big_plan = _plan("wave", 1000, 8, "bnb", SolveOptions(order="fixed"), seed=3)
    failure = parse_failure(paper, paper_plan, paper.receivers.ids[paper_plan.receiver[2]])
    rows = [
        _row(f"{paper.name}, highs mean_fuel", paper, paper_plan, args.step),
        _row(f"{paper.name}, docking failure of "
             f"{paper.receivers.ids[failure[0]]} + highs re-plan", paper, paper_plan, args.step,
             [failure]),
        _row(f"{wave.name}, greedy", wave, wave_plan, args.step),
        _row(f"{big.name}, bnb total_time fixed order", big, big_plan, args.step),
    ]
    lines = [
        "# Simulation benchmark",
        "",
        f"Command: `python benchmarks/sim.py --step {args.step}`; machine: "
        f"{platform.machine()}, Python {platform.python_version()}, one process; wall time is "
        "engine + sampling + separation.",
        "",
        "| case | n | K | simulated s | samples | events | wall s | met slot | refuelled "
        "| max / median fuel error kg | within 1 kg | whole-flight sep m (offset) "
        "| refuelling-level sep m | cruise levels (pairs resolved) "
        "| re-plans | circles | move-ups by 1 / 2 | warnings |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['case']} | {r['receivers']} | {r['tankers']} | {r['simulated_s']:.0f} "
            f"| {r['samples']} | {r['events']} | {r['wall_s']:.2f} | {r['met']}/{r['receivers']} "
            f"| {r['refuelled']} | {r['fuel_err_max_kg']:.2g} / {r['fuel_err_median_kg']:.2g} "
            f"| {r['within_tol']} | {r['sep_m']:.1f} ({r['offset_m']:.0f}) "
            f"| {r['area_sep_m']:.1f} | {r['levels']} ({r['resolved']}) "
            f"| {r['replans']} | {r['circles']} "
            f"| {r['moves'][1]} / {r['moves'][2]} | {r['warnings']} |")
    lines += [
        "",
        f"Fuel error: simulated fuel at refuel start minus the plan's phi, over the receivers "
        f"that met their planned slot; tolerance {FUEL_TOL_KG:.0f} kg. Every receiver flies "
        "the route the model prices (approach to the gate, entry line, final turn) at one "
        "cruise speed and holds in whole circles for the hold phi prices, so the error is "
        "rounding. Whole-flight separation is the 3-D distance between any two aircraft "
        "(docked pairs and a receiver joining its own tanker excluded), with cruise levels "
        "given by receiver; the refuelling-level figure is among loiter circles, final turns "
        "and tankers. The docking-failure row re-plans, so its receivers moved by the re-plan "
        "do not count as meeting their planned slot.",
        "",
    ]
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
