"""The instance JSON format ``aar-opt/instance@1``, read and written exactly as SPEC §9 gives it.

Loading validates every field and raises :class:`ValueError` (bad value) or :class:`TypeError`
(wrong kind) with a message naming the aircraft, the field and the value, e.g.
``receiver R7: fuel_kg -3.0 must be >= 0``.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from aar_opt.instance import (
    TRAVEL_MODES,
    FloatArray,
    Instance,
    Receivers,
    Tankers,
)

FORMAT = "aar-opt/instance@1"

# (field, kind, check) per aircraft field; kind "number", "point", "class" or "id".
Check = tuple[str, str, Callable[[FloatArray], NDArray[np.bool_]] | None, str]

_TANKER_FIELDS: tuple[Check, ...] = (
    ("speed_m_s", "number", lambda v: v > 0, "> 0"),
    ("thrust_factor", "number", lambda v: v > 1, "> 1"),
    ("refuel_time_s", "number", lambda v: v > 0, "> 0"),
    ("operation_time_s", "number", lambda v: v >= 0, ">= 0"),
    ("margin", "number", lambda v: v >= 1, ">= 1"),
    ("center_m", "point", None, ""),
    ("heading_rad", "number", None, ""),
    ("phase_s", "number", None, ""),
)

_RECEIVER_FIELDS: tuple[Check, ...] = (
    ("release_s", "number", lambda v: v >= 0, ">= 0"),
    ("position_m", "point", None, ""),
    ("heading_rad", "number", None, ""),
    ("speed_min_m_s", "number", lambda v: v > 0, "> 0"),
    ("speed_max_m_s", "number", lambda v: v > 0, "> 0"),
    ("turn_radius_m", "number", lambda v: v > 0, "> 0"),
    ("fuel_kg", "number", lambda v: v >= 0, ">= 0"),
    ("capacity_kg", "number", lambda v: v > 0, "> 0"),
    ("range_m_per_kg", "number", lambda v: v > 0, "> 0"),
    ("loiter_burn_kg_s", "number", lambda v: v >= 0, ">= 0"),
    ("reserve_kg", "number", lambda v: v >= 0, ">= 0"),
    ("priority_class", "class", None, ""),
    ("weight", "number", lambda v: v >= 0, ">= 0"),
)

_TOP_FIELDS = (
    "format", "name", "travel", "gravity_m_s2", "horizon_passes", "queue", "tankers",
    "receivers",
)
_QUEUE_FIELDS = ("points_per_side", "offset_m")


def _is_number(value: object) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def _check_keys(where: str, record: Mapping[str, Any], expected: Sequence[str]) -> None:
    missing = [k for k in expected if k not in record]
    if missing:
        raise ValueError(f"{where}: missing field {missing[0]!r}")
    unknown = [k for k in record if k not in expected]
    if unknown:
        raise ValueError(f"{where}: unknown field {unknown[0]!r}")


def _number(where: str, field: str, value: object) -> float:
    if not _is_number(value):
        raise TypeError(f"{where}: {field} {value!r} must be a number")
    number = float(value)  # type: ignore[arg-type]
    if not math.isfinite(number):
        raise ValueError(f"{where}: {field} {value!r} must be finite")
    return number


def _aircraft_label(kind: str, index: int, record: object) -> str:
    if isinstance(record, Mapping) and isinstance(record.get("id"), str):
        return f"{kind} {record['id']}"
    return f"{kind} #{index}"


def _parse_fleet(
    kind: str, records: object, checks: Sequence[Check]
) -> tuple[tuple[str, ...], dict[str, FloatArray]]:
    if not isinstance(records, list):
        raise TypeError(f"instance: {kind}s must be a list, not {type(records).__name__}")
    if not records:
        raise ValueError(f"instance: {kind}s must not be empty")
    expected = ["id", *(c[0] for c in checks)]
    columns: dict[str, list[Any]] = {c[0]: [] for c in checks}
    ids: list[str] = []
    for index, record in enumerate(records):
        where = _aircraft_label(kind, index, record)
        if not isinstance(record, Mapping):
            raise TypeError(f"{where}: must be an object, not {type(record).__name__}")
        _check_keys(where, record, expected)
        if not isinstance(record["id"], str) or not record["id"]:
            raise TypeError(f"{where}: id {record['id']!r} must be a non-empty string")
        ids.append(record["id"])
        for field, shape, _, _ in checks:
            value = record[field]
            if shape == "point":
                if not (isinstance(value, list) and len(value) == 2):
                    raise TypeError(f"{where}: {field} {value!r} must be a list [x, y]")
                columns[field].append([_number(where, field, v) for v in value])
            elif shape == "class":
                if value is not None and (not isinstance(value, int) or isinstance(value, bool)):
                    raise TypeError(f"{where}: {field} {value!r} must be an integer or null")
                columns[field].append(math.nan if value is None else float(value))
            else:
                columns[field].append(_number(where, field, value))
    seen: set[str] = set()
    for aircraft_id in ids:
        if aircraft_id in seen:
            raise ValueError(f"{kind} {aircraft_id}: duplicate id {aircraft_id!r}")
        seen.add(aircraft_id)
    arrays = {k: np.asarray(v, dtype=np.float64) for k, v in columns.items()}
    for field, _, check, rule in checks:
        if check is None:
            continue
        bad = np.flatnonzero(~check(arrays[field]))
        if bad.size:
            i = int(bad[0])
            raise ValueError(f"{kind} {ids[i]}: {field} {float(arrays[field][i])!r} must be {rule}")
    return tuple(ids), arrays


def _first_bad(
    kind: str, ids: Sequence[str], mask: NDArray[np.bool_], text: Callable[[int], str]
) -> None:
    bad = np.flatnonzero(mask)
    if bad.size:
        i = int(bad[0])
        raise ValueError(f"{kind} {ids[i]}: {text(i)}")


def instance_from_dict(data: object) -> Instance:
    """Build and validate an :class:`Instance` from the parsed ``aar-opt/instance@1`` JSON.

    Raises ``ValueError`` or ``TypeError`` naming the aircraft, the field and the value.
    """
    if not isinstance(data, Mapping):
        raise TypeError(f"instance: must be a JSON object, not {type(data).__name__}")
    if "format" in data and data["format"] != FORMAT:
        raise ValueError(f"instance: format {data['format']!r} is not {FORMAT!r}")
    _check_keys("instance", data, _TOP_FIELDS)
    if not isinstance(data["name"], str):
        raise TypeError(f"instance: name {data['name']!r} must be a string")
    if data["travel"] not in TRAVEL_MODES:
        raise ValueError(f"instance: travel {data['travel']!r} must be one of {TRAVEL_MODES}")
    gravity = _number("instance", "gravity_m_s2", data["gravity_m_s2"])
    if gravity <= 0:
        raise ValueError(f"instance: gravity_m_s2 {gravity!r} must be > 0")
    horizon = data["horizon_passes"]
    if horizon is not None:
        if not isinstance(horizon, int) or isinstance(horizon, bool):
            raise TypeError(f"instance: horizon_passes {horizon!r} must be an integer or null")
        if horizon < 1:
            raise ValueError(f"instance: horizon_passes {horizon!r} must be >= 1")
    queue = data["queue"]
    if not isinstance(queue, Mapping):
        raise TypeError(f"instance: queue {queue!r} must be an object")
    _check_keys("queue", queue, _QUEUE_FIELDS)
    points = queue["points_per_side"]
    if not isinstance(points, int) or isinstance(points, bool):
        raise TypeError(f"queue: points_per_side {points!r} must be an integer")
    if points < 1:
        raise ValueError(f"queue: points_per_side {points!r} must be >= 1")
    offset = _number("queue", "offset_m", queue["offset_m"])
    if offset < 0:
        raise ValueError(f"queue: offset_m {offset!r} must be >= 0")

    tanker_ids, t = _parse_fleet("tanker", data["tankers"], _TANKER_FIELDS)
    receiver_ids, r = _parse_fleet("receiver", data["receivers"], _RECEIVER_FIELDS)
    _first_bad(
        "receiver", receiver_ids, r["speed_min_m_s"] > r["speed_max_m_s"],
        lambda i: f"speed_min_m_s {float(r['speed_min_m_s'][i])!r} must be <= speed_max_m_s "
        f"{float(r['speed_max_m_s'][i])!r}",
    )
    _first_bad(
        "receiver", receiver_ids, r["fuel_kg"] > r["capacity_kg"],
        lambda i: f"fuel_kg {float(r['fuel_kg'][i])!r} must be <= capacity_kg "
        f"{float(r['capacity_kg'][i])!r}",
    )
    _first_bad(
        "receiver", receiver_ids, r["reserve_kg"] > r["fuel_kg"],
        lambda i: f"reserve_kg {float(r['reserve_kg'][i])!r} must be <= fuel_kg "
        f"{float(r['fuel_kg'][i])!r}",
    )
    return Instance(
        name=data["name"],
        travel=data["travel"],
        gravity_m_s2=gravity,
        horizon_passes=horizon,
        queue_points_per_side=points,
        queue_offset_m=offset,
        tankers=Tankers(ids=tanker_ids, **t),
        receivers=Receivers(ids=receiver_ids, **r),
    )


def _fleet_records(fleet: Tankers | Receivers, checks: Sequence[Check]) -> list[dict[str, Any]]:
    records = []
    for i, aircraft_id in enumerate(fleet.ids):
        record: dict[str, Any] = {"id": aircraft_id}
        for field, shape, _, _ in checks:
            value = getattr(fleet, field)[i]
            if shape == "point":
                record[field] = [float(value[0]), float(value[1])]
            elif shape == "class":
                record[field] = None if math.isnan(value) else int(value)
            else:
                record[field] = float(value)
        records.append(record)
    return records


def instance_to_dict(instance: Instance) -> dict[str, Any]:
    """The ``aar-opt/instance@1`` JSON object of an instance."""
    return {
        "format": FORMAT,
        "name": instance.name,
        "travel": instance.travel,
        "gravity_m_s2": instance.gravity_m_s2,
        "horizon_passes": instance.horizon_passes,
        "queue": {
            "points_per_side": instance.queue_points_per_side,
            "offset_m": instance.queue_offset_m,
        },
        "tankers": _fleet_records(instance.tankers, _TANKER_FIELDS),
        "receivers": _fleet_records(instance.receivers, _RECEIVER_FIELDS),
    }


def load_instance(path: str | Path) -> Instance:
    """Read and validate an instance JSON file.

    Raises ``ValueError`` for unreadable JSON or bad values, ``TypeError`` for wrong kinds.
    """
    text = Path(path).read_text()
    try:
        data = json.loads(text)
    except json.JSONDecodeError as error:
        raise ValueError(f"{path}: not valid JSON ({error})") from None
    return instance_from_dict(data)


def save_instance(instance: Instance, path: str | Path) -> None:
    """Write an instance as ``aar-opt/instance@1`` JSON (one receiver per line)."""
    data = instance_to_dict(instance)
    receivers = data.pop("receivers")
    head = json.dumps(data, indent=1)[:-2]
    body = ",\n  ".join(json.dumps(r) for r in receivers)
    Path(path).write_text(f'{head},\n "receivers": [\n  {body}\n ]\n}}\n')


def check_instance(instance: Instance) -> Instance:
    """Validate an instance built in code by a JSON round trip; returns it unchanged."""
    instance_from_dict(json.loads(json.dumps(instance_to_dict(instance))))
    return instance
