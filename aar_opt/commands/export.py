"""``aar-opt export INSTANCE --format mps|lp|cpsat [options as solve] -o FILE``.

``mps`` and ``lp`` write the canonical MILP (objective in its own sense: the fuel objectives
maximised); ``cpsat`` writes the CP-SAT model protobuf (text format when FILE ends in
``.txt`` or ``.pbtxt``, binary otherwise), with times and fuel scaled to integers.
"""

from __future__ import annotations

import argparse
from typing import Any

from aar_opt.api.model_files import EXPORT_FORMATS as FORMATS
from aar_opt.commands.solve import add_model_options, model_arguments


def register(subparsers: Any) -> None:
    """Add the ``export`` subcommand."""
    parser = subparsers.add_parser("export")
    parser.add_argument("instance", help="instance JSON file")
    parser.add_argument("--format", required=True, choices=FORMATS)
    add_model_options(parser)
    parser.add_argument("-o", "--output", required=True, metavar="FILE")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Write the model file (:func:`aar_opt.api.export`) and print its sizes."""
    from aar_opt.api import export

    sizes = export(args.instance, args.format, args.output, **model_arguments(args))
    shown = ", ".join(f"{k} {v}" for k, v in sizes.items() if not isinstance(v, dict))
    print(f"wrote {args.output} ({args.format}: {shown})")
    return 0
