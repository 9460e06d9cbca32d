"""The explicit solver registry: name → "module:Class". Adding a solver adds one line here.

Modules are imported on first use, so listing the solvers does not import every solver
library; a solver whose library is missing is still listed, with its install hint.
"""

from __future__ import annotations

import importlib
from functools import cache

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
