"""OR-Tools CP-SAT with its own natural model of SPEC §5.

The model:

- one Boolean ``x[e]`` per allowed pair e = (i, s); exactly one per receiver (C1), at most
  one per slot (C2);
- an integer time variable ``t[i] = sum_e T[e] x[e]`` per receiver (C3 only; also for
  ``makespan``), in **ticks** of ``1 / ticks_per_unit`` s;
- sequencing C3 as linear inequalities on those times: ``fixed`` — ``t[a] <= t[b]`` for
  consecutive receivers of the sequence; ``classes`` — one boundary variable ``b[c]`` per class
  boundary with ``t[i] <= b[c] <= t[j]`` for i of class c and j of class c + 1; ``free`` —
  none;
- capacity C4: for each slot q of a queue, the literals of the pairs of that queue whose
  receiver would be holding just before ``tau_q`` (``ebar < tau_q <= tau_e``) sum to at most m;
- the objective as integer coefficients per pair (``total_time``, ``weighted_time``,
  ``mean_fuel`` as the fuel sum), or a bottleneck variable ``z`` (``min_fuel``: max z with
  ``z <= phi_i``; ``makespan``: min z with ``z >= t_i``).

**Scaling.** CP-SAT needs integers. Seconds and kilograms are scaled by ``ticks_per_unit``
(default :data:`TICKS_PER_UNIT` = 10**6: microseconds and milligrams) and rounded to the
nearest integer; the scale is divided by 10 until the largest objective value fits
:data:`MAX_OBJECTIVE_TICKS`. Slot times for the time variables are rounded the same way, then
nudged up by whole ticks where needed so that slot times more than ``TIME_TOL_S`` apart stay in
the same strict order (times within ``TIME_TOL_S`` of the first of a group share one value,
as the validator treats them as simultaneous): sequencing is exact whatever the scale.

The reported objective is recomputed in true units from the chosen pairs. The bound is CP-SAT's
scaled bound converted back with the worst rounding error of the coefficients, so it stays
valid for the true problem. Rounding can make the optimum of the scaled model differ from the
true optimum, so a proven scaled optimum is reported ``optimal`` only when the true objective is
within ``options.gap`` of the converted bound, and ``feasible`` otherwise.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    from ortools.sat.python import cp_model

from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.pair_objective import objective_of_pairs, pair_values
from aar_opt.slots import TIME_TOL_S, Problem
from aar_opt.solvers.base import (
    Features,
    SolveResult,
    Status,
    library_limit_s,
    no_schedule,
    relative_gap,
)
from aar_opt.solvers.trace import TraceRecorder

logger = logging.getLogger(__name__)

TICKS_PER_UNIT = 10**6
MAX_OBJECTIVE_TICKS = 2**53
BOUND_RTOL = 1e-12  # float noise allowed on top of options.gap when calling a result optimal
LINEARIZATION_LEVEL = 2  # CP-SAT's LP relaxation includes the at-most-one rows

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


@dataclass(frozen=True, slots=True, eq=False)
class CpSatModel:
    """A built CP-SAT model and what is needed to read its solution back.

    ``model`` is the ``cp_model.CpModel`` (``model.export_to_file(path)`` writes its
    protobuf); ``literal_index`` the proto index of ``x[e]`` for each allowed pair e;
    ``ticks_per_unit`` the scale of times (ticks per s) and fuel (ticks per kg);
    ``bound_shift`` the worst rounding error of the objective in ticks, subtracted from
    CP-SAT's bound (a minimisation's lower bound, a maximisation's upper bound) to keep it
    valid in true units; ``bound_divisor`` converts the corrected bound to the objective's
    units (``ticks_per_unit``, times n for ``mean_fuel``).
    """

    model: cp_model.CpModel
    literal_index: IntArray
    objective: Objective
    ticks_per_unit: int
    bound_shift: float
    bound_divisor: float

    def true_bound(self, scaled_bound: float) -> float:
        """A bound in the objective's units, valid for the unscaled problem."""
        value = (scaled_bound - self.bound_shift) / self.bound_divisor
        towards = math.inf if self.objective.maximise else -math.inf
        return math.nextafter(value, towards)


def choose_scale(problem: Problem, objective: Objective, ticks_per_unit: int) -> int:
    """``ticks_per_unit`` divided by 10 until the largest objective value fits in ticks."""
    values = np.abs(pair_values(problem, objective))
    if objective in (Objective.MIN_FUEL, Objective.MAKESPAN):
        total = float(values.max(initial=0.0))
    else:  # a sum over receivers of one value each
        largest = np.zeros(problem.n_receivers)
        np.maximum.at(largest, problem.pairs.receiver, values)
        total = float(largest.sum())
    scale = int(ticks_per_unit)
    while scale > 1 and total * scale > MAX_OBJECTIVE_TICKS:
        scale //= 10
    return scale


