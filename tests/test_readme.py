"""The README's set-up commands are the ones CI runs."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _commands() -> list[str]:
    return [line.strip() for line in (ROOT / "README.md").read_text().splitlines()
            if line.startswith("    python3 -m venv")]


def test_readme_opens_with_demo_and_test_commands():
    demo, tests = _commands()[:2]
    assert demo.endswith("aar-opt demo")
    assert "pytest" in tests


def test_ci_runs_the_readme_test_command_then_ruff_and_mypy():
    tests = _commands()[1]
    ci = [line.strip() for line in (ROOT / ".ci" / "run").read_text().splitlines()]
    assert tests in ci
    assert ci.index(tests) < ci.index(".venv/bin/ruff check .") < ci.index(".venv/bin/mypy aar_opt")
    assert "set -euo pipefail" in ci  # a failing check fails the run
