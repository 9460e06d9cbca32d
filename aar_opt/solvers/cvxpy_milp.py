"""cvxpy front end of the canonical MILP, solved by HiGHS (``cvxpy-highs``).

The model is one ``cp.Variable(N)`` with its integer columns and column bounds as variable
attributes, and at most three vectorised constraints built from sparse constant matrices:
equality rows, rows with a finite upper bound, rows with a finite lower bound. cvxpy compiles
the problem (``get_problem_data``, counted into ``build_s``) before HiGHS runs
(``solve_via_data``, ``solve_s``). cvxpy reports values on a time limit even without an
incumbent, so the schedule is read only when HiGHS says it holds a primal solution.
"""

from __future__ import annotations

import importlib.util
import time
import warnings
from typing import Any

import numpy as np

from aar_opt.model import MilpModel, build_model
from aar_opt.options import SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.base import MILP_FEATURES, SolveResult, Status, library_limit_s
from aar_opt.solvers.highs import highs_version, new_highs
from aar_opt.solvers.milp_result import highs_status, milp_result, quiet_highs_banner

INSTALL_HINT = "pip install 'cvxpy>=1.5,<2' 'highspy>=1.7,<2'"


def cvxpy_problem(model: MilpModel) -> tuple[Any, Any]:
    """The model as a minimising ``cp.Problem`` on ``c @ x`` and its variable ``x``."""
    import cvxpy as cp

    integer = np.flatnonzero(model.integer)
    x = cp.Variable(len(model.c), name="x", integer=(integer,) if integer.size else False,
                    bounds=[model.col_lower, model.col_upper])
    lower, upper = model.row_lower, model.row_upper
    equal = lower == upper
    constraints = []
    for rows, build in (
        (equal, lambda a, r: a @ x == upper[r]),
        (~equal & np.isfinite(upper), lambda a, r: a @ x <= upper[r]),
        (~equal & np.isfinite(lower), lambda a, r: a @ x >= lower[r]),
    ):
        index = np.flatnonzero(rows)
        if index.size:
            constraints.append(build(model.A[index], index))
    return cp.Problem(cp.Minimize(model.c @ x), constraints), x


class CvxpyHighs:
    """The canonical MILP through cvxpy, solved by HiGHS."""

    name = "cvxpy-highs"
    features = MILP_FEATURES
    install_hint = INSTALL_HINT
    packages = ("cvxpy", "highspy")
    trace_source = "end"

    def is_available(self) -> bool:
        """True when cvxpy imports and lists HiGHS among its installed solvers."""
        if importlib.util.find_spec("cvxpy") is None:
            return False
        import cvxpy as cp

        return cp.HIGHS in cp.installed_solvers()

    def version(self) -> str:
        """cvxpy's version and highspy's."""
        import cvxpy as cp

        return f"cvxpy {cp.__version__}, HiGHS {highs_version()}"

    def supports(self, problem: Problem, options: SolveOptions) -> str | None:
        """Every problem and option set of the canonical model."""
        return None

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        """Build the canonical model, state it in cvxpy, compile it and let HiGHS solve it."""
        import cvxpy as cp

        version = self.version()
        started = time.perf_counter()
        model = build_model(problem, options)
        program, x = cvxpy_problem(model)
        compile_started = time.perf_counter()
        data, chain, inverse = program.get_problem_data(cp.HIGHS)
        compiled = time.perf_counter()
        build_s, compile_s = compiled - started, compiled - compile_started
        solver_options: dict[str, Any] = {"threads": options.threads,
                                          "random_seed": options.seed,
                                          "mip_rel_gap": options.gap}
        limit = library_limit_s(options, build_s)
        if limit is not None:
            solver_options["time_limit"] = float(limit)
        quiet_highs_banner()
        new_highs(options.threads)  # rebuilds HiGHS's process-wide scheduler if needed
        started = time.perf_counter()
        raw = chain.solve_via_data(program, data, False, False, solver_options)
        solve_s = time.perf_counter() - started
        info = raw["info"]
        status = highs_status(raw["model_status"], info.primal_solution_status == 2)
        extra: dict[str, Any] = {"highs_status": raw["model_status"], "compile_s": compile_s}
        values = None
        if status.has_schedule:
            with warnings.catch_warnings():
                # cvxpy says this of every incumbent HiGHS stops with on a limit.
                warnings.filterwarnings("ignore", message="Solution may be inaccurate",
                                        category=UserWarning)
                program.unpack_results(raw, chain, inverse)
            extra["cvxpy_status"] = program.status
            values = x.value
        return milp_result(
            solver=self.name, version=version, problem=problem, model=model, options=options,
            status=status, x=values, bound_cx=float(info.mip_dual_bound), build_s=build_s,
            solve_s=solve_s, nodes=int(info.mip_node_count),
            message=f"HiGHS: {raw['model_status']}" if status is Status.ERROR else "",
            extra=extra,
        )
