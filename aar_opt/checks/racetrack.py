"""Tanker pass times and the gate of every queue, for the validator (SPEC §2, Eqs. 1–4).

Per tanker: refuel leg ``t_internal = (t_refuel + t_operation) * gamma`` (Eq. 1) of length
``L = v_t * t_internal`` (Eq. 2), turn radius ``R = v_t**2 / (g * sqrt(2 K_T - 2))`` (Eq. 3),
half circle ``pi R / v_t`` (Eq. 4), period ``T = 2 (t_internal + pi R / v_t)``. The tanker
passes A at ``phase + p T`` and B at ``phase + T/2 + p T``.

Queue (k, X) is column ``2k + side`` (side 0 = A, 1 = B). In the tanker's frame
``A = (-L/2, -R)`` with outboard unit ``u = (0, -1)``, and ``B = (L/2, R)`` with ``u = (0, 1)``;
``w = -rot90(u)`` is ``(-1, 0)`` at A and ``(1, 0)`` at B. The gate
``G = X + (m+1) l u + r w`` is therefore ``(-L/2 - r, -R - (m+1) l)`` for A and its mirror
image through the centre for B, entered on heading ``-u``: ``pi/2`` at A, ``-pi/2`` at B, plus
the racetrack's heading. ``r`` is the largest receiver turn radius (the loiter radius),
``l = 2 r + l_offset`` the queue spacing (Eq. 5), and the procedure from the gate to X is
``(m+1) l - r + pi r / 2`` long.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from aar_opt.instance import Instance

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


@dataclass(frozen=True, slots=True)
class Gates:
    """Pass times and queue gates of every tanker, SI units.

    ``period_s`` and ``phase_s`` have shape (K,); ``gate_m`` (2K, 2) and
    ``gate_heading_rad`` (2K,) are the gate of queue ``2k + side`` and the heading it is
    entered on; ``loiter_radius_m`` is r and ``procedure_m`` the length of the procedure
    from a gate to its rendezvous point.
    """

    period_s: FloatArray
    phase_s: FloatArray
    gate_m: FloatArray
    gate_heading_rad: FloatArray
    loiter_radius_m: float
    procedure_m: float

    def pass_time_s(self, queue: IntArray, passes: IntArray) -> FloatArray:
        """Time (s) the tanker of ``queue`` (2k + side) passes its point on pass ``passes``."""
        tanker, side = np.divmod(queue, 2)
        period = self.period_s[tanker]
        return self.phase_s[tanker] + side * period / 2 + passes * period


def gates(instance: Instance) -> Gates:
    """Pass times and gates of the tankers of ``instance`` (module docstring)."""
    t = instance.tankers
    leg_s = (t.refuel_time_s + t.operation_time_s) * t.margin
    half_leg_m = t.speed_m_s * leg_s / 2
    turn_m = t.speed_m_s**2 / (instance.gravity_m_s2 * np.sqrt(2 * t.thrust_factor - 2))
    period = 2 * (leg_s + np.pi * turn_m / t.speed_m_s)
    r = float(instance.receivers.turn_radius_m.max())
    m = instance.queue_points_per_side
    out_m = (m + 1) * (2 * r + instance.queue_offset_m)
    gate_a = np.stack([-half_leg_m - r, -turn_m - out_m], axis=-1)  # (K, 2), tanker frame
    local = np.stack([gate_a, -gate_a], axis=1)  # (K, 2 sides, 2)
    cos, sin = np.cos(t.heading_rad)[:, None], np.sin(t.heading_rad)[:, None]
    world = np.stack([cos * local[..., 0] - sin * local[..., 1],
                      sin * local[..., 0] + cos * local[..., 1]], axis=-1)
    world = world + t.center_m[:, None, :]
    heading = t.heading_rad[:, None] + np.array([np.pi / 2, -np.pi / 2])[None, :]
    return Gates(
        period_s=period, phase_s=t.phase_s, gate_m=world.reshape(-1, 2),
        gate_heading_rad=heading.reshape(-1), loiter_radius_m=r,
        procedure_m=out_m - r + np.pi * r / 2,
    )
