"""The suite's own settings (``tests/conftest.py``): every test has a time limit that ends a
hung test, and every Hypothesis test draws its examples as the loaded profile says."""

from __future__ import annotations

import importlib
import os
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest
from hypothesis import settings

from tests.helpers import REPO, plugin_path

# the limit the hanging test below is given (s), and how long it would hang without one
SHORT_LIMIT_S = 2
HANG_S = 60
# its pytest starts in a few seconds on loaded cores: a run this long was not stopped
STOPPED_WITHIN_S = 40


def test_every_test_has_a_time_limit(request: pytest.FixtureRequest) -> None:
    assert request.config.getvalue("timeout") > 0
    assert request.config.getvalue("timeout_method") == "thread"
    lifted = [item.nodeid for item in request.session.items
              if (marker := item.get_closest_marker("timeout")) is not None
              and not (marker.args and marker.args[0] > 0)]
    assert not lifted, lifted


def test_a_test_that_hangs_in_a_call_is_stopped_at_its_limit(tmp_path: Path) -> None:
    """A test waiting in a call that never returns (here a child's) fails at the suite's
    limit, with the stack of where it waited; the limit here is the suite's own setting,
    made short by the hanging run's conftest."""
    (tmp_path / "conftest.py").write_text(
        "import tests.conftest as suite\n"
        f"suite.TIMEOUT_S = {SHORT_LIMIT_S}\n"
        "pytest_configure = suite.pytest_configure\n")
    (tmp_path / "test_hang.py").write_text(
        "import subprocess\n\n\n"
        "def test_hangs():\n"
        f"    subprocess.run(['sleep', '{HANG_S}'])\n")
    env = {key: value for key, value in os.environ.items()
           if key not in ("PYTEST_ADDOPTS", "PYTEST_TIMEOUT")}
    env["PYTHONPATH"] = plugin_path()
    started = time.monotonic()
    done = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                           str(tmp_path)], cwd=tmp_path, env=env, capture_output=True,
                          text=True, timeout=HANG_S + 30)
    took = time.monotonic() - started
    output = done.stdout + done.stderr
    assert done.returncode != 0, output
    # the watchdog's banner, and the stack down to the call it waited in
    assert "+ Timeout +" in output and "in test_hangs" in output, output
    assert took < STOPPED_WITHIN_S, (took, output)


def _hypothesis_tests() -> dict[str, Any]:
    """Every Hypothesis test function of the suite's modules, by module and name."""
    found = {}
    for path in sorted((REPO / "tests").glob("test_*.py")):
        module = importlib.import_module(f"tests.{path.stem}")
        for name, value in vars(module).items():
            candidates = [value, *vars(value).values()] if isinstance(value, type) else [value]
            found.update({f"{path.stem}.{getattr(c, '__qualname__', name)}": c
                          for c in candidates if getattr(c, "is_hypothesis_test", False)})
    return found


def test_every_hypothesis_test_follows_the_loaded_profile() -> None:
    """No Hypothesis test of the suite draws its examples otherwise than the loaded profile
    (derandomized, no example database, under the default ``ci``)."""
    loaded = settings.default
    tests = _hypothesis_tests()
    assert len(tests) >= 5, sorted(tests)  # nine when this was written
    differ = [name for name, test in tests.items()
              if (test._hypothesis_internal_use_settings.derandomize != loaded.derandomize
                  or test._hypothesis_internal_use_settings.database != loaded.database)]
    assert not differ, differ
