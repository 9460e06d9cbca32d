"""A sweep's runs: every instance × solver × options × seed its solvers take, unique by run id.

A combination a solver's features refuse is left out and counted; so are the runs of a
registered solver that is not installed here (named with its install hint, never stored, so
the same command runs them once it is). A form a solver does not read
(``Features.sequencing``, ``Features.capacity_form``), or that does not apply (the sequencing
form in the free order, the capacity form without capacity), is planned as its default: one
run, not several identical ones.

A sweep's ``noise_seeds`` add, for each run made with its first seed, one run per noise seed
that records the run it repeats (:attr:`RunSpec.repeat_of`); the harness makes it only when
that run solved.
"""

from __future__ import annotations

import dataclasses
import importlib
import itertools
import logging
from collections.abc import Sequence
from dataclasses import dataclass, field

from aar_opt.bench.record import RunSpec, run_id
from aar_opt.bench.sweep import Sweep, SweepInstance, sweep_instances
from aar_opt.options import SolveOptions
from aar_opt.solvers.base import Features
from aar_opt.solvers.registry import SOLVERS, get_solver

logger = logging.getLogger(__name__)


def solver_features(solver: str) -> Features:
    """Capability flags of a registered solver or of a ``module:Class`` plug-in."""
    if solver in SOLVERS:
        return get_solver(solver).features
    module_name, _, class_name = solver.partition(":")
    try:
        plugin = getattr(importlib.import_module(module_name), class_name)()
    except (ImportError, AttributeError) as error:
        raise ValueError(f"sweep: solver plug-in {solver!r} cannot be loaded ({error})") from None
    features: Features = plugin.features
    return features


def install_hint_if_missing(solver: str) -> str | None:
    """Why a registered solver cannot run here (not installed: its install hint); None when
    it can, and for a ``module:Class`` plug-in (checked where it runs)."""
    if solver not in SOLVERS:
        return None
    plugin = get_solver(solver)
    return None if plugin.is_available() else plugin.install_hint


@dataclass(frozen=True, slots=True)
class Plan:
    """Every run of a sweep (unique by run id), how many combinations a solver refuses, and
    the runs left out because their solver is not installed here (``not_installed``: how
    many; ``missing``: solver name to install hint)."""

    runs: tuple[RunSpec, ...]
    instances: dict[str, SweepInstance]
    inapplicable: int
    not_installed: int = 0
    missing: dict[str, str] = field(default_factory=dict)


def plan_sweep(sweeps: Sweep | Sequence[Sweep]) -> Plan:
    """Expand sweeps (or one) into runs, unique by run id; combinations a solver's features
    refuse are left out and counted, and so are the runs of a solver not installed here (not
    stored: the same command runs them once it is installed)."""
    runs: dict[str, RunSpec] = {}
    instances: dict[str, SweepInstance] = {}
    inapplicable = 0
    for sweep in [sweeps] if isinstance(sweeps, Sweep) else sweeps:
        found, refused = _plan_one(sweep, runs)
        instances.update((item.sha, item) for item in found)
        inapplicable += refused
    missing = {solver: hint for solver in sorted({spec.solver for spec in runs.values()})
               if (hint := install_hint_if_missing(solver)) is not None}
    kept = tuple(spec for spec in runs.values() if spec.solver not in missing)
    return Plan(runs=kept, instances=instances, inapplicable=inapplicable,
                not_installed=len(runs) - len(kept), missing=missing)


def _plan_one(sweep: Sweep, runs: dict[str, RunSpec]) -> tuple[list[SweepInstance], int]:
    instances = sweep_instances(sweep)
    inapplicable = 0
    features_of = {solver: solver_features(solver) for solver in sweep.solvers}
    for item, solver, objective, order, capacity, sequencing, form, seed, trace in (
        itertools.product(instances, sweep.solvers, sweep.objectives, sweep.orders,
                          sweep.capacity, sweep.sequencing, sweep.capacity_form, sweep.seeds,
                          sweep.trace)):
        features = features_of[solver]
        options = SolveOptions(objective=objective, order=order, capacity=capacity,
                               sequencing=sequencing, capacity_form=form,
                               time_limit_s=sweep.time_limit_s, threads=sweep.threads,
                               seed=seed, gap=sweep.gap, trace=trace)
        if features.refusal(options):
            inapplicable += 1
            continue
        options = features.planned(options)
        first = _add(runs, sweep, item, solver, features, options, repeat_of=None)
        if seed == sweep.seeds[0]:
            for noise_seed in sweep.noise_seeds:
                _add(runs, sweep, item, solver, features,
                     dataclasses.replace(options, seed=noise_seed), repeat_of=first)
    logger.info("sweep %s: %d instances, %d runs so far, %d refused by solver features",
                sweep.name, len(instances), len(runs), inapplicable)
    return instances, inapplicable


def _add(runs: dict[str, RunSpec], sweep: Sweep, item: SweepInstance, solver: str,
         features: Features, options: SolveOptions, repeat_of: str | None) -> str:
    """Plan the run of ``solver`` on ``item`` with ``options``; its run id. A run planned
    twice keeps its first plan, unless that was a noise-seed run and this one is made
    whatever happens."""
    rid = run_id(item.sha, solver, options, sweep.repeats)
    held = runs.get(rid)
    if held is None or (held.repeat_of is not None and repeat_of is None):
        runs[rid] = RunSpec(
            run_id=rid, instance_sha=item.sha, instance_name=item.name, source=item.source,
            family=item.family, instance_set=item.instance_set, n_receivers=item.n_receivers,
            n_tankers=item.n_tankers, solver=solver, exact=features.exact, options=options,
            kill_after_s=sweep.repeats * sweep.time_limit_s + sweep.grace_s,
            relaxation=features.relaxation, repeats=sweep.repeats, repeat_of=repeat_of)
    return rid
