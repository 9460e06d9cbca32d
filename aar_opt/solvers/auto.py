"""``auto``: the default solver, the exact method the project's own benchmarks show fastest.

The rule is :data:`RULES`, one row per (order modes, capacity, objectives, receivers) with
the solver it picks and the benchmark report it was read from. The first row that matches a
case names the preferred method; when that method refuses the case (its features or its
``supports``) or is not installed, the next exact method in :data:`FALLBACK`, then in
registry order, that takes it is run instead, so ``auto`` takes every problem some exact
solver takes. The result is the chosen solver's own (status, objective, bound, nodes,
version) under the name ``auto``, with ``chosen`` and ``reason`` in its ``extra``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.base import BuiltInSolver, Features, Solver, SolveResult
from aar_opt.solvers.registry import get_solver, solver_names

# the objectives the benchmark reports below measured; the other two are not measured
MEASURED = frozenset({Objective.TOTAL_TIME, Objective.MEAN_FUEL, Objective.MIN_FUEL})
UNMEASURED = frozenset(Objective) - MEASURED
# no report found a size past which another method overtakes the one a row names
ANY_SIZE = (0, math.inf)
SPECIAL = "results/special/report.md"
BNB_FIXED = "results/bnb/report.md"
BNB_ORDERS = "results/bnb_orders/report.md"


@dataclass(frozen=True, slots=True)
class Rule:
    """One row of the rule: the cases it covers and the solver it picks.

    ``receivers`` is the half-open range [low, high) of receiver counts; ``source`` the
    benchmark report the row was read from (``None`` when no report measured the case);
    ``evidence`` what that report shows, or why this method without a measurement.
    """

    orders: frozenset[Order]
    capacity: bool
    objectives: frozenset[Objective]
    receivers: tuple[float, float]
    solver: str
    source: str | None
    evidence: str

    def matches(self, options: SolveOptions, n_receivers: int) -> bool:
        """True when the row covers (order, capacity, objective, size) of the case."""
        low, high = self.receivers
        return (options.order in self.orders and options.capacity == self.capacity
                and options.objective in self.objectives and low <= n_receivers < high)


def _rule(orders: set[Order], capacity: bool, objectives: frozenset[Objective], solver: str,
          source: str | None, evidence: str) -> Rule:
    return Rule(frozenset(orders), capacity, objectives, ANY_SIZE, solver, source, evidence)


FIXED, CLASSES, FREE = Order.FIXED, Order.CLASSES, Order.FREE
RULES: tuple[Rule, ...] = (
    _rule({FIXED}, False, MEASURED, "dp", SPECIAL,
          "proved every case, 11 to 2,000 receivers, 21.6x-1,441x faster than HiGHS and "
          "CP-SAT wherever they proved it; 100,000 receivers in 1.5-2.2 s"),
    _rule({FIXED}, False, UNMEASURED, "dp", None,
          "not measured for this objective; dp is exact for it and the fastest measured "
          f"method for the other objectives in this setting ({SPECIAL})"),
    _rule({FREE}, False, MEASURED, "lap", SPECIAL,
          "proved every case, 11 to 2,000 receivers, 11.1x-4,783x faster than HiGHS and "
          "CP-SAT wherever they proved it"),
    _rule({FREE}, False, UNMEASURED, "lap", None,
          "not measured for this objective; lap is exact for it and the fastest measured "
          f"method for the other objectives in this setting ({SPECIAL})"),
    _rule({FIXED}, True, MEASURED, "bnb", BNB_FIXED,
          "6.7x-157x faster than the best of HiGHS and CP-SAT on the wave cases both "
          "proved, over 21x-316x on those only bnb proved in 20 s (100 and 200 receivers); "
          "proves all three objectives at 1,000 receivers; fastest exact method on every "
          "family in results/reference/report.md"),
    _rule({FIXED}, True, UNMEASURED, "bnb", None,
          "not measured for this objective; bnb is exact for it and the fastest measured "
          f"method for the other objectives in this setting ({BNB_FIXED})"),
    _rule({CLASSES, FREE}, True, MEASURED, "bnb", BNB_ORDERS,
          "proved all 78 paper and medium cases in 20 s (HiGHS or CP-SAT 73); 12.3x "
          "(stream) to 23x (paper) faster than the best of HiGHS and CP-SAT (shifted "
          "geometric mean per family, >9.86x over all), and slower on no case (least "
          "1.06x)"),
    _rule({CLASSES, FREE}, True, UNMEASURED, "bnb", None,
          "not measured for this objective; bnb is exact for it, as for the measured "
          f"objectives in this setting ({BNB_ORDERS})"),
    _rule({CLASSES}, False, MEASURED, "bnb", BNB_ORDERS,
          "its exact class chain proved all 39 cases, 13.5x (stream) to >261x (wave) faster "
          "than HiGHS (shifted geometric mean per family, >49.2x over all), which proved 35"),
    _rule({CLASSES}, False, UNMEASURED, "bnb", None,
          "not measured for this objective; bnb is exact for it and the fastest measured "
          f"method for the other objectives in this setting ({BNB_ORDERS})"),
)

# after the rule's choice, the exact methods tried in turn (then the rest of the registry)
FALLBACK = ("bnb", "highs", "cpsat")


@dataclass(frozen=True, slots=True)
class Choice:
    """The solver ``auto`` runs for a case (``None`` when no exact method takes it) and why."""

    solver: str | None
    reason: str


def rule_for(options: SolveOptions, n_receivers: int,
             rules: tuple[Rule, ...] | None = None) -> Rule | None:
    """The first row of ``rules`` (default :data:`RULES`) covering the case, or ``None``."""
    table = RULES if rules is None else rules
    return next((rule for rule in table if rule.matches(options, n_receivers)), None)


def _refusal(name: str, problem: Problem, options: SolveOptions) -> str | None:
    """Why the registered exact solver ``name`` cannot run the case; ``None`` when it can."""
    try:
        solver: Solver = get_solver(name)
    except ImportError as error:
        return f"cannot be imported ({error})"
    if not solver.is_available():
        return f"is not installed ({solver.install_hint})"
    return solver.features.refusal(options) or solver.supports(problem, options)


def _exact(name: str) -> bool:
    """True for a registered exact solver other than ``auto`` (unimportable ones included)."""
    if name == AutoSolver.name:
        return False
    try:
        return get_solver(name).features.exact
    except ImportError:
        return True


def _case(options: SolveOptions, n_receivers: int) -> str:
    return (f"{options.order} order, capacity {'on' if options.capacity else 'off'}, "
            f"{options.objective}, {n_receivers} receivers")


def choose(problem: Problem, options: SolveOptions,
           rules: tuple[Rule, ...] | None = None) -> Choice:
    """The exact method ``auto`` runs for (problem, options) under ``rules`` (default
    :data:`RULES`), with the reason in words."""
    n = problem.n_receivers
    rule = rule_for(options, n, rules)
    preferred = [] if rule is None else [rule.solver]
    candidates = [name for name in dict.fromkeys([*preferred, *FALLBACK, *solver_names()])
                  if _exact(name)]
    refused: list[str] = []
    for name in candidates:
        refusal = _refusal(name, problem, options)
        if refusal is None:
            break
        refused.append(f"{name}: {refusal}")
    else:
        return Choice(None, f"{_case(options, n)}: no exact method applies ("
                      + "; ".join(refused) + ")")
    if rule is not None and name == rule.solver:
        cited = f" ({rule.source})" if rule.source else ""
        return Choice(name, f"{_case(options, n)} -> {name}: {rule.evidence}{cited}")
    why = ("no rule covers this case" if rule is None
           else f"the rule's {rule.solver} does not apply ({refused[0]})")
    return Choice(name, f"{_case(options, n)} -> {name}: the next exact method that applies; "
                  f"{why}")


class AutoSolver(BuiltInSolver):
    """Runs the exact method :func:`choose` picks; reports its result as ``auto``."""

    name = "auto"
    features = Features(exact=True)
    trace_source = "end"  # its own; the chosen method's trace comes through (extra "chosen")

    def supports(self, problem: Problem, options: SolveOptions) -> str | None:
        """Refuses only when no registered exact method takes the case."""
        choice = choose(problem, options)
        return choice.reason if choice.solver is None else None

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        """Solve with the chosen method; its result keeps its status, bound, nodes, version."""
        choice = choose(problem, options)
        if choice.solver is None:
            raise ValueError(choice.reason)
        result = get_solver(choice.solver).solve(problem, options)
        return result.replace(solver=self.name, extra={
            **result.extra, "chosen": choice.solver, "reason": choice.reason})