def slot_ticks(time_s: FloatArray, ticks_per_unit: int) -> IntArray:
    """Integer slot times (ticks) in the same order as ``time_s`` (see the module docstring)."""
    order = np.argsort(time_s, kind="stable")
    ticks = np.empty(len(time_s), dtype=np.int64)
    group_start, previous = -math.inf, -(2**62)
    for k in order:
        t = float(time_s[k])
        if t - group_start > TIME_TOL_S:
            group_start = t
            previous = max(int(round(t * ticks_per_unit)), previous + 1)
        ticks[k] = previous
    return ticks


def _holding_pairs(problem: Problem) -> tuple[IntArray, IntArray]:
    """(pair e, queue slot q) for every pair whose receiver holds just before ``tau_q``.

    Pair e of queue Q holds just before slot q of Q when ``ebar_e < tau_q - TIME_TOL_S``
    and ``tau_q <= tau_e`` (the validator's C4 test).
    """
    pairs, slots, tracks = problem.pairs, problem.slots, problem.tracks
    slot = pairs.slot
    holds = pairs.time_s > pairs.latest_s + TIME_TOL_S
    e = np.flatnonzero(holds)
    tanker, side, last = slots.tanker[slot[e]], slots.side[slot[e]], slots.passes[slot[e]]
    period = tracks.period_s[tanker]
    base = tracks.phase_s[tanker] + side * period / 2
    first = np.maximum(np.floor((pairs.latest_s[e] - base) / period).astype(np.int64), 0)
    count = np.maximum(last - first + 1, 0)
    pair = np.repeat(e, count)
    offsets = np.cumsum(count) - count
    passes = np.arange(len(pair), dtype=np.int64) - np.repeat(offsets, count) + np.repeat(
        first, count)
    q = slots.index(slots.tanker[slot[pair]], slots.side[slot[pair]], passes)
    keep = (q >= 0) & (pairs.latest_s[pair] < slots.time_s[q] - TIME_TOL_S)
    return pair[keep], q[keep]


def build_cpsat_model(
    problem: Problem, options: SolveOptions, ticks_per_unit: int = TICKS_PER_UNIT
) -> CpSatModel:
    """Build the CP-SAT model of ``problem`` under ``options`` (see the module docstring).

    ``ticks_per_unit`` is the nominal scale (ticks per second and per kilogram).
    """
    from ortools.sat.python import cp_model

    objective = options.objective
    pairs, n = problem.pairs, problem.n_receivers
    n_pairs = len(pairs)
    scale = choose_scale(problem, objective, ticks_per_unit)
    model = cp_model.CpModel()
    model.name = f"aar-opt {problem.instance.name} {objective} {options.order}"
    x = [model.new_bool_var(f"x{e}") for e in range(n_pairs)]
    literal_index = np.array([v.index for v in x], dtype=np.int64)
    starts = pairs.start.tolist()
    for i in range(n):
        model.add_exactly_one(x[starts[i]:starts[i + 1]])
    by_slot = np.argsort(pairs.slot, kind="stable")
    slot_sorted = pairs.slot[by_slot]
    cuts = np.flatnonzero(np.diff(slot_sorted)) + 1
    for group in np.split(by_slot, cuts):
        if len(group) > 1:
            model.add_at_most_one([x[e] for e in group.tolist()])

    ticks = slot_ticks(problem.slots.time_s, scale)[pairs.slot]
    needs_time = options.order is not Order.FREE or objective is Objective.MAKESPAN
    t: list[cp_model.IntVar] = []
    if needs_time:
        for i in range(n):
            lo, hi = starts[i], starts[i + 1]
            domain = sorted(set(ticks[lo:hi].tolist())) or [0]
            var = model.new_int_var_from_domain(cp_model.Domain.from_values(domain), f"t{i}")
            if hi > lo:
                model.add(var == cp_model.LinearExpr.weighted_sum(x[lo:hi], ticks[lo:hi].tolist()))
            t.append(var)
    _add_sequencing(model, problem, options.order, t, ticks)
    if options.capacity:
        pair, q = _holding_pairs(problem)
        order = np.argsort(q, kind="stable")
        pair, q = pair[order], q[order]
        m = problem.instance.queue_points_per_side
        for group in np.split(pair, np.flatnonzero(np.diff(q)) + 1):
            if len(group) > m:
                model.add(cp_model.LinearExpr.sum([x[e] for e in group.tolist()]) <= m)

    values = pair_values(problem, objective)
    bound_shift, divisor = _add_objective(model, problem, objective, x, t, values, ticks, scale)
    return CpSatModel(model=model, literal_index=literal_index, objective=objective,
                      ticks_per_unit=scale, bound_shift=bound_shift, bound_divisor=divisor)


