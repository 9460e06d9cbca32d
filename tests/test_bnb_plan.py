"""The plan of a ``bnb`` run: the documented table is the plan, every phase it names runs,
each phase keeps to its budget and the search gets its share."""

from __future__ import annotations

import itertools
import json
import math
import pkgutil
import re
import time

import pytest

from aar_opt.bench.record import MAX_EXTRA_CHARS
from aar_opt.generate import generate
from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.slots import build_problem
from aar_opt.solvers.bnb import plan as plan_module
from aar_opt.solvers.bnb.plan import (
    DONE,
    NO_TIME,
    OUT_OF_TIME,
    PARAMS,
    PROVED,
    Found,
    Kind,
    Phase,
    Root,
    Skip,
    Step,
    plan_for,
    run_phases,
)
from aar_opt.solvers.bnb.search import BranchAndBound, Search

TIMING_SLACK_S = 0.05  # a phase may end this late: a sleep and a clock read past its stop


def _documented() -> dict[tuple[Order, bool, Kind], tuple[list[str], str]]:
    """The plan module's table: (order, capacity, kind) -> (phase labels, search)."""
    doc = plan_module.__doc__
    assert doc is not None
    items = re.findall(r"^- (\w+), (on|off), ([^:]+): (.+?);\s+then\s+([\w -]+?)\n(?=- |\n)",
                       doc, flags=re.MULTILINE | re.DOTALL)
    table = {}
    for order, capacity, kinds, phases, search in items:
        named = list(Kind) if kinds == "all" else [Kind(k) for k in kinds.split(" / ")]
        for kind in named:
            labels = [label.strip() for label in " ".join(phases.split()).split(",")]
            table[(Order(order), capacity == "on", kind)] = (labels, search.strip())
    return table


OBJECTIVE_OF = {Kind.TIME_SUM: Objective.TOTAL_TIME, Kind.FUEL_SUM: Objective.MEAN_FUEL,
                Kind.TIME_BOTTLENECK: Objective.MAKESPAN,
                Kind.FUEL_BOTTLENECK: Objective.MIN_FUEL}
MODES = list(itertools.product(Order, [False, True], Kind))


def test_the_documented_table_is_the_plan_of_every_mode() -> None:
    """Every (order, capacity, objective kind) has one line in the plan module's docstring,
    and it lists the phases, budgets and search that :func:`plan_for` gives."""
    table = _documented()
    assert set(table) == set(MODES)
    for order, capacity, kind in MODES:
        plan = plan_for(order, capacity, OBJECTIVE_OF[kind])
        labels = [step.label for step in (*plan.build, *plan.steps)]
        assert table[(order, capacity, kind)] == (labels, plan.search), (order, capacity, kind)
    # weighted_time is of the same kind as total_time
    assert plan_for(Order.FREE, True, Objective.WEIGHTED_TIME) == plan_for(
        Order.FREE, True, Objective.TOTAL_TIME)


@pytest.mark.parametrize(("order", "capacity", "kind"), MODES)
def test_every_phase_of_a_plan_runs_in_its_mode(order: Order, capacity: bool,
                                                kind: Kind) -> None:
    """wave 12 x 2: the run of each mode knows every phase its plan names, and reports each
    of them in the plan's order, the search last, with its outcome: done, out of time, or
    skipped and why."""
    problem = build_problem(generate("wave", 12, 2, 0).instance)
    options = SolveOptions(objective=OBJECTIVE_OF[kind], order=order, capacity=capacity)
    plan = plan_for(order, capacity, options.objective)
    assert {step.name for step in (*plan.build, *plan.steps)} <= set(
        Search(problem, options).phases())
    result = BranchAndBound().solve(problem, options)
    names = [phase["name"] for phase in result.extra["phases"]]
    assert names[:-1] == [step.name for step in (*plan.build, *plan.steps)]
    # the LP tree searches where the free LP was solved, the depth-first search elsewhere
    assert names[-1] in {plan.search, "depth-first"}
    for phase in result.extra["phases"]:
        assert phase["time_s"] >= 0 and phase["incumbents"] >= 0 and phase["bans"] >= 0
        outcome = phase["outcome"]
        assert outcome in (DONE, OUT_OF_TIME) or outcome.startswith("skipped: "), phase
        if outcome.startswith("skipped: "):
            assert len(outcome) > len("skipped: ") and phase["bound"] is None


