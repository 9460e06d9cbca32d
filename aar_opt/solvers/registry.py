"""The explicit solver registry: name → "module:Class". Adding a solver adds one line here.

Modules are imported on first use, so listing the solvers does not import every solver
library; a solver whose library is missing is still listed, with its install hint.
"""

from __future__ import annotations

import importlib
from functools import cache
from importlib import metadata
from typing import Any

from aar_opt.solvers.base import Solver

SOLVERS: dict[str, str] = {
    "auto": "aar_opt.solvers.auto:AutoSolver",
    "highs": "aar_opt.solvers.highs:HighsSolver",
    "highs-lp": "aar_opt.solvers.relaxation:HighsLp",
    "pulp-cbc": "aar_opt.solvers.pulp_milp:PulpCbc",
    "pulp-highs": "aar_opt.solvers.pulp_milp:PulpHighs",
    "cvxpy-highs": "aar_opt.solvers.cvxpy_milp:CvxpyHighs",
    "ortools-scip": "aar_opt.solvers.ortools_mip:OrtoolsScip",
    "ortools-cbc": "aar_opt.solvers.ortools_mip:OrtoolsCbc",
    "scip": "aar_opt.solvers.scip:ScipSolver",
    "gurobi": "aar_opt.solvers.commercial.gurobi:GurobiSolver",
    "xpress": "aar_opt.solvers.commercial.xpress:XpressSolver",
    "cplex": "aar_opt.solvers.commercial.cplex:CplexSolver",
    "cpsat": "aar_opt.solvers.cpsat:CpSatSolver",
    "bnb": "aar_opt.solvers.bnb:BranchAndBound",
    "dp": "aar_opt.solvers.dp:DynamicProgram",
    "lap": "aar_opt.solvers.assignment:LinearAssignment",
    "greedy": "aar_opt.solvers.greedy:Greedy",
    "random": "aar_opt.solvers.random_assign:RandomAssignment",
}


@cache
def get_solver(name: str) -> Solver:
    """The solver registered under ``name``; ``ValueError`` listing the valid names otherwise."""
    if name not in SOLVERS:
        raise ValueError(f"unknown solver {name!r}; valid names: {', '.join(SOLVERS)}")
    module_name, class_name = SOLVERS[name].split(":")
    solver: Solver = getattr(importlib.import_module(module_name), class_name)()
    return solver


def solver_names() -> list[str]:
    """All registered solver names, in registry order."""
    return list(SOLVERS)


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
