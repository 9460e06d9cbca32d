"""``aar-opt simulate INSTANCE SCHEDULE``: fly a schedule and report it against the plan."""

from __future__ import annotations

import argparse
import json
import math
from typing import Any

from aar_opt.api import simulate
from aar_opt.sim import DEFAULT_STEP_S, write_trajectories


def register(subparsers: Any) -> None:
    """Add the ``simulate`` subcommand."""
    parser = subparsers.add_parser(
        "simulate",
        description="Fly SCHEDULE on INSTANCE: per receiver slot timing and fuel against the "
        "plan, minimum separation over the whole flight, optional docking failures "
        "with re-planning.")
    parser.add_argument("instance", help="instance JSON")
    parser.add_argument("schedule", help="schedule JSON (aar-opt/schedule@1)")
    parser.add_argument("--json", action="store_true", help="print the report as JSON")
    parser.add_argument("--step", type=float, default=DEFAULT_STEP_S, metavar="S",
                        help=f"sampling step in seconds (default {DEFAULT_STEP_S})")
    parser.add_argument("--trajectories", metavar="FILE",
                        help="write sampled trajectories (.npz arrays, else CSV)")
    parser.add_argument("--plot", metavar="FILE", help="draw the tracks (paper Fig. 10)")
    parser.add_argument("--fail-docking", nargs="+", default=[], metavar="RECEIVER:SLOT",
                        help="make docking fail: RECEIVER (its planned slot) or "
                        "RECEIVER:TANKER-SIDE-PASS, e.g. R3:T1-A-2")
    parser.add_argument("--solver", default="highs",
                        help="solver for re-planning after a failure (default highs)")
    parser.set_defaults(func=run)


def _fmt(value: float | None, digits: int = 1) -> str:
    return "-" if value is None or not math.isfinite(value) else f"{value:.{digits}f}"


def _print_summary(report: dict[str, Any]) -> None:
    print(f"instance {report['instance']}: simulated {report['duration_s']:.0f} s "
          f"at {report['step_s']} s steps in {report['wall_s']:.2f} s wall")
    print(f"{'receiver':<10}{'met':>5}{'err s':>9}{'fuel kg':>10}{'plan kg':>10}"
          f"{'diff kg':>9}{'point':>7}{'circles':>8}  note")
    for r in report["receivers"]:
        print(f"{r['receiver']:<10}{'yes' if r['met_slot'] else 'NO':>5}"
              f"{_fmt(r['time_error_s'], 2):>9}{_fmt(r['fuel_at_refuel_kg']):>10}"
              f"{_fmt(r['planned_fuel_kg']):>10}{_fmt(r['fuel_error_kg']):>9}"
              f"{r['entry_queue_point']:>7}{r['loiter_circles']:>8}  {r['reason'] or ''}")
    pair = report["min_separation_pair"]
    print(f"min separation, whole flight {_fmt(report['min_separation_m'])} m "
          f"({' / '.join(pair) if pair else '-'} at {_fmt(report['min_separation_time_s'])} s), "
          f"offset {report['offset_m']} m: {'ok' if report['separation_ok'] else 'BELOW'}")
    apair = report["refuelling_level_min_separation_pair"]
    print(f"min separation at the refuelling level "
          f"{_fmt(report['refuelling_level_min_separation_m'])} m "
          f"({' / '.join(apair) if apair else '-'})")
    levels = report["levels"]
    print(f"cruise levels: {levels['count']}, {levels['spacing_m']} m apart; "
          f"{len(levels['resolved_pairs'])} pairs separated by level")
    ix = report["indexes"]
    print(f"fuel at refuel start of the {_fmt(ix['met'], 0)} receivers on their planned slot: "
          f"min {_fmt(ix['flown_min_fuel_kg'])} kg, mean {_fmt(ix['flown_mean_fuel_kg'])} kg "
          f"(plan {_fmt(ix['planned_min_fuel_kg'])} / {_fmt(ix['planned_mean_fuel_kg'])}); "
          f"all met their slots: {'yes' if report['all_met_slot'] else 'NO'}")
    for replan in report["replans"]:
        print(f"re-plan at {replan['time_s']:.1f} s after {replan['receiver']}: "
              f"{replan['cause']}; {replan['solver']} {replan['status']}"
              f"{': ' + replan['message'] if replan['message'] else ''}; "
              f"extra time {replan['extra_time_s']:.1f} s, "
              f"fuel change {replan['fuel_change_kg']:+.1f} kg")
        for lost in replan["not_refuellable"]:
            print(f"  not refuellable: {lost['receiver']}: {lost['reason']}")
    for text in report["plan_violations"]:
        print(f"plan violation: {text}")
    for text in report["warnings"]:
        print(f"warning: {text}")


def run(args: argparse.Namespace) -> int:
    """Simulate; exit 0 when every receiver was refuelled, 1 when some was not."""
    result = simulate(args.instance, args.schedule, step_s=args.step,
                      fail_docking=args.fail_docking, solver=args.solver)
    if args.trajectories:
        write_trajectories(result, args.trajectories)
    if args.plot:
        from aar_opt.sim.figures import plot_tracks

        plot_tracks(result, args.plot)
    report = result.to_dict()
    if args.json:
        print(json.dumps(report, indent=1))
    else:
        _print_summary(report)
    return 0 if all(r["refuelled"] for r in report["receivers"]) else 1
