import math

import numpy as np
import pytest

from aar_opt.geometry import clearance, distance_to_track_m, racetracks
from aar_opt.instance_format import instance_from_dict
from tests.helpers import instance_dict, receiver


def test_racetrack_matches_hand_computation():
    # t_internal = (200 + 120) * 1.1 = 352 s;  L = 150 * 352 = 52,800 m
    # R = 150**2 / (9.80665 * sqrt(2*1.5 - 2)) = 22,500 / 9.80665 = 2,294.3615 m
    # t_arc = pi * R / v = pi * 2,294.3615 / 150 = 48.0530 s;  T = 2 * (352 + 48.0530) = 800.1060 s
    tracks = racetracks(instance_from_dict(instance_dict()))
    assert tracks.leg_time_s[0] == pytest.approx(352.0)
    assert tracks.leg_length_m[0] == pytest.approx(52_800.0)
    assert tracks.turn_radius_m[0] == pytest.approx(2294.3615, abs=1e-3)
    assert tracks.arc_time_s[0] == pytest.approx(48.0530, abs=1e-3)
    assert tracks.period_s[0] == pytest.approx(800.1060, abs=1e-3)
    a, b, c, d = tracks.points_m[0]
    np.testing.assert_allclose(a, [-26_400.0, -2294.3615], atol=1e-3)
    np.testing.assert_allclose(b, [26_400.0, 2294.3615], atol=1e-3)
    np.testing.assert_allclose(c, [26_400.0, -2294.3615], atol=1e-3)
    np.testing.assert_allclose(d, [-26_400.0, 2294.3615], atol=1e-3)


def test_queue_points_spaced_outboard():
    # l = 2 * 800 + 300 = 1,900 m; A_j = A - j*l along -y, B_j = B + j*l along +y
    tracks = racetracks(instance_from_dict(instance_dict()))
    assert tracks.queue_spacing_m == pytest.approx(1900.0)
    np.testing.assert_allclose(tracks.queue_points_m[0, 0, :, 1],
                               -2294.3615 - 1900.0 * np.arange(1, 4), atol=1e-3)
    np.testing.assert_allclose(tracks.queue_points_m[0, 1, :, 1],
                               2294.3615 + 1900.0 * np.arange(1, 4), atol=1e-3)


def test_rotation_and_centre():
    # heading pi/2 maps local (x, y) to (-y, x); centre shifts everything by (1000, 2000)
    data = instance_dict()
    data["tankers"][0].update(heading_rad=math.pi / 2, center_m=[1000.0, 2000.0])
    a = racetracks(instance_from_dict(data)).points_m[0, 0]
    np.testing.assert_allclose(a, [1000.0 + 2294.3615, 2000.0 - 26_400.0], atol=1e-3)


def test_pass_times():
    data = instance_dict()
    data["tankers"][0]["phase_s"] = 50.0
    tracks = racetracks(instance_from_dict(data))
    t = tracks.pass_time_s(np.array([0, 0]), np.array([0, 1]), np.array([2, 2]))
    np.testing.assert_allclose(t, [50.0 + 2 * 800.1060, 50.0 + 2.5 * 800.1060], atol=1e-2)


def test_distance_to_track():
    tracks = racetracks(instance_from_dict(instance_dict()))
    points = np.array([[0.0, 0.0], [0.0, -3294.3615], [26_400.0 + 3294.3615, 0.0]])
    # centre: R away from both legs; below the leg by 1,000 m; right of the arc by 1,000 m
    np.testing.assert_allclose(distance_to_track_m(tracks, 0, points),
                               [2294.3615, 1000.0, 1000.0], atol=1e-3)


def test_clearance_of_default_placement():
    # circle A1 centre is l = 1,900 m from A: 1,900 - 800 = 1,100 m to the track;
    # neighbouring circles: 1,900 - 2 * 800 = 300 m = l_offset
    check = clearance(instance_from_dict(instance_dict()))
    assert check.track_m == pytest.approx(1100.0)
    assert check.circles_m == pytest.approx(300.0)
    assert check.ok


def test_clearance_between_tankers_reports_overlap():
    data = instance_dict()
    second = dict(data["tankers"][0], id="T2", center_m=[0.0, 3000.0])
    data["tankers"].append(second)
    check = clearance(instance_from_dict(data))
    assert not check.ok
    assert "T2" in check.worst_track or "T2" in check.worst_circles


def test_loiter_radius_is_largest_receiver_radius():
    data = instance_dict([receiver("R1"), receiver("R2", turn_radius_m=1200.0)])
    tracks = racetracks(instance_from_dict(data))
    assert tracks.loiter_radius_m == 1200.0
    assert tracks.queue_spacing_m == pytest.approx(2 * 1200.0 + 300.0)
