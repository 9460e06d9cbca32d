"""The ``>>>`` examples of :mod:`aar_opt.api` run as written (pytest's global options unchanged)."""

from __future__ import annotations

import doctest

import aar_opt.api


def test_api_examples_run() -> None:
    results = doctest.testmod(aar_opt.api, optionflags=doctest.ELLIPSIS, verbose=False)
    assert results.attempted >= 10  # every main function has examples
    assert results.failed == 0
