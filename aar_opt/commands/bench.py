"""``aar-opt bench SWEEP.toml --store RESULTS.sqlite``: run a sweep, resumable, one row per run.

The grid options (``--instances``, ``--solvers``, ``--time-limit``, ...) give a sweep on the
command line, or override the file's keys (in every part). Exit status 0 when every planned
run this process took is in the store (failed runs are recorded results); 1 when runs were
lost on the cluster or the Dask scheduler went away (one line on stderr; the same command
does the rest); 2 for a bad sweep file or option; 130 on Ctrl-C and 143 on SIGTERM, after the
runs under way were killed and their claims released (the same command resumes).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import logging
import shlex
import signal
import sys
import threading
from collections.abc import Iterator
from types import FrameType
from typing import Any

from aar_opt.api.sweeps import SweepInterrupted, bench_sweep


def register(subparsers: Any) -> None:
    """Add the ``bench`` subcommand."""
    parser = subparsers.add_parser(
        "bench",
        description="Run every instance x solver x options x seed of a sweep file, each run in "
        "its own process with a hard kill past its time limit; rows go to an SQLite store as "
        "runs end, and running the same command again resumes.")
    parser.add_argument("sweep", nargs="?", help="sweep file (TOML); optional with --instances "
                        "and --solvers")
    parser.add_argument("--store", required=True, help="SQLite result store (created if missing)")
    parser.add_argument("--jobs", type=int, default=None,
                        help="runs in parallel on this machine (default: the CPU count)")
    parser.add_argument("--scheduler", default=None, metavar="ADDRESS",
                        help="Dask scheduler address: send the runs to that cluster")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    parser.add_argument("--json", action="store_true",
                        help="print the summary (planned, done, skipped, failed, lost, "
                        "inapplicable, not_installed, unneeded) as JSON")
    grid = parser.add_argument_group("grid (sweep keys; override the file's)")
    grid.add_argument("--instances", action="append", metavar="GLOB",
                      help="instance files (repeatable)")
    for option, _, kind in _LIST_OPTIONS[1:]:
        grid.add_argument(f"--{option}", metavar="A,B", help=f"comma-separated {kind}")
    grid.add_argument("--time-limit", type=float, metavar="S", help="seconds per run")
    grid.add_argument("--threads", type=int, metavar="N", help="threads per run")
    parser.set_defaults(func=run)


# (option, sweep key, what the items are)
_LIST_OPTIONS = (
    ("instances", "instances", "globs"),
    ("solvers", "solvers", "solver names"),
    ("objectives", "objectives", "objectives"),
    ("orders", "orders", "order modes"),
    ("capacity", "capacity", "on/off values"),
    ("sequencing", "sequencing", "sequencing forms"),
    ("capacity-form", "capacity_form", "capacity forms"),
    ("seeds", "seeds", "solver seeds"),
)


def _item(key: str, text: str) -> object:
    if key == "capacity":
        if text not in ("on", "off", "true", "false"):
            raise ValueError(f"--capacity value {text!r} must be on or off")
        return text in ("on", "true")
    if key == "seeds":
        try:
            return int(text)
        except ValueError:
            raise ValueError(f"--seeds value {text!r} must be an integer") from None
    return text


def _overrides(args: argparse.Namespace) -> dict[str, Any]:
    found: dict[str, Any] = {}
    if args.instances:
        found["instances"] = list(args.instances)
    for _, key, _ in _LIST_OPTIONS[1:]:
        value = getattr(args, key)
        if value is not None:
            found[key] = [_item(key, part.strip()) for part in value.split(",") if part.strip()]
    if args.time_limit is not None:
        found["time_limit_s"] = args.time_limit
    if args.threads is not None:
        found["threads"] = args.threads
    return found


def _command(args: argparse.Namespace) -> str:
    words = ["aar-opt", "bench", *([args.sweep] if args.sweep else []), "--store", args.store]
    if args.jobs is not None:
        words += ["--jobs", str(args.jobs)]
    if args.scheduler:
        words += ["--scheduler", args.scheduler]
    for glob in args.instances or []:
        words += ["--instances", glob]
    for option, key, _ in _LIST_OPTIONS[1:]:
        if getattr(args, key) is not None:
            words += [f"--{option}", getattr(args, key)]
    if args.time_limit is not None:
        words += ["--time-limit", f"{args.time_limit:g}"]
    if args.threads is not None:
        words += ["--threads", str(args.threads)]
    return shlex.join(words)


def run(args: argparse.Namespace) -> int:
    """Run what the store lacks of the sweep (:func:`aar_opt.api.sweeps.bench_sweep`), print
    the summary."""
    overrides = _overrides(args)
    if not args.sweep and not ("instances" in overrides and "solvers" in overrides):
        raise ValueError("bench: give a sweep file, or --instances and --solvers")
    if args.scheduler and not args.verbose:
        _silence_dask()
    try:
        with _terminate_as_interrupt():
            done = bench_sweep(args.sweep or overrides, args.store, jobs=args.jobs,
                               scheduler=args.scheduler, progress=not args.quiet,
                               overrides=overrides, command=_command(args))
    except Terminated:
        print("aar-opt: terminated", file=sys.stderr)
        return EXIT_TERMINATED
    except SweepInterrupted as error:
        print(f"aar-opt: error: {error}, run the same command against a running scheduler to "
              "do the rest", file=sys.stderr)
        return 1
    summary = done.counts
    if args.json:
        print(json.dumps(summary.to_dict()))
    else:
        print(f"{summary.planned} runs planned: {summary.done} done ({summary.failed} failed), "
              f"{summary.skipped} already stored or taken by another process, {summary.lost} "
              f"lost on the cluster, {summary.inapplicable} combinations refused by solver "
              f"features, {summary.unneeded} noise-seed runs not needed (their first seed did "
              "not solve)")
    if done.missing:
        print(f"{summary.not_installed} runs left out, their solvers not installed here: "
              + "; ".join(f"{name} ({hint})" for name, hint in done.missing.items()),
              file=sys.stderr)
    if summary.lost:
        print(f"aar-opt: error: {summary.lost} runs lost on the cluster (not stored); run the "
              "same command again to do them", file=sys.stderr)
        return 1
    return 0


class Terminated(KeyboardInterrupt):
    """SIGTERM during a sweep, raised in the main thread: a KeyboardInterrupt, so that it
    leaves as Ctrl-C does (the runs under way killed, claims released, the sweep's end
    recorded), where the default action would end the process at once."""


EXIT_TERMINATED = 128 + signal.SIGTERM  # the shell's status for a process ended by SIGTERM


@contextlib.contextmanager
def _terminate_as_interrupt() -> Iterator[None]:
    """While the block runs, SIGTERM raises :class:`Terminated` (in the main thread only,
    where Python runs signal handlers); a second SIGTERM is ignored while the first one's
    clean-up runs."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def terminate(number: int, frame: FrameType | None) -> None:
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        raise Terminated

    previous = signal.signal(signal.SIGTERM, terminate)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def _silence_dask() -> None:
    """Mute the Dask client's own logging (its reconnect and shutdown tracebacks would bury
    the one-line verdict); importing it first sets its levels, which are then raised."""
    import distributed  # noqa: F401  (configures the "distributed.*" loggers)

    for name in list(logging.root.manager.loggerDict):
        if name == "distributed" or name.startswith("distributed."):
            logging.getLogger(name).setLevel(logging.CRITICAL)

