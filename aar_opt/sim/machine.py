"""The receiver state machine (paper Fig. 8) as one explicit table.

States are the paper's phases plus the flight back: mission, cruise, waiting, rendezvous,
refueling, return. Every transition is a row of :data:`TRANSITIONS`:
``(state, event) -> (next state, action)``; the engine looks the pair up and runs the named
action, and a pair missing from the table is an error, never a silent no-op.

Events: ``release`` (mission over, head for the tanker), ``reach_gate`` (arrived at the
queue's entry gate), ``reach_point`` (arrived at a queue point), ``circle_done`` (a full
loiter circle flown: the velocity controller decides), the controller's decisions ``hold``
(one more circle), ``move_up`` (fly forward one or two points, Fig. 7) and ``depart`` (leave
for the rendezvous point), ``reach_rendezvous`` (met the tanker), ``refuel_done``,
``dock_failed`` (the docking attempt failed; the plan is re-solved), ``reassigned`` (a
re-plan gave the receiver a new slot), ``no_slot`` (a re-plan found none: the receiver goes
home unrefuelled) and ``reach_home``.
"""

from __future__ import annotations

import enum


class State(enum.IntEnum):
    """Phase of a receiver (the paper's five phases and the return)."""

    MISSION = 0
    CRUISE = 1
    WAITING = 2
    RENDEZVOUS = 3
    REFUELING = 4
    RETURN = 5


class Event(enum.StrEnum):
    """What happens to a receiver; see the module docstring."""

    RELEASE = "release"
    REACH_GATE = "reach_gate"
    REACH_POINT = "reach_point"
    CIRCLE_DONE = "circle_done"
    HOLD = "hold"
    MOVE_UP = "move_up"
    DEPART = "depart"
    REACH_RENDEZVOUS = "reach_rendezvous"
    REFUEL_DONE = "refuel_done"
    DOCK_FAILED = "dock_failed"
    REASSIGNED = "reassigned"
    NO_SLOT = "no_slot"
    REACH_HOME = "reach_home"


S, E = State, Event

#: (state, event) -> (next state, action name run by the engine)
TRANSITIONS: dict[tuple[State, Event], tuple[State, str]] = {
    (S.MISSION, E.RELEASE): (S.CRUISE, "fly_to_tanker"),
    (S.MISSION, E.REASSIGNED): (S.MISSION, "keep_course"),
    (S.MISSION, E.NO_SLOT): (S.MISSION, "stand_down"),
    (S.CRUISE, E.REACH_GATE): (S.CRUISE, "enter_queue"),
    (S.CRUISE, E.REACH_POINT): (S.WAITING, "loiter"),
    (S.CRUISE, E.REACH_RENDEZVOUS): (S.REFUELING, "dock"),
    (S.CRUISE, E.REASSIGNED): (S.CRUISE, "fly_to_tanker"),
    (S.CRUISE, E.NO_SLOT): (S.RETURN, "fly_home"),
    (S.WAITING, E.CIRCLE_DONE): (S.WAITING, "decide"),
    (S.WAITING, E.HOLD): (S.WAITING, "loiter"),
    (S.WAITING, E.MOVE_UP): (S.WAITING, "move_up"),
    (S.WAITING, E.REACH_POINT): (S.WAITING, "loiter"),
    (S.WAITING, E.DEPART): (S.RENDEZVOUS, "fly_in"),
    (S.WAITING, E.REASSIGNED): (S.CRUISE, "leave_queue"),
    (S.WAITING, E.NO_SLOT): (S.RETURN, "leave_queue_home"),
    (S.RENDEZVOUS, E.REACH_RENDEZVOUS): (S.REFUELING, "dock"),
    (S.REFUELING, E.REFUEL_DONE): (S.RETURN, "fly_home"),
    (S.REFUELING, E.DOCK_FAILED): (S.CRUISE, "replan"),
    (S.RETURN, E.REACH_HOME): (S.MISSION, "end_track"),
}


def next_state(state: State, event: Event) -> tuple[State, str]:
    """The table row for ``(state, event)``; ``ValueError`` naming both when there is none."""
    try:
        return TRANSITIONS[(state, event)]
    except KeyError:
        raise ValueError(f"no transition from state {state.name.lower()} on event "
                         f"{event.value}") from None
