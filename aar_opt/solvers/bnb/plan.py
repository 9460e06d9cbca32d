"""The plan of a ``bnb`` run: for each order, capacity and objective kind, the phases before
the search in order, each with its budget, read from one :class:`Params`.

The capacity bans are made in the build, before the time limit runs (the search's tables
are built on the pairs they leave). Every later phase runs for at most its share of the
whole time limit from when it starts (and at most its seconds, where it has a cap); every
phase ends by ``1 - tree_share`` of the limit, so the search after them gets at least
``tree_share`` of it (and all the time the phases leave). A phase without a share is quick
(a heuristic, one assignment, a ban rule) and only kept to that end. Every phase but the
capacity bans and the greedy is skipped once the bound the phases found proves the
incumbent; some apply only where an earlier one found something (each phase's docstring
says where: :class:`~aar_opt.solvers.bnb.search.Search`,
:class:`~aar_opt.solvers.bnb.fixed_order.FixedOrder`,
:class:`~aar_opt.solvers.bnb.open_root.OpenRoot`).

Each phase returns what it found (:class:`Found`: a bound of every node, bans, a child
ranking, node bounds, and what later phases read), or why it does not apply to the run
(:class:`Skip`); :func:`run_phases` merges what it found into the run's :class:`Root`, which
the search then reads, and records every planned phase's outcome, time and result for
``extra.phases`` of the solve's result (:class:`PhaseRecord`), so that a run left unproven
says which phases ran out of time and which did not run, and why. Incumbents go to the
run's one incumbent.

Objective kinds: *time sum* (``total_time``, ``weighted_time``), *fuel sum*
(``mean_fuel``), *time bottleneck* (``makespan``), *fuel bottleneck* (``min_fuel``). With
the default parameters (``tests/test_bnb_plan.py`` checks this table against
:func:`plan_for`):

Each line: order, capacity, objective kinds: the phases in order (each with its most share
of the limit, and its cap in seconds where it has one); then the search.

- fixed, off, time sum / time bottleneck: greedy; then depth-first
- fixed, on, time sum / time bottleneck: capacity bans, greedy; then depth-first
- fixed, off, fuel sum: greedy, cost-to-go 0.25, bucket lagrangian 0.2; then depth-first
- fixed, on, fuel sum: capacity bans, greedy, assignment 0.05, priced sequence 0.4,
  cost-to-go 0.25, bucket lagrangian 0.2; then depth-first
- fixed, off, fuel bottleneck: greedy, bucket lagrangian 0.2; then depth-first
- fixed, on, fuel bottleneck: capacity bans, greedy, assignment 0.05, bucket lagrangian 0.2;
  then depth-first
- classes, off, all: greedy, root chain 0.75, beam chain 0.2, warm start 0.25 (10 s); then
  depth-first
- classes, on, time sum / fuel sum: capacity bans, greedy, assignment 0.05, root chain 0.5,
  beam chain 0.2, root ascent 0.95, class branching 0.9, classes LP 0.3, free LP 0.5,
  chain ascent 0.25, warm start 0.4, LP bans; then depth-first
- classes, on, time bottleneck / fuel bottleneck: capacity bans, greedy, assignment 0.05,
  root chain 0.5, beam chain 0.2, warm start 0.4, threshold 0.5, level proof 0.5; then
  depth-first
- free, off, all: greedy, assignment 0.05, mended assignment 0.25, warm start 0.25 (10 s);
  then depth-first
- free, on, time sum / fuel sum: capacity bans, greedy, assignment 0.05,
  mended assignment 0.25, free LP 0.5, warm start 0.25 (10 s); then LP tree
- free, on, time bottleneck / fuel bottleneck: capacity bans, greedy, assignment 0.05,
  mended assignment 0.25, threshold 0.5, warm start 0.25 (10 s); then depth-first

The free order's LP tree searches where the free LP was solved; where it was not, the
depth-first search does, after the warm start (which applies only then).

The phases on DPs over subsets of an instant's slots (priced sequence, cost-to-go, root
chain, beam chain) apply only where no instant holds more than
:data:`~.tables.SUBSET_SLOTS_MOST` slots (16 tankers passing together make 2^16 subsets).

The *assignment* (one least-cost or bottleneck assignment of the receivers to distinct
slots, without capacity) bounds every order with capacity on (the fixed order's time
objectives aside: the search's root, the earliest sweep, bounds them at once and closer),
right after the greedy's incumbent, so that a run has both within seconds whatever its
later phases manage: every
schedule of the fixed or classes order is one of the free order on the same pairs (SPEC §5:
the orders share the pairs, C1, C2, C4 and the objective; the order only adds the C3
rows), so a bound of the free order bounds them too (``tests/test_bnb_free_bound.py``
checks it against brute force and HiGHS). For ``classes`` it is the classes order's own
matching (:mod:`.remaining_matching`: later classes wait for the first one), for ``fixed``
the free order's.
"""

