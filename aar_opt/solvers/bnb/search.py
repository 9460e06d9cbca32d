"""Assembly of one branch-and-bound run, and the ``bnb`` solver.

:class:`Search` picks the modules of the order mode: the fixed order's brancher and
dominance, or the ``classes`` / ``free`` brancher with its list of node bounds
(:func:`open_order_bounds`); it runs the phases of the mode's plan (:mod:`.plan`), then the
search the plan names (the depth-first tree, or for the ``free`` order with capacity and a
sum objective the branch-and-bound on the root's LP, :mod:`.lp_tree`).

The result is ``optimal`` only when the search finished within ``options.gap``; on the time
limit the best schedule (``feasible``) or ``time_limit_no_solution`` comes back with the
proven bound (the larger of the root's and the least over the unexplored nodes). Its
``extra.phases`` lists each phase of the plan and the search: name, seconds, the bound it
gave (None: none), the new incumbents it found, the pairs it banned, and its outcome (done,
out of time, or skipped and why: :class:`~aar_opt.solvers.bnb.plan.PhaseRecord`).
"""

from __future__ import annotations

import math
import time

import numpy as np

from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.pair_objective import objective_of_pairs
from aar_opt.slots import Problem
from aar_opt.solvers.base import (
    BuiltInSolver,
    Features,
    SolveResult,
    Status,
    no_schedule,
    relative_gap,
)
from aar_opt.solvers.bnb.bans import counting_bans, sequence_bans
from aar_opt.solvers.bnb.exact_chain import ClassSetChain
from aar_opt.solvers.bnb.fixed_dominance import FixedDominance
from aar_opt.solvers.bnb.fixed_order import FixedOrder
from aar_opt.solvers.bnb.heuristics import greedy, warm_start
from aar_opt.solvers.bnb.lp_tree import LpTree
from aar_opt.solvers.bnb.occupancy import Occupancy
from aar_opt.solvers.bnb.open_order import ClassLayout, NodeBound, OpenOrder
from aar_opt.solvers.bnb.open_root import OpenRoot
from aar_opt.solvers.bnb.plan import (
    DONE,
    OUT_OF_TIME,
    PARAMS,
    Found,
    Params,
    Phase,
    PhaseRecord,
    Root,
    Skip,
    plan_for,
    run_phases,
)
from aar_opt.solvers.bnb.remaining_matching import RemainingMatching
from aar_opt.solvers.bnb.tables import Tables, build_tables
from aar_opt.solvers.bnb.tree import Incumbent, TreeSearch
from aar_opt.solvers.bnb.virtual_sweep import VirtualSweep
from aar_opt.solvers.trace import TraceRecorder

GAP_RTOL = 1e-9  # relative rounding allowed on the gap test of an optimal result
GAP_ATOL = 1e-12  # absolute rounding allowed on it (a zero gap option)


def open_order_bounds(problem: Problem, options: SolveOptions, tables: Tables,
                      state: Occupancy, layout: ClassLayout) -> list[NodeBound]:
    """The node bounds of ``classes`` / ``free``, cheapest and most often decisive first."""
    bounds: list[NodeBound] = []
    if options.order is Order.CLASSES:
        if options.objective in (Objective.TOTAL_TIME, Objective.MAKESPAN):
            bounds.append(VirtualSweep(problem, options, tables, state, layout))
        bounds.append(ClassSetChain(tables, state, layout))
    bounds.append(RemainingMatching(problem, tables, state, layout))
    return bounds


