"""The ``aar-opt`` command: parsing, exit codes and progress display, nothing else.

Each subcommand lives in :mod:`aar_opt.commands` as a module with ``register(subparsers)``,
which adds its parser and sets ``func(args) -> int``. Only the module of the command being run
is imported (``aar-opt --help`` imports none), so a command pays only for what it uses. Exit
status: 0 a result, 1 no result, 2 bad input or usage (one line on stderr, no traceback).
"""

from __future__ import annotations

import argparse
import importlib
import logging
import sys
from collections.abc import Sequence

# name -> the one-line help listed by ``aar-opt --help``
COMMANDS = {
    "generate": "generate an instance of a family (feasible by construction)",
    "info": "sizes, racetracks, slots, pairs, clearance",
    "solvers": "list the registered solvers",
    "solve": "solve an instance with one solver",
    "validate": "check a schedule against an instance",
    "export": "write the model as MPS, LP or CP-SAT file",
    "bench": "run a benchmark sweep into a result store (resumable)",
    "report": "write a benchmark report (Markdown or HTML, PNG plots) from a store",
    "simulate": "fly a schedule in a kinematic simulation",
    "demo": "solve the paper's scenario with every solver and write a short report",
}

EXIT_OK, EXIT_NO_RESULT, EXIT_BAD_INPUT = 0, 1, 2


class UsageError(Exception):
    """Bad command-line usage; reported on one line with exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # type: ignore[override]
        raise UsageError(f"{self.prog}: {message}")


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The argument parser: ``command``'s full parser, every other subcommand as a name only.

    Parameters
    ----------
    command : str, optional
        The subcommand whose module is imported and registered; ``None`` imports none (enough
        to find the command's name and to print ``aar-opt --help``).
    """
    parser = _Parser(prog="aar-opt", description=__doc__.splitlines()[0])
    parser.add_argument("-v", "--verbose", action="store_true", help="log progress to stderr")
    subparsers = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for name, text in COMMANDS.items():
        if name == command:
            importlib.import_module(f"aar_opt.commands.{name}").register(subparsers)
        else:
            subparsers.add_parser(name, help=text, add_help=False)
    return parser


def parse_args(argv: Sequence[str] | None = None) -> argparse.Namespace:
    """Parse the command line, importing only the chosen subcommand's module."""
    argv = sys.argv[1:] if argv is None else list(argv)
    command = build_parser().parse_known_args(argv)[0].command
    return build_parser(command).parse_args(argv)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    try:
        args = parse_args(argv)
        logging.basicConfig(level=logging.INFO if args.verbose else logging.WARNING,
                            format="%(levelname)s %(name)s: %(message)s")
        status: int = args.func(args)
        return status
    except (UsageError, ValueError, TypeError, KeyError, OSError) as error:
        message = error.args[0] if isinstance(error, KeyError) and error.args else error
        print(f"aar-opt: error: {message}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("aar-opt: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
