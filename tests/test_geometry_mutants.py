"""Hand-worked values of :mod:`aar_opt.geometry` that the mutation run showed unchecked
(results/mutation/README.md names each mutant these tests kill).

The sample tanker (``tests.helpers.TANKER``): v = 150 m/s, leg time 352 s, L = 52,800 m
(half leg 26,400 m); with K_T = 1.5 the turn radius is R = 150**2 / g = 2,294.3615 m, and the
default queue of 3 points with l = 2 * 800 + 300 = 1,900 m.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from aar_opt.geometry import clearance, distance_to_track_m, racetracks
from aar_opt.instance_format import instance_from_dict
from tests.helpers import instance_dict

HALF_M = 26_400.0
RADIUS_M = 2294.3615  # R at K_T = 1.5, where sqrt(2 K_T - 2) = 1 hides a * swapped for a /


def test_turn_radius_with_a_thrust_factor_of_two() -> None:
    """Eq. 3 at K_T = 2: R = 150**2 / (9.80665 * sqrt(2)) = 1,622.3586 m, the half circle
    pi R / 150 = 33.9786 s, the period 2 (352 + 33.9786) = 771.9572 s, A = (-26,400, -R)."""
    data = instance_dict()
    data["tankers"][0]["thrust_factor"] = 2.0
    tracks = racetracks(instance_from_dict(data))
    assert tracks.turn_radius_m[0] == pytest.approx(1622.3586, abs=1e-3)
    assert tracks.arc_time_s[0] == pytest.approx(33.9786, abs=1e-3)
    assert tracks.period_s[0] == pytest.approx(771.9572, abs=1e-3)
    np.testing.assert_allclose(tracks.points_m[0, 0], [-HALF_M, -1622.3586], atol=1e-3)


def test_distance_to_a_moved_and_turned_track() -> None:
    """A track centred at (1,000, 2,000) with heading pi/2 (its legs along +y): the world
    point (1,000 + R + 500, 2,000) lies in its frame at (0, -(R + 500)), 500 m from the leg
    through A; (1,000, 2,000 - 26,400 - R - 700) lies at (-26,400 - R - 700, 0), 700 m
    outside the arc D->A."""
    data = instance_dict()
    data["tankers"][0].update(heading_rad=math.pi / 2, center_m=[1000.0, 2000.0])
    tracks = racetracks(instance_from_dict(data))
    points = np.array([[1000.0 + RADIUS_M + 500.0, 2000.0],
                       [1000.0, 2000.0 - HALF_M - RADIUS_M - 700.0]])
    np.testing.assert_allclose(distance_to_track_m(tracks, 0, points), [500.0, 700.0],
                               atol=1e-3)


def test_distance_to_the_left_arc_and_inside_the_track() -> None:
    """Left of the arc D->A by 1,000 m: (-26,400 - R - 1,000, 0) is 1,000 m away; inside
    the stadium at (-26,400 + R, 0), on the full left circle but not on its flown half, the
    nearest track is a leg, R away; at (-26,400 - 300, 0), 300 m beyond the leg ends on
    the axis, the arc is R - 300 away."""
    tracks = racetracks(instance_from_dict(instance_dict()))
    points = np.array([[-HALF_M - RADIUS_M - 1000.0, 0.0], [-HALF_M + RADIUS_M, 0.0],
                       [-HALF_M - 300.0, 0.0]])
    np.testing.assert_allclose(distance_to_track_m(tracks, 0, points),
                               [1000.0, RADIUS_M, RADIUS_M - 300.0], atol=1e-3)


def test_clearance_names_its_worst_circles() -> None:
    """Default placement: A1 and B1 are both 1,900 - 800 = 1,100 m from the track, the first
    found is A1; neighbouring circles A1, A2 are 1,900 - 1,600 = 300 m apart."""
    check = clearance(instance_from_dict(instance_dict()))
    assert check.worst_track == "circle T1 A1 to track T1"
    assert check.worst_circles == "circles T1 A1 and T1 A2"
    assert check.required_m == 300.0


def test_clearance_with_one_point_per_side() -> None:
    """m = 1: two circles, A1 = (-26,400, -(R + 1,900)) and B1 its mirror image, so their
    edges are hypot(52,800, 2 (R + 1,900)) - 2 * 800 = 51,862.236 m apart."""
    data = instance_dict()
    data["queue"]["points_per_side"] = 1
    check = clearance(instance_from_dict(data))
    expected = math.hypot(2 * HALF_M, 2 * (RADIUS_M + 1900.0)) - 1600.0
    assert check.circles_m == pytest.approx(expected, abs=1e-3)
    assert check.worst_circles == "circles T1 A1 and T1 B1"
    assert check.track_m == pytest.approx(1100.0, abs=1e-6)


def test_clearance_finds_a_circle_near_another_tanker() -> None:
    """T2 centred 2R + 5,700 + 900 m above T1: its lower leg runs 900 m above T1's B3 (at
    y = R + 3 * 1,900), whose circle then keeps 900 - 800 = 100 m; T2's A3 is as far from
    T1's upper leg (a tie, the first found being T1's B3)."""
    data = instance_dict()
    data["tankers"].append(dict(data["tankers"][0], id="T2",
                                center_m=[0.0, 2 * RADIUS_M + 5700.0 + 900.0]))
    check = clearance(instance_from_dict(data))
    assert check.track_m == pytest.approx(100.0, abs=1e-3)
    assert check.worst_track == "circle T1 B3 to track T2"
    assert check.circles_m == pytest.approx(300.0, abs=1e-6)
    assert not check.ok


def test_queue_points_of_a_moved_and_turned_track() -> None:
    """Heading 0: A_j = (-26,400, -R - 1,900 j) and B_j = (26,400, R + 1,900 j). Heading
    pi/2 maps local (x, y) to (-y, x), then the centre (1,000, 2,000) is added:
    A_1 = (1,000 + R + 1,900, 2,000 - 26,400), B_1 = (1,000 - R - 1,900, 2,000 + 26,400)."""
    tracks = racetracks(instance_from_dict(instance_dict()))
    np.testing.assert_allclose(tracks.queue_points_m[0, 0, :, 0], [-HALF_M] * 3, atol=1e-9)
    np.testing.assert_allclose(tracks.queue_points_m[0, 1, :, 0], [HALF_M] * 3, atol=1e-9)
    data = instance_dict()
    data["tankers"][0].update(heading_rad=math.pi / 2, center_m=[1000.0, 2000.0])
    turned = racetracks(instance_from_dict(data))
    np.testing.assert_allclose(turned.queue_points_m[0, 0, 0],
                               [1000.0 + RADIUS_M + 1900.0, 2000.0 - HALF_M], atol=1e-3)
    np.testing.assert_allclose(turned.queue_points_m[0, 1, 0],
                               [1000.0 - RADIUS_M - 1900.0, 2000.0 + HALF_M], atol=1e-3)


def test_gate_of_a_turned_track() -> None:
    """Heading pi/2: A = (R, -26,400), its outboard u = (1, 0) and w = -rot90(u) = (0, -1),
    so the gate G = A + 4 * 1,900 u + 800 w = (R + 7,600, -27,200), entered on heading
    -u: pi. At B, u = (-1, 0), w = (0, 1): G = (-R - 7,600, 27,200), heading 0."""
    data = instance_dict()
    data["tankers"][0]["heading_rad"] = math.pi / 2
    tracks = racetracks(instance_from_dict(data))
    np.testing.assert_allclose(tracks.gate_m[0, 0], [RADIUS_M + 7600.0, -27_200.0], atol=1e-3)
    np.testing.assert_allclose(tracks.gate_m[0, 1], [-RADIUS_M - 7600.0, 27_200.0], atol=1e-3)
    assert abs(math.remainder(tracks.gate_heading_rad[0, 0] - math.pi, 2 * math.pi)) < 1e-9
    assert abs(math.remainder(tracks.gate_heading_rad[0, 1], 2 * math.pi)) < 1e-9


def test_racetrack_arrays_are_read_only() -> None:
    """Every stage shares one Racetracks: its arrays cannot be written through."""
    tracks = racetracks(instance_from_dict(instance_dict()))
    for array in (tracks.period_s, tracks.points_m, tracks.queue_points_m, tracks.gate_m,
                  tracks.gate_heading_rad, tracks.outboard):
        with pytest.raises(ValueError, match="read-only"):
            array[(0,) * array.ndim] = 1.0


def test_distance_to_a_track_turned_by_a_quarter_of_pi() -> None:
    """Heading pi/4 (the track is symmetric under a half turn, so pi/2 cannot tell a frame
    turned the wrong way): the world point rot(pi/4) (0, -(R + 500)) is 500 m below the leg
    through A; turned by -pi/4 instead it would sit at (R + 500, 0), R from both legs."""
    data = instance_dict()
    data["tankers"][0]["heading_rad"] = math.pi / 4
    tracks = racetracks(instance_from_dict(data))
    offset = (RADIUS_M + 500.0) / math.sqrt(2.0)
    point = np.array([[offset, -offset]])
    np.testing.assert_allclose(distance_to_track_m(tracks, 0, point), [500.0], atol=1e-3)
