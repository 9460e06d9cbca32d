"""Hypothesis profiles: ``ci`` (the default) runs the same examples every time; ``explore``
draws new ones. Choose with ``HYPOTHESIS_PROFILE=explore``.

Every test has a time limit (pytest-timeout): :data:`TIMEOUT_S` unless ``--timeout``,
``PYTEST_TIMEOUT`` or the ini file set another, or the test's own ``pytest.mark.timeout``."""

from __future__ import annotations

import os

import pytest
from hypothesis import settings

PROFILE_ENV = "HYPOTHESIS_PROFILE"
DEFAULT_PROFILE = "ci"

# derandomized: the examples follow from each test's code, so a red CI run is red again on
# rerun and a green one stays green; no example database (a rerun reads nothing saved);
# no deadline (two busy cores make any per-example time limit a flake)
settings.register_profile("ci", derandomize=True, max_examples=100, deadline=None,
                          print_blob=True)
# random draws and the example database, for looking for new failures by hand
settings.register_profile("explore", derandomize=False, max_examples=500, deadline=None)
settings.load_profile(os.environ.get(PROFILE_ENV, DEFAULT_PROFILE))

# seconds a test may take, setup and teardown included: the slowest took 156 s in a whole
# suite run on two cores at a load of 12 (a few seconds on a quiet machine), so only a hang
# (a library looping, a child that never answers) reaches it; the test then fails with every
# thread's stack instead of holding the suite until CI's 90 minutes run out
TIMEOUT_S = 600.0
# a watchdog thread ends the hung test's process (pytest-xdist reports the test failed and
# starts a new worker): it fires while the test waits in a library call or on a child, where
# a signal would wait for the call to return. A loop that holds the GIL stops both: run such
# a case in a child process with a timeout of its own (tests/test_matching.py does).
TIMEOUT_METHOD = "thread"


@pytest.hookimpl(tryfirst=True)
def pytest_configure(config: pytest.Config) -> None:
    """Give pytest-timeout this suite's limit and method where nothing else set them
    (before the plugin reads its settings)."""
    if not config.pluginmanager.hasplugin("timeout"):
        return
    if (config.option.timeout is None and "PYTEST_TIMEOUT" not in os.environ
            and not config.getini("timeout")):
        config.option.timeout = TIMEOUT_S
    if config.option.timeout_method is None and not config.getini("timeout_method"):
        config.option.timeout_method = TIMEOUT_METHOD