from __future__ import annotations

import dataclasses
import enum
import math
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from aar_opt.options import Objective, Order
from aar_opt.solvers.bnb.subgradient import AscentRule
from aar_opt.solvers.bnb.tables import INF, BoolArray

if TYPE_CHECKING:
    from aar_opt.solvers.bnb.bucket_lagrangian import Lagrangian
    from aar_opt.solvers.bnb.capacity_lp import CapacityPrices
    from aar_opt.solvers.bnb.chain_ascent import Ascent
    from aar_opt.solvers.bnb.exact_chain import ClassSetChain
    from aar_opt.solvers.bnb.occupancy import Occupancy
    from aar_opt.solvers.bnb.open_order import NodeBound
    from aar_opt.solvers.bnb.sequence_lagrangian import PricedSequence
    from aar_opt.solvers.bnb.tree import Incumbent
    from aar_opt.solvers.instant_dp import CostToGo


class Kind(enum.StrEnum):
    """What a plan tells objectives apart by: a sum or a bottleneck, of times or of fuel."""

    TIME_SUM = "time sum"
    FUEL_SUM = "fuel sum"
    TIME_BOTTLENECK = "time bottleneck"
    FUEL_BOTTLENECK = "fuel bottleneck"

    @classmethod
    def of(cls, objective: Objective) -> Kind:
        """The kind of ``objective``."""
        return {Objective.TOTAL_TIME: cls.TIME_SUM, Objective.WEIGHTED_TIME: cls.TIME_SUM,
                Objective.MEAN_FUEL: cls.FUEL_SUM, Objective.MAKESPAN: cls.TIME_BOTTLENECK,
                Objective.MIN_FUEL: cls.FUEL_BOTTLENECK}[objective]

    @property
    def bottleneck(self) -> bool:
        """True for the bottleneck kinds (the worst receiver's term counts)."""
        return self in (Kind.TIME_BOTTLENECK, Kind.FUEL_BOTTLENECK)


