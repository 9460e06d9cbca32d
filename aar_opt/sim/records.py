"""The engine's records: planned slots, the transition log, each receiver's run-time state,
and re-plans (what was asked, what came back)."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

from aar_opt.sim.controller import FlightPlan
from aar_opt.sim.kinematics import Segment
from aar_opt.sim.machine import State

Point = tuple[float, float]


@dataclass(frozen=True, slots=True)
class Slot:
    """A planned rendezvous: tanker, side (0 = A, 1 = B), pass, time (s), planned fuel (kg)."""

    tanker: int
    side: int
    passes: int
    time_s: float
    fuel_kg: float

    @property
    def queue(self) -> int:
        """Queue index 2k + side."""
        return 2 * self.tanker + self.side


@dataclass(frozen=True, slots=True)
class LogEntry:
    """One transition: time, receiver index, event, states, position, unwrapped heading, fuel."""

    time_s: float
    receiver: int
    event: str
    state: str
    next_state: str
    position_m: Point
    heading_rad: float
    fuel_kg: float


@dataclass(slots=True)
class Aircraft:
    """Mutable run-time state of one receiver inside the engine."""

    index: int
    state: State
    slot: Slot | None
    segments: list[Segment]
    generation: int = 0
    queue: int = -1
    point: int = 0
    circles: int = 0
    entry_point: int = 0
    next_period_s: float = 0.0
    move_to: int = 0
    leg_speed_m_s: float = 0.0
    arrival_s: float = math.nan
    fuel_at_refuel_kg: float = math.nan
    refuelled: bool = False
    reason: str | None = None
    attempts: list[tuple[Slot, float, str]] = field(default_factory=list)
    pending_no_slot: str | None = None
    plan: FlightPlan | None = None
    circles_left: int = 0
    replanned: bool = False
    replan_cause: str | None = None
    planned_for: Slot | None = None
    first_arrival_s: float = math.nan
    first_fuel_kg: float = math.nan


Replanner = Callable[[float, list[int]], "ReplanOutcome"]


@dataclass(frozen=True, slots=True)
class ReplanOutcome:
    """New slots for the receivers of a re-plan (``None`` where none), and what was done."""

    slots: dict[int, Slot | None]
    solver: str
    status: str
    message: str
    reasons: dict[int, str] = field(default_factory=dict)


@dataclass(frozen=True, slots=True)
class ReplanRecord:
    """A docking failure or missed slot and the re-plan that followed."""

    receiver: int
    slot: Slot
    time_s: float
    cause: str
    outcome: ReplanOutcome
    before: dict[int, Slot]
