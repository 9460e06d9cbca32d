"""``aar-opt solve INSTANCE [--solver NAME] [options] [-o SCHEDULE] [--json]``.

Without ``--solver`` the ``auto`` solver picks the exact method (``chosen``) and says why
(``reason``): in the JSON object, or on one stderr line without ``--json``.

Every schedule goes through the validator before it is printed or written. Exit status 0 for
a schedule or a proof of infeasibility, 1 for no result (error, time limit without schedule),
2 for bad input.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

from aar_opt.options import (
    DEFAULT_GAP,
    CapacityForm,
    Objective,
    Order,
    Sequencing,
    SolveOptions,
)

if TYPE_CHECKING:  # the solver stack is imported by ``run`` only: ``export`` shares the options
    from aar_opt.solvers.run import CheckedRun


def add_model_options(parser: argparse.ArgumentParser) -> None:
    """The options shared by ``solve`` and ``export``: objective, order, capacity, limits."""
    parser.add_argument("--objective", choices=[o.value for o in Objective],
                        default=Objective.TOTAL_TIME.value)
    parser.add_argument("--order", choices=[o.value for o in Order], default=Order.FIXED.value)
    parser.add_argument("--no-capacity", action="store_true",
                        help="drop the queue capacity constraint C4")
    parser.add_argument("--sequencing", choices=[s.value for s in Sequencing],
                        default=Sequencing.DISAGGREGATED.value,
                        help="linear form of the sequencing constraints in the MILP")
    parser.add_argument("--capacity-form", choices=[c.value for c in CapacityForm],
                        default=SolveOptions().capacity_form.value,
                        help="linear form of the queue capacity constraints in the MILP")
    parser.add_argument("--time-limit", type=float, default=None, metavar="S",
                        help="wall seconds for the solve (default: none)")
    parser.add_argument("--threads", type=int, default=1, metavar="N")
    parser.add_argument("--seed", type=int, default=0, metavar="S")
    parser.add_argument("--gap", type=float, default=DEFAULT_GAP, metavar="G",
                        help=f"relative optimality gap (default {DEFAULT_GAP:g})")


def options_from_args(args: argparse.Namespace) -> SolveOptions:
    """The :class:`SolveOptions` of parsed arguments (``ValueError`` on a bad value)."""
    return SolveOptions(
        objective=Objective(args.objective), order=Order(args.order),
        capacity=not args.no_capacity, sequencing=Sequencing(args.sequencing),
        capacity_form=CapacityForm(args.capacity_form),
        time_limit_s=math.inf if args.time_limit is None else args.time_limit,
        threads=args.threads, seed=args.seed, gap=args.gap,
    )


def register(subparsers: Any) -> None:
    """Add the ``solve`` subcommand."""
    parser = subparsers.add_parser("solve")
    parser.add_argument("instance", help="instance JSON file")
    parser.add_argument("--solver", default="auto",
                        help="solver name (see `aar-opt solvers`; default auto: the exact "
                        "method the benchmarks show fastest for the case)")
    add_model_options(parser)
    parser.add_argument("-o", "--output", metavar="SCHEDULE",
                        help="write the schedule JSON here")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.set_defaults(func=run)


def _number(value: float) -> float | None:
    return float(value) if math.isfinite(value) else None


def run_summary(run: CheckedRun, instance_name: str) -> dict[str, Any]:
    """The ``solve --json`` object: status, objective, bound, gap, times, schedule, objectives."""
    result = run.result
    return {
        "instance": instance_name,
        "solver": result.solver,
        "solver_version": result.solver_version,
        "chosen": result.extra.get("chosen", result.solver),
        "reason": result.extra.get("reason"),
        "status": str(result.status),
        "objective": _number(result.objective),
        "bound": _number(result.bound),
        "gap": _number(result.gap),
        "build_s": result.build_s,
        "solve_s": result.solve_s,
        "nodes": result.nodes,
        "options": result.options.to_dict(),
        "message": result.message,
    }


def run(args: argparse.Namespace) -> int:
    """Solve, validate, print (and write the schedule)."""
    from aar_opt.instance_format import load_instance
    from aar_opt.schedule import schedule_to_dict
    from aar_opt.slots import build_problem
    from aar_opt.solvers.base import Status
    from aar_opt.solvers.run import solve

    instance = load_instance(args.instance)
    options = options_from_args(args)
    problem = build_problem(instance)
    checked = solve(problem, args.solver, options)
    result, validation = checked.result, checked.validation
    summary = run_summary(checked, instance.name)
    document: dict[str, Any] | None = None
    # a schedule the validator rejected (status error) is neither printed nor written
    accepted = validation is not None and result.status.has_schedule
    schedule = result.schedule(problem) if accepted else None
    if validation is not None and schedule is not None:
        objectives = validation.objectives.to_dict() if validation.objectives else {}
        document = schedule_to_dict(instance, schedule, validation.time_s,
                                    validation.queue_points, objectives)
        summary["schedule"] = document["assignments"]
        summary["objectives"] = document["objectives"]
    else:
        summary["schedule"] = None
        summary["objectives"] = None
    if args.output:
        if document is None:
            print(f"aar-opt: no schedule to write to {args.output} ({result.status})",
                  file=sys.stderr)
        else:
            Path(args.output).write_text(json.dumps(document, indent=1) + "\n")
    if args.json:
        print(json.dumps(summary, indent=1))
    else:
        if summary["reason"]:
            print(f"aar-opt: {summary['solver']}: {summary['reason']}", file=sys.stderr)
        _print_human(summary, options)
    found = result.status.has_schedule or result.status in (Status.INFEASIBLE, Status.BOUND)
    return 0 if found else 1


def _print_human(summary: dict[str, Any], options: SolveOptions) -> None:
    def show(value: float | None) -> str:
        return "-" if value is None else f"{value:.6f}"

    print(f"{summary['instance']}: {summary['solver']} {summary['solver_version']} "
          f"-> {summary['status']}")
    print(f"  {options.objective}: {show(summary['objective'])}  bound {show(summary['bound'])}"
          f"  gap {show(summary['gap'])}")
    print(f"  build {summary['build_s']:.3f} s, solve {summary['solve_s']:.3f} s, "
          f"nodes {summary['nodes']}")
    if summary["message"]:
        print(f"  {summary['message']}")
    for entry in summary["schedule"] or []:
        print(f"  {entry['receiver']:>8} {entry['tanker']} {entry['side']} pass "
              f"{entry['pass']:<3} t={entry['time_s']:.1f} s queue point {entry['queue_point']}")
