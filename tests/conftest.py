"""Shared test helpers: the tiny hand-made instances and cached brute-force optima."""

from __future__ import annotations

from collections.abc import Callable
from functools import cache
from pathlib import Path

import pytest
from brute_force import BruteForce

from aar_opt.instance import load_instance
from aar_opt.options import Objective, Order
from aar_opt.slots import Problem, build_problem

FIXTURES = Path(__file__).resolve().parent / "fixtures"

Optima = dict[Objective, float | None]


def fixture_path(name: str) -> Path:
    """Path of ``tests/fixtures/<name>.json``."""
    return FIXTURES / f"{name}.json"


@cache
def problem_of(path: str) -> Problem:
    """The problem of an instance file, built once per test session."""
    return build_problem(load_instance(path))


@cache
def brute_force_of(path: str) -> BruteForce:
    """The brute-force enumeration of an instance file, built once per test session."""
    return BruteForce(problem_of(path))


@cache
def brute_optima(path: str, order: Order, capacity: bool) -> Optima:
    """Brute-force optimum of every objective for (instance file, order, capacity)."""
    return brute_force_of(path).optima(order, capacity)


@pytest.fixture(scope="session")
def tiny_problem() -> Callable[[str], Problem]:
    """``tiny_problem(name)``: the problem of the fixture ``tests/fixtures/<name>.json``."""
    return lambda name: problem_of(str(fixture_path(name)))
