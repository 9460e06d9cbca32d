"""``aar-opt report --store RESULTS.sqlite -o DIR [--format md|html]``: the benchmark report.

``--export-csv FILE`` and ``--export-parquet FILE`` also write the runs table as flat files
(either may be given without ``-o``). ``--baseline OTHER.sqlite`` adds a section comparing the
store with another store of the same sweep (:mod:`aar_opt.report.baseline`).
"""

from __future__ import annotations

import argparse
import shlex
from pathlib import Path
from typing import Any

from aar_opt.api.stores import write_report
from aar_opt.bench.store import Store, export_csv, export_parquet
from aar_opt.report.build import FORMATS


def register(subparsers: Any) -> None:
    """Add the ``report`` subcommand."""
    parser = subparsers.add_parser(
        "report",
        description="Per-instance table, shifted geometric means, performance profiles, "
        "gap and time versus size, primal integrals and the paper's fuel indexes.")
    parser.add_argument("--store", required=True, help="SQLite result store of aar-opt bench")
    parser.add_argument("-o", "--output", metavar="DIR", help="folder for the report and plots")
    parser.add_argument("--format", choices=FORMATS, default="md", help="report format")
    parser.add_argument("--baseline", metavar="STORE",
                        help="another store of the same sweep to compare with (before/after)")
    parser.add_argument("--export-csv", metavar="FILE", help="write every run to a CSV file")
    parser.add_argument("--export-parquet", metavar="FILE",
                        help="write every run to a Parquet file")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Write what was asked for; print the paths written."""
    if not (args.output or args.export_csv or args.export_parquet):
        raise ValueError("report: give -o DIR, --export-csv FILE or --export-parquet FILE")
    if not Path(args.store).exists():
        raise ValueError(f"--store {args.store}: no such file")
    if args.export_csv or args.export_parquet:
        with Store(args.store, read_only=True) as store:
            if args.export_csv:
                count = export_csv(store, args.export_csv)
                print(f"{count} runs written to {args.export_csv}")
            if args.export_parquet:
                count = export_parquet(store, args.export_parquet)
                print(f"{count} runs written to {args.export_parquet}")
    if args.output:
        words = ["aar-opt", "report", "--store", args.store, "-o", args.output]
        words += ["--format", args.format] if args.format != "md" else []
        words += ["--baseline", args.baseline] if args.baseline else []
        for flag, value in (("--export-csv", args.export_csv),
                            ("--export-parquet", args.export_parquet)):
            words += [flag, value] if value else []
        path = write_report(args.store, args.output, args.format, baseline=args.baseline,
                            command=shlex.join(words))
        print(f"report written to {path}")
    return 0
