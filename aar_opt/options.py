"""The choices every solver takes: objective, order mode, capacity and the forms of their rows,
limits."""

from __future__ import annotations

import enum
import math
from dataclasses import asdict, dataclass
from typing import Any

DEFAULT_GAP = 1e-6


class Objective(enum.StrEnum):
    """What to optimise (SPEC §5); fuel objectives are maximised, the others minimised."""

    TOTAL_TIME = "total_time"
    MEAN_FUEL = "mean_fuel"
    MIN_FUEL = "min_fuel"
    MAKESPAN = "makespan"
    WEIGHTED_TIME = "weighted_time"

    @property
    def maximise(self) -> bool:
        """True for the fuel objectives (kg, larger is better)."""
        return self in (Objective.MEAN_FUEL, Objective.MIN_FUEL)

    @property
    def worst(self) -> float:
        """The objective value reported when there is no schedule: +inf or -inf by sense."""
        return -math.inf if self.maximise else math.inf

    def better(self, a: float, b: float) -> bool:
        """True when value ``a`` is strictly better than ``b`` in this objective's sense."""
        return a > b if self.maximise else a < b


class Order(enum.StrEnum):
    """Sequencing constraint C3: the paper's total order, between classes only, or none."""

    FIXED = "fixed"
    CLASSES = "classes"
    FREE = "free"


class Sequencing(enum.StrEnum):
    """Linear form of C3 in the MILP: slot-time sums, or time-indexed cumulative sums."""

    AGGREGATED = "aggregated"
    DISAGGREGATED = "disaggregated"


class CapacityForm(enum.StrEnum):
    """Linear form of C4 in the MILP: one row per pass over every pair holding at it, or a
    running occupancy count per queue (two nonzeros per holding pair)."""

    INTERVAL = "interval"
    CUMULATIVE = "cumulative"


@dataclass(frozen=True, slots=True)
class SolveOptions:
    """Options shared by every solver.

    ``time_limit_s`` is wall seconds for the solve (``inf`` for none); ``gap`` the relative
    optimality gap at which an exact solver may stop and call the result optimal. ``trace``
    False runs without the solvers' trace callbacks (the trace is then the end record alone):
    the baseline that measures what tracing costs.
    """

    objective: Objective = Objective.TOTAL_TIME
    order: Order = Order.FIXED
    capacity: bool = True
    sequencing: Sequencing = Sequencing.DISAGGREGATED
    capacity_form: CapacityForm = CapacityForm.INTERVAL
    time_limit_s: float = math.inf
    threads: int = 1
    seed: int = 0
    gap: float = DEFAULT_GAP
    trace: bool = True

    def __post_init__(self) -> None:
        object.__setattr__(self, "objective", Objective(self.objective))
        object.__setattr__(self, "order", Order(self.order))
        object.__setattr__(self, "sequencing", Sequencing(self.sequencing))
        object.__setattr__(self, "capacity_form", CapacityForm(self.capacity_form))
        if not self.time_limit_s > 0:
            raise ValueError(f"time_limit_s {self.time_limit_s!r} must be > 0")
        if self.threads < 1:
            raise ValueError(f"threads {self.threads!r} must be >= 1")
        if not 0 <= self.gap < 1:
            raise ValueError(f"gap {self.gap!r} must be in [0, 1)")

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON-ready dict (enums as strings; an infinite time limit as null)."""
        data = asdict(self)
        data.update(objective=str(self.objective), order=str(self.order),
                    sequencing=str(self.sequencing), capacity_form=str(self.capacity_form))
        if math.isinf(self.time_limit_s):
            data["time_limit_s"] = None
        return data

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> SolveOptions:
        """Inverse of :meth:`to_dict`."""
        data = dict(data)
        if data.get("time_limit_s") is None:
            data["time_limit_s"] = math.inf
        return cls(**data)
