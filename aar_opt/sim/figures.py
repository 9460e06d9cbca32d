"""The paper's Fig. 10 from a simulation: the trajectories (Fig. 9, the fuel indexes, is
:func:`aar_opt.report.plots.fuel_bars`).

It draws with matplotlib's non-interactive Agg backend into a file.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from aar_opt.sim.kinematics import tanker_pose  # noqa: E402
from aar_opt.sim.machine import State  # noqa: E402
from aar_opt.sim.report import SimResult  # noqa: E402


def _draw(result: SimResult, ax: plt.Axes, window: tuple[float, float] | None) -> None:
    inst, tracks, s = result.instance, result.tracks, result.samples()
    colours = plt.get_cmap("tab20")(np.linspace(0, 1, max(inst.n_receivers, 2)))
    for i, rid in enumerate(inst.receivers.ids):
        flying = s.state[:, i] != State.MISSION
        if window is not None:
            flying &= (s.time_s >= window[0]) & (s.time_s <= window[1])
        if not flying.any():
            continue
        xy = np.where(flying[:, None], s.position_m[:, i], np.nan) / 1000
        ax.plot(xy[:, 0], xy[:, 1], lw=0.8, color=colours[i], label=rid)
        ax.plot(*(inst.receivers.position_m[i] / 1000), marker="o", ms=3, color=colours[i])
    for k in range(inst.n_tankers):
        times = np.linspace(0, tracks.period_s[k], 400)
        track, _ = tanker_pose(tracks, k, tracks.phase_s[k] + times)
        ax.plot(track[:, 0] / 1000, track[:, 1] / 1000, color="black", lw=2)
        for name, p in zip("ABCD", tracks.points_m[k], strict=True):
            ax.annotate(name, p / 1000, fontsize=9, fontweight="bold")
    circle = np.linspace(0, 2 * math.pi, 60)
    r = tracks.loiter_radius_m
    for q in tracks.queue_points_m.reshape(-1, 2):
        ax.plot(q[0] / 1000, q[1] / 1000, marker="+", color="grey")
        ax.plot((q[0] + r * np.cos(circle)) / 1000, (q[1] + r * np.sin(circle)) / 1000,
                color="grey", lw=0.6, ls="--")
    for layout in result.layouts:
        line = np.array([layout.entry(layout.gate_index), layout.turn_start()]) / 1000
        ax.plot(line[:, 0], line[:, 1], color="grey", lw=0.8, ls=":")
        ax.plot(*(np.array(layout.entry(layout.gate_index)) / 1000), marker="v", color="grey",
                ms=4)
    ax.set_aspect("equal")
    ax.set_xlabel("x (km)")
    ax.set_ylabel("y (km)")


def plot_tracks(result: SimResult, path: str | Path, title: str | None = None) -> None:
    """Fig. 10: every receiver's track (mission phase left out), the racetracks, the queue
    points with their loiter circles, the entry lines (dotted) and the queue gates
    (triangles); left the whole flight, right the refuelling area."""
    tracks = result.tracks
    fig, (whole, area) = plt.subplots(1, 2, figsize=(15, 7))
    _draw(result, whole, None)
    whole.set_title("whole flight")
    whole.legend(fontsize=7, ncol=2, loc="best")
    _draw(result, area, None)
    corners = np.concatenate([tracks.points_m.reshape(-1, 2),
                              tracks.queue_points_m.reshape(-1, 2)]) / 1000
    margin = 3 * tracks.queue_spacing_m / 1000
    area.set_xlim(corners[:, 0].min() - margin, corners[:, 0].max() + margin)
    area.set_ylim(corners[:, 1].min() - margin, corners[:, 1].max() + margin)
    area.set_title("refuelling area: racetrack, loiter circles,\n"
                   "entry lines (dotted), queue gates (triangles)", fontsize=10)
    fig.suptitle(title or f"Receiver tracks, {result.instance.name}")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
