"""Shared test helpers: the tiny hand-made instances and cached brute-force optima."""

from __future__ import annotations

from collections.abc import Callable
from functools import cache
from pathlib import Path

import pytest
from brute_force import BruteForce

from aar_opt.generate import generate
from aar_opt.instance import load_instance
from aar_opt.options import Objective, Order
from aar_opt.slots import Problem, build_problem

FIXTURES = Path(__file__).resolve().parent / "fixtures"
GENERATED_PREFIX = "generate:"

Optima = dict[Objective, float | None]


def fixture_path(name: str) -> Path:
    """Path of ``tests/fixtures/<name>.json``."""
    return FIXTURES / f"{name}.json"


@cache
def problem_of(source: str) -> Problem:
    """The problem of an instance file, built once per test session.

    ``source`` is a path, or ``generate:FAMILY:N:K:SEED`` for a generated instance.
    """
    if source.startswith(GENERATED_PREFIX):
        family, n, k, seed = source.removeprefix(GENERATED_PREFIX).split(":")
        return build_problem(generate(family, int(n), int(k), seed=int(seed)).instance)
    return build_problem(load_instance(source))


@cache
def brute_force_of(source: str) -> BruteForce:
    """The brute-force enumeration of an instance (see :func:`problem_of`), built once."""
    return BruteForce(problem_of(source))


@cache
def brute_optima(source: str, order: Order, capacity: bool) -> Optima:
    """Brute-force optimum of every objective for (instance, order, capacity)."""
    return brute_force_of(source).optima(order, capacity)


@pytest.fixture(scope="session")
def tiny_problem() -> Callable[[str], Problem]:
    """``tiny_problem(name)``: the problem of the fixture ``tests/fixtures/<name>.json``."""
    return lambda name: problem_of(str(fixture_path(name)))
