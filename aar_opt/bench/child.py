"""The process a benchmark run lives in: ``python -m aar_opt.bench.child RESULT.json``.

It reads one JSON line from standard input (``instance`` as an instance dict, ``solver``,
``options``, ``repeats``), solves ``repeats`` times (default 1) through
:func:`aar_opt.solvers.run.solve` (which validates the schedule and compares objectives) and
writes the outcome as JSON to ``RESULT.json``: the last solve's result, with the median build
and solve times of the solves; its ``extra.peak_rss_mb`` is the process's peak resident
memory (:func:`aar_opt.solvers.run.peak_rss_mb`). Standard input stays open while the run
lasts; when it closes (the harness died) the child kills its own process group, so no
orphan keeps a core busy.

A solver given as ``module:Class`` (a plug-in outside the package) is registered under that
name in this process only.
"""

from __future__ import annotations

import json
import os
import signal
import statistics
import sys
import threading
import time
from pathlib import Path
from typing import Any

from aar_opt.bench.record import NOT_APPLICABLE
from aar_opt.instance_format import instance_from_dict
from aar_opt.options import SolveOptions
from aar_opt.slots import build_problem
from aar_opt.solvers import registry
from aar_opt.solvers.run import solve


def _die_with_parent() -> None:
    sys.stdin.read()
    os.killpg(os.getpgid(0), signal.SIGKILL)


def run_payload(payload: dict[str, Any]) -> dict[str, Any]:
    """Solve one run described by ``payload``; the result dict of :func:`make_record`."""
    started_at_s = time.time()
    started = time.perf_counter()
    instance = instance_from_dict(payload["instance"])
    problem = build_problem(instance)
    name = payload["solver"]
    options = SolveOptions.from_dict(payload["options"])
    if ":" in name:
        registry.SOLVERS.setdefault(name, name)
    prepare_s = time.perf_counter() - started
    repeats = int(payload.get("repeats", 1))
    times = []
    for _ in range(repeats):  # the first solves warm up imports and first calls
        checked = solve(problem, name, options)
        times.append((checked.result.build_s, checked.result.solve_s))
        if not checked.applies:
            break
    common = {"prepare_s": prepare_s, "n_pairs": len(problem.pairs),
              "started_at_s": started_at_s, "solved_at_s": time.time()}
    result = checked.result
    if not checked.applies:
        return {"status": NOT_APPLICABLE, "solver_version": result.solver_version,
                "message": result.message, **common}
    validation = checked.validation
    objectives = None
    if validation is not None and validation.objectives is not None:
        objectives = validation.objectives.to_dict()
    extra = dict(result.extra)
    if repeats > 1:
        extra["repeat_s"] = [[build_s, solve_s] for build_s, solve_s in times]
    return {
        "status": str(result.status), "solver_version": result.solver_version,
        "objective": result.objective, "bound": result.bound, "gap": result.gap,
        "nodes": result.nodes, "build_s": statistics.median(t[0] for t in times),
        "solve_s": statistics.median(t[1] for t in times),
        "valid": None if validation is None else validation.valid,
        "objectives": objectives, "message": result.message, "extra": extra,
        "trace": [point.to_list() for point in result.trace], **common,
    }


def main() -> int:
    """Entry point of the child process."""
    target = Path(sys.argv[1])
    payload = json.loads(sys.stdin.readline())
    threading.Thread(target=_die_with_parent, daemon=True).start()
    result = run_payload(payload)
    partial = target.with_suffix(".partial")
    partial.write_text(json.dumps(result, default=str))
    partial.replace(target)
    return 0


if __name__ == "__main__":
    sys.exit(main())
