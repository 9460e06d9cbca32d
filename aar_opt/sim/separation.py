"""Minimum separation between aircraft, from the sampled trajectories.

**What is measured.** The plan deconflicts the refuelling area, not the cruise: receivers
fly straight from their missions and may cross anywhere on the way in or home. So the
separation checked against ``offset_m`` is among the aircraft in the refuelling area — the
receivers waiting (loitering or moving up) and on the departure lane, and every tanker. A
receiver docked to a tanker is one aircraft with it (not counted apart), and a receiver on
its lane is not measured against the tanker it is joining (the join itself closes to zero).
For information, :func:`min_separation` also gives the smallest distance between any two
airborne receivers (cruise and return included, docked ones excepted).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from aar_opt.sim.kinematics import Samples
from aar_opt.sim.machine import State

FloatArray = NDArray[np.float64]

AREA_STATES = (State.WAITING, State.RENDEZVOUS)
AIRBORNE_STATES = (State.CRUISE, State.WAITING, State.RENDEZVOUS, State.RETURN)
_PAIRS_PER_CHUNK = 4_000_000


@dataclass(frozen=True, slots=True)
class Separation:
    """Smallest distance (m), the pair (aircraft labels) and the time (s) it occurs."""

    distance_m: float
    pair: tuple[str, str] | None
    time_s: float


def _closest(
    samples: Samples, tankers_m: FloatArray, active: NDArray[np.bool_], labels: list[str],
    with_tankers: bool,
) -> Separation:
    """Closest pair among the active receivers (and the tankers) over the time grid.

    Steps go in chunks; each chunk holds only the receivers active in it, so the cost
    follows the number of aircraft present together, not the fleet size.
    """
    steps, n = samples.state.shape
    k = tankers_m.shape[1] if with_tankers else 0
    best = Separation(np.inf, None, np.nan)
    tanker_index = np.arange(k)
    s0, chunk = 0, 256
    while s0 < steps:
        s1 = min(steps, s0 + chunk)
        users = np.flatnonzero(active[s0:s1].any(axis=0))
        width = len(users) + k
        if (s1 - s0) * width * width > _PAIRS_PER_CHUNK and s1 - s0 > 1:
            chunk = max(1, _PAIRS_PER_CHUNK // (width * width))
            continue
        if width >= 2:
            pos = samples.position_m[s0:s1, users]
            valid = active[s0:s1, users]
            if k:
                pos = np.concatenate([pos, tankers_m[s0:s1]], axis=1)
                valid = np.concatenate([valid, np.ones((s1 - s0, k), bool)], axis=1)
            mask = valid[:, :, None] & valid[:, None, :]
            mask &= np.triu(np.ones((width, width), dtype=bool), 1)[None]
            if k:  # a receiver joining a tanker is not measured against it
                joining = samples.partner[s0:s1, users][:, :, None] == tanker_index[None, None]
                mask[:, :len(users), len(users):] &= ~joining
            if mask.any():
                delta = pos[:, :, None, :] - pos[:, None, :, :]
                dist = np.where(mask, np.hypot(delta[..., 0], delta[..., 1]), np.inf)
                step, a, b = np.unravel_index(int(np.argmin(dist)), dist.shape)
                if dist[step, a, b] < best.distance_m:
                    names = [labels[int(u)] for u in users] + labels[n:n + k]
                    best = Separation(float(dist[step, a, b]), (names[a], names[b]),
                                      float(samples.time_s[s0 + step]))
        s0, chunk = s1, 256
    return best


def min_separation(
    samples: Samples, tankers_m: FloatArray, labels: list[str]
) -> tuple[Separation, Separation]:
    """(refuelling-area separation, airborne-receiver separation).

    ``tankers_m`` has shape (T, K, 2) on the same time grid; ``labels`` names the n receivers
    then the K tankers.
    """
    area = _closest(samples, tankers_m, np.isin(samples.state, AREA_STATES), labels, True)
    airborne = np.isin(samples.state, AIRBORNE_STATES)
    return area, _closest(samples, tankers_m, airborne, labels, False)