def _add_sequencing(
    model: cp_model.CpModel, problem: Problem, order: Order, t: list[cp_model.IntVar],
    ticks: IntArray,
) -> None:
    if order is Order.FIXED:
        seq = problem.sequence.tolist()
        for a, b in zip(seq[:-1], seq[1:], strict=True):
            model.add(t[a] <= t[b])
    elif order is Order.CLASSES:
        lo, hi = int(ticks.min(initial=0)), int(ticks.max(initial=0))
        rank = problem.class_rank
        for c in range(int(rank.max(initial=0))):
            boundary = model.new_int_var(lo, hi, f"b{c}")
            for i in np.flatnonzero(rank == c).tolist():
                model.add(t[i] <= boundary)
            for j in np.flatnonzero(rank == c + 1).tolist():
                model.add(t[j] >= boundary)


def _add_objective(
    model: cp_model.CpModel, problem: Problem, objective: Objective, x: list[cp_model.IntVar],
    t: list[cp_model.IntVar],
    values: FloatArray, ticks: IntArray, scale: int,
) -> tuple[float, float]:
    """Set the objective; returns (bound shift in ticks, divisor to true units)."""
    from ortools.sat.python import cp_model

    pairs, n = problem.pairs, problem.n_receivers
    if objective is Objective.MAKESPAN:
        error = ticks - values * scale
        z = model.new_int_var(int(ticks.min(initial=0)), int(ticks.max(initial=0)), "z")
        for var in t:
            model.add(z >= var)
        model.minimize(z)
        return float(error.max(initial=0.0)), float(scale)
    coef = np.rint(values * scale).astype(np.int64)
    error = coef - values * scale
    if objective is Objective.MIN_FUEL:
        z = model.new_int_var(int(coef.min(initial=0)), int(coef.max(initial=0)), "z")
        starts = pairs.start.tolist()
        for i in range(n):
            lo, hi = starts[i], starts[i + 1]
            model.add(z <= cp_model.LinearExpr.weighted_sum(x[lo:hi], coef[lo:hi].tolist()))
        model.maximize(z)
        return float(error.min(initial=0.0)), float(scale)
    expression = cp_model.LinearExpr.weighted_sum(x, coef.tolist())
    nonempty = pairs.start[1:] > pairs.start[:-1]
    heads = pairs.start[:-1][nonempty]
    if objective is Objective.MEAN_FUEL:
        model.maximize(expression)
        worst = np.minimum.reduceat(error, heads) if len(error) else error
        return float(worst.sum()), float(scale) * n
    model.minimize(expression)
    worst = np.maximum.reduceat(error, heads) if len(error) else error
    return float(worst.sum()), float(scale)


def unknown_bound(built: CpSatModel, scaled_bound: float) -> float:
    """The bound of a solve that ended without a solution (status ``UNKNOWN``), in true units;
    NaN where CP-SAT has none. Stopped before it bounded anything (in presolve, say), CP-SAT
    reports 0, the field's default, which for a maximisation of fuel would claim no schedule
    reaches 0 kg: 0 and infinities count as no bound."""
    if scaled_bound == 0.0 or not math.isfinite(scaled_bound):
        return math.nan
    return built.true_bound(scaled_bound)


def chosen_pairs(problem: Problem, built: CpSatModel, solution: Any) -> IntArray:
    """The pair of each receiver (receivers in instance order) in a CP-SAT solution vector."""
    values = np.asarray(solution, dtype=np.int64)
    chosen = np.flatnonzero(values[built.literal_index] > 0)
    pair_of = np.empty(problem.n_receivers, dtype=np.int64)
    pair_of[problem.pairs.receiver[chosen]] = chosen
    return pair_of


def trace_cpsat(solver: Any, problem: Problem, built: CpSatModel,
                recorder: TraceRecorder) -> Any:
    """Connect ``recorder`` to a CP-SAT solve: the solution callback to return (pass it to
    ``solver.solve``) records each incumbent in true units (recomputed from its pairs) with
    the bound then; ``solver.best_bound_callback`` records the bound as it moves. Bounds are
    converted with :meth:`CpSatModel.true_bound`, so they hold for the unscaled problem."""
    from ortools.sat.python import cp_model

    objective = built.objective

    def incumbent(callback: Any) -> None:
        pairs = chosen_pairs(problem, built, callback.response_proto.solution)
        scaled = float(callback.best_objective_bound)
        recorder.incumbent(objective_of_pairs(problem, objective, pairs),
                           built.true_bound(scaled) if math.isfinite(scaled) else math.nan)

    def on_bound(scaled: float) -> None:
        if math.isfinite(scaled):
            recorder.bound(built.true_bound(scaled))

    report = recorder.guarded(incumbent)

    class Incumbents(cp_model.CpSolverSolutionCallback):
        def on_solution_callback(self) -> None:
            report(self)

    solver.best_bound_callback = recorder.guarded(on_bound)
    return Incumbents()


