"""Instance families (SPEC §9), each seeded, deterministic and feasible by construction.

Every generated instance comes with a **witness**: a schedule that the validator accepts with
the fixed refuelling order and queue capacity on. Reserves are set from it: with tightness 0
they sit at the family's own (generous) level, with tightness 1 at the witness's fuel at refuel
start minus :data:`RESERVE_MARGIN_KG`; in between they move linearly. Reserves never exceed the
witness fuel, so the witness stays allowed whatever the tightness.

The families' draws are in :mod:`aar_opt.families`.

The witness of ``paper``, ``wave`` and ``tight`` is the earliest free slot in sequence order
that keeps every queue within capacity (:func:`aar_opt.witness.capacity_witness`); a draw
without one is redrawn with the next sub-seed, and :attr:`Generated.draws` says how many
draws it took.
"""

from __future__ import annotations

import dataclasses
import logging
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from aar_opt.families import DRAFTS, Draft
from aar_opt.geometry import racetracks
from aar_opt.instance import Instance
from aar_opt.options import Order
from aar_opt.schedule import Schedule, make_schedule
from aar_opt.slots import (
    arrival_windows,
    build_problem,
    derived_horizon,
    fuel_at_refuel_kg,
)
from aar_opt.validate import validate
from aar_opt.witness import capacity_witness, queues_overflow

log = logging.getLogger(__name__)

FAMILIES = ("paper", "wave", "stream", "tight")
MAX_DRAWS = 50
RESERVE_MARGIN_KG = 1e-3
"""At tightness 1 a receiver's reserve is its witness fuel minus this (kg)."""

IntArray = NDArray[np.int64]


@dataclass(frozen=True, slots=True)
class Generated:
    """A generated instance, its witness schedule and the number of draws it took."""

    instance: Instance
    witness: Schedule
    draws: int


# --------------------------------------------------------------------------- generate


def _check_arguments(family: str, receivers: int, tankers: int, seed: int, tightness: float
                     ) -> None:
    if family not in FAMILIES:
        raise ValueError(f"family {family!r} must be one of {', '.join(FAMILIES)}")
    for name, value, low in (("receivers", receivers, 1), ("tankers", tankers, 1),
                             ("seed", seed, 0)):
        if not isinstance(value, int | np.integer) or isinstance(value, bool):
            raise TypeError(f"{name} {value!r} must be an integer")
        if value < low:
            raise ValueError(f"{name} {value!r} must be >= {low}")
    if not isinstance(tightness, int | float) or isinstance(tightness, bool):
        raise TypeError(f"tightness {tightness!r} must be a number")
    if not 0.0 <= tightness <= 1.0:
        raise ValueError(f"tightness {tightness!r} must be in [0, 1]")


def _name(family: str, n: int, k: int, seed: int, tightness: float) -> str:
    name = f"{family}-n{n}-k{k}-s{seed}"
    return f"{name}-t{tightness:g}" if tightness else name


def _finish(
    draft: Draft, plan: tuple[IntArray, IntArray, IntArray], tightness: float, name: str,
) -> tuple[Instance, Schedule]:
    """Reserves from the witness fuel and the tightness, the horizon, the witness schedule."""
    instance = draft.instance
    tanker, side, passes = plan
    tracks = racetracks(instance)
    distance, _, latest = arrival_windows(instance, tracks)
    index, point = np.arange(instance.n_receivers), 2 * tanker + side
    tau = tracks.pass_time_s(tanker, side, passes)
    fuel = fuel_at_refuel_kg(instance, tracks, index, distance[index, point],
                             latest[index, point], tau)[0]
    r = instance.receivers
    top = fuel - RESERVE_MARGIN_KG
    slack = np.clip(np.minimum(top - r.reserve_kg, draft.slack_cap_kg), 0.0, None)
    reserve = np.clip(top - (1.0 - tightness) * slack, 0.0, None)
    instance = instance.replace(
        name=name, receivers=dataclasses.replace(r, reserve_kg=reserve),
    )
    instance = instance.replace(horizon_passes=derived_horizon(instance))
    witness = make_schedule(index, tanker, side, passes, tau,
                            meta={"instance": name, "solver": "witness"})
    return instance, witness


def generate(
    family: str, receivers: int, tankers: int = 1, seed: int = 0, tightness: float = 0.0
) -> Generated:
    """Generate an instance of ``family`` with a witness the validator accepts.

    Parameters
    ----------
    family : one of :data:`FAMILIES`.
    receivers, tankers : fleet sizes n and K (>= 1).
    seed : non-negative integer; the same arguments give the same instance.
    tightness : in [0, 1]; 0 leaves reserves at the family's level, 1 sets each to the
        witness fuel at refuel start minus :data:`RESERVE_MARGIN_KG`.

    Raises ``ValueError``/``TypeError`` naming a bad argument, and ``ValueError`` when no
    feasible draw is found in :data:`MAX_DRAWS` draws.
    """
    _check_arguments(family, receivers, tankers, seed, tightness)
    n, k, tightness = int(receivers), int(tankers), float(tightness)
    name = _name(family, n, k, int(seed), tightness)
    fallback: Generated | None = None
    for draw in range(MAX_DRAWS):
        rng = np.random.default_rng([int(seed), FAMILIES.index(family), n, k, draw])
        draft = DRAFTS[family](rng, n, k)
        if draft is None:
            continue
        plan, overflows = draft.plan, False
        if plan is None:
            problem = build_problem(draft.instance)
            chosen = capacity_witness(problem)
            if chosen is None:
                log.info("%s draw %d: no witness in sequence order", name, draw)
                continue
            s = problem.slots
            plan = (s.tanker[chosen], s.side[chosen], s.passes[chosen])
            overflows = draft.fill_queues and queues_overflow(problem)
        instance, witness = _finish(draft, plan, tightness, name)
        verdict = validate(instance, witness, Order.FIXED, capacity=True)
        if not verdict.valid:
            log.warning("%s draw %d: witness rejected: %s", name, draw,
                        verdict.violations[0].message)
            continue
        made = Generated(instance=instance, witness=witness, draws=draw + 1)
        if overflows or not draft.fill_queues:
            return made
        fallback = fallback or made
    if fallback is not None:
        log.info("%s: no draw whose queues overflow; kept draw %d", name, fallback.draws)
        return fallback
    raise ValueError(f"family {family}: no feasible draw for {n} receivers and {k} tankers "
                     f"in {MAX_DRAWS} draws (seed {seed})")