@dataclass(frozen=True, slots=True)
class Params:
    """Every budget of a ``bnb`` run, as a share of the whole time limit, the caps on them,
    and the rule of each Lagrangian ascent (:class:`~.subgradient.AscentRule`); each default
    with its reason."""

    assignment_share: float = 0.05  # the assignment's bound: one assignment (1.2 s of CPU at
    # 5,000 x 32), so that it and the greedy's incumbent are known by 10 % of the limit
    mend_share: float = 0.25  # the free order's assignment mended for capacity by moves: at
    # 5,000 x 32 mean_fuel it took minutes of a loaded machine, and gave a schedule 0.03 % from
    # the bound; the LP and the search after it need the rest
    tree_share: float = 0.05  # least share the search gets: every phase ends before it, so
    # a root whose phases run out of time still leaves the search its open-node bound
    chain_share: float = 0.5  # exact class chain at the root, with capacity: its optimum is
    # often the optimum with capacity too, and its bound the best the search has
    chain_alone_share: float = 0.75  # the same without capacity, where it is the optimum
    beam_share: float = 0.2  # the chain's heuristic pass where the exact one ran out of time:
    # within 0.6 % of its optimum at 1,000 x 8 mean_fuel, in a third of its time
    window_share: float = 0.1  # the search of one set of class windows (and at most the
    # phase's end): most take one LP, but a fractional one can branch long
    root_ascent_share: float = 0.95  # ascent over the exact chain where it is too slow for
    # the nodes: the search after it has only the chain of slot counts, weak at that size
    # (1,000 x 8: the first chain takes 7-10 s, each step 2-6 s, the proof 5 to 8 steps)
    branch_share: float = 0.9  # branching on class boundaries after that ascent: the search
    # after it has only the chain of slot counts, weak at that size
    classes_lp_share: float = 0.3  # the classes order's LP: past it, the free LP's prices
    free_lp_share: float = 0.5  # the free order's LP: the search needs the rest
    ascent_share: float = 0.25  # ascent over the exact class chain from the LP's prices
    master_share: float = 0.1  # of an ascent's own time, for its futility test's master
    # LPs: one takes 6-25 ms at 1,000 x 8, against 0.3-1.2 s for a chain there
    warm_start_share: float = 0.25  # the fixed-order search of a warm start
    warm_start_s: float = 10.0  # most seconds of a warm start: past it the own search pays
    classes_warm_share: float = 0.4  # the same for the classes order with capacity, with
    # no cap: there the fixed order's optimum is often the classes optimum, which the root's
    # bound then proves
    threshold_share: float = 0.5  # the bisection of the bottleneck threshold
    proof_share: float = 0.5  # the Lagrangian proof of the bottleneck incumbent
    priced_share: float = 0.4  # the ascent of the fixed order's priced sequence DP: it often
    # proves the optimum, and its multipliers are those of the cost-to-go after it
    cost_to_go_share: float = 0.25  # building the cost-to-go (past it: the sweep's tail)
    lagrangian_share: float = 0.2  # the subgradient ascent of the bucket relaxation
    # the bucket relaxation's multipliers: 100 steps after the first evaluation, as later
    # ones rarely raise the bound; a first step factor of 0.2, as without an incumbent the
    # goal is a guess; a step at least 1e-9 from its goal, so that a met goal still moves
    bucket_ascent: AscentRule = AscentRule(rounds=101, first_step=0.2, stall=8,
                                           least_step=1e-3, least_gap=1e-9, better_rtol=1e-9)
    # the priced sequence DP's: at 1,000 x 8 mean_fuel it meets the incumbent in 12 to 18
    sequence_ascent: AscentRule = AscentRule(rounds=100, stall=5, least_step=1e-3)
    # the exact class chain's: the bound rarely moves after a few dozen steps; a gain under
    # 1e-8 of the bound does not count for the root's patience
    chain_ascent: AscentRule = AscentRule(rounds=60, stall=3, patience_rtol=1e-8)
    root_patience: int = 6  # steps of the root's chain ascent with next to no gain before
    # the branching: at 1,000 x 8 s4 the bound gains 3e-8 of itself at step 21, < 1e-8 after
    node_rounds: int = 8  # chain ascent steps at a node of the branching on class
    # boundaries: from its parent's multipliers, the children of 1,000 x 8 s4 (classes,
    # mean_fuel) prove the incumbent within 2 s each
    proof_ascent: AscentRule = AscentRule(rounds=50)  # the bottleneck proof's unit steps at
    # each level: a proof comes within a few, or not soon


PARAMS = Params()


@dataclass(frozen=True, slots=True)
class Step:
    """One phase of a plan: its ``name``, its most ``share`` of the limit (None: no budget,
    a quick phase) and its most seconds ``most_s``."""

    name: str
    share: float | None = None
    most_s: float = math.inf

    @property
    def label(self) -> str:
        """The phase as the plan's table writes it: name, share, cap in seconds."""
        text = self.name if self.share is None else f"{self.name} {self.share:g}"
        return text if math.isinf(self.most_s) else f"{text} ({self.most_s:g} s)"


ALWAYS = frozenset({"capacity bans", "greedy"})  # the phases that run even on a proven root


@dataclass(frozen=True, slots=True)
class Plan:
    """The phases of one mode in order: those of the build (``build``), then those within
    the time limit (``steps``); the ``search`` after them, and the least share of the limit
    that search gets (``tree_share``)."""

    build: tuple[Step, ...]
    steps: tuple[Step, ...]
    search: str
    tree_share: float

    def stop(self, step: Step, started: float, limit_s: float, now: float) -> float:
        """The perf_counter instant by which ``step``, starting ``now``, ends, in a run
        started at ``started`` with ``limit_s`` seconds."""
        root_end = started + (1.0 - self.tree_share) * limit_s
        if step.share is None:
            return root_end
        return min(root_end, now + step.share * limit_s, now + step.most_s)


