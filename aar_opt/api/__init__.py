"""The Python interface: one call per step of the ``aar-opt`` tour, over the same code paths.

Instances and schedules may be given as objects or as paths of their JSON files. Units are
those of the model: times in seconds (``_s``), fuel in kilograms (``_kg``), positions in
metres (``_m``); objectives in their own units and sense (``total_time``, ``makespan`` and
``weighted_time`` in s, minimised; ``mean_fuel`` and ``min_fuel`` in kg, maximised).

Errors: bad input (a value, a kind, a file, a name) raises :class:`InputError`, whose
message names the field, the aircraft and the value, as the command line's exit-2 line
does; a solver that does not apply to the options raises :class:`NotApplicableError` (an
:class:`InputError`) with the reason. Infeasibility, a time limit without a schedule or a
schedule the validator rejects are statuses of the :class:`Result`, not exceptions.

One module a job: :mod:`.inputs` (what the calls take, the exceptions), :mod:`.files`
(instance and schedule files, generated instances), :mod:`.solving` (solve, validate,
simulate), :mod:`.model_files` (the model for outside solvers), :mod:`.catalog` (the
registered solvers), :mod:`.sweeps` (benchmark sweeps into a result store), :mod:`.stores`
(a store's runs and traces as Arrow tables, its report). Solver libraries, the MILP model,
the simulation, the harness and pyarrow are imported by the calls that use them, so
``generate_instance``, ``validate_schedule`` and the file functions need numpy alone.
"""

from aar_opt.api.catalog import SolverInfo, list_solvers
from aar_opt.api.files import (
    generate_instance,
    generate_with_witness,
    load_instance,
    load_schedule,
    save_instance,
    save_schedule,
)
from aar_opt.api.inputs import InputError, NotApplicableError
from aar_opt.api.model_files import export
from aar_opt.api.solving import make_schedule, simulate, solve, validate_schedule
from aar_opt.api.stores import runs_table, traces_table, write_report
from aar_opt.api.sweeps import SweepInterrupted, SweepSummary, bench_sweep
from aar_opt.generate import Generated
from aar_opt.instance import Instance
from aar_opt.options import Objective, Order
from aar_opt.result import Result
from aar_opt.schedule import Schedule
from aar_opt.solvers.base import Status
from aar_opt.validate import Objectives, Validation

__all__ = [
    "Generated", "InputError", "Instance", "NotApplicableError", "Objective", "Objectives",
    "Order", "Result", "Schedule", "SolverInfo", "Status", "SweepInterrupted", "SweepSummary",
    "Validation", "bench_sweep", "export", "generate_instance", "generate_with_witness",
    "list_solvers", "load_instance", "load_schedule", "make_schedule", "runs_table",
    "save_instance", "save_schedule", "simulate", "solve", "traces_table", "validate_schedule",
    "write_report",
]
