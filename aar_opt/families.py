"""The instance families' draws (SPEC §9), each seeded; :mod:`aar_opt.generate` finishes
them (reserves, horizon, witness).

Families:

``paper``
    The paper's Sec. V: one tanker (more stacked in parallel if asked), receivers released
    together at 0 west of the racetrack, fuel uniform in [1400, 1600] kg, earliest arrivals
    spread less than one period. The sequence (least fuel first) is drawn, not arranged, so
    the fuller, nearer receivers come last and hold longest.
``wave``
    Formations of 2–4 receivers returning in bursts (waves) of about six receivers per tanker
    to one or more parallel tankers sharing one phase; each formation's priority class is its
    place in the arrival order. Queues have two points per side, and draws whose earliest
    slots in sequence order overflow a queue are preferred
    (:func:`aar_opt.witness.queues_overflow`), so capacity binds; when none of
    :data:`aar_opt.generate.MAX_DRAWS` draws does, the first feasible one is kept.
``stream``
    Releases over a long horizon at about 90 % of the tankers' service rate (two receivers per
    period per tanker), tankers 250 km apart on a grid with staggered phases. Built backwards
    from a planned witness (slot first, then the receiver that flies to it), fully vectorised:
    the family for 1,000–100,000 receivers. Classes group consecutive slots; inside a class the
    fuel order follows the plan.
``tight``
    Smaller waves than ``wave`` (about four receivers per tanker) at a higher load and with
    1000–1300 kg; reserves sit a quarter to one period of holding below the witness fuel
    already at tightness 0, so fuel deadlines bind.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from aar_opt.geometry import Racetracks, racetracks
from aar_opt.instance import (
    STANDARD_GRAVITY_M_S2,
    Instance,
    Receivers,
    Tankers,
    make_receivers,
    make_tankers,
)
from aar_opt.slots import arrival_windows, flyable, hold_s
from aar_opt.travel import route_lengths_m

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

# The paper's tanker and receivers (SPEC §9 example numbers).
_TANKER = {"speed_m_s": 150.0, "thrust_factor": 1.5, "refuel_time_s": 200.0,
           "operation_time_s": 120.0, "margin": 1.1}
_QUEUE_OFFSET_M = 300.0
_TURN_RADIUS_M = 800.0
_CAPACITY_KG = 3000.0
_STREAM_LOAD = 0.9
_STREAM_SPACING_M = 250_000.0


@dataclass(frozen=True, slots=True)
class Draft:
    """One draw: the instance with provisional reserves (the family's floor, kg), the most
    its reserves may sit below the witness fuel at tightness 0 (kg), a planned witness
    (slot tanker, side, pass per receiver) or ``None`` to search one, and whether to prefer
    draws whose queues overflow without capacity (C4 binds)."""

    instance: Instance
    slack_cap_kg: FloatArray
    plan: tuple[IntArray, IntArray, IntArray] | None
    fill_queues: bool = False


# --------------------------------------------------------------------------- shared pieces


def _tankers(k: int, centers: FloatArray, phases: FloatArray) -> Tankers:
    return make_tankers(
        ids=[f"T{j + 1}" for j in range(k)],
        **{name: np.full(k, value) for name, value in _TANKER.items()},
        center_m=centers, heading_rad=np.zeros(k), phase_s=phases,
    )


def _tracks(tankers: Tankers, points_per_side: int) -> Racetracks:
    """Racetracks of ``tankers`` with loiter circles of the largest receiver turn radius."""
    probe = make_receivers(
        ids=["probe"], release_s=[0.0], position_m=[[0.0, 0.0]], heading_rad=[0.0],
        speed_min_m_s=[60.0], speed_max_m_s=[110.0], turn_radius_m=[_TURN_RADIUS_M],
        fuel_kg=[1.0], capacity_kg=[1.0], range_m_per_kg=[1.0], loiter_burn_kg_s=[0.0],
        reserve_kg=[0.0], priority_class=[np.nan], weight=[1.0],
    )
    return racetracks(_instance("probe", tankers, probe, points_per_side))


def _instance(name: str, tankers: Tankers, receivers: Receivers, points_per_side: int) -> Instance:
    return Instance(
        name=name, travel="euclidean", gravity_m_s2=STANDARD_GRAVITY_M_S2, horizon_passes=None,
        queue_points_per_side=points_per_side, queue_offset_m=_QUEUE_OFFSET_M,
        tankers=tankers, receivers=receivers,
    )


def _stacked_centers(k: int, points_per_side: int) -> FloatArray:
    """Centres (m) of k parallel racetracks stacked along y, queues and tracks well clear."""
    probe = _tracks(_tankers(1, np.zeros((1, 2)), np.zeros(1)), points_per_side)
    outboard = float(probe.turn_radius_m[0]) + points_per_side * probe.queue_spacing_m + (
        probe.loiter_radius_m)
    spacing = 2 * outboard + 2 * _QUEUE_OFFSET_M + 2000.0
    y = spacing * (np.arange(k) - (k - 1) / 2)
    return np.stack([np.zeros(k), y], axis=1)


def _receivers(
    position_m: FloatArray, release_s: FloatArray, fuel_kg: FloatArray, reserve_kg: FloatArray,
    classes: FloatArray, rng: np.random.Generator | None, target_m: FloatArray,
) -> Receivers:
    """Receivers heading for ``target_m`` (n, 2); performance drawn from ``rng`` when given,
    the paper's fixed numbers when ``rng`` is None. Drawn values are rounded (1 m, 0.1 s,
    0.1 kg, 0.1 m/s) so the files stay readable."""
    n = len(release_s)
    position_m = np.round(position_m)
    delta = target_m - position_m
    if rng is None:
        speed_min, speed_max = np.full(n, 60.0), np.full(n, 110.0)
        turn, range_, burn = np.full(n, _TURN_RADIUS_M), np.full(n, 400.0), np.full(n, 0.12)
        weight = np.ones(n)
    else:
        speed_min = np.round(rng.uniform(55.0, 65.0, n), 1)
        speed_max = np.round(rng.uniform(100.0, 120.0, n), 1)
        turn = np.round(rng.uniform(600.0, _TURN_RADIUS_M, n))
        range_ = np.round(rng.uniform(350.0, 450.0, n), 1)
        burn = np.round(rng.uniform(0.10, 0.14, n), 4)
        weight = rng.integers(1, 4, n).astype(np.float64)
    width = len(str(n))
    return make_receivers(
        ids=[f"R{i + 1:0{width}d}" for i in range(n)], release_s=np.round(release_s, 1),
        position_m=position_m, heading_rad=np.round(np.arctan2(delta[:, 1], delta[:, 0]), 4),
        speed_min_m_s=speed_min, speed_max_m_s=speed_max, turn_radius_m=turn,
        fuel_kg=np.round(fuel_kg, 1), capacity_kg=np.full(n, _CAPACITY_KG), range_m_per_kg=range_,
        loiter_burn_kg_s=burn, reserve_kg=reserve_kg, priority_class=classes, weight=weight,
    )


# --------------------------------------------------------------------------- families


def _draft_paper(rng: np.random.Generator, n: int, k: int) -> Draft | None:
    m = 4
    tankers = _tankers(k, _stacked_centers(k, m), np.zeros(k))
    bearing = rng.uniform(np.radians(150.0), np.radians(210.0), n)
    radius = rng.uniform(100_000.0, 170_000.0, n)
    position = radius[:, None] * np.stack([np.cos(bearing), np.sin(bearing)], axis=1)
    fuel = rng.uniform(1400.0, 1600.0, n)
    receivers = _receivers(position, np.zeros(n), fuel, np.full(n, 500.0), np.full(n, np.nan),
                           None, np.zeros((n, 2)))
    instance = _instance("paper", tankers, receivers, m)
    tracks = racetracks(instance)
    _, earliest, _ = arrival_windows(instance, tracks)
    first = earliest.min(axis=1)
    if first.max() - first.min() >= tracks.period_s.min():
        return None
    return Draft(instance, np.full(n, np.inf), None)


def _waves(
    rng: np.random.Generator, n: int, k: int, per_tanker: int, load: float,
    fuel_range: tuple[float, float], floor_kg: float,
) -> Instance:
    """Formations in waves of about ``per_tanker`` receivers per tanker around k stacked
    tankers; each formation's class is its place in the arrival order."""
    m = 2
    tankers = _tankers(k, _stacked_centers(k, m), np.zeros(k))
    period = float(_tracks(tankers, m).period_s[0])
    sizes = rng.integers(2, 5, n)
    ends = np.cumsum(sizes)
    count = int(np.searchsorted(ends, n)) + 1
    sizes = np.diff(np.minimum(ends[:count], n), prepend=0)
    formation = np.repeat(np.arange(count), sizes)
    per_wave = per_tanker * k
    wave = (np.minimum(ends[:count], n) - sizes) // per_wave
    gap = per_wave / (2 * k) * period / load
    release = wave * gap + rng.uniform(0.0, period / 2, count)
    bearing = rng.uniform(0.0, 2 * np.pi, count)
    radius = rng.uniform(60_000.0, 140_000.0, count)
    leader = radius[:, None] * np.stack([np.cos(bearing), np.sin(bearing)], axis=1)
    position = leader[formation] + rng.normal(0.0, 1000.0, (n, 2))
    fuel = rng.uniform(*fuel_range, n)
    arrival = release + radius / 110.0  # formation's earliest arrival at the cluster (s)
    rank = np.empty(count)
    rank[np.lexsort((arrival, wave))] = np.arange(count)
    receivers = _receivers(position, release[formation], fuel, np.full(n, floor_kg),
                           rank[formation], rng, np.zeros((n, 2)))
    return _instance("wave", tankers, receivers, m)