class Search:
    """One branch-and-bound run: tables, occupancy, incumbent, the mode's bounds, its plan's
    phases (:attr:`records` once run), the search."""

    def __init__(self, problem: Problem, options: SolveOptions, params: Params = PARAMS
                 ) -> None:
        self.problem, self.options, self.params = problem, options, params
        self.tables = build_tables(problem, options)
        self.state = Occupancy(self.tables, options.capacity)
        self.best = Incumbent(options.gap)
        self.plan = plan_for(options.order, options.capacity, options.objective, params)
        self.root = Root()
        self.fixed: FixedOrder | None = None
        self.open_root: OpenRoot | None = None
        self.records = run_phases(self.plan, self.plan.build, self.phases(), self.root,
                                  self.best, self.state, time.perf_counter(), math.inf)
        if options.order is Order.FIXED:
            self.fixed = FixedOrder(problem, options, self.tables, self.state, self.best,
                                    params)
            dominance = FixedDominance(problem, self.tables, self.state, self.fixed.order)
            self.tree: TreeSearch | LpTree = TreeSearch(self.tables, self.state, self.best,
                                                        self.fixed, dominance)
        else:
            layout = ClassLayout(problem, options, self.tables)
            bounds = open_order_bounds(problem, options, self.tables, self.state, layout)
            self.open = OpenOrder(self.tables, self.state, self.best, layout, bounds)
            self.open_root = OpenRoot(problem, options, self.tables, self.state, self.best,
                                      layout, params)
            self.root.bounds = list(bounds)
            self.tree = TreeSearch(self.tables, self.state, self.best, self.open)

    @property
    def nodes(self) -> int:
        """Nodes explored, a warm start's included."""
        return self.root.nodes + self.tree.nodes

    @property
    def timed_out(self) -> bool:
        """True when the tree stopped on the deadline."""
        return self.tree.timed_out

    def open_bound(self) -> float:
        """Least bound over the unexplored nodes (see :meth:`TreeSearch.open_bound`)."""
        return self.tree.open_bound()

    def phases(self) -> dict[str, Phase]:
        """Every phase this run's mode may take, by the plan's name of it."""
        phases: dict[str, Phase] = {"capacity bans": self.capacity_bans,
                                    "greedy": self.greedy, "warm start": self.warm_start}
        if self.fixed is not None:
            fixed = self.fixed
            phases.update({"assignment": fixed.assignment,
                           "priced sequence": fixed.priced_sequence,
                           "cost-to-go": fixed.cost_to_go,
                           "bucket lagrangian": fixed.bucket_lagrangian})
        if self.open_root is not None:
            r = self.open_root
            phases.update({"assignment": r.assignment,
                           "mended assignment": r.mended_assignment,
                           "root chain": r.root_chain,
                           "beam chain": r.beam_chain, "root ascent": r.root_ascent,
                           "class branching": r.class_branching, "classes LP": r.classes_lp,
                           "free LP": r.free_lp, "chain ascent": r.chain_ascent,
                           "LP bans": r.lp_bans, "threshold": r.threshold,
                           "level proof": r.level_proof})
        return phases

    def capacity_bans(self, root: Root, stop: float) -> Found:
        """Phase: the pairs capacity rules out in every order (:func:`.counting_bans`) and,
        in the fixed order, in its sequence (:func:`.sequence_bans`)."""
        alive = counting_bans(self.problem, self.tables, self.state.alive())
        if self.options.order is Order.FIXED:
            alive = sequence_bans(self.problem, self.tables, self.problem.sequence.tolist(),
                                  alive)
        return Found(bans=~alive)

    def greedy(self, root: Root, stop: float) -> Found:
        """Phase: the greedy's schedule (:func:`.incumbent.greedy`) as an incumbent."""
        greedy(self.problem, self.tables, self.state, self.best)
        return Found()

    def warm_start(self, root: Root, stop: float) -> Found | Skip:
        """Phase: the fixed order's search until ``stop``, its best schedule offered
        (skipped where the free order's LP tree searches: it finds its own incumbents)."""
        if self.options.order is Order.FREE and root.found.prices is not None:
            return Skip("the LP tree finds its own incumbents")
        return Found(nodes=warm_start(self.problem, self.options, stop, self.best,
                                      self._warm_search))

    def run(self, deadline: float) -> float:
        """The plan's phases, then the search until done or past ``deadline``
        (perf_counter s); returns the root bound."""
        started = time.perf_counter()
        limit_s = max(0.0, deadline - started)
        if self.open_root is not None:
            for bound in self.root.bounds:
                bound.deadline = deadline
            self.open_root.deadline, self.open_root.limit_s = deadline, limit_s
        self.records += run_phases(self.plan, self.plan.steps, self.phases(), self.root,
                                   self.best, self.state, started, limit_s, self.tree.on_bound)
        root = self.root
        name = "depth-first"
        if self.fixed is not None:
            self.fixed.use(root)
        else:
            self.open.use(root)
            prices = root.found.prices
            if self.plan.search == "LP tree" and prices is not None:
                lp_tree = LpTree(self.tables, self.state, self.best, prices.lp, root.floor)
                lp_tree.on_bound = self.tree.on_bound
                self.tree, name = lp_tree, "LP tree"
        now, before = time.perf_counter(), self.best.improvements
        value = self.tree.run(deadline)
        self.records.append(PhaseRecord(name, time.perf_counter() - now, value,
                                        self.best.improvements - before, 0,
                                        OUT_OF_TIME if self.timed_out else DONE))
        return value

    def _warm_search(self, problem: Problem, options: SolveOptions) -> Search:
        """The fixed-order search of a warm start, telling this search's trace of its
        incumbents as it finds them (each is a schedule of this problem too)."""
        warm = Search(problem, options, self.params)
        warm.best.on_improve = self.best.on_improve
        return warm

    def trace(self, recorder: TraceRecorder, sign: float) -> None:
        """Tell ``recorder`` each new incumbent, the root's bound as the phases raise it, and
        the tree's bound samples; ``sign`` turns the internal (minimised) values into the
        objective's sense."""
        self.best.on_improve = recorder.guarded(lambda value: recorder.incumbent(sign * value))
        self.tree.on_bound = recorder.guarded(lambda bound: recorder.bound(sign * bound))


