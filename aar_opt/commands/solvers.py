"""``aar-opt solvers [--check] [--json]``: every registered solver, available or not, with its
features.

Availability and versions come from the installed packages' metadata, without importing the
solver libraries; ``--check`` imports each library and asks it (whether a backend was built
in, the versions of bundled binaries).
"""

from __future__ import annotations

import argparse
import json
from typing import Any

from aar_opt.solvers.registry import SOLVERS, solver_entry


def register(subparsers: Any) -> None:
    """Add the ``solvers`` subcommand."""
    parser = subparsers.add_parser("solvers")
    parser.add_argument("--json", action="store_true", help="print a JSON list")
    parser.add_argument("--check", action="store_true",
                        help="import each solver library and ask it (backends built in, "
                        "versions of bundled binaries) instead of reading package metadata")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Print every registered solver."""
    entries = [solver_entry(name, args.check) for name in SOLVERS]
    if args.json:
        print(json.dumps(entries, indent=1))
        return 0
    for e in entries:
        if e["available"]:
            f = e["features"]
            kind = "relaxation" if f["relaxation"] else "exact" if f["exact"] else "heuristic"
            print(f"{e['name']:<14} {kind:<10} orders={','.join(f['orders']):<20} "
                  f"capacity={'/'.join('on' if c else 'off' for c in f['capacity']):<7} "
                  f"{e['version']}")
        else:
            print(f"{e['name']:<14} not available: {e['install_hint']}")
    return 0
