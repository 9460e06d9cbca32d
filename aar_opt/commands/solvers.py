"""``aar-opt solvers [--json]``: every registered solver, available or not, with its features."""

from __future__ import annotations

import argparse
import json
from typing import Any

from aar_opt.solvers.registry import SOLVERS, get_solver


def solver_entry(name: str) -> dict[str, Any]:
    """Name, availability, version, features and (when not available) the install hint."""
    try:
        solver = get_solver(name)
    except ImportError as error:
        return {"name": name, "available": False, "version": None, "features": None,
                "install_hint": f"cannot import {SOLVERS[name]}: {error}"}
    available = solver.is_available()
    f = solver.features
    entry: dict[str, Any] = {
        "name": name,
        "available": available,
        "version": solver.version() if available else None,
        "features": {
            "exact": f.exact,
            "orders": sorted(str(o) for o in f.orders),
            "objectives": sorted(str(o) for o in f.objectives),
            "capacity": sorted(f.capacity),
            "sequencing": sorted(str(s) for s in f.sequencing),
            "capacity_form": sorted(str(c) for c in f.capacity_form),
            "relaxation": f.relaxation,
        },
    }
    if not available:
        entry["install_hint"] = solver.install_hint
    return entry


def register(subparsers: Any) -> None:
    """Add the ``solvers`` subcommand."""
    parser = subparsers.add_parser("solvers", help="list the registered solvers")
    parser.add_argument("--json", action="store_true", help="print a JSON list")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Print every registered solver."""
    entries = [solver_entry(name) for name in SOLVERS]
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
