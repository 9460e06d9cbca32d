"""Hand-worked paths of :mod:`aar_opt.travel` that the mutation run showed unchecked
(results/mutation/README.md names each mutant these tests kill): the words, piece amounts and
leaving headings the simulation flies, which the route lengths alone do not show.

Receivers turn at rho = 800 m. The gate is T1's B gate with the tanker turned by pi/4 and
moved, so no heading is along an axis. ``u`` is the gate heading's unit vector, ``n`` its
left normal. Each path is also flown piece by piece (:func:`_fly`) to its end pose.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from aar_opt.checks.paths import dubins_m
from aar_opt.geometry import Racetracks, racetracks
from aar_opt.instance_format import instance_from_dict
from aar_opt.travel import (
    Path,
    approach_path,
    approach_paths,
    dubins_paths,
    free_heading_path,
    free_heading_paths,
    route_lengths_m,
)
from tests.helpers import instance_dict, receiver

RHO = 800.0
QUEUE = 1  # T1 B
# the two-turn path to a point one radius beside the start, with gamma = asin(1/4): a first
# arc 2 gamma (cos 2 gamma = 7/8: the second circle 2 rho from the first and rho from the
# point) and a second one 3 pi/2 + gamma
GAMMA = math.asin(0.25)
POSE_TOL = 1e-6  # metres and radians: a flown path ends on its target to round-off


def _data(*positions: tuple[list[float], float], travel: str = "euclidean") -> dict:
    data = instance_dict([receiver(f"R{i + 1}", position_m=p, heading_rad=h)
                          for i, (p, h) in enumerate(positions)] or None, travel=travel)
    data["tankers"][0].update(heading_rad=math.pi / 4, center_m=[5000.0, -3000.0])
    return data


def _tracks() -> Racetracks:
    return racetracks(instance_from_dict(_data()))


def _gate(tracks: Racetracks) -> tuple[np.ndarray, float, np.ndarray, np.ndarray]:
    h = float(tracks.gate_heading_rad[0, 1])
    u, n = np.array([math.cos(h), math.sin(h)]), np.array([-math.sin(h), math.cos(h)])
    return tracks.gate_m[0, 1], h, u, n


def _fly(path: Path) -> tuple[np.ndarray, float]:
    """End pose of ``path`` flown piece by piece: a turn by ``a`` about the centre one radius
    to its side, a straight of ``a`` metres along the heading."""
    assert len(path.amounts) == len(path.word)
    p, h = np.array(path.start_m, dtype=float), path.heading_rad
    for piece, a in zip(path.word, path.amounts, strict=True):
        if piece == "S":
            p = p + a * np.array([math.cos(h), math.sin(h)])
            continue
        s = 1.0 if piece == "L" else -1.0
        centre = p + s * path.radius_m * np.array([-math.sin(h), math.cos(h)])
        h += s * a
        p = centre - s * path.radius_m * np.array([-math.sin(h), math.cos(h)])
    return p, h


def _same_heading(a: float, b: float) -> bool:
    return abs(math.remainder(a - b, 2 * math.pi)) < POSE_TOL


def _check_flown(path: Path, end: np.ndarray, heading: float | None) -> None:
    p, h = _fly(path)
    np.testing.assert_allclose(p, end, atol=POSE_TOL)
    if heading is not None:
        assert _same_heading(h, heading)
    turns = sum(a for c, a in zip(path.word, path.amounts, strict=True) if c != "S")
    straights = sum(a for c, a in zip(path.word, path.amounts, strict=True) if c == "S")
    assert path.length_m == pytest.approx(path.radius_m * turns + straights, abs=POSE_TOL)


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_euclidean_approach_straight_then_one_turn(side: float) -> None:
    """From rho before the gate and 2 rho to its right (left for -1), on any heading: a
    straight rho on the heading h + pi/2 (h - pi/2), then a right (left) quarter turn into
    the gate: rho (1 + pi/2) = 2,056.637 m. Computed backwards from the gate, the word is
    LS (RS)."""
    tracks = _tracks()
    gate, h, u, n = _gate(tracks)
    start = gate - RHO * u - side * 2 * RHO * n
    path = approach_path(tracks, QUEUE, tuple(start), 1.0, RHO, "euclidean")
    assert path.word == ("SR" if side > 0 else "SL")
    assert path.amounts == pytest.approx((RHO, math.pi / 2))
    assert _same_heading(path.heading_rad, h + side * math.pi / 2)
    assert path.length_m == pytest.approx(RHO * (1 + math.pi / 2))
    assert (path.start_m, path.radius_m) == (tuple(start), RHO)
    _check_flown(path, gate, h)
    length, word, _, leave = approach_paths(tracks, start[None], np.array([1.0]),
                                            np.array([RHO]), "euclidean")
    assert int(word[0, QUEUE]) == (0 if side > 0 else 1)
    assert _same_heading(float(leave[0, QUEUE]), h + side * math.pi / 2)


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_euclidean_approach_from_beside_the_gate(side: float) -> None:
    """From one radius to the left of the gate (right for -1): no straight fits; a left
    turn of 3 pi/2 + gamma and a right one of 2 gamma (mirrored), leaving on
    h + pi/2 + gamma: rho (3 pi/2 + 3 gamma) = 4,376.396 m. Backwards the word is LR (RL)."""
    tracks = _tracks()
    gate, h, _, n = _gate(tracks)
    start = gate + side * RHO * n
    path = approach_path(tracks, QUEUE, tuple(start), 0.0, RHO, "euclidean")
    assert path.word == ("LR" if side > 0 else "RL")
    assert path.amounts == pytest.approx((3 * math.pi / 2 + GAMMA, 2 * GAMMA))
    assert _same_heading(path.heading_rad, h + side * (math.pi / 2 + GAMMA))
    assert path.length_m == pytest.approx(RHO * (3 * math.pi / 2 + 3 * GAMMA))
    _check_flown(path, gate, h)
    word = approach_paths(tracks, start[None], np.zeros(1), np.array([RHO]), "euclidean")[1]
    assert int(word[0, QUEUE]) == (2 if side > 0 else 3)


def test_route_lengths_are_the_approach_plus_the_procedure() -> None:
    """The four euclidean starts above, as receivers: d(i, T1 B) is each approach plus the
    procedure."""
    tracks = _tracks()
    gate, _, u, n = _gate(tracks)
    starts = [gate - RHO * u - 2 * RHO * n, gate - RHO * u + 2 * RHO * n, gate + RHO * n,
              gate - RHO * n]
    instance = instance_from_dict(_data(*[(s.tolist(), 0.5) for s in starts]))
    approach = RHO * np.array([1 + math.pi / 2, 1 + math.pi / 2, 3 * math.pi / 2 + 3 * GAMMA,
                               3 * math.pi / 2 + 3 * GAMMA])
    np.testing.assert_allclose(route_lengths_m(instance, tracks)[:, QUEUE],
                               approach + tracks.procedure_m, rtol=1e-12)


def test_dubins_approach_turn_straight_turn() -> None:
    """Facing against the gate heading, 4 rho to the left of the gate: a left quarter turn,
    a straight 2 rho and a left quarter turn into the gate (LSL): rho (pi + 2) = 4,113.274 m.
    A Dubins path leaves on the start heading."""
    tracks = _tracks()
    gate, h, _, n = _gate(tracks)
    start = gate + 4 * RHO * n
    path = approach_path(tracks, QUEUE, tuple(start), h + math.pi, RHO, "dubins")
    assert path.word == "LSL"
    assert path.amounts == pytest.approx((math.pi / 2, 2 * RHO, math.pi / 2))
    assert (path.start_m, path.heading_rad, path.radius_m) == (tuple(start), h + math.pi, RHO)
    assert path.length_m == pytest.approx(RHO * (math.pi + 2))
    _check_flown(path, gate, h)
    _, word, _, leave = approach_paths(tracks, start[None], np.array([h + math.pi]),
                                       np.array([RHO]), "dubins")
    assert word.dtype == np.int64 and int(word[0, QUEUE]) == 0
    np.testing.assert_allclose(leave, h + math.pi)


# end poses in the frame of the start (heading +x), in radii: a hand-worked word and amounts
# for the turn-straight-turn words, the word alone (found by flying it) for the three turns
DUBINS_CASES = [
    ((0.0, 4.0, math.pi), "LSL", (math.pi / 2, 2.0, math.pi / 2)),
    ((0.0, -4.0, math.pi), "RSR", (math.pi / 2, 2.0, math.pi / 2)),
    ((2.0, 3.0, 0.0), "LSR", (math.pi / 2, 1.0, math.pi / 2)),
    ((2.0, -3.0, 0.0), "RSL", (math.pi / 2, 1.0, math.pi / 2)),
    ((1.0, 0.5, math.pi), "RLR", None),
    ((1.0, -0.5, math.pi), "LRL", None),
]


@pytest.mark.parametrize(("end", "expected", "amounts"), DUBINS_CASES)
def test_dubins_paths_words_and_amounts(end: tuple[float, float, float], expected: str,
                                        amounts: tuple[float, ...] | None) -> None:
    """From (1,000, -500) on heading 0.7: the straight in metres, the turns in radians (the
    middle turn of RLR and LRL too), and the path flown ends on the end pose."""
    start, h0 = np.array([1000.0, -500.0]), 0.7
    u, n = np.array([math.cos(h0), math.sin(h0)]), np.array([-math.sin(h0), math.cos(h0)])
    target = start + RHO * (end[0] * u + end[1] * n)
    length, word, got = dubins_paths(start, np.array(h0), target, np.array(h0 + end[2]),
                                     np.array(RHO))
    assert word.dtype == np.int64
    path = Path(tuple(start), h0, RHO, expected, tuple(float(a) for a in got), float(length))
    assert ("LSL", "RSR", "LSR", "RSL", "RLR", "LRL")[int(word)] == expected
    if amounts is not None:
        scaled = tuple(a * RHO if c == "S" else a for c, a in zip(expected, amounts,
                                                                   strict=True))
        assert tuple(got) == pytest.approx(scaled)
    _check_flown(path, target, h0 + end[2])


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_free_heading_path_home(side: float) -> None:
    """From (100, 200) on heading 0.3 to the point rho ahead and 2 rho to the left (right):
    a left (right) quarter turn and a straight rho, rho (1 + pi/2) = 2,056.637 m."""
    start, h0 = (100.0, 200.0), 0.3
    u, n = np.array([math.cos(h0), math.sin(h0)]), np.array([-math.sin(h0), math.cos(h0)])
    target = np.array(start) + RHO * u + side * 2 * RHO * n
    path = free_heading_path(start, h0, RHO, (float(target[0]), float(target[1])))
    assert path.word == ("LS" if side > 0 else "RS")
    assert path.amounts == pytest.approx((math.pi / 2, RHO))
    assert (path.start_m, path.heading_rad, path.radius_m) == (start, h0, RHO)
    assert path.length_m == pytest.approx(RHO * (1 + math.pi / 2))
    _check_flown(path, target, h0 + side * math.pi / 2)


def test_no_warnings_at_a_turning_centre_or_far_away() -> None:
    """The point at the centre of the left turning circle (0, rho) divides by zero in the
    two-turn paths, a far one takes them out of reach (an arccos argument above 1): neither
    warns. The centre is reached by the right-left path of length rho (3 pi/2 + 3 gamma)."""
    x, y = np.array([0.0, 0.0, 50 * RHO]), np.array([RHO, -RHO, 3 * RHO])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        length, word, amounts = free_heading_paths(x, y, np.array(RHO))
    assert (word.dtype, amounts.dtype) == (np.int64, np.float64)
    np.testing.assert_allclose(length[:2], RHO * (3 * math.pi / 2 + 3 * GAMMA))
    assert word[:2].tolist() == [3, 2]


@pytest.mark.parametrize("distance_m", [700.0, 800.0])
def test_a_receiver_straight_before_the_gate(distance_m: float) -> None:
    """On the entry line's extension, 700 m and 800 m before the gate: the approach is that
    straight. (The free-heading path's first turn, 0, rounded there to just under 2 pi, and
    a full extra circle was priced: 2 pi rho = 5,026.5 m too long.)"""
    tracks = _tracks()
    gate, h, u, _ = _gate(tracks)
    start = gate - distance_m * u
    path = approach_path(tracks, QUEUE, tuple(start), 0.0, RHO, "euclidean")
    assert path.length_m == pytest.approx(distance_m, abs=POSE_TOL)
    _check_flown(path, gate, h)


@pytest.mark.parametrize("turn_rad", [0.25, 1.0, 2.0])
@pytest.mark.parametrize("sense", [1.0, -1.0])
def test_dubins_path_along_the_turning_circle(turn_rad: float, sense: float) -> None:
    """An end pose on the start's own turning circle, a turn of 0.25, 1 or 2 rad on from it:
    the path is that arc, rho * turn, as the validator's :func:`aar_opt.checks.paths.dubins_m`
    finds. (The straight of the turn-straight-turn words, of length 0 there, came out as the
    square root of a negative round-off or on a heading just off, and a word with a full
    extra circle or a longer one was kept.)"""
    start, h0 = np.array([1000.0, -500.0]), 0.7
    centre = start + sense * RHO * np.array([-math.sin(h0), math.cos(h0)])
    h1 = h0 + sense * turn_rad
    end = centre - sense * RHO * np.array([-math.sin(h1), math.cos(h1)])
    length, word, amounts = dubins_paths(start, np.array(h0), end, np.array(h1), np.array(RHO))
    assert float(length) == pytest.approx(RHO * turn_rad, abs=POSE_TOL)
    checked = dubins_m(start[None], np.array([h0]), end[None], np.array([h1]), np.array([RHO]))
    assert float(length) == pytest.approx(float(checked[0, 0]), abs=POSE_TOL)
    path = Path(tuple(start), h0, RHO, ("LSL", "RSR", "LSR", "RSL", "RLR", "LRL")[int(word)],
                tuple(float(a) for a in amounts), float(length))
    _check_flown(path, end, h1)