class CpSatSolver:
    """OR-Tools CP-SAT on the model of :func:`build_cpsat_model`.

    Options map to CP-SAT parameters: ``time_limit_s`` → ``max_time_in_seconds``, ``threads``
    → ``num_workers``, ``seed`` → ``random_seed``, ``gap`` → ``relative_gap_limit``;
    ``nodes`` reports ``num_branches``. The sequencing form does not apply: C3 is stated on the
    time variables.
    """

    name = "cpsat"
    features = Features(exact=True)
    trace_source = "callbacks"
    install_hint = "pip install ortools"
    packages = ("ortools",)

    def __init__(self, ticks_per_unit: int = TICKS_PER_UNIT) -> None:
        self.ticks_per_unit = ticks_per_unit

    def is_available(self) -> bool:
        """True when ``ortools`` imports."""
        try:
            import ortools.sat.python.cp_model  # noqa: F401
        except ImportError:
            return False
        return True

    def version(self) -> str:
        """The OR-Tools version."""
        from importlib.metadata import version

        return version("ortools")

    def supports(self, problem: Problem, options: SolveOptions) -> str | None:
        """CP-SAT takes every problem the features cover."""
        return None

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        """Build and solve; the objective is recomputed in true units, the bound kept valid."""
        from ortools.sat.python import cp_model

        version = self.version()
        started = time.perf_counter()
        built = build_cpsat_model(problem, options, self.ticks_per_unit)
        build_s = time.perf_counter() - started
        solver = cp_model.CpSolver()
        params = solver.parameters
        limit = library_limit_s(options, build_s)
        if limit is not None:
            params.max_time_in_seconds = limit
        params.num_workers = options.threads
        params.random_seed = options.seed
        params.relative_gap_limit = options.gap
        # without the at-most-one rows in its LP a lone worker cannot close the free order
        # (an assignment problem with an integral LP) in 20 s even at 11 receivers
        params.linearization_level = LINEARIZATION_LEVEL
        started = time.perf_counter()
        recorder = TraceRecorder(options.objective.maximise)
        code = solver.solve(built.model, trace_cpsat(solver, problem, built, recorder)
                            if options.trace else None)
        solve_s = time.perf_counter() - started
        return self._result(solver, code, problem, options, built, version,
                            build_s, solve_s).traced(recorder)

    def _result(self, solver: Any, code: Any, problem: Problem, options: SolveOptions,
                built: CpSatModel, version: str, build_s: float, solve_s: float) -> SolveResult:
        """The result of a finished solve (status ``code``), in true units."""
        from ortools.sat.python import cp_model

        nodes = int(solver.num_branches)
        extra = {"ticks_per_unit": built.ticks_per_unit, "cpsat_status": solver.status_name(code)}
        common: dict[str, Any] = {"build_s": build_s, "solve_s": solve_s, "nodes": nodes,
                                  "extra": extra}
        if code == cp_model.INFEASIBLE:
            return no_schedule(self.name, version, Status.INFEASIBLE, options, **common)
        if code not in (cp_model.OPTIMAL, cp_model.FEASIBLE):
            if code == cp_model.UNKNOWN:
                bound = unknown_bound(built, float(solver.best_objective_bound))
                return no_schedule(self.name, version, Status.TIME_LIMIT_NO_SOLUTION, options,
                                   "no solution within the limit", bound=bound, **common)
            return no_schedule(self.name, version, Status.ERROR, options,
                               f"CP-SAT status {solver.status_name(code)}", **common)
        pair_of = chosen_pairs(problem, built, solver.response_proto.solution)
        slot = np.asarray(problem.pairs.slot[pair_of], dtype=np.int64)
        value = objective_of_pairs(problem, options.objective, pair_of)
        bound = built.true_bound(float(solver.best_objective_bound))
        bound = max(bound, value) if options.objective.maximise else min(bound, value)
        status = Status.FEASIBLE
        if code == cp_model.OPTIMAL and relative_gap(value, bound) <= options.gap + BOUND_RTOL:
            status = Status.OPTIMAL
        extra["scaled_objective"] = float(solver.objective_value)
        return SolveResult(solver=self.name, solver_version=version, status=status,
                           options=options, objective=value, bound=bound, slot=slot,
                           message="" if status is Status.OPTIMAL or code != cp_model.OPTIMAL
                           else "scaled model optimal; rounding leaves a gap in true units",
                           **common)
