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
from scipy.spatial import cKDTree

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


def _area_separation(samples: Samples, tankers_m: FloatArray, labels: list[str]) -> Separation:
    steps, n = samples.state.shape
    k = tankers_m.shape[1]
    active = np.isin(samples.state, AREA_STATES)
    best = Separation(np.inf, None, np.nan)
    users = np.flatnonzero(active.any(axis=0))
    width = len(users) + k
    if width < 2:
        return best
    chunk = max(1, _PAIRS_PER_CHUNK // (width * width))
    tanker_index = np.arange(k)
    upper = np.triu(np.ones((width, width), dtype=bool), 1)
    for s0 in range(0, steps, chunk):
        s1 = min(steps, s0 + chunk)
        pos = np.concatenate([samples.position_m[s0:s1, users], tankers_m[s0:s1]], axis=1)
        valid = np.concatenate([active[s0:s1, users], np.ones((s1 - s0, k), bool)], axis=1)
        mask = valid[:, :, None] & valid[:, None, :] & upper[None]
        # a receiver joining a tanker is not measured against it
        partner = samples.partner[s0:s1, users]
        joining = partner[:, :, None] == tanker_index[None, None, :]
        mask[:, :len(users), len(users):] &= ~joining
        if not mask.any():
            continue
        delta = pos[:, :, None, :] - pos[:, None, :, :]
        dist = np.where(mask, np.hypot(delta[..., 0], delta[..., 1]), np.inf)
        flat = int(np.argmin(dist))
        step, a, b = np.unravel_index(flat, dist.shape)
        if dist[step, a, b] < best.distance_m:
            names = [labels[int(u)] for u in users] + labels[n:]
            best = Separation(float(dist[step, a, b]), (names[a], names[b]),
                              float(samples.time_s[s0 + step]))
    return best


def _receiver_separation(samples: Samples, labels: list[str]) -> Separation:
    airborne = np.isin(samples.state, AIRBORNE_STATES)
    best = Separation(np.inf, None, np.nan)
    for step in np.flatnonzero(airborne.sum(axis=1) >= 2):
        who = np.flatnonzero(airborne[step])
        points = samples.position_m[step, who]
        dist, index = cKDTree(points).query(points, k=2)
        a = int(np.argmin(dist[:, 1]))
        if dist[a, 1] < best.distance_m:
            best = Separation(float(dist[a, 1]),
                              (labels[int(who[a])], labels[int(who[index[a, 1]])]),
                              float(samples.time_s[step]))
    return best


def min_separation(
    samples: Samples, tankers_m: FloatArray, labels: list[str]
) -> tuple[Separation, Separation]:
    """(refuelling-area separation, airborne-receiver separation).

    ``tankers_m`` has shape (T, K, 2) on the same time grid; ``labels`` names the n receivers
    then the K tankers.
    """
    return _area_separation(samples, tankers_m, labels), _receiver_separation(samples, labels)
