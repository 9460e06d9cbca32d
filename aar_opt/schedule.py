"""Schedules: which slot (tanker, side, pass) each receiver refuels in; ``aar-opt/schedule@1``.

A :class:`Schedule` is a list of assignments held as aligned arrays. It may be broken (a
receiver missing or assigned twice): the validator reports such faults, it is not the loader's
job. Loading rejects only what cannot be read: unknown ids, wrong kinds, a bad side.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from aar_opt.geometry import SIDES
from aar_opt.instance import Instance

FORMAT = "aar-opt/schedule@1"

IntArray = NDArray[np.int64]
FloatArray = NDArray[np.float64]


@dataclass(frozen=True, slots=True, eq=False)
class Schedule:
    """Assignments as aligned arrays (one entry per assignment, receivers by index).

    ``time_s`` is the slot time the file states (NaN when it gives none); the validator checks
    it against the racetrack. ``meta`` carries the optional ``instance``, ``solver``,
    ``options``, ``status``, ``objective`` and ``bound`` of the file.
    """

    receiver: IntArray
    tanker: IntArray
    side: IntArray
    passes: IntArray
    time_s: FloatArray
    meta: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for array in (self.receiver, self.tanker, self.side, self.passes, self.time_s):
            array.flags.writeable = False

    def __len__(self) -> int:
        return len(self.receiver)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Schedule):
            return False
        return all(
            np.array_equal(getattr(self, n), getattr(other, n), equal_nan=True)
            for n in ("receiver", "tanker", "side", "passes", "time_s")
        )


def make_schedule(
    receiver: Any, tanker: Any, side: Any, passes: Any, time_s: Any = None,
    meta: dict[str, Any] | None = None,
) -> Schedule:
    """A schedule from sequences; ``time_s`` NaN where not given."""
    receiver = np.asarray(receiver, dtype=np.int64)
    times = np.full(len(receiver), np.nan) if time_s is None else np.asarray(time_s, float)
    return Schedule(
        receiver=receiver.copy(), tanker=np.asarray(tanker, dtype=np.int64).copy(),
        side=np.asarray(side, dtype=np.int64).copy(),
        passes=np.asarray(passes, dtype=np.int64).copy(), time_s=times.copy(),
        meta=dict(meta or {}),
    )


def _int_field(where: str, entry: Mapping[str, Any], name: str) -> int:
    value = entry.get(name)
    if not isinstance(value, int) or isinstance(value, bool):
        raise TypeError(f"{where}: {name} {value!r} must be an integer")
    return value


def schedule_from_dict(data: object, instance: Instance) -> Schedule:
    """Read a parsed ``aar-opt/schedule@1`` object against ``instance`` (ids to indices).

    Needs only ``format`` and ``assignments``. Raises ``ValueError``/``TypeError`` naming the
    entry and field on unknown ids, wrong kinds or a side other than "A"/"B".
    """
    if not isinstance(data, Mapping):
        raise TypeError(f"schedule: must be a JSON object, not {type(data).__name__}")
    if data.get("format") != FORMAT:
        raise ValueError(f"schedule: format {data.get('format')!r} is not {FORMAT!r}")
    entries = data.get("assignments")
    if not isinstance(entries, list):
        raise TypeError(f"schedule: assignments {entries!r} must be a list")
    receiver_index = {rid: i for i, rid in enumerate(instance.receivers.ids)}
    tanker_index = {tid: k for k, tid in enumerate(instance.tankers.ids)}
    rows: list[tuple[int, int, int, int, float]] = []
    for n, entry in enumerate(entries):
        where = f"schedule assignment #{n}"
        if not isinstance(entry, Mapping):
            raise TypeError(f"{where}: must be an object")
        rid, tid, side = entry.get("receiver"), entry.get("tanker"), entry.get("side")
        if rid not in receiver_index:
            raise ValueError(f"{where}: receiver {rid!r} is not in instance {instance.name!r}")
        if tid not in tanker_index:
            raise ValueError(f"{where}: tanker {tid!r} is not in instance {instance.name!r}")
        if side not in SIDES:
            raise ValueError(f"{where}: side {side!r} must be 'A' or 'B'")
        time = entry.get("time_s")
        if time is not None and (not isinstance(time, int | float) or isinstance(time, bool)):
            raise TypeError(f"{where}: time_s {time!r} must be a number")
        rows.append((
            receiver_index[rid], tanker_index[tid], SIDES.index(side),
            _int_field(where, entry, "pass"), math.nan if time is None else float(time),
        ))
    receiver, tanker, side, passes, time_s = (
        [row[c] for row in rows] for c in range(5)
    )
    meta = {k: data[k] for k in ("instance", "solver", "options", "status", "objective", "bound")
            if k in data}
    return make_schedule(receiver, tanker, side, passes, time_s, meta=meta)


def load_schedule(path: str | Path, instance: Instance) -> Schedule:
    """Read a schedule JSON file against ``instance``; ``ValueError`` if it is not JSON."""
    try:
        data = json.loads(Path(path).read_text())
    except json.JSONDecodeError as error:
        raise ValueError(f"{path}: not valid JSON ({error})") from None
    return schedule_from_dict(data, instance)


def _json_number(value: float | None) -> float | None:
    return None if value is None or not math.isfinite(value) else float(value)


def schedule_to_dict(
    instance: Instance, schedule: Schedule, time_s: FloatArray, queue_points: IntArray,
    objectives: Mapping[str, float] | None = None,
) -> dict[str, Any]:
    """The ``aar-opt/schedule@1`` object; slot times and queue points as the validator derives.

    Non-finite numbers (no objective, no bound) are written as null.
    """
    meta = schedule.meta
    assignments = [
        {
            "receiver": instance.receivers.ids[int(i)],
            "tanker": instance.tankers.ids[int(k)],
            "side": SIDES[int(s)],
            "pass": int(p),
            "time_s": float(t),
            "queue_point": int(q),
        }
        for i, k, s, p, t, q in zip(
            schedule.receiver, schedule.tanker, schedule.side, schedule.passes, time_s,
            queue_points, strict=True,
        )
    ]
    return {
        "format": FORMAT,
        "instance": meta.get("instance", instance.name),
        "solver": meta.get("solver"),
        "options": meta.get("options", {}),
        "status": meta.get("status"),
        "objective": _json_number(meta.get("objective")),
        "bound": _json_number(meta.get("bound")),
        "objectives": {k: _json_number(v) for k, v in (objectives or {}).items()},
        "assignments": assignments,
    }