def plan_for(order: Order, capacity: bool, objective: Objective,
             params: Params = PARAMS) -> Plan:
    """The plan of a run in ``order``, with or without ``capacity``, for ``objective``."""
    kind, p = Kind.of(objective), params
    build = (Step("capacity bans"),) if capacity else ()
    steps = [Step("greedy")]
    if capacity and (order is not Order.FIXED or kind in (Kind.FUEL_SUM, Kind.FUEL_BOTTLENECK)):
        # the free order's bound, a bound of every order, early: the later phases may give
        # none within the limit at 16 tankers (the fixed order's time objectives need it not:
        # the search's root, the earliest sweep, bounds them at once, and closer)
        steps.append(Step("assignment", p.assignment_share))
    search = "depth-first"
    warm = Step("warm start", p.warm_start_share, p.warm_start_s)
    if order is Order.FIXED:
        if kind is Kind.FUEL_SUM:
            if capacity:
                steps.append(Step("priced sequence", p.priced_share))
            steps.append(Step("cost-to-go", p.cost_to_go_share))
        if kind in (Kind.FUEL_SUM, Kind.FUEL_BOTTLENECK):
            steps.append(Step("bucket lagrangian", p.lagrangian_share))
        return Plan(build, tuple(steps), search, p.tree_share)
    classes = order is Order.CLASSES
    if classes:
        steps += [Step("root chain", p.chain_share if capacity else p.chain_alone_share),
                  Step("beam chain", p.beam_share)]
    elif not capacity:
        steps.append(Step("assignment", p.assignment_share))
    if not classes:
        steps.append(Step("mended assignment", p.mend_share))
    classes_warm = Step("warm start", p.classes_warm_share)
    if not capacity:
        steps.append(warm)
    elif kind.bottleneck:
        threshold = Step("threshold", p.threshold_share)
        steps += ([classes_warm, threshold, Step("level proof", p.proof_share)] if classes
                  else [threshold, warm])
    elif classes:
        steps += [Step("root ascent", p.root_ascent_share),
                  Step("class branching", p.branch_share),
                  Step("classes LP", p.classes_lp_share), Step("free LP", p.free_lp_share),
                  Step("chain ascent", p.ascent_share), classes_warm, Step("LP bans")]
    else:
        steps += [Step("free LP", p.free_lp_share), warm]
        search = "LP tree"
    return Plan(build, tuple(steps), search, p.tree_share)


@dataclass(frozen=True, slots=True)
class Found:
    """What one phase found. ``bound``: a bound of every node (-inf: none); ``bans``: the
    pairs it rules out (None: none); ``nodes``: nodes it explored; ``note``: what the record
    should say of how it ran (a weaker form taken, for one). The other fields, when set,
    replace the run's (see :class:`Root`)."""

    bound: float = -INF
    bans: BoolArray | None = None
    nodes: int = 0
    note: str = ""
    rank: list[float] | None = None
    bounds: list[NodeBound] | None = None
    timed_out_chain: ClassSetChain | None = None
    root_chain: tuple[ClassSetChain, float, list[int]] | None = None
    root_ascent: Ascent | None = None
    prices: CapacityPrices | None = None
    priced: PricedSequence | None = None
    to_go: tuple[CostToGo, list[float], float] | None = None
    lag: Lagrangian | None = None


@dataclass
class Root:
    """What the phases of a run found, merged in order; the phases read it, the search
    starts from it: ``floor``, the best bound of every node; ``nodes``, nodes the phases
    explored; ``bounds``, the node bounds of ``classes`` / ``free``; ``found``, the last
    value the phases gave each other field of :class:`Found`:

    ``rank``: the order children are tried in (by pair; None: by cost);
    ``timed_out_chain``: the exact chain where it ran out of time at the root;
    ``root_chain``: the root's exact chain, its value and schedule, where it is too slow for
    the nodes; ``root_ascent``: the ascent over it; ``prices``: the LP's; ``priced``: the
    fixed order's priced sequence DP; ``to_go``: its cost-to-go, on the pair costs it was
    built on, less the offset of those; ``lag``: the bucket relaxation's multipliers.
    """

    floor: float = -INF
    nodes: int = 0
    bounds: list[NodeBound] = field(default_factory=list)
    found: Found = field(default_factory=Found)

    def merge(self, found: Found) -> None:
        """Take what ``found`` holds: its bound if better, its nodes, its node bounds and
        every other field it sets (bans excepted: :func:`run_phases` makes them)."""
        self.floor = max(self.floor, found.bound)
        self.nodes += found.nodes
        if found.bounds is not None:
            self.bounds = found.bounds
        self.found = dataclasses.replace(self.found, **{
            name: value for name in _REPLACED
            if (value := getattr(found, name)) is not None})


