"""A result store of :func:`bench_sweep` (or ``aar-opt bench``) read back: its runs and traces
as typed Arrow tables, and its benchmark report.

An Arrow table becomes a pandas ``DataFrame`` with ``.to_pandas()`` when pandas is installed
(``pip install aar-opt[frames]``); nulls are then NaN (numbers) or ``None``. ``pyarrow``
itself reads the tables with ``.column(name)``, ``.filter``, ``.group_by`` and
``.join(traces, "run_id")``.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING

from aar_opt.api.inputs import input_errors

if TYPE_CHECKING:
    import pyarrow as pa

    from aar_opt.bench.store import Store


def runs_table(store: str | Path) -> pa.Table:
    """Every run of a store as an Arrow table, one row per run, ordered by instance name,
    solver and start time.

    A number or flag the run has none of (no schedule, no bound, a run that died before it
    reported) is null. ``objective`` and ``bound`` are in the units and sense of
    ``objective_kind`` (``s|kg`` below): s, minimised, for ``total_time``, ``makespan`` and
    ``weighted_time``; kg, maximised, for ``mean_fuel`` and ``min_fuel``.

    Parameters
    ----------
    store : path
        An SQLite store written by :func:`bench_sweep` or ``aar-opt bench``.

    Returns
    -------
    pyarrow.Table
        The columns of the store's ``runs`` table, in this order:

        ==============  ======  ====  ==========================================================
        column          type    unit  meaning
        ==============  ======  ====  ==========================================================
        run_id          string        the run's id: a hash of instance, solver and options
        instance_sha    string        SHA-256 of the instance's canonical JSON
        instance_name   string        the instance's ``name``
        source          string        the instance file, or the generator call that made it
        family          string        ``paper``, ``wave``, ``stream``, ``tight`` or the file's
        instance_set    string        the generator spec's ``set``, or the file's folder
        n_receivers     int64         receivers in the instance
        n_tankers       int64         tankers in the instance
        n_pairs         int64         allowed (receiver, slot) pairs: the model's variables
        solver          string        the registered name (or ``module:Class``)
        solver_version  string        the solver library's version
        exact           bool          the solver proves optimality
        objective_kind  string        ``total_time``, ``mean_fuel``, ``min_fuel``, ...
        order           string        ``fixed``, ``classes`` or ``free``
        capacity        bool          queue capacity (C4) enforced
        sequencing      string        the MILP's C3 rows: ``aggregated`` or ``disaggregated``
        time_limit_s    float64  s    the run's time limit (null: none)
        threads         int64         solver threads
        seed            int64         solver seed
        gap_target      float64       relative gap at which an exact solver may stop
        status          string        the solver's ``optimal``, ``feasible``, ``infeasible``,
                                      ``time_limit_no_solution``, ``bound``, ``error``, or
                                      ``time_limit`` (killed), ``not_applicable``
        objective       float64  s|kg the solver's objective (null: no schedule)
        bound           float64  s|kg the best proven bound (null: none)
        gap             float64       relative gap between objective and bound
        nodes           int64         branch-and-bound nodes or search branches (-1: unknown)
        valid           bool          the validator accepted the schedule (null: none)
        total_time_s    float64  s    validator's sum of times from release to refuel start
        mean_fuel_kg    float64  kg   validator's mean fuel at refuel start
        min_fuel_kg     float64  kg   validator's least fuel at refuel start
        makespan_s      float64  s    validator's last refuel start
        prepare_s       float64  s    reading the instance and building its slots and pairs
        build_s         float64  s    building the solver's model
        solve_s         float64  s    solving it
        wall_s          float64  s    the run's process from launch to exit
        started_at      string        when the run started (ISO 8601, UTC)
        host            string        the host that ran it
        machine         string        the host's CPU, memory and OS (JSON)
        packages        string        versions of the packages in use (JSON)
        message         string        the solver's, validator's or harness's word
        extra           string        solver-specific details (JSON)
        launch_s        float64  s    from the process's launch to the start of the build
        store_s         float64  s    from the end of the solve to the row handed to the store
        ==============  ======  ====  ==========================================================

    Raises
    ------
    InputError
        No such file, or not a result store.

    Examples
    --------
    >>> import os, tempfile
    >>> store = os.path.join(tempfile.mkdtemp(), "runs.sqlite")
    >>> sweep = {"generate": [{"family": "paper", "receivers": 4}], "solvers": ["greedy"],
    ...          "time_limit_s": 20}
    >>> _ = bench_sweep(sweep, store)
    >>> runs = runs_table(store)
    >>> runs.num_rows, str(runs.schema.field("solve_s").type), runs.column("status").to_pylist()
    (1, 'double', ['feasible'])
    >>> traces_table(store).column_names
    ['run_id', 't_s', 'incumbent', 'bound']
    """
    with _opened(store) as opened:
        return opened.runs_table()


def traces_table(store: str | Path) -> pa.Table:
    """Every anytime-trace record of a store as an Arrow table (SPEC section 11), each run's
    records in the order written (of time).

    Columns: ``run_id`` (string; the run's row in :func:`runs_table`), ``t_s`` (float64, s
    since the solve started, the build excluded), ``incumbent`` and ``bound`` (float64, in the
    units and sense of the run's objective; null while there is none). Empty for a store
    written before traces were kept.

    Raises
    ------
    InputError
        No such file, or not a result store.
    """
    with _opened(store) as opened:
        return opened.traces_table()


@contextlib.contextmanager
def _opened(store: str | Path) -> Iterator[Store]:
    """The store opened read-only; :class:`InputError` when it is none."""
    from aar_opt.bench.store import Store

    with input_errors(), Store(store, read_only=True) as opened:
        yield opened


def write_report(store: str | Path, out_dir: str | Path, format: str = "md", *,
                 baseline: str | Path | None = None, command: str | None = None) -> Path:
    """Write the benchmark report of a store (``aar-opt report``): ``report.md`` (or
    ``report.html``), its PNG plots and ``anytime.csv`` into ``out_dir``.

    Parameters
    ----------
    store : path
        A result store holding at least one run.
    out_dir : path
        The folder to write into (created if missing).
    format : str
        ``md`` or ``html``.
    baseline : path, optional
        Another store of the same sweep (at another commit, say): a section compares each
        method's results and times on the problems both stores ran.
    command : str, optional
        The command the report's header gives for rebuilding it; by default this call.

    Returns
    -------
    Path
        The report file.

    Raises
    ------
    InputError
        No such store (or baseline), a store with no run, an unknown format.
    """
    from aar_opt.report.build import write_report as _write_report

    if command is None:
        arguments = [repr(str(store)), repr(str(out_dir))]
        arguments += [f"format={format!r}"] if format != "md" else []
        arguments += [f"baseline={str(baseline)!r}"] if baseline is not None else []
        command = f"aar_opt.write_report({', '.join(arguments)})"
    with input_errors():
        return _write_report(store, out_dir, format, command=command, baseline=baseline)
