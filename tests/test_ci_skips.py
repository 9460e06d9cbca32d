"""``.ci/run`` ends with one line counting the skipped tests by reason, however it ends.

The script is run for real in a scratch copy of ``.ci/``, with its set-up and test command
swapped for a pytest run of a small file of known skips, and its linters for ``true`` or
``false``: what is checked is the line it prints last and the status it exits with.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from tests.helpers import REPO

SAMPLE = '''
import pytest

@pytest.mark.skipif(True, reason="gurobipy not installed")
@pytest.mark.parametrize("x", [1, 2])
def test_needs_gurobi(x):
    pass

def test_needs_cplex():
    pytest.skip("cplex not installed")

@pytest.mark.xfail(reason="a known fault: not a skip")
def test_known():
    assert False

def test_runs():
    pass
'''
SETUP = "rm -rf .venv"
TESTS = ".venv/bin/pytest -q -n auto"  # the end of the README's test command, as .ci/run has it
LINTERS = (".venv/bin/ruff check .", ".venv/bin/mypy aar_opt")
RUN_S = 120.0  # a pytest run of four tests; never near this unless something hangs


def _ci(tmp_path: Path, linter: str) -> subprocess.CompletedProcess[str]:
    """Run a copy of ``.ci/run`` whose checks are the sample's tests and ``linter``."""
    (tmp_path / ".ci").mkdir()
    (tmp_path / ".ci" / "skips.py").write_text((REPO / ".ci" / "skips.py").read_text())
    (tmp_path / "test_sample.py").write_text(SAMPLE)
    lines = []
    for line in (REPO / ".ci" / "run").read_text().splitlines():
        if line == SETUP:
            continue
        if line.endswith(TESTS):
            line = f"{sys.executable} -m pytest -q -p no:cacheprovider test_sample.py"
        elif line in LINTERS:
            line = linter
        lines.append(line)
    script = tmp_path / ".ci" / "run"
    script.write_text("\n".join(lines) + "\n")
    env = {key: value for key, value in os.environ.items() if key != "PYTEST_ADDOPTS"}
    return subprocess.run(["bash", str(script)], cwd=tmp_path, env=env, capture_output=True,
                          text=True, timeout=RUN_S)


def test_the_ci_script_has_the_lines_this_test_replaces() -> None:
    lines = (REPO / ".ci" / "run").read_text().splitlines()
    assert SETUP in lines and all(linter in lines for linter in LINTERS)
    assert sum(line.endswith(TESTS) for line in lines) == 1


@pytest.mark.parametrize(("linter", "status"), [("true", 0), ("false", 1)])
def test_ci_ends_with_the_skips_by_reason(tmp_path: Path, linter: str, status: int) -> None:
    done = _ci(tmp_path, linter)
    assert done.returncode == status, done.stderr  # a failing check still fails the run
    assert "1 passed, 3 skipped, 1 xfailed" in done.stdout
    # the commonest reason first; the expected failure is no skip
    assert done.stdout.splitlines()[-1] == (
        "skipped: 3 (2 gurobipy not installed; 1 cplex not installed)")
