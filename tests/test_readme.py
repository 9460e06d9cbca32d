"""The README's set-up commands are the ones CI runs, and its Python tour runs as written."""

import subprocess
import sys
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


def _python_block() -> str:
    text = (ROOT / "README.md").read_text().split("\n## Python\n", 1)[1].split("\n## ", 1)[0]
    return "\n".join(line[4:] for line in text.splitlines() if line.startswith("    ")) + "\n"


def test_the_readme_python_tour_runs_as_written(tmp_path: Path) -> None:
    block = _python_block()
    assert "aar_opt.solve(" in block and "aar_opt.validate_schedule(" in block
    done = subprocess.run([sys.executable, "-c", block], cwd=tmp_path, capture_output=True,
                          text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    assert (tmp_path / "plan.json").is_file() and (tmp_path / "wave.mps").is_file()
    assert "dp does not apply" in done.stdout
    assert (tmp_path / "runs.sqlite").is_file() and (tmp_path / "report" / "report.md").is_file()
    assert "aar_opt.bench_sweep(" in block and "aar_opt.runs_table(" in block
