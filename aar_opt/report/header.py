"""The report's header: the commands that rebuild it and what a reader needs to reproduce it.

From the store alone: the ``bench`` commands; per sweep its dates, commit, sweep file hash,
``--jobs`` as run and how quiet the machine was (load averages and the calibration workload's
times at the start and the end, :mod:`aar_opt.bench.provenance`); the machines (CPU model,
cores, RAM, OS, Python); the pip packages; each solver's library version and licence kind;
the solver parameters (time limits, the kill past them, threads, gap targets, solver seeds,
solves per run); the runs and their statuses. A sweep stored before a fact was recorded says
``not recorded``.
"""

from __future__ import annotations

import json
from collections import Counter, defaultdict
from collections.abc import Iterable, Sequence
from statistics import median
from typing import Any

from aar_opt.bench.provenance import provenance_of
from aar_opt.bench.record import RunRecord
from aar_opt.report.document import number, table

NOT_RECORDED = "not recorded"


def _load(state: dict[str, Any]) -> str:
    load = state.get("load")
    return f"{load[0]:.2f}" if load else NOT_RECORDED


def _calibration(state: dict[str, Any]) -> str:
    times = state.get("calibration_s")
    if not times:
        return NOT_RECORDED
    return (f"{number(median(times) * 1e3, 3)} ms ({number(min(times) * 1e3, 3)}–"
            f"{number(max(times) * 1e3, 3)})")


def _sweep_rows(sweeps: Sequence[dict[str, Any]]) -> list[list[object]]:
    rows = []
    for sweep in sweeps:
        found = provenance_of(sweep)
        start, end = found.get("start", {}), found.get("end", {})
        sha = found.get("sweep_sha256")
        rows.append([sweep["id"], sweep["started_at"] or "-", sweep.get("finished_at") or "-",
                     sweep.get("done") if sweep.get("done") is not None else "-",
                     found.get("commit", NOT_RECORDED),
                     sha[:12] if sha else ("-" if found else NOT_RECORDED),
                     found.get("jobs", NOT_RECORDED), _load(start), _load(end),
                     _calibration(start), _calibration(end)])
    return rows


def _machines(records: Sequence[RunRecord]) -> list[str]:
    lines = []
    for (host, machine), count in Counter((r.host, r.machine) for r in records).most_common():
        info = json.loads(machine or "{}")
        ram = info.get("ram_gib")
        lines.append(f"- Machine: {host or 'unknown host'}: {info.get('processor', '?')}, "
                     f"{info.get('cpu_count', '?')} logical CPUs, "
                     f"{f'{ram:g} GiB RAM' if ram else 'RAM ' + NOT_RECORDED}, "
                     f"{info.get('platform', '?')}, Python {info.get('python', '?')} "
                     f"({count} runs)")
    return lines


def _solver_lines(records: Sequence[RunRecord], sweeps: Sequence[dict[str, Any]]) -> list[str]:
    licences: dict[str, str] = {}
    for sweep in sweeps:
        for name, entry in provenance_of(sweep).get("solvers", {}).items():
            if "licence" in entry:
                licences[name] = entry["licence"]
    versions: dict[str, set[str]] = defaultdict(set)
    for r in records:
        if r.solver_version:
            versions[r.solver].add(r.solver_version)
    parts = []
    for name in sorted({r.solver for r in records}):
        text = "; ".join(sorted(versions[name])) or "version " + NOT_RECORDED
        if name in licences:
            text += f", {licences[name]} licence"
        parts.append(f"`{name}` {text}")
    return ["- Solver libraries: " + ", ".join(parts)] if parts else []


def _values(values: Iterable[object], unit: str = "") -> str:
    found = sorted({v for v in values if v is not None}, key=str)
    return ", ".join(f"{v:g}{unit}" if isinstance(v, float) else f"{v}{unit}"
                     for v in found) or "-"


def _parameter_line(records: Sequence[RunRecord], sweeps: Sequence[dict[str, Any]]) -> str:
    parts = [part for sweep in sweeps for part in json.loads(sweep.get("sweep") or "[]")
             if isinstance(part, dict)]
    graces = [part.get("grace_s") for part in parts]
    noise_seeds = [seed for part in parts for seed in part.get("noise_seeds", [])]
    noise = ("; noise seeds " + _values(noise_seeds) + " (each run of a part's first seed "
             "that solved is made again with them after every other run; a run left open "
             "at its limit is not, its time being the limit)") if noise_seeds else ""
    return ("- Solver parameters: time limit " + _values((r.time_limit_s for r in records), " s")
            + "; killed " + (_values(graces, " s") if any(g is not None for g in graces)
                             else NOT_RECORDED) + " past the limit; threads "
            + _values(r.threads for r in records) + "; relative gap target "
            + _values(r.gap_target for r in records) + "; solver seeds "
            + _values(r.seed for r in records) + "; solves per run process "
            + _values(r.repeats for r in records) + " (the median of several kept)" + noise)


def header_lines(records: Sequence[RunRecord], sweeps: Sequence[dict[str, Any]],
                 command: str) -> list[str]:
    """The header of a report of ``records``, whose ``bench`` invocations are ``sweeps``;
    ``command`` is the one writing the report."""
    lines = ["# Benchmark report", ""]
    commands = list(dict.fromkeys(s["command"] for s in sweeps if s["command"]))
    commands += [command] if command else []
    if commands:
        lines.append("Command" + ("s" if len(commands) > 1 else "") + ":")
        lines += ["", "```", *commands, "```", ""]
    lines += _machines(records)
    packages = Counter(r.packages for r in records if r.packages not in ("", "{}"))
    for text, _ in packages.most_common(2):
        versions = json.loads(text)
        lines.append("- Packages: " + ", ".join(
            f"{name} {version or 'absent'}" for name, version in sorted(versions.items())))
    lines += [*_solver_lines(records, sweeps), _parameter_line(records, sweeps)]
    starts = sorted(r.started_at for r in records if r.started_at)
    if starts:
        lines.append(f"- Runs: {len(records)}, started {starts[0]} to {starts[-1]} (UTC)")
    statuses = Counter(r.status for r in records)
    lines.append("- Statuses: " + ", ".join(f"{s} {c}" for s, c in statuses.most_common()))
    if sweeps:
        lines += [
            "", "Sweeps: the commit of the code, the sweep file's SHA-256 (first 12 digits), "
            "the runs in parallel as run, the 1-minute load average and the time of a fixed "
            "calibration workload (median of five passes, range in brackets) before the first "
            "run and after the last. A load near the number of jobs and calibration times "
            "close to each other say the machine was as busy as the sweep made it, no busier.",
            "", table(["sweep", "started", "finished", "runs done", "commit", "sweep file",
                       "jobs", "load at start", "load at end", "calibration at start",
                       "calibration at end"], _sweep_rows(sweeps)),
        ]
    return [*lines, ""]
