"""Run a benchmark sweep into a result store, as ``aar-opt bench`` does (the command calls
:func:`bench_sweep`).

Each run is isolated in its own process with a hard kill past its time limit plus grace;
each row is committed as its run ends, so an interrupted sweep resumes: the same call again
runs only what the store lacks. Several calls (or commands) on one store split its runs.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from aar_opt.api.inputs import input_errors

if TYPE_CHECKING:
    from aar_opt.bench.harness import Summary
    from aar_opt.bench.plan import Plan
    from aar_opt.bench.record import RunRecord
    from aar_opt.bench.store import Store

SweepLike = str | Path | Mapping[str, Any]
"""A sweep TOML file's path, or the same structure as a dict (SPEC section 10)."""


@dataclass(frozen=True, slots=True)
class SweepSummary:
    """What one :func:`bench_sweep` call did.

    Attributes
    ----------
    counts : Summary
        ``planned`` runs in the sweep, ``done`` run and stored now (``failed`` of them:
        crashed, killed at the limit or rejected by the validator, which are results),
        ``skipped`` already in the store or run meanwhile by another process, ``lost`` on a
        cluster (not stored: the same call does them again), ``inapplicable`` combinations
        a solver's features refuse, ``not_installed`` runs left out because their solver is
        not installed here, ``unneeded`` noise-seed runs not made because the run they
        repeat did not solve; ``counts.to_dict()`` is what ``aar-opt bench --json`` prints.
    missing : dict of str to str
        Each solver not installed here, with its install hint.
    store : Path
        The store written.
    """

    counts: Summary
    missing: dict[str, str]
    store: Path


class SweepInterrupted(RuntimeError):
    """The Dask scheduler went away during :func:`bench_sweep`; ``stored`` of the ``planned``
    runs are in the store, and the same call against a running scheduler does the rest."""

    def __init__(self, message: str, stored: int, planned: int) -> None:
        super().__init__(f"{message}; {stored} of {planned} runs stored")
        self.stored = stored
        self.planned = planned


