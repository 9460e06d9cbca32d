"""Problem data: tankers and receivers as frozen struct-of-arrays, and the instance.

The JSON format that reads, checks and writes them is :mod:`aar_opt.instance_format`.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

TRAVEL_MODES = ("euclidean", "dubins")
STANDARD_GRAVITY_M_S2 = 9.80665

FloatArray = NDArray[np.float64]


def _freeze(array: NDArray[Any]) -> NDArray[Any]:
    array.flags.writeable = False
    return array


def _fields_equal(a: object, b: object) -> bool:
    for field in dataclasses.fields(a):  # type: ignore[arg-type]
        x, y = getattr(a, field.name), getattr(b, field.name)
        if isinstance(x, np.ndarray):
            if not np.array_equal(x, y, equal_nan=x.dtype.kind == "f"):
                return False
        elif x != y:
            return False
    return True


class _Fleet:
    """Shared behaviour of the fleets: arrays frozen on creation, equality by array values."""

    __slots__ = ()
    ids: tuple[str, ...]

    def __post_init__(self) -> None:
        for field in dataclasses.fields(self):  # type: ignore[arg-type]
            value = getattr(self, field.name)
            if isinstance(value, np.ndarray):
                _freeze(value)

    def __eq__(self, other: object) -> bool:
        return type(other) is type(self) and _fields_equal(self, other)

    def __len__(self) -> int:
        return len(self.ids)


@dataclass(frozen=True, slots=True, eq=False)
class Tankers(_Fleet):
    """All tankers of an instance, one array entry per tanker (struct of arrays).

    ``center_m`` has shape (K, 2): the racetrack centre in the world frame; ``heading_rad`` the
    rotation of the racetrack frame (its refuel legs lie along the rotated x axis); ``phase_s``
    the time the tanker passes its rendezvous point A for pass 0.
    """

    ids: tuple[str, ...]
    speed_m_s: FloatArray
    thrust_factor: FloatArray
    refuel_time_s: FloatArray
    operation_time_s: FloatArray
    margin: FloatArray
    center_m: FloatArray
    heading_rad: FloatArray
    phase_s: FloatArray


@dataclass(frozen=True, slots=True, eq=False)
class Receivers(_Fleet):
    """All receivers of an instance, one array entry per receiver (struct of arrays).

    ``position_m`` has shape (n, 2). ``priority_class`` holds the human-set class as a float,
    NaN where none is given (such receivers rank after every classed one).
    """

    ids: tuple[str, ...]
    release_s: FloatArray
    position_m: FloatArray
    heading_rad: FloatArray
    speed_min_m_s: FloatArray
    speed_max_m_s: FloatArray
    turn_radius_m: FloatArray
    fuel_kg: FloatArray
    capacity_kg: FloatArray
    range_m_per_kg: FloatArray
    loiter_burn_kg_s: FloatArray
    reserve_kg: FloatArray
    priority_class: FloatArray
    weight: FloatArray


@dataclass(frozen=True, slots=True, eq=False)
class Instance:
    """One refuelling scenario: tankers, receivers and the planning settings.

    ``travel`` is ``"euclidean"`` or ``"dubins"``; ``horizon_passes`` the number of passes per
    tanker that form slots (``None``: derived from the receivers' fuel deadlines);
    ``queue_points_per_side`` the queue length m per rendezvous point; ``queue_offset_m`` the
    safety margin ``l_offset`` of Eq. 5 in metres.
    """

    name: str
    travel: str
    gravity_m_s2: float
    horizon_passes: int | None
    queue_points_per_side: int
    queue_offset_m: float
    tankers: Tankers
    receivers: Receivers

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Instance):
            return False
        return all(
            getattr(self, f.name) == getattr(other, f.name) for f in dataclasses.fields(self)
        )

    @property
    def n_receivers(self) -> int:
        """Number of receivers n."""
        return len(self.receivers)

    @property
    def n_tankers(self) -> int:
        """Number of tankers K."""
        return len(self.tankers)

    def replace(self, **changes: Any) -> Instance:
        """A copy with the given fields replaced (the arrays are shared, read-only)."""
        return dataclasses.replace(self, **changes)

    def receiver_index(self, receiver_id: str) -> int:
        """Index of the receiver with this id; ``KeyError`` naming it when absent."""
        try:
            return self.receivers.ids.index(receiver_id)
        except ValueError:
            raise KeyError(f"unknown receiver id {receiver_id!r}") from None

    def tanker_index(self, tanker_id: str) -> int:
        """Index of the tanker with this id; ``KeyError`` naming it when absent."""
        try:
            return self.tankers.ids.index(tanker_id)
        except ValueError:
            raise KeyError(f"unknown tanker id {tanker_id!r}") from None


def make_receivers(**columns: Any) -> Receivers:
    """Receivers from columns (sequences or arrays), converted to float64 arrays.

    ``ids`` is a sequence of strings; every other field of :class:`Receivers` is required.
    """
    ids = tuple(columns.pop("ids"))
    return Receivers(ids=ids, **{k: np.array(v, dtype=np.float64) for k, v in columns.items()})


def make_tankers(**columns: Any) -> Tankers:
    """Tankers from columns (sequences or arrays), converted to float64 arrays."""
    ids = tuple(columns.pop("ids"))
    return Tankers(ids=ids, **{k: np.array(v, dtype=np.float64) for k, v in columns.items()})
