"""Hypothesis profiles: ``ci`` (the default) runs the same examples every time; ``explore``
draws new ones. Choose with ``HYPOTHESIS_PROFILE=explore``."""

from __future__ import annotations

import os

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