def bench_sweep(sweep: SweepLike, store: str | Path, *, jobs: int | None = None,
                scheduler: str | None = None, progress: bool = False,
                overrides: Mapping[str, Any] | None = None,
                command: str | None = None) -> SweepSummary:
    """Run every instance x solver x options x seed of a sweep that ``store`` lacks.

    Parameters
    ----------
    sweep : path or dict
        A sweep TOML file, or its content as a dict: ``instances`` (globs, relative to the
        working directory) or ``generate`` (a list of generator tables), ``solvers``,
        ``objectives``, ``orders``, ``capacity``, ``seeds``, ``time_limit_s`` (s per run),
        ``threads``, optionally ``part`` (a list of grids of their own), ... as in
        :mod:`aar_opt.bench.sweep`.
    store : path
        The SQLite result store (created, with its folder, when missing).
    jobs : int, optional
        Runs in parallel on this machine (>= 1; default the CPU count).
    scheduler : str, optional
        A Dask scheduler address: the runs go to that cluster instead.
    progress : bool
        Draw a progress bar (rich) on standard error, or in a Jupyter notebook's output
        cell, where it needs ``ipywidgets`` (``pip install aar-opt[notebook]``).
    overrides : dict, optional
        Sweep keys replacing the sweep's own, in every part (e.g. ``{"time_limit_s": 5}``).
    command : str, optional
        The command the store records for the report's header; by default this call.

    Returns
    -------
    SweepSummary
        The counts (``counts.done``, ``counts.skipped``, ...), the solvers not installed.

    Raises
    ------
    InputError
        A bad sweep (the message names the key), an instance glob that matches no file, a
        store that is not one, ``jobs`` below 1.
    SweepInterrupted
        The Dask scheduler went away (the runs stored are kept).

    Examples
    --------
    >>> import os, tempfile
    >>> store = os.path.join(tempfile.mkdtemp(), "runs.sqlite")
    >>> sweep = {"generate": [{"family": "paper", "receivers": 4}],
    ...          "solvers": ["highs", "greedy"], "time_limit_s": 20}
    >>> bench_sweep(sweep, store).counts.done
    2
    >>> bench_sweep(sweep, store).counts.skipped  # both stored: nothing is run again
    2
    """
    from aar_opt.bench.harness import SchedulerLost, run_sweep
    from aar_opt.bench.plan import plan_sweep
    from aar_opt.bench.provenance import file_sha256
    from aar_opt.bench.store import Store
    from aar_opt.bench.sweep import load_sweep, sweep_text, sweeps_from_dict

    with input_errors():
        if jobs is not None and (isinstance(jobs, bool) or not isinstance(jobs, int)
                                 or jobs < 1):
            raise ValueError(f"jobs {jobs!r} must be an integer >= 1")
        extra = dict(overrides or {})
        if isinstance(sweep, str | Path):
            sweeps, sha256 = load_sweep(sweep, extra), file_sha256(sweep)
        elif isinstance(sweep, Mapping):
            sweeps, sha256 = sweeps_from_dict(dict(sweep), extra), None
        else:
            raise TypeError(f"sweep {type(sweep).__name__!r} must be a path or a dict")
        plan = plan_sweep(sweeps)
        Path(store).parent.mkdir(parents=True, exist_ok=True)
        opened = Store(store)
    if command is None:
        command = _call_text(sweep, store, jobs, scheduler, extra)
    with opened:
        arguments: dict[str, Any] = {"jobs": jobs, "scheduler": scheduler, "command": command,
                                     "sweep": sweep_text(sweeps), "sweep_sha256": sha256}
        try:
            counts = (_with_progress(plan, opened, arguments) if progress
                      else run_sweep(plan, opened, **arguments))
        except SchedulerLost as error:
            stored = len(opened.done_ids() & {spec.run_id for spec in plan.runs})
            raise SweepInterrupted(str(error), stored, len(plan.runs)) from error
    return SweepSummary(counts=counts, missing=dict(plan.missing), store=Path(store))


def _call_text(sweep: SweepLike, store: str | Path, jobs: int | None, scheduler: str | None,
               overrides: Mapping[str, Any]) -> str:
    """This call as Python, for the store's record of the command that made its runs."""
    source = repr(str(sweep)) if isinstance(sweep, str | Path) else repr(dict(sweep))
    words = [source, repr(str(store))]
    words += [f"{name}={value!r}" for name, value in (
        ("jobs", jobs), ("scheduler", scheduler), ("overrides", dict(overrides) or None))
        if value is not None]
    return f"aar_opt.bench_sweep({', '.join(words)})"


def _with_progress(plan: Plan, store: Store, arguments: dict[str, Any]) -> Summary:
    """:func:`~aar_opt.bench.harness.run_sweep` with a rich progress bar: runs done of those
    pending, failed runs, elapsed time and the time left."""
    from rich.console import Console
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    from aar_opt.bench.harness import run_sweep

    bar = Progress(
        TextColumn("[bold]bench"), BarColumn(), MofNCompleteColumn(),
        TextColumn("{task.fields[failed]} failed"), TimeElapsedColumn(), TextColumn("eta"),
        TimeRemainingColumn(), console=Console(stderr=True), transient=False,
    )
    task = bar.add_task("bench", total=None, failed=0)
    failed = 0

    def on_start(pending: int, skipped: int) -> None:
        bar.update(task, total=pending)
        if skipped:
            bar.console.print(f"{skipped} runs already in {store.path}, skipped")

    def on_result(record: RunRecord | None) -> None:
        nonlocal failed
        failed += record is not None and record.failed
        bar.update(task, advance=1, failed=failed)

    with bar:
        return run_sweep(plan, store, on_start=on_start, on_result=on_result, **arguments)