class BranchAndBound(BuiltInSolver):
    """Exact depth-first branch-and-bound (see :mod:`aar_opt.solvers.bnb`); its trace holds
    every incumbent the heuristics and the tree find and samples of the open bound."""

    name = "bnb"
    features = Features(exact=True)
    trace_source = "callbacks"

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        """Branch and bound within ``options.time_limit_s`` (wall seconds, the build's
        included)."""
        started = time.perf_counter()
        objective = options.objective
        sign = -1.0 if objective.maximise else 1.0
        counts = np.diff(problem.pairs.start)
        if problem.n_receivers == 0 or np.any(counts == 0):
            ids = problem.instance.receivers.ids
            lacking = ", ".join(ids[int(i)] for i in np.flatnonzero(counts == 0))
            return no_schedule(self.name, self.version(), Status.INFEASIBLE, options,
                               f"receivers without an allowed slot: {lacking}" if lacking
                               else "no receivers", build_s=time.perf_counter() - started,
                               nodes=0)
        search = Search(problem, options)
        built = time.perf_counter()
        recorder = TraceRecorder(objective.maximise)
        if options.trace:
            search.trace(recorder, sign)
        # the build counts against the limit: ``aar-opt solve`` kills a solve past it (with 5 %
        # and 1 s to spare), and at 5,000 x 32 the tables and capacity bans take 10-30 s
        root = search.run(started + options.time_limit_s)
        finished = time.perf_counter()
        if search.timed_out:  # both are valid: the root's and the open nodes' least bound
            bound = max(root, search.open_bound())
        else:
            bound = min(search.best.value, search.best.gap_floor)
        extra = {"root_bound": sign * root, "timed_out": search.timed_out,
                 "phases": [record.to_dict(sign) for record in search.records]}
        if search.best.pairs is None:
            status = Status.TIME_LIMIT_NO_SOLUTION if search.timed_out else Status.INFEASIBLE
            return no_schedule(
                self.name, self.version(), status, options,
                "time limit before a schedule" if search.timed_out else
                "search exhausted: no schedule meets every constraint",
                bound=sign * bound if search.timed_out else math.nan,
                build_s=built - started, solve_s=finished - built, nodes=search.nodes,
                extra=extra).traced(recorder)
        slot = np.empty(problem.n_receivers, dtype=np.int64)
        chosen = np.asarray(search.best.pairs, dtype=np.int64)
        slot[problem.pairs.receiver[chosen]] = problem.pairs.slot[chosen]
        value = objective_of_pairs(problem, objective, chosen)
        proven = sign * bound
        optimal = (not search.timed_out
                   and relative_gap(value, proven) <= options.gap * (1 + GAP_RTOL) + GAP_ATOL)
        return SolveResult(
            solver=self.name, solver_version=self.version(),
            status=Status.OPTIMAL if optimal else Status.FEASIBLE, options=options,
            objective=value, bound=proven, build_s=built - started,
            solve_s=finished - built, nodes=search.nodes, slot=slot,
            message="" if optimal else "time limit", extra=extra,
        ).traced(recorder)
