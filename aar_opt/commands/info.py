"""``aar-opt info INSTANCE [--json]``: sizes, racetracks, slots, allowed pairs, clearance."""

from __future__ import annotations

import argparse
import json
from typing import Any

import numpy as np

from aar_opt.geometry import clearance
from aar_opt.instance_format import load_instance
from aar_opt.slots import Problem, build_problem


def register(subparsers: Any) -> None:
    """Add the ``info`` subcommand."""
    parser = subparsers.add_parser("info")
    parser.add_argument("instance", help="instance JSON file")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.set_defaults(func=run)


def describe(problem: Problem) -> dict[str, Any]:
    """Everything ``info`` reports, as a JSON-ready dict (SI units in the key names)."""
    instance, tracks = problem.instance, problem.tracks
    check = clearance(instance, tracks)
    pairs_per_receiver = np.diff(problem.pairs.start)
    return {
        "name": instance.name,
        "travel": instance.travel,
        "receivers": instance.n_receivers,
        "tankers": [
            {
                "id": tid,
                "leg_time_s": float(tracks.leg_time_s[k]),
                "leg_length_m": float(tracks.leg_length_m[k]),
                "turn_radius_m": float(tracks.turn_radius_m[k]),
                "arc_time_s": float(tracks.arc_time_s[k]),
                "period_s": float(tracks.period_s[k]),
                "A_m": tracks.points_m[k, 0].tolist(),
                "B_m": tracks.points_m[k, 1].tolist(),
                "C_m": tracks.points_m[k, 2].tolist(),
                "D_m": tracks.points_m[k, 3].tolist(),
            }
            for k, tid in enumerate(instance.tankers.ids)
        ],
        "queue_points_per_side": instance.queue_points_per_side,
        "queue_spacing_m": tracks.queue_spacing_m,
        "loiter_radius_m": tracks.loiter_radius_m,
        "horizon_passes": problem.slots.horizon_passes,
        "slots": len(problem.slots),
        "allowed_pairs": len(problem.pairs),
        "receivers_without_slot": [
            instance.receivers.ids[i] for i in np.flatnonzero(pairs_per_receiver == 0)
        ],
        "clearance": {
            "ok": check.ok,
            "required_m": check.required_m,
            "track_m": check.track_m,
            "circles_m": check.circles_m,
            "worst_track": check.worst_track,
            "worst_circles": check.worst_circles,
        },
    }


def _text(info: dict[str, Any]) -> str:
    lines = [
        f"instance {info['name']}: {info['receivers']} receivers, {len(info['tankers'])} "
        f"tankers, travel {info['travel']}",
    ]
    for t in info["tankers"]:
        lines.append(
            f"  tanker {t['id']}: period {t['period_s']:.1f} s, leg {t['leg_length_m']:.0f} m "
            f"({t['leg_time_s']:.1f} s), turn radius {t['turn_radius_m']:.1f} m "
            f"({t['arc_time_s']:.1f} s per arc)"
        )
    c = info["clearance"]
    lines += [
        f"  queues: {info['queue_points_per_side']} points per side, spacing "
        f"{info['queue_spacing_m']:.1f} m, loiter radius {info['loiter_radius_m']:.1f} m",
        f"  slots: {info['slots']} ({info['horizon_passes']} passes per tanker), allowed pairs: "
        f"{info['allowed_pairs']}",
        f"  clearance {'ok' if c['ok'] else 'VIOLATED'}: {c['track_m']:.1f} m to tracks "
        f"({c['worst_track']}), {c['circles_m']:.1f} m between circles ({c['worst_circles']}); "
        f"required {c['required_m']:.1f} m",
    ]
    if info["receivers_without_slot"]:
        lines.append(f"  receivers without any allowed slot: "
                     f"{', '.join(info['receivers_without_slot'])}")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    """Print the description of one instance."""
    info = describe(build_problem(load_instance(args.instance)))
    print(json.dumps(info, indent=1) if args.json else _text(info))
    return 0
