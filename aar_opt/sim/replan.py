"""Re-planning after a failed docking or a missed slot.

The receivers not yet committed (in mission, cruise or waiting) are put into a reduced
instance: each one's current position, heading and fuel become its release state, released
at the failure time (a receiver still on its mission keeps its own later release); the
tankers, their phases and the queue settings are unchanged, the horizon is derived again,
and routes are priced as Dubins paths from each receiver's pose (the engine flies re-planned
receivers so).
The reduced instance is solved by the chosen registered solver through
:func:`aar_opt.solvers.run.solve` (validated like every run); there is no fallback to another
method. The failed receiver comes back to queues the plan may have filled and out of its
place in the refuelling order, so when the re-plan is infeasible under the schedule's
options it is solved again without queue capacity (extra receivers hold past the last queue
point), then also in free order; the message lists each infeasible try and the options that
solved it. A receiver whose fuel is below its reserve or that has no allowed slot left is
reported with the reason and the rest are planned; when the solver is unknown, unavailable
or finds no schedule, every receiver of the re-plan is reported with the solver's reason.
"""

from __future__ import annotations

import dataclasses
import logging
import math

import numpy as np

from aar_opt.diagnose import diagnose
from aar_opt.instance_format import instance_from_dict, instance_to_dict
from aar_opt.options import Order, SolveOptions
from aar_opt.sim.engine import Engine
from aar_opt.sim.machine import State
from aar_opt.sim.records import ReplanOutcome, Slot
from aar_opt.slots import build_problem
from aar_opt.solvers.base import Status
from aar_opt.solvers.run import solve

logger = logging.getLogger(__name__)


def make_replanner(
    engine: Engine, solver: str, options: SolveOptions
) -> None:
    """Give ``engine`` a re-planner that solves reduced instances with ``solver``."""
    instance = engine.instance
    r = instance.receivers

    def replan(time_s: float, receivers: list[int]) -> ReplanOutcome:
        data = instance_to_dict(instance)
        records, kept, reasons = [], [], {}
        for i in receivers:
            a = engine.aircraft[i]
            record = dict(data["receivers"][i])
            if not (a.state is State.MISSION and r.release_s[i] > time_s):
                position, heading, fuel = engine.pose(a, time_s)
                heading = math.remainder(heading, 2 * math.pi)
                record.update(release_s=time_s, position_m=list(position),
                              heading_rad=heading, fuel_kg=fuel)
                if fuel < r.reserve_kg[i]:
                    reasons[i] = (f"receiver {r.ids[i]}: fuel {fuel:.1f} kg at {time_s:.1f} s "
                                  f"is below its reserve {r.reserve_kg[i]:.1f} kg")
                    continue
            records.append(record)
            kept.append(i)
        slots: dict[int, Slot | None] = {i: None for i in receivers}
        if not kept:
            return ReplanOutcome(slots, solver, "infeasible", "no receiver left to plan",
                                 reasons)
        # airborne receivers have a heading: the re-plan prices Dubins routes, as they fly them
        data.update(name=f"{instance.name}-replan-{time_s:.0f}s", horizon_passes=None,
                    travel="dubins")
        while kept:
            data["receivers"] = records
            problem = build_problem(instance_from_dict(data))
            # receivers without any allowed slot cannot be planned: report them, plan the rest
            counts = np.diff(problem.pairs.start)
            if np.any(counts == 0):
                # with the free order, diagnose lists exactly these receivers, in index order
                why = diagnose(problem, Order.FREE)
                for missing, text in zip(np.flatnonzero(counts == 0), why, strict=True):
                    reasons[kept[int(missing)]] = text
                keep = counts > 0
                records = [rec for rec, k in zip(records, keep, strict=True) if k]
                kept = [i for i, k in zip(kept, keep, strict=True) if k]
                continue
            notes: list[str] = []
            try:
                for attempt in _relaxations(options):
                    run = solve(problem, solver, attempt)
                    if run.result.status is not Status.INFEASIBLE:
                        break
                    notes.append(f"infeasible with {_describe(attempt)}"
                                 f"{' (' + run.result.message + ')' if run.result.message else ''}")
            except ValueError as error:  # unknown solver name
                return ReplanOutcome(slots, solver, "error", str(error), reasons)
            result = run.result
            if notes and result.status.has_schedule:
                notes.append(f"solved with {_describe(attempt)}")
            if notes:
                result = result.replace(message="; ".join(notes))
            schedule = result.schedule(problem) if result.status.has_schedule else None
            if schedule is None or run.validation is None:
                logger.info("re-plan at %.1f s: %s %s", time_s, result.status, result.message)
                return ReplanOutcome(slots, solver, str(result.status),
                                     result.message or "no schedule", reasons)
            validation = run.validation
            for row, i in enumerate(kept):
                slots[i] = Slot(int(schedule.tanker[row]), int(schedule.side[row]),
                                int(schedule.passes[row]), float(validation.time_s[row]),
                                float(validation.fuel_kg[row]))
            return ReplanOutcome(slots, solver, str(result.status), result.message, reasons)
        return ReplanOutcome(slots, solver, "infeasible", "no receiver has an allowed slot",
                             reasons)

    engine.replanner = replan


def _relaxations(options: SolveOptions) -> list[SolveOptions]:
    """The options to try in turn: as given, without queue capacity, then in free order."""
    tries = [options]
    if options.capacity:
        tries.append(dataclasses.replace(options, capacity=False))
    if options.order is not Order.FREE:
        tries.append(dataclasses.replace(options, capacity=False, order=Order.FREE))
    return tries


def _describe(options: SolveOptions) -> str:
    return f"order {options.order}, queue capacity {'on' if options.capacity else 'off'}"
