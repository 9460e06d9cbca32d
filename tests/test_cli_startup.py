"""A command imports only what it runs: measured in a fresh interpreter's ``sys.modules``."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from aar_opt.cli import main
from tests.helpers import FIXTURES

# what a command that does not plot, solve a MILP or run a sweep must leave unimported
HEAVY = ("matplotlib", "scipy", "highspy", "ortools", "pulp", "cvxpy", "distributed", "pandas")

# the command's exit status (``main``'s return value, or the code of the ``SystemExit`` that
# ``--help`` raises) goes out with the modules: a command that failed may have stopped before
# the imports it would make
_PROBE = """
import contextlib, io, json, sys
from aar_opt.cli import main
with contextlib.redirect_stdout(io.StringIO()):
    try:
        status = main(sys.argv[1:])
    except SystemExit as stop:
        status = 0 if stop.code is None else stop.code
print(json.dumps({"status": status, "modules": sorted(sys.modules)}))
"""


def imported_by(*argv: str) -> set[str]:
    """The top-level packages imported by ``aar-opt ARGV`` in a fresh interpreter; the
    command must succeed (exit status 0), else the test fails with its standard error."""
    done = subprocess.run([sys.executable, "-c", _PROBE, *argv], capture_output=True,
                          text=True, check=True, timeout=120)
    probe = json.loads(done.stdout)
    assert probe["status"] == 0, (
        f"aar-opt {' '.join(argv)} exited with status {probe['status']!r}: {done.stderr}")
    return {name.split(".")[0] for name in probe["modules"]}


def test_help_imports_no_command_dependency() -> None:
    modules = imported_by("--help")
    assert modules.isdisjoint(HEAVY), modules & set(HEAVY)
    assert "numpy" not in modules


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> dict[str, str]:
    """An instance, a schedule of it and a folder to write to."""
    folder = tmp_path_factory.mktemp("startup")
    instance, schedule = folder / "two.json", folder / "two_schedule.json"
    instance.write_text((FIXTURES / "two_sides.json").read_text())
    assert main(["solve", str(instance), "--solver", "greedy", "-o", str(schedule)]) == 0
    return {"instance": str(instance), "schedule": str(schedule), "tmp": str(folder)}


@pytest.mark.parametrize("argv", [
    ("info", "{instance}"),
    ("validate", "{instance}", "{schedule}"),
    ("generate", "paper", "--receivers", "4", "-o", "{tmp}/made.json"),
    ("solve", "--help"),
    ("solvers",),
])
def test_light_commands_import_no_plotting_nor_solver_library(argv: tuple[str, ...],
                                                              files: dict[str, str]) -> None:
    modules = imported_by(*(word.format(**files) for word in argv))
    # ``solvers`` imports the project's MILP model (scipy) to read the features, no library
    expected = {"scipy"} if argv == ("solvers",) else set()
    assert modules & set(HEAVY) == expected


def test_export_imports_only_the_library_that_writes(files: dict[str, str]) -> None:
    modules = imported_by("export", files["instance"], "--format", "mps", "-o",
                          f"{files['tmp']}/model.mps")
    assert modules & set(HEAVY) == {"scipy", "highspy"}  # the model, and HiGHS writes MPS
