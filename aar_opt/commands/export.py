"""``aar-opt export INSTANCE --format mps|lp|cpsat [options as solve] -o FILE``.

``mps`` and ``lp`` write the canonical MILP (objective in its own sense: the fuel objectives
maximised); ``cpsat`` writes the CP-SAT model protobuf (text format when FILE ends in
``.txt`` or ``.pbtxt``, binary otherwise), with times and fuel scaled to integers.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from aar_opt.commands.solve import add_model_options, options_from_args
from aar_opt.instance_format import load_instance
from aar_opt.model import build_model
from aar_opt.model.export import write_milp
from aar_opt.options import SolveOptions
from aar_opt.slots import build_problem

FORMATS = ("mps", "lp", "cpsat")


def register(subparsers: Any) -> None:
    """Add the ``export`` subcommand."""
    parser = subparsers.add_parser("export")
    parser.add_argument("instance", help="instance JSON file")
    parser.add_argument("--format", required=True, choices=FORMATS)
    add_model_options(parser)
    parser.add_argument("-o", "--output", required=True, metavar="FILE")
    parser.set_defaults(func=run)


def export_model(instance_path: str | Path, file_format: str, options: SolveOptions,
                 output: str | Path) -> dict[str, Any]:
    """Build and write the model; returns its sizes (and the CP-SAT scale for ``cpsat``)."""
    problem = build_problem(load_instance(instance_path))
    if file_format == "cpsat":
        from aar_opt.solvers.cpsat import build_cpsat_model

        built = build_cpsat_model(problem, options)
        if not built.model.export_to_file(str(output)):
            raise OSError(f"CP-SAT could not write {output}")
        proto = built.model.proto
        return {"variables": len(proto.variables), "constraints": len(proto.constraints),
                "ticks_per_unit": built.ticks_per_unit}
    model = build_model(problem, options)
    write_milp(model, output, file_format)
    return model.summary()


def run(args: argparse.Namespace) -> int:
    """Write the model file and print its sizes."""
    sizes = export_model(args.instance, args.format, options_from_args(args), args.output)
    shown = ", ".join(f"{k} {v}" for k, v in sizes.items() if not isinstance(v, dict))
    print(f"wrote {args.output} ({args.format}: {shown})")
    return 0
