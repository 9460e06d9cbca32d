import math

import numpy as np
import pytest

from aar_opt.travel import dubins_free_heading_m, euclidean_m

RHO = 1.0


def _one(x: float, y: float, heading: float = 0.0, rho: float = RHO) -> float:
    return float(dubins_free_heading_m(np.zeros((1, 2)), np.array([heading]), np.array([rho]),
                                       np.array([[x, y]]))[0, 0])


def test_euclidean():
    d = euclidean_m(np.array([[0.0, 0.0], [3.0, 0.0]]), np.array([[3.0, 4.0]]))
    np.testing.assert_allclose(d, [[5.0], [4.0]])


def test_known_cases():
    assert _one(5.0, 0.0) == pytest.approx(5.0)  # straight ahead
    assert _one(0.0, 2.0) == pytest.approx(math.pi)  # half circle to the left
    assert _one(0.0, -2.0) == pytest.approx(math.pi)  # half circle to the right
    assert _one(1.0, 1.0) == pytest.approx(math.pi / 2)  # quarter circle
    # behind at (-3, 0): turn 3.785 rad around (0, 1), then the 3 m tangent
    assert _one(-3.0, 0.0) == pytest.approx(math.pi + 2 * math.atan(1 / 3) + 3.0)
    # scale: lengths scale with the radius and the distance
    assert _one(-300.0, 0.0, rho=100.0) == pytest.approx(100 * _one(-3.0, 0.0))


def test_heading_rotation():
    # the start heading rotates the problem: facing +y, the point (0, 5) is straight ahead
    assert _one(0.0, 5.0, heading=math.pi / 2) == pytest.approx(5.0)


def _arc(x, y, h, turn, angle):
    """Pose after turning by ``angle`` (>= 0) to the left (turn=+1) or right (-1), radius RHO."""
    cx, cy = x - turn * RHO * np.sin(h), y + turn * RHO * np.cos(h)
    h2 = h + turn * angle
    return cx + turn * RHO * np.sin(h2), cy - turn * RHO * np.cos(h2), h2


def _sampled_shortest(px: float, py: float, step: float) -> float:
    """Shortest sampled path turn-turn-straight (covers CS, CC and CCS) ending near (px, py)."""
    angles = np.arange(0.0, 2 * np.pi, step)
    a, b = np.meshgrid(angles, angles, indexing="ij")
    best = np.inf
    for t1 in (1, -1):
        for t2 in (1, -1):
            x1, y1, h1 = _arc(0.0, 0.0, 0.0, t1, a)
            x2, y2, h2 = _arc(x1, y1, h1, t2, b)
            dx, dy = px - x2, py - y2
            along = dx * np.cos(h2) + dy * np.sin(h2)
            across = np.abs(-dx * np.sin(h2) + dy * np.cos(h2))
            ok = (along >= -2 * step) & (across <= 2 * step * (1 + np.abs(along)))
            length = RHO * (a + b) + np.maximum(along, 0)
            if ok.any():
                best = min(best, float(length[ok].min()))
    return best


@pytest.mark.parametrize("point", [
    (5.0, 0.0), (-3.0, 0.0), (0.0, 1.0), (0.5, 0.5), (0.3, -0.2), (1.5, -1.5), (-0.5, 2.5),
    (2.0, 0.1), (0.0, 0.05), (-1.0, -0.5),
])
def test_dubins_against_sampled_three_arc_paths(point):
    step = 0.006
    sampled = _sampled_shortest(*point, step=step)
    # sampling accepts end points within a few steps of the target, so it may undercut a bit
    assert _one(*point) == pytest.approx(sampled, abs=0.05)


def test_vectorised_shapes():
    rng = np.random.default_rng(0)
    starts, targets = rng.normal(size=(7, 2)), rng.normal(size=(3, 2))
    d = dubins_free_heading_m(starts, rng.normal(size=7), np.full(7, 0.5), targets)
    assert d.shape == (7, 3)
    assert np.all(d >= euclidean_m(starts, targets) - 1e-12)