_REPLACED = tuple(f.name for f in dataclasses.fields(Found)
                  if f.name not in ("bound", "bans", "nodes", "bounds", "note"))

@dataclass(frozen=True, slots=True)
class Skip:
    """A phase that does not apply to a run, and why (``reason``, for the record)."""

    reason: str


Phase = Callable[[Root, float], Found | Skip]  # (what the run found, stop perf_counter s):
# what the phase found, or why it does not apply

DONE, OUT_OF_TIME = "done", "out of time"  # the outcomes of a phase that ran
SKIPPED = "skipped: "  # the outcome of a phase that did not run starts so, its reason after
PROVED = f"{SKIPPED}the bound proves the incumbent"
NO_TIME = f"{SKIPPED}no time left"


@dataclass(frozen=True, slots=True)
class PhaseRecord:
    """What one planned phase took and gave: ``seconds``, its ``bound`` (internal,
    minimised; -inf: none), the new ``incumbents`` it found, the pairs it ``banned``, and
    its ``outcome``: :data:`DONE`, :data:`OUT_OF_TIME` (it ended at its stop), or
    ``skipped: ...`` with the reason (:data:`PROVED`, :data:`NO_TIME`, a :class:`Skip`'s);
    and the ``note`` its :class:`Found` gave."""

    name: str
    seconds: float
    bound: float
    incumbents: int
    banned: int
    outcome: str = DONE
    note: str = ""

    def to_dict(self, sign: float) -> dict[str, Any]:
        """JSON-ready: ``sign`` turns the bound into the objective's sense (None: none)."""
        return {"name": self.name, "time_s": self.seconds,
                "bound": sign * self.bound if math.isfinite(self.bound) else None,
                "incumbents": self.incumbents, "bans": self.banned, "outcome": self.outcome,
                "note": self.note}


def run_phases(plan: Plan, steps: tuple[Step, ...], phases: Mapping[str, Phase], root: Root,
               best: Incumbent, state: Occupancy, started: float, limit_s: float,
               on_bound: Callable[[float], None] | None = None) -> list[PhaseRecord]:
    """Run ``steps`` of ``plan`` in order (``phases``: each by name), each until its stop,
    merging what each finds into ``root`` and banning what it bans in ``state``; the record
    of every step, run or skipped. The run started at ``started`` (perf_counter s) with
    ``limit_s`` seconds. ``on_bound``, when given, is told the root's bound each time a
    phase raises it, so that a run's trace has a bound as soon as the phases find one."""
    records: list[PhaseRecord] = []
    for step in steps:
        now = time.perf_counter()
        stop = plan.stop(step, started, limit_s, now)
        if step.name not in ALWAYS and (root.floor >= best.prune_level() or now >= stop):
            skipped = PROVED if root.floor >= best.prune_level() else NO_TIME
            records.append(PhaseRecord(step.name, 0.0, -INF, 0, 0, skipped))
            continue
        before = best.improvements
        found = phases[step.name](root, stop)
        if isinstance(found, Skip):
            records.append(PhaseRecord(step.name, time.perf_counter() - now, -INF, 0, 0,
                                       f"{SKIPPED}{found.reason}"))
            continue
        banned = 0
        if found.bans is not None:
            out = found.bans & state.alive()
            banned = int(out.sum())
            if banned:
                state.ban(~out)
        floor = root.floor
        root.merge(found)
        if on_bound is not None and floor < root.floor < INF:
            on_bound(root.floor)
        ended = time.perf_counter()
        records.append(PhaseRecord(step.name, ended - now, found.bound,
                                   best.improvements - before, banned,
                                   OUT_OF_TIME if ended >= stop else DONE, found.note))
    return records