def _draft_wave(rng: np.random.Generator, n: int, k: int) -> Draft:
    instance = _waves(rng, n, k, per_tanker=6, load=0.85, fuel_range=(1300.0, 1700.0),
                      floor_kg=450.0)
    return Draft(instance, np.full(n, np.inf), None, fill_queues=True)


def _draft_tight(rng: np.random.Generator, n: int, k: int) -> Draft:
    instance = _waves(rng, n, k, per_tanker=4, load=0.95, fuel_range=(1000.0, 1300.0),
                      floor_kg=0.0)
    period = float(racetracks(instance).period_s[0])
    cap = instance.receivers.loiter_burn_kg_s * rng.uniform(0.25, 1.0, n) * period
    return Draft(instance, cap, None)


def _draft_stream(rng: np.random.Generator, n: int, k: int) -> Draft:
    m = 3
    columns = math.ceil(math.sqrt(k))
    grid = np.stack([np.arange(k) % columns, np.arange(k) // columns], axis=1)
    centers = (grid - grid.mean(axis=0)) * _STREAM_SPACING_M
    probe = _tracks(_tankers(k, centers, np.zeros(k)), m)
    period = float(probe.period_s[0])
    step = period / (2 * k)
    tankers = _tankers(k, centers, np.arange(k, dtype=np.float64) * step)
    tracks = _tracks(tankers, m)

    # plan: n of the global slot sequence g (time g * step) at about _STREAM_LOAD
    max_hold = (m - 0.05) * period
    d_lo, d_hi = 40_000.0, 150_000.0
    g0 = math.ceil((d_hi / 55.0 + max_hold) / step) + 1
    span = math.ceil(n / _STREAM_LOAD)
    g = g0 + np.sort(rng.choice(span, size=n, replace=False))
    tanker, side, passes = g % k, (g // k) % 2, g // (2 * k)
    tau = tracks.pass_time_s(tanker, side, passes)
    point = tracks.rendezvous_m[tanker, side]

    # receivers flying to their planned point; holds below m periods keep capacity by design
    receivers = _receivers(np.zeros((n, 2)), np.zeros(n), np.zeros(n), np.zeros(n),
                           np.zeros(n), rng, np.ones((n, 2)))
    distance = rng.uniform(d_lo, d_hi, n)
    bearing = rng.uniform(0.0, 2 * np.pi, n)
    position = np.round(
        point + distance[:, None] * np.stack([np.cos(bearing), np.sin(bearing)], axis=1))
    receivers = dataclasses.replace(
        receivers, position_m=position,
        heading_rad=np.round(np.arctan2(*(point - position).T[::-1]), 4))
    index = np.arange(n)
    tracks = racetracks(_instance("stream", tankers, receivers, m))  # this fleet's loiter radius
    route = route_lengths_m(_instance("stream", tankers, receivers, m), tracks)
    distance = route[index, 2 * tanker + side]
    hold = np.where(rng.random(n) < 0.5, rng.uniform(0.0, max_hold, n), 0.0)
    speed = rng.uniform(receivers.speed_min_m_s, receivers.speed_max_m_s)
    release = np.floor((tau - hold - distance / speed) * 10.0) / 10.0  # down: keeps e <= tau
    # a hold whole circles cannot fly (too short, or too long for N circles and too short
    # for N + 1 at top speed) is dropped: the receiver flies in at a speed within its bounds
    released = _instance("stream", tankers, dataclasses.replace(receivers, release_s=release), m)
    latest = release + distance / receivers.speed_min_m_s
    flown = hold_s(released, tracks, index, latest, tau)[0]
    stuck = ~flyable(release + distance / receivers.speed_max_m_s, tau, flown)
    release = np.where(stuck, np.floor((tau - distance / speed) * 10.0) / 10.0, release)
    release = np.where(stuck & (tau - release > distance / receivers.speed_min_m_s),
                       tau - distance / receivers.speed_min_m_s, release)

    # sequence = plan order: classes of 4k consecutive slots, fuel at A ascending inside
    classes = (np.arange(n) // (4 * k)).astype(np.float64)
    target = _sorted_within(classes, rng.uniform(700.0, 1100.0, n))
    fuel = target + route[:, 0::2].min(axis=1) / receivers.range_m_per_kg
    cap = receivers.loiter_burn_kg_s * rng.uniform(1.0, 3.0, n) * period
    receivers = dataclasses.replace(receivers, release_s=release, fuel_kg=fuel,
                                    priority_class=classes)
    instance = _instance("stream", tankers, receivers, m)
    return Draft(instance, cap, (tanker.astype(np.int64), side.astype(np.int64),
                                  passes.astype(np.int64)))


def _sorted_within(groups: FloatArray, values: FloatArray) -> FloatArray:
    """``values`` rearranged so they ascend inside each run of equal (sorted) ``groups``."""
    order = np.lexsort((values, groups))
    return values[order]


# each family's draw from (rng, receivers, tankers); None: redraw
DRAFTS: dict[str, Callable[[np.random.Generator, int, int], Draft | None]] = {
    "paper": _draft_paper, "wave": _draft_wave, "stream": _draft_stream, "tight": _draft_tight,
}
