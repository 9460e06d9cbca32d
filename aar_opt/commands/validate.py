"""``aar-opt validate INSTANCE SCHEDULE [--order ...] [--no-capacity] [--json]``.

Exit status 0 when the schedule is valid, 1 when it is not (violations listed), 2 bad input.
"""

from __future__ import annotations

import argparse
import json
from typing import Any

from aar_opt.api import validate_schedule
from aar_opt.options import Order


def register(subparsers: Any) -> None:
    """Add the ``validate`` subcommand."""
    parser = subparsers.add_parser("validate")
    parser.add_argument("instance", help="instance JSON file")
    parser.add_argument("schedule", help="schedule JSON file")
    parser.add_argument("--order", choices=[o.value for o in Order], default="fixed")
    parser.add_argument("--no-capacity", action="store_true", help="do not check queue capacity")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Validate (:func:`aar_opt.api.validate_schedule`); print the verdict, violations and
    objectives."""
    result = validate_schedule(args.instance, args.schedule, args.order,
                               capacity=not args.no_capacity)
    if args.json:
        print(json.dumps(result.to_dict(), indent=1))
    else:
        print(f"{'valid' if result.valid else 'INVALID'}: {len(result.violations)} violations")
        for violation in result.violations:
            print(f"  [{violation.kind}] {violation.message}")
        if result.objectives is not None:
            for name, value in result.objectives.to_dict().items():
                print(f"  {name}: {value:.6g}")
    return 0 if result.valid else 1
