"""``aar-opt demo [-o DIR]``: the paper's scenario solved by every solver, checked and reported.

Exit status 0 when every applicable run returned a valid schedule, 1 otherwise.
"""

from __future__ import annotations

import argparse
from typing import Any

from aar_opt.demo import DEFAULT_OUTPUT, run_demo


def register(subparsers: Any) -> None:
    """Add the ``demo`` subcommand."""
    parser = subparsers.add_parser(
        "demo",
        description="Generate the paper's scenario (11 receivers, one tanker), solve it with "
        "every registered solver and the greedy and random baselines, validate every "
        "schedule, and write a report with a Fig. 9-style plot.")
    parser.add_argument("-o", "--output", default=str(DEFAULT_OUTPUT), metavar="DIR",
                        help=f"output folder (default {DEFAULT_OUTPUT})")
    parser.add_argument("--jobs", type=int, default=None,
                        help="runs in parallel (default: the CPU count)")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run the demo and print one line per method and the report path."""
    if args.jobs is not None and args.jobs < 1:
        raise ValueError(f"--jobs {args.jobs} must be >= 1")
    result = run_demo(args.output, jobs=args.jobs)
    for record in result.records:
        value = "-" if record.objective is None else f"{record.objective:.6g}"
        setting = f"{record.order}, capacity {'on' if record.capacity else 'off'}"
        print(f"{record.solver:>14} {record.objective_kind:<11} seed {record.seed} "
              f"{setting:<20} {record.status:<22} {value:>12} valid={record.valid}")
    for solver, reason in result.unavailable.items():
        print(f"{solver:>14} unavailable: {reason}")
    print(f"report written to {result.report}")
    return 0 if result.all_valid else 1
