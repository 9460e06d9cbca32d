"""Simulation wall time: the paper scenario and a 200-receiver ``wave`` instance.

Run from the repository root::

    python benchmarks/sim.py [--step 0.5] [-o results/sim/benchmark.md]

Plans: the paper scenario with the mean-fuel optimum (HiGHS), the wave instance with the
greedy Algorithm 1 (4 tankers). Each simulation is timed end to end (engine, sampling,
separation) on one core; also one run of the paper scenario with a forced docking failure
and re-plan. Writes a Markdown note.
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


def _plan(family: str, n: int, k: int, solver: str, options: SolveOptions):
    instance = generate(family, n, k, seed=0).instance
    problem = build_problem(instance)
    run = solve(problem, solver, options)
    if not run.result.status.has_schedule:
        raise SystemExit(f"{instance.name}: {solver} {run.result.status} {run.result.message}")
    return instance, run.result.schedule(problem)


def _row(label: str, instance, schedule, step: float, failures=()) -> dict:
    started = time.perf_counter()
    result = simulate(instance, schedule, step_s=step, failures=failures)
    wall = time.perf_counter() - started
    errors = np.array([r.fuel_error_kg for r in result.receivers if r.refuelled])
    moves = {1: 0, 2: 0}
    for e in result.log:
        if e.event == "move_up":
            end = next(x for x in result.log if x.receiver == e.receiver
                       and x.time_s >= e.time_s and x.event == "reach_point")
            moves[round(math.dist(e.position_m, end.position_m) /
                        result.tracks.queue_spacing_m)] += 1
    return {
        "case": label, "receivers": instance.n_receivers, "tankers": instance.n_tankers,
        "simulated_s": float(result.samples.time_s[-1]), "samples": len(result.samples.time_s),
        "events": len(result.log), "wall_s": wall,
        "met": sum(r.met_slot for r in result.receivers),
        "refuelled": sum(r.refuelled for r in result.receivers),
        "fuel_err_max_kg": float(np.abs(errors).max()) if errors.size else float("nan"),
        "fuel_err_median_kg": float(np.median(np.abs(errors))) if errors.size else float("nan"),
        "within_tol": int((np.abs(errors) <= FUEL_TOL_KG).sum()),
        "sep_m": result.separation.distance_m, "offset_m": instance.queue_offset_m,
        "receiver_sep_m": result.receiver_separation.distance_m,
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
    failure = parse_failure(paper, paper_plan, paper.receivers.ids[paper_plan.receiver[2]])
    rows = [
        _row(f"{paper.name}, highs mean_fuel", paper, paper_plan, args.step),
        _row(f"{paper.name}, docking failure of "
             f"{paper.receivers.ids[failure[0]]} + highs re-plan", paper, paper_plan, args.step,
             [failure]),
        _row(f"{wave.name}, greedy", wave, wave_plan, args.step),
    ]
    lines = [
        "# Simulation benchmark",
        "",
        f"Command: `python benchmarks/sim.py --step {args.step}`; machine: "
        f"{platform.machine()}, Python {platform.python_version()}, one process; wall time is "
        "engine + sampling + separation.",
        "",
        "| case | n | K | simulated s | samples | events | wall s | met slot | refuelled "
        "| max / median fuel error kg | within tol | area sep m (offset) | receiver sep m "
        "| re-plans | circles | move-ups by 1 / 2 | warnings |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['case']} | {r['receivers']} | {r['tankers']} | {r['simulated_s']:.0f} "
            f"| {r['samples']} | {r['events']} | {r['wall_s']:.2f} | {r['met']}/{r['receivers']} "
            f"| {r['refuelled']} | {r['fuel_err_max_kg']:.1f} / {r['fuel_err_median_kg']:.1f} "
            f"| {r['within_tol']} | {r['sep_m']:.0f} ({r['offset_m']:.0f}) "
            f"| {r['receiver_sep_m']:.0f} | {r['replans']} | {r['circles']} "
            f"| {r['moves'][1]} / {r['moves'][2]} | {r['warnings']} |")
    lines += [
        "",
        f"Fuel error: simulated fuel at refuel start minus the plan's phi; tolerance "
        f"{FUEL_TOL_KG:.0f} kg. Receivers that hold fly via the queue gate and the departure "
        "lane instead of straight to the rendezvous point; a short hold cannot absorb that "
        "detour by flying slower, so the detour is paid in cruise fuel (the largest errors "
        "are receivers holding under three minutes). Area separation is among waiting and "
        "lane receivers and the tankers (docked pairs and a receiver joining its own tanker "
        "excluded); receiver separation includes the cruise and the flight home, which the "
        "plan does not deconflict. Warnings: queue overflow past the last point (a re-plan "
        "that relaxed capacity) and slots reused by a re-plan.",
        "",
    ]
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
