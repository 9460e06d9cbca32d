"""What the Python interface takes: instances and schedules as objects or file paths, the
solve options as names, and its two exception types.

:class:`InputError` is bad input, whose message names the field, the aircraft and the value,
as the command line's exit-2 line does; :class:`NotApplicableError` a solver that does not
apply to the options.
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import Iterator
from pathlib import Path

from aar_opt import instance_format as _instance_format
from aar_opt import schedule as _schedule
from aar_opt.instance import Instance
from aar_opt.options import (
    CapacityForm,
    Objective,
    Order,
    Sequencing,
    SolveOptions,
)
from aar_opt.result import Result
from aar_opt.schedule import Schedule

InstanceLike = Instance | str | Path
"""An :class:`Instance`, or the path of its ``aar-opt/instance@1`` JSON file."""
ScheduleLike = Schedule | str | Path
"""A :class:`Schedule` (e.g. ``Result.schedule``), or the path of its JSON file."""

class InputError(ValueError):
    """Bad input: the message names the field, the aircraft and the value, e.g.
    ``receiver R7: fuel_kg -3.0 must be >= 0``.

    Raised for what the command line answers with exit status 2: a bad value or kind in an
    instance or schedule, an unreadable file, an unknown solver, family or id, an option out
    of range. The original exception is its ``__cause__``.
    """


class NotApplicableError(InputError):
    """The named solver does not apply to the problem or the options; the message is the
    solver's reason (e.g. ``dp does not apply: order free not supported ...``), and
    ``result`` the refusal as a :class:`Result` (status ``error``, that reason its message),
    which the command line prints as its answer."""

    def __init__(self, result: Result) -> None:
        super().__init__(result.message)
        self.result = result


@contextlib.contextmanager
def input_errors() -> Iterator[None]:
    """Turn the exceptions the command line maps to exit status 2 into :class:`InputError`."""
    try:
        yield
    except InputError:
        raise
    except (ValueError, TypeError, KeyError, OSError) as error:
        # a KeyError's str() quotes its message; the CLI prints args[0] too
        message = error.args[0] if isinstance(error, KeyError) and error.args else error
        raise InputError(str(message)) from error


def as_instance(instance: InstanceLike) -> Instance:
    """The instance, read from its file or checked field by field (a JSON round trip)."""
    with input_errors():
        if isinstance(instance, Instance):
            return _instance_format.check_instance(instance)
        if isinstance(instance, str | Path):
            return _instance_format.load_instance(instance)
        raise TypeError(f"instance {type(instance).__name__!r} must be an Instance or a path")


def as_schedule(schedule: ScheduleLike | Result, instance: Instance) -> Schedule:
    """The schedule of a :class:`Result` (which must have one), given as is, or read from
    its file against ``instance``."""
    with input_errors():
        if isinstance(schedule, Result):
            if schedule.schedule is None:
                raise ValueError(f"result of {schedule.solver} has no schedule "
                                 f"(status {schedule.status}: {schedule.message})")
            return schedule.schedule
        if isinstance(schedule, Schedule):
            return schedule
        if isinstance(schedule, str | Path):
            return _schedule.load_schedule(schedule, instance)
        raise TypeError(f"schedule {type(schedule).__name__!r} must be a Schedule, a Result "
                        "or a path")


def solve_options(objective: Objective | str, order: Order | str, capacity: bool,
             time_limit: float | None, threads: int, seed: int, gap: float,
             sequencing: Sequencing | str, capacity_form: CapacityForm | str) -> SolveOptions:
    """The :class:`SolveOptions` of the calls' arguments, each name checked (time limit in s,
    ``None`` for none)."""
    with input_errors():
        for name, value, kind in (("objective", objective, Objective), ("order", order, Order),
                                  ("sequencing", sequencing, Sequencing),
                                  ("capacity_form", capacity_form, CapacityForm)):
            if value not in {str(v) for v in kind}:
                raise ValueError(f"{name} {value!r} must be one of "
                                 f"{', '.join(str(v) for v in kind)}")
        if not isinstance(capacity, bool):
            raise TypeError(f"capacity {capacity!r} must be True or False")
        return SolveOptions(
            objective=Objective(objective), order=Order(order), capacity=capacity,
            sequencing=Sequencing(sequencing), capacity_form=CapacityForm(capacity_form),
            time_limit_s=math.inf if time_limit is None else float(time_limit),
            threads=threads, seed=seed, gap=gap,
        )
