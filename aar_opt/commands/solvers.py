"""``aar-opt solvers [--check] [--json]``: every registered solver, available or not, with its
features.

Availability and versions come from the installed packages' metadata, without importing the
solver libraries; ``--check`` imports each library and asks it (whether a backend was built
in, the versions of bundled binaries).
"""

from __future__ import annotations

import argparse
import json
from importlib import metadata
from typing import Any

from aar_opt.solvers.base import Solver
from aar_opt.solvers.registry import SOLVERS, get_solver


def installed_versions(solver: Solver) -> str | None:
    """``"cvxpy 1.9.4, highspy 1.16.1"``: the installed versions of the packages ``solver`` needs.

    ``None`` when one of them is not installed; the aar-opt version for a built-in method.
    """
    if not solver.packages:
        return solver.version()
    try:
        return ", ".join(f"{package} {metadata.version(package)}" for package in solver.packages)
    except metadata.PackageNotFoundError:
        return None


def solver_entry(name: str, check: bool = False) -> dict[str, Any]:
    """Name, availability, version, features, where its anytime trace comes from
    (``trace_source``: callbacks, log or end) and (when not available) the install hint.

    Parameters
    ----------
    name : str
        A registered solver name.
    check : bool
        Import the solver's libraries and ask them (slower) instead of reading package metadata.
    """
    try:
        solver = get_solver(name)
    except ImportError as error:
        return {"name": name, "available": False, "version": None, "features": None,
                "trace_source": None, "install_hint": f"cannot import {SOLVERS[name]}: {error}"}
    if check:
        available = solver.is_available()
        version = solver.version() if available else None
    else:
        version = installed_versions(solver)
        available = version is not None
    f = solver.features
    entry: dict[str, Any] = {
        "name": name,
        "available": available,
        "version": version,
        "features": {
            "exact": f.exact,
            "orders": sorted(str(o) for o in f.orders),
            "objectives": sorted(str(o) for o in f.objectives),
            "capacity": sorted(f.capacity),
            "sequencing": sorted(str(s) for s in f.sequencing),
            "capacity_form": sorted(str(c) for c in f.capacity_form),
            "relaxation": f.relaxation,
        },
        "trace_source": solver.trace_source,
    }
    if not available:
        entry["install_hint"] = solver.install_hint
    return entry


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
