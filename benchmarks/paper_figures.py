"""The paper's Fig. 9 and Fig. 10 for the paper scenario, from simulations.

Fig. 9: the minimum and the mean fuel at refuel start (the paper's two indexes), measured in
the simulation, for seven random assignments in sequence order (solver ``random``, seeds
0-6), the greedy Algorithm 1 and the mean-fuel optimum (HiGHS). Fig. 10: the trajectories
flown under the optimal plan.

Run from the repository root::

    python benchmarks/paper_figures.py [-o results/paper]

Writes ``fig9_fuel_indexes.png``, ``fig10_trajectories.png`` and ``fig9.json`` (the numbers).
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np

from aar_opt.generate import generate
from aar_opt.options import SolveOptions
from aar_opt.report.plots import fuel_bars
from aar_opt.sim import simulate
from aar_opt.sim.figures import plot_tracks
from aar_opt.slots import build_problem
from aar_opt.solvers.run import solve


def main() -> None:
    """Solve, simulate and draw."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--out", default="results/paper", help="output folder")
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    instance = generate("paper", 11, 1, seed=0).instance
    problem = build_problem(instance)
    runs = [(f"random {seed}", "random", SolveOptions(seed=seed)) for seed in range(7)]
    runs += [("greedy", "greedy", SolveOptions()),
             ("optimal (mean fuel)", "highs", SolveOptions(objective="mean_fuel"))]
    rows = []
    optimal = None
    for label, solver, options in runs:
        run = solve(problem, solver, options)
        schedule = run.result.schedule(problem) if run.result.status.has_schedule else None
        if schedule is None or run.validation is None:
            raise SystemExit(f"{label}: {run.result.status} {run.result.message}")
        result = simulate(instance, schedule)
        fuel = np.array([r.fuel_at_refuel_kg for r in result.receivers])
        rows.append({
            "label": label, "solver": solver, "seed": options.seed,
            "objective": str(options.objective),
            "simulated_min_fuel_kg": float(fuel.min()),
            "simulated_mean_fuel_kg": float(fuel.mean()),
            "planned_min_fuel_kg": float(run.validation.fuel_kg.min()),
            "planned_mean_fuel_kg": float(run.validation.fuel_kg.mean()),
            "all_met_slot": result.all_met,
            "min_separation_m": result.separation.distance_m,
        })
        print(f"{label:<22} min {fuel.min():7.1f} kg  mean {fuel.mean():7.1f} kg  "
              f"(plan {run.validation.fuel_kg.min():7.1f} / {run.validation.fuel_kg.mean():7.1f})"
              f"  met {result.all_met}  separation {result.separation.distance_m:.0f} m")
        if solver == "highs":
            optimal = result
    fuel_bars([r["label"] for r in rows], [r["simulated_min_fuel_kg"] for r in rows],
              [r["simulated_mean_fuel_kg"] for r in rows], out / "fig9_fuel_indexes.png",
              f"Fuel at refuel start in simulation, {instance.name}")
    assert optimal is not None
    plot_tracks(optimal, out / "fig10_trajectories.png",
                title=f"Trajectories under the mean-fuel optimal plan, {instance.name}")
    (out / "fig9.json").write_text(json.dumps(
        {"instance": instance.name, "runs": [
            {k: (v if not isinstance(v, float) or math.isfinite(v) else None)
             for k, v in r.items()} for r in rows]}, indent=1) + "\n")


if __name__ == "__main__":
    main()
