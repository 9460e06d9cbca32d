"""``aar-opt solve INSTANCE [--solver NAME] [options] [-o SCHEDULE] [--json]``.

Without ``--solver`` the ``auto`` solver picks the exact method (``chosen``) and says why
(``reason``): in the JSON object, or on one stderr line without ``--json``.

The command is :func:`aar_opt.api.solve`: every schedule goes through the validator before
it is printed or written. Exit status 0 for a schedule or a proof of infeasibility, 1 for no
result (error, time limit without schedule, a solver that does not apply to the options: an
``error`` answer whose message says why), 2 for bad input.

With ``--time-limit`` the solve runs under the watchdog (:mod:`aar_opt.solvers.watchdog`): a
library that does not stop on its limit is killed past the limit plus 5 % and 1 s, and the
answer is ``time_limit_no_solution`` with the bound it had traced.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from aar_opt.options import (
    DEFAULT_GAP,
    CapacityForm,
    Objective,
    Order,
    Sequencing,
    SolveOptions,
)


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


def model_arguments(args: argparse.Namespace) -> dict[str, Any]:
    """The model's keyword arguments of :func:`aar_opt.api.solve` and :func:`aar_opt.api.export`
    from parsed arguments: objective, order, capacity and the row forms."""
    return {"objective": args.objective, "order": args.order, "capacity": not args.no_capacity,
            "sequencing": args.sequencing, "capacity_form": args.capacity_form}


def limit_arguments(args: argparse.Namespace) -> dict[str, Any]:
    """The limits' keyword arguments of :func:`aar_opt.api.solve`: time limit (s), threads,
    seed, gap."""
    return {"time_limit": args.time_limit, "threads": args.threads, "seed": args.seed,
            "gap": args.gap}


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


def run(args: argparse.Namespace) -> int:
    """Solve, validate, print (and write the schedule), through :func:`aar_opt.api.solve`."""
    from aar_opt.api import NotApplicableError, save_schedule, solve

    try:
        result = solve(args.instance, args.solver, **model_arguments(args),
                       **limit_arguments(args), watchdog=True)
    except NotApplicableError as refused:  # SPEC §9: no result, exit 1, the reason printed
        result = refused.result
    summary = result.to_dict()
    if args.output:
        if result.schedule is None:
            print(f"aar-opt: no schedule to write to {args.output} ({result.status})",
                  file=sys.stderr)
        else:
            save_schedule(result, args.output)
    if args.json:
        print(json.dumps(summary, indent=1))
    else:
        if summary["reason"]:
            print(f"aar-opt: {summary['solver']}: {summary['reason']}", file=sys.stderr)
        _print_human(summary)
    return 0 if result.has_result() else 1


def _print_human(summary: dict[str, Any]) -> None:
    def show(value: float | None) -> str:
        return "-" if value is None else f"{value:.6f}"

    print(f"{summary['instance']}: {summary['solver']} {summary['solver_version']} "
          f"-> {summary['status']}")
    print(f"  {summary['options']['objective']}: {show(summary['objective'])}  "
          f"bound {show(summary['bound'])}  gap {show(summary['gap'])}")
    print(f"  build {summary['build_s']:.3f} s, solve {summary['solve_s']:.3f} s, "
          f"nodes {summary['nodes']}")
    if summary["message"]:
        print(f"  {summary['message']}")
    for entry in summary["schedule"] or []:
        print(f"  {entry['receiver']:>8} {entry['tanker']} {entry['side']} pass "
              f"{entry['pass']:<3} t={entry['time_s']:.1f} s queue point {entry['queue_point']}")
