"""The scripts in ``examples/`` run as their docstrings say, on the published stores."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_profile_from_store_draws_the_hard_study(tmp_path: Path) -> None:
    store = tmp_path / "runs.sqlite"  # a copy: reading may leave SQLite's -shm file beside it
    shutil.copy(ROOT / "results" / "hard" / "runs.sqlite", store)
    figure = tmp_path / "proved.png"
    done = subprocess.run([sys.executable, str(ROOT / "examples" / "profile_from_store.py"),
                           str(store), "-o", str(figure)], capture_output=True, text=True,
                          timeout=300, cwd=tmp_path)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.strip() == f"figure written to {figure}"
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and figure.stat().st_size > 20_000