def test_each_phase_keeps_to_its_share_and_the_search_gets_its_own() -> None:
    """The longest plan (classes, capacity, a sum objective) with every phase of a budget
    taking all the time it is given (the others none), in a 0.6 s run: each ends by its
    share of the whole limit from its start (the first, the root chain, exactly then), and
    the phases together by ``1 - tree_share`` of it, which leaves the search at least
    ``tree_share``."""
    plan = plan_for(Order.CLASSES, True, Objective.MEAN_FUEL)
    limit_s = 0.6
    spans: dict[str, tuple[float, float, float]] = {}

    def use_all(step: Step) -> Phase:
        def phase(root: Root, stop: float) -> Found:
            begun = time.perf_counter()
            if step.share is not None:
                time.sleep(max(0.0, stop - begun))
            spans[step.name] = (begun, stop, time.perf_counter())
            return Found()
        return phase

    search = Search(build_problem(generate("wave", 12, 2, 0).instance),
                    SolveOptions(objective=Objective.MEAN_FUEL, order=Order.CLASSES))
    started = time.perf_counter()
    records = run_phases(plan, plan.steps, {step.name: use_all(step) for step in plan.steps},
                         Root(), search.best, search.state, started, limit_s)
    ended = time.perf_counter()
    root_end = started + (1 - PARAMS.tree_share) * limit_s
    assert ended <= root_end + TIMING_SLACK_S
    assert limit_s - (ended - started) >= PARAMS.tree_share * limit_s - TIMING_SLACK_S
    assert "root chain" in spans and "root ascent" in spans
    for step in plan.steps:
        if step.name not in spans:  # the root's end came first
            continue
        begun, stop, end = spans[step.name]
        share = math.inf if step.share is None else step.share
        assert stop <= min(begun + share * limit_s, begun + step.most_s, root_end) + 1e-9
        assert end <= stop + TIMING_SLACK_S
    assert spans["root chain"][1] == pytest.approx(
        spans["root chain"][0] + PARAMS.chain_share * limit_s, abs=1e-3)
    # every step is recorded: a phase of a budget used it all, one without none, and those
    # the root's end came before did not run
    assert [r.name for r in records] == [step.name for step in plan.steps]
    for step, record in zip(plan.steps, records, strict=True):
        expected = (NO_TIME if step.name not in spans
                    else DONE if step.share is None else OUT_OF_TIME)
        assert record.outcome == expected, step.name
    assert NO_TIME in {r.outcome for r in records}


def test_a_proven_root_and_a_phase_that_does_not_apply_are_recorded_as_skipped() -> None:
    """A phase that returns :class:`Skip` is recorded with its reason; once a phase's bound
    proves the incumbent (here: no schedule can exist, an infinite bound), the later
    phases are skipped as proved, the greedy (which always runs) aside."""
    plan = plan_for(Order.CLASSES, True, Objective.MEAN_FUEL)
    first, second, *rest = plan.steps
    assert first.name == "greedy"
    phases: dict[str, Phase] = {step.name: (lambda root, stop: Found()) for step in rest}
    phases["greedy"] = lambda root, stop: Skip("a reason")
    phases[second.name] = lambda root, stop: Found(bound=math.inf, note="proof")
    search = Search(build_problem(generate("wave", 12, 2, 0).instance),
                    SolveOptions(objective=Objective.MEAN_FUEL, order=Order.CLASSES))
    records = run_phases(plan, plan.steps, phases, Root(), search.best, search.state,
                         time.perf_counter(), 60.0)
    assert [(r.outcome, r.note) for r in records[:2]] == [("skipped: a reason", ""),
                                                          (DONE, "proof")]
    assert {r.outcome for r in records[2:]} == {PROVED}
    assert records[1].to_dict(-1.0)["bound"] is None  # an infinite bound is written as none


def test_the_package_table_names_every_module() -> None:
    """The package docstring's table of modules lists each module of ``bnb`` once."""
    import aar_opt.solvers.bnb as bnb

    assert bnb.__doc__ is not None
    listed = re.findall(r"^:mod:`\.(\w+)`", bnb.__doc__, flags=re.MULTILINE)
    assert sorted(listed) == sorted(m.name for m in pkgutil.iter_modules(bnb.__path__))


def test_the_phases_of_the_longest_plan_are_stored_whole() -> None:
    """wave 20 x 16, classes, capacity, mean_fuel (the longest plan, with reasons of 16
    tankers passing together): its phase records fit in what a bench store keeps of an
    ``extra`` entry (they are over 2,000 characters)."""
    problem = build_problem(generate("wave", 20, 16, 0).instance)
    result = BranchAndBound().solve(problem, SolveOptions(
        objective=Objective.MEAN_FUEL, order=Order.CLASSES, time_limit_s=60.0))
    phases = json.dumps(result.extra["phases"])
    assert 2000 < len(phases) <= MAX_EXTRA_CHARS


@pytest.mark.parametrize(("order", "objective"), [(Order.CLASSES, Objective.MEAN_FUEL),
                                                  (Order.FREE, Objective.TOTAL_TIME)])
def test_the_trace_has_the_first_phase_bound_when_that_phase_ends(order: Order,
                                                                   objective: Objective) -> None:
    """wave 30 x 2, capacity on: the first bound of the trace is the first phase bound (the
    assignment's), recorded by the end of that phase, not at the search's start."""
    problem = build_problem(generate("wave", 30, 2, 0).instance)
    result = BranchAndBound().solve(problem, SolveOptions(objective=objective, order=order))
    first = next(p for p in result.extra["phases"] if p["bound"] is not None)
    assert first["name"] == "assignment"
    point = next(p for p in result.trace if not math.isnan(p.bound))
    assert point.bound == pytest.approx(first["bound"], rel=1e-12)
    before = result.extra["phases"][:result.extra["phases"].index(first) + 1]
    assert point.t_s <= sum(p["time_s"] for p in before) + 0.05
