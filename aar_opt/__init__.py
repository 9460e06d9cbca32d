"""aar-opt: rendezvous scheduling for autonomous aerial refuelling of UAV fleets.

The Python interface is :mod:`aar_opt.api`, its names re-exported here::

    import aar_opt
    instance = aar_opt.generate_instance("paper", 5, 1, seed=0)
    result = aar_opt.solve(instance, solver="highs")
    summary = aar_opt.bench_sweep("benchmarks/reference.toml", "runs.sqlite")
    runs = aar_opt.runs_table("runs.sqlite").to_pandas()

The pipeline, one module per stage: :mod:`aar_opt.instance` (data) and
:mod:`aar_opt.instance_format` (its JSON) →
:mod:`aar_opt.geometry` (racetracks, queue points) → :mod:`aar_opt.travel` (path lengths) →
:mod:`aar_opt.slots` (tanker passes, windows, allowed pairs, sequence) → :mod:`aar_opt.model`
(the canonical sparse MILP) → :mod:`aar_opt.solvers` → :mod:`aar_opt.schedule` →
:mod:`aar_opt.validate` → :mod:`aar_opt.bench` → :mod:`aar_opt.report`; :mod:`aar_opt.sim`
flies a schedule.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

__all__ = [
    "Generated", "InputError", "Instance", "NotApplicableError", "Objective", "Objectives",
    "Order", "Result", "Schedule", "SolverInfo", "Status", "SweepInterrupted", "SweepSummary",
    "Validation", "bench_sweep", "export", "generate_instance", "generate_with_witness",
    "list_solvers", "load_instance", "load_schedule", "make_schedule", "runs_table",
    "save_instance", "save_schedule", "simulate", "solve", "traces_table", "validate_schedule",
    "write_report",
]  # the names of aar_opt.api.__all__ (a test checks they agree)

if TYPE_CHECKING:
    from aar_opt.api import (
        Generated,
        InputError,
        Instance,
        NotApplicableError,
        Objective,
        Objectives,
        Order,
        Result,
        Schedule,
        SolverInfo,
        Status,
        SweepInterrupted,
        SweepSummary,
        Validation,
        bench_sweep,
        export,
        generate_instance,
        generate_with_witness,
        list_solvers,
        load_instance,
        load_schedule,
        make_schedule,
        runs_table,
        save_instance,
        save_schedule,
        simulate,
        solve,
        traces_table,
        validate_schedule,
        write_report,
    )


def __getattr__(name: str) -> Any:
    # the API is imported on first use, so that ``aar-opt --help`` imports no numpy
    if name in __all__:
        return getattr(importlib.import_module("aar_opt.api"), name)
    raise AttributeError(f"module 'aar_opt' has no attribute {name!r}")
