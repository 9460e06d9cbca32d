"""What a reader needs to reproduce a sweep: the machine, the code, and how quiet the machine was.

Each ``bench`` invocation stores, in its row of the store's ``sweeps`` table
(:meth:`aar_opt.bench.store.Store.begin_sweep`), a JSON object with

- ``commit``: the git commit of the ``aar_opt`` source tree, with ``+dirty`` when tracked
  files of the package differ from it (not the result stores a sweep writes), or
  ``unknown`` outside a git checkout;
- ``sweep_sha256``: the SHA-256 of the sweep file's bytes (``None`` for a sweep given on the
  command line alone);
- ``jobs``: the runs in parallel as actually run (the CPU count when ``--jobs`` was not
  given), or ``"dask"`` for a cluster;
- ``solvers``: per solver of the sweep, its library's own version (``Solver.version``) and,
  for the commercial ones, the kind of licence in use;
- ``start`` and ``end``: the :func:`machine_state` before the first run and after the last.

:func:`machine_state` times :func:`calibration_workload` (a fixed mix of NumPy, SciPy and
pure-Python work, the same every time) (after one warm-up pass)
:data:`CALIBRATION_REPEATS` times and reads the load
average: when the spread of those times, or the difference between start and end, is large,
the machine was busy and small differences between solvers are noise.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import platform
import subprocess
import time
from collections.abc import Mapping
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np

CALIBRATION_REPEATS = 5
CALIBRATION_SIZE = 300  # the assignment problem of the workload is this square (rows)


def _cpu_model() -> str:
    with contextlib.suppress(OSError):
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    return platform.processor() or platform.machine()


def _ram_gib() -> float | None:
    with contextlib.suppress(OSError, ValueError, IndexError):
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal:"):
                return round(int(line.split()[1]) / 2**20, 1)
    return None


@cache
def machine_info() -> str:
    """JSON object describing this machine: OS (``platform``), CPU model (``processor``),
    logical CPUs (``cpu_count``), RAM in GiB (``ram_gib``) and the Python version."""
    return json.dumps({
        "platform": platform.platform(), "processor": _cpu_model(),
        "cpu_count": os.cpu_count(), "ram_gib": _ram_gib(), "python": platform.python_version(),
    }, sort_keys=True)


def calibration_workload() -> float:
    """One pass of the fixed workload; returns a checksum (so nothing is optimised away).

    A seeded 300 x 300 assignment problem (SciPy), a sort of 10^6 seeded floats (NumPy) and
    a pure-Python loop of 10^6 steps: about 0.1 s on a 2020s CPU core.
    """
    from scipy.optimize import linear_sum_assignment

    rng = np.random.default_rng(20261222)
    cost = rng.random((CALIBRATION_SIZE, CALIBRATION_SIZE))
    rows, cols = linear_sum_assignment(cost)
    values = np.sort(rng.random(1_000_000))
    total = 0
    for step in range(1_000_000):
        total = (total + step * step) % 1_000_003
    return float(cost[rows, cols].sum() + values[500_000] + total)


def machine_state() -> dict[str, Any]:
    """The 1-, 5- and 15-minute load averages (``load``) and the wall times of
    :data:`CALIBRATION_REPEATS` passes of :func:`calibration_workload` (``calibration_s``, s)."""
    calibration_workload()  # warm-up: imports and first calls
    times = []
    for _ in range(CALIBRATION_REPEATS):
        began = time.perf_counter()
        calibration_workload()
        times.append(round(time.perf_counter() - began, 5))
    load = [round(value, 2) for value in os.getloadavg()]
    return {"load": load, "calibration_s": times}


def provenance_of(sweep: dict[str, Any]) -> dict[str, Any]:
    """The provenance object of a row of the store's ``sweeps`` table (empty for a sweep
    stored before provenance was recorded)."""
    found: dict[str, Any] = json.loads(sweep.get("provenance") or "{}")
    return found


def source_commit() -> str:
    """The git commit of the source tree this package runs from (``+dirty`` when a tracked
    file of the package itself changed: a result store the sweep writes does not count), or
    ``unknown``."""
    package = Path(__file__).resolve().parents[1]
    root = package.parent
    try:
        head = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], check=True,
                              capture_output=True, text=True, timeout=10).stdout.strip()
        changed = subprocess.run(["git", "-C", str(root), "status", "--porcelain",
                                  "--untracked-files=no", "--", str(package)], check=True,
                                 capture_output=True, text=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return head + ("+dirty" if changed else "")


def same_source_env(environ: Mapping[str, str]) -> dict[str, str]:
    """``environ`` for a Python process that imports ``aar_opt`` from the source tree this one
    runs, so that the commit recorded is the code that solved: that tree's directory first on
    ``PYTHONPATH``, then the ``PYTHONPATH`` given, then the working directory (where a
    plug-in solver's module may be), with ``PYTHONSAFEPATH`` set, as ``-c`` and ``-m`` would
    otherwise put the working directory before all of them."""
    root = str(Path(__file__).resolve().parents[2])
    paths = [root, *filter(None, [environ.get("PYTHONPATH")]), os.getcwd()]
    return {**environ, "PYTHONPATH": os.pathsep.join(dict.fromkeys(paths)),
            "PYTHONSAFEPATH": "1"}


def file_sha256(path: str | Path) -> str:
    """SHA-256 (hex) of a file's bytes."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def solver_versions(names: list[str]) -> dict[str, dict[str, str]]:
    """Per solver name: its library's own ``version`` and, where the solver reports one, the
    kind of ``licence`` in use (``size-limited`` or ``full``)."""
    from aar_opt.solvers.registry import get_solver

    found: dict[str, dict[str, str]] = {}
    for name in names:
        try:
            solver = get_solver(name)
            entry = {"version": solver.version()}
            licence = getattr(solver, "licence", None)
            if licence is not None:
                entry["licence"] = "size-limited" if licence().limited else "full"
        except Exception as error:  # a broken plug-in must not stop the sweep
            entry = {"version": f"unknown ({type(error).__name__}: {error})"}
        found[name] = entry
    return found
