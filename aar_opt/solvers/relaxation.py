"""``highs-lp``: the LP relaxation of the canonical MILP by HiGHS, a bound and no schedule.

It builds the same model as the MILP front ends (every order, objective, capacity and both
forms of C3 and C4), drops integrality and reports the LP optimum as ``bound`` in the
objective's own units and sense, with status ``bound``. An infeasible LP proves the MILP
infeasible. Reports show these runs in a section of their own: never solved, and failed only
when the run crashed or was killed.
"""

from __future__ import annotations

import time

from aar_opt.model import build_model
from aar_opt.options import SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.base import MILP_FEATURES, Features, SolveResult, Status, no_schedule
from aar_opt.solvers.highs import HighsBacked, solve_lp_relaxation

_STATUSES = {"Optimal": Status.BOUND, "Infeasible": Status.INFEASIBLE,
             "Time limit reached": Status.TIME_LIMIT_NO_SOLUTION}


class HighsLp(HighsBacked):
    """The canonical model's LP relaxation, solved by HiGHS."""

    name = "highs-lp"
    features = Features(exact=False, sequencing=MILP_FEATURES.sequencing,
                        capacity_form=MILP_FEATURES.capacity_form, relaxation=True)

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        """Build the model, solve its LP relaxation; the LP optimum is the bound (s or kg)."""
        started = time.perf_counter()
        model = build_model(problem, options)
        build_s = time.perf_counter() - started
        lp = solve_lp_relaxation(model, options)
        status = _STATUSES.get(lp.status, Status.ERROR)
        return no_schedule(
            self.name, self.version(), status, options,
            "" if status is not Status.ERROR else f"HiGHS LP ended with {lp.status}",
            bound=lp.objective, build_s=build_s, solve_s=lp.seconds,
            extra={"model": model.summary(), "lp_status": lp.status,
                   "iterations": lp.iterations})
