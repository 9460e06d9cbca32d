"""Each receiver's route, arrival window, hold and fuel, and the refuelling sequence (SPEC §3).

- ``d(i, X)``: the approach to the gate of X (:mod:`~aar_opt.checks.paths`, by the instance's
  travel) plus the procedure;
- ``e = r + d / v_max`` and ``ebar = r + d / v_min`` (s);
- the hold before a slot at ``tau``: with ``wait = tau - ebar > 0``, the fewest whole loiter
  circles that can last it, ``N = max(1, ceil(wait / c_slow))``, and
  ``hold = max(wait, N c_fast)``, where ``c_fast = 2 pi r / v_max`` and
  ``c_slow = 2 pi r / v_min``; 0 when the receiver need not wait;
- ``phi = f - d / k - w hold`` (kg);
- the sequence of Eq. 12: ascending priority class (unclassed last), then ascending fuel at the
  nearest tanker's A, ``f - min_k d(i, A_k) / k``, then id.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from aar_opt.checks.paths import dubins_m, free_start_m
from aar_opt.checks.racetrack import Gates
from aar_opt.instance import Instance

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

TIME_TOL_S = 1e-6  # instants closer than this are one: a window met, a tie in order or queue
FUEL_TOL_KG = 1e-6  # fuel this far below a reserve still meets it
WHOLE_CIRCLES_TOL = 1e-12  # a wait of N slow circles up to round-off takes N circles, not N+1


@dataclass(frozen=True, slots=True)
class Routes:
    """Route length ``distance_m``, earliest ``earliest_s`` and latest no-hold arrival
    ``latest_s`` of every receiver at every rendezvous point, each (n, 2K), column 2k + side."""

    distance_m: FloatArray
    earliest_s: FloatArray
    latest_s: FloatArray


def routes(instance: Instance, gates: Gates) -> Routes:
    """Routes and arrival windows of every receiver of ``instance`` (module docstring)."""
    r = instance.receivers
    if instance.travel == "dubins":
        approach = dubins_m(r.position_m, r.heading_rad, gates.gate_m, gates.gate_heading_rad,
                            r.turn_radius_m)
    else:
        approach = free_start_m(r.position_m, gates.gate_m, gates.gate_heading_rad,
                                r.turn_radius_m)
    distance = approach + gates.procedure_m
    return Routes(distance_m=distance,
                  earliest_s=r.release_s[:, None] + distance / r.speed_max_m_s[:, None],
                  latest_s=r.release_s[:, None] + distance / r.speed_min_m_s[:, None])


def hold_s(instance: Instance, gates: Gates, receiver: IntArray, latest_s: FloatArray,
           time_s: FloatArray) -> FloatArray:
    """Hold (s) of each receiver meeting its tanker at ``time_s`` with no-hold arrival
    ``latest_s`` (arrays aligned with ``receiver``); 0 where it need not wait."""
    r, circle_m = instance.receivers, 2 * np.pi * gates.loiter_radius_m
    fastest, slowest = circle_m / r.speed_max_m_s[receiver], circle_m / r.speed_min_m_s[receiver]
    wait = time_s - latest_s
    circles = np.maximum(1.0, np.ceil(wait / slowest - WHOLE_CIRCLES_TOL))
    return np.where(wait > TIME_TOL_S, np.maximum(wait, circles * fastest), 0.0)


def fuel_kg(instance: Instance, receiver: IntArray, distance_m: FloatArray, hold: FloatArray
            ) -> FloatArray:
    """Fuel ``phi`` (kg) at refuel start after flying ``distance_m`` and holding ``hold`` s."""
    r = instance.receivers
    return (r.fuel_kg[receiver] - distance_m / r.range_m_per_kg[receiver]
            - r.loiter_burn_kg_s[receiver] * hold)


def sequence(instance: Instance, distance_m: FloatArray) -> tuple[IntArray, IntArray]:
    """The refuelling sequence (receiver indices, Eq. 12) and each receiver's class rank
    (position of its class among the distinct classes, unclassed last)."""
    r = instance.receivers
    at_a = r.fuel_kg - distance_m[:, 0::2].min(axis=1) / r.range_m_per_kg
    classes = [np.inf if np.isnan(c) else float(c) for c in r.priority_class]
    key = [(c, float(f), rid) for c, f, rid in zip(classes, at_a, r.ids, strict=True)]
    levels = sorted(set(classes))
    rank = np.array([levels.index(c) for c in classes], dtype=np.int64)
    return np.array(sorted(range(len(key)), key=key.__getitem__), dtype=np.int64), rank
