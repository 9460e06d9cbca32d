import itertools
import json
import subprocess
import sys

import numpy as np
import pytest

from aar_opt.solvers import matching
from aar_opt.solvers.matching import min_cost_full_matching

# this 5 x 5 matrix (weighted times from a branch-and-bound node) makes SciPy's sparse
# min_weight_full_bipartite_matching loop forever; zeros are forbidden pairs
HANG = np.array([
    [118.250013, 918.356002, 1718.46199, 2518.56798, 0.0],
    [0.0, 326.899797, 1127.00579, 1927.11178, 2727.21776],
    [0.0, 1.0, 401.052994, 0.0, 0.0],
    [0.0, 1003.28795, 1803.39394, 2603.49993, 0.0],
    [0.0, 0.0, 874.834983, 1674.94097, 2475.04696],
])


def _brute(dense):
    best = np.inf
    for perm in itertools.permutations(range(dense.shape[1]), dense.shape[0]):
        cost = dense[np.arange(dense.shape[0]), perm].sum()
        best = min(best, cost)
    return best


def _solve(dense):
    row, col = np.nonzero(dense)
    return min_cost_full_matching(row, col, dense[row, col], dense.shape)


# the matching runs in a fresh interpreter, killed past this (s): a hang fails the test and
# does not hang the suite; the solve takes milliseconds, the interpreter's start a few seconds
# on a loaded machine
HANG_DEADLINE_S = 60.0
_MATCH_HANG = """
import json, sys
import numpy as np
from aar_opt.solvers.matching import min_cost_full_matching
dense = np.array(json.loads(sys.argv[1]))
row, col = np.nonzero(dense)
matched = min_cost_full_matching(row, col, dense[row, col], dense.shape)
print(json.dumps(None if matched is None else matched.tolist()))
"""


def test_case_that_hangs_scipy_sparse():
    try:
        done = subprocess.run([sys.executable, "-c", _MATCH_HANG, json.dumps(HANG.tolist())],
                              capture_output=True, text=True, timeout=HANG_DEADLINE_S)
    except subprocess.TimeoutExpired:
        pytest.fail(f"min_cost_full_matching did not return within {HANG_DEADLINE_S:g} s on "
                    "the matrix that hangs SciPy's sparse matching")
    assert done.returncode == 0, done.stderr
    matched = json.loads(done.stdout)
    assert matched is not None and sorted(matched) == sorted(set(matched))
    cost = HANG[np.arange(5), matched].sum()
    assert cost == pytest.approx(_brute(np.where(HANG > 0, HANG, np.inf)))


@pytest.mark.parametrize("dense_limit", [matching.DENSE_LIMIT, 0])
def test_random_against_brute_force(monkeypatch, dense_limit):
    monkeypatch.setattr(matching, "DENSE_LIMIT", dense_limit)
    rng = np.random.default_rng(3)
    for _ in range(40):
        rows, cols = rng.integers(1, 5), rng.integers(4, 7)
        dense = np.where(rng.random((rows, cols)) < 0.6, rng.uniform(1, 100, (rows, cols)), 0.0)
        matched = _solve(dense)
        best = _brute(np.where(dense > 0, dense, np.inf))
        if np.isinf(best):
            assert matched is None
        else:
            assert len(set(matched.tolist())) == rows
            assert dense[np.arange(rows), matched].sum() == pytest.approx(best)
