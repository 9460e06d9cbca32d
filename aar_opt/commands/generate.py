"""``aar-opt generate FAMILY --receivers N [--tankers K] [--seed S] [--tightness X] -o FILE``."""

from __future__ import annotations

import argparse
from typing import Any

from aar_opt.api import generate_with_witness, save_instance
from aar_opt.generate import FAMILIES


def register(subparsers: Any) -> None:
    """Add the ``generate`` subcommand."""
    parser = subparsers.add_parser(
        "generate",
        description="Generate a seeded instance of a family with a witness schedule; writes "
        "the instance JSON and prints one summary line.",
    )
    parser.add_argument("family", choices=FAMILIES, help="instance family")
    parser.add_argument("--receivers", type=int, required=True, help="number of receivers n")
    parser.add_argument("--tankers", type=int, default=1, help="number of tankers K (1)")
    parser.add_argument("--seed", type=int, default=0, help="random seed, >= 0 (0)")
    parser.add_argument("--tightness", type=float, default=0.0,
                        help="0 = family reserves, 1 = reserves at the witness fuel (0)")
    parser.add_argument("-o", "--output", required=True, help="instance JSON file to write")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Generate, write the instance and print ``name n tankers draws``."""
    made = generate_with_witness(args.family, args.receivers, args.tankers, args.seed,
                                 args.tightness)
    save_instance(made.instance, args.output)
    instance = made.instance
    print(f"{instance.name}: {instance.n_receivers} receivers, {instance.n_tankers} tankers, "
          f"{made.draws} draws -> {args.output}")
    return 0
