"""The ``>>>`` examples of :mod:`aar_opt.api` run as written (pytest's global options unchanged)."""

from __future__ import annotations

import doctest

import aar_opt.api
from aar_opt.api import catalog, files, inputs, model_files, solving, stores, sweeps


def test_api_examples_run() -> None:
    public = {name: getattr(aar_opt.api, name) for name in aar_opt.api.__all__}
    attempted = 0
    for module in (aar_opt.api, catalog, files, inputs, model_files, solving, stores,
                   sweeps):
        results = doctest.testmod(module, extraglobs=public, optionflags=doctest.ELLIPSIS,
                                  verbose=False)
        assert results.failed == 0, module.__name__
        attempted += results.attempted
    assert attempted >= 10  # every main function has examples
