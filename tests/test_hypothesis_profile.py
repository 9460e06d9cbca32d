"""The Hypothesis profile of ``tests/conftest.py``: by default the examples repeat."""

from __future__ import annotations

import os

from hypothesis import given, settings
from hypothesis import strategies as st

from tests.conftest import DEFAULT_PROFILE, PROFILE_ENV


def _drawn(profile: settings) -> list[int]:
    """The examples a fresh property test is given under ``profile``."""
    seen: list[int] = []

    @profile
    @given(st.integers())
    def probe(value: int) -> None:
        seen.append(value)

    probe()
    return seen


def test_the_loaded_profile_is_the_chosen_one() -> None:
    chosen = settings.get_profile(os.environ.get(PROFILE_ENV, DEFAULT_PROFILE))
    assert settings.default.derandomize == chosen.derandomize
    assert settings.default.max_examples == chosen.max_examples


def test_the_default_profile_repeats_its_examples() -> None:
    ci = settings.get_profile(DEFAULT_PROFILE)
    assert ci.derandomize and ci.database is None and ci.deadline is None
    first, second = _drawn(ci), _drawn(ci)
    assert len(first) > 1 and first == second
