"""The validator computes what it checks itself.

Its import graph within ``aar_opt`` never reaches the stages that build the solvers' allowed
pairs (:mod:`aar_opt.slots`, :mod:`aar_opt.travel`), and its own SPEC computations
(:mod:`aar_opt.checks`) none of the model's geometry either. Those computations are then
checked against the model's, two implementations of SPEC §2–3 that must agree: pass times,
gates and route lengths on random poses near and far from the gates, in both travel modes,
and on hand-worked cases.
"""

from __future__ import annotations

import ast
import dataclasses
from pathlib import Path

import numpy as np
import pytest

import aar_opt
from aar_opt.checks.flight import routes
from aar_opt.checks.racetrack import gates
from aar_opt.geometry import racetracks
from aar_opt.instance import Instance
from aar_opt.instance_format import instance_from_dict, load_instance
from aar_opt.travel import route_lengths_m
from tests.helpers import ELEVEN_KM_FROM_A, PERIOD_S, fixture_path, instance_dict, receiver

PACKAGE = Path(aar_opt.__file__).parent
MODEL_STAGES = {"aar_opt.slots", "aar_opt.travel"}
ROUTE_TOL_M = 1e-6  # two computations of one path agree to round-off


def _source(module: str) -> Path | None:
    """File of an ``aar_opt`` module, or ``None`` for a name that is not a module."""
    base = PACKAGE.joinpath(*module.split(".")[1:])
    for path in (base.with_suffix(".py"), base / "__init__.py"):
        if path.is_file():
            return path
    return None


def _imported(module: str) -> set[str]:
    """The ``aar_opt`` modules one module imports: each named module and, for
    ``from X import name``, X.name where that is a module; the packages above them (whose
    ``__init__`` runs first) except ``aar_opt`` itself."""
    path = _source(module)
    assert path is not None, module
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parent = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                base = f"{parent}.{base}" if base else parent
            names.add(base)
            names |= {f"{base}.{alias.name}" for alias in node.names}
    found = set()
    for name in names:
        if name.startswith("aar_opt.") and _source(name) is not None:
            parts = name.split(".")
            found |= {".".join(parts[:i]) for i in range(2, len(parts) + 1)}
    return found


def import_graph(module: str) -> set[str]:
    """Every ``aar_opt`` module that importing ``module`` runs (besides ``aar_opt`` itself)."""
    seen, todo = {module}, [module]
    while todo:
        for name in _imported(todo.pop()) - seen:
            seen.add(name)
            todo.append(name)
    return seen


def test_the_import_graph_is_read_in_full() -> None:
    # a module known to price the pairs reaches both stages, through the slots
    assert import_graph("aar_opt.witness") >= MODEL_STAGES
    assert "aar_opt.checks.paths" in import_graph("aar_opt.validate")


def test_validator_imports_nothing_of_the_model_stages() -> None:
    graph = import_graph("aar_opt.validate")
    assert not graph & MODEL_STAGES, sorted(graph)
    # what it shares: the data types, the options and the side labels
    assert graph - {m for m in graph if m.startswith("aar_opt.checks")} == {
        "aar_opt.validate", "aar_opt.instance", "aar_opt.options", "aar_opt.schedule",
        "aar_opt.geometry"}


def test_its_computations_import_no_model_geometry() -> None:
    for module in ("aar_opt.checks.racetrack", "aar_opt.checks.paths", "aar_opt.checks.flight"):
        assert not import_graph(module) & (MODEL_STAGES | {"aar_opt.geometry"}), module


def _with_receivers(instance: Instance, rng: np.random.Generator, n: int, travel: str
                    ) -> Instance:
    """``n`` receivers in random poses around a random gate (within 100 m to 50 km of it)."""
    r = instance.receivers
    gate = gates(instance).gate_m[rng.integers(0, 2 * instance.n_tankers)]
    scale = rng.choice([100.0, 1000.0, 5000.0, 50000.0])
    others = {name: np.resize(getattr(r, name), n).copy()
              for name in ("release_s", "speed_min_m_s", "speed_max_m_s", "fuel_kg",
                           "capacity_kg", "range_m_per_kg", "loiter_burn_kg_s", "reserve_kg",
                           "priority_class", "weight")}
    moved = dataclasses.replace(
        r, ids=tuple(f"R{i}" for i in range(n)), position_m=gate + rng.normal(0, scale, (n, 2)),
        heading_rad=rng.uniform(-7, 7, n), turn_radius_m=rng.uniform(500, 1500, n), **others)
    return instance.replace(travel=travel, receivers=moved)


@pytest.mark.parametrize("travel", ["euclidean", "dubins"])
def test_route_lengths_agree_with_the_model(travel: str) -> None:
    rng = np.random.default_rng(3)
    base = load_instance(fixture_path("two_tankers"))
    for _ in range(60):
        instance = _with_receivers(base, rng, 40, travel)
        mine = routes(instance, gates(instance)).distance_m
        model = route_lengths_m(instance, racetracks(instance))
        np.testing.assert_allclose(mine, model, rtol=0, atol=ROUTE_TOL_M)


def test_pass_times_and_gates_agree_with_the_model() -> None:
    for name in ("two_tankers", "two_sides", "single_queue"):
        instance = load_instance(fixture_path(name))
        mine, model = gates(instance), racetracks(instance)
        queue = np.arange(2 * instance.n_tankers)
        for p in (0, 1, 7):
            np.testing.assert_allclose(
                mine.pass_time_s(queue, np.full_like(queue, p)),
                model.pass_time_s(queue // 2, queue % 2, np.full_like(queue, p)), atol=1e-9)
        np.testing.assert_allclose(mine.gate_m, model.gate_m.reshape(-1, 2), atol=1e-9)
        np.testing.assert_allclose(np.cos(mine.gate_heading_rad - model.gate_heading_rad.ravel()),
                                   1.0)
        assert mine.procedure_m == pytest.approx(model.procedure_m, abs=1e-9)


@pytest.mark.parametrize("travel", ["euclidean", "dubins"])
def test_route_by_hand_on_the_entry_line(travel: str) -> None:
    # the sample tanker (period 800.106 s, see test_geometry), 3 queue points, offset 300 m,
    # loiter radius 800 m: l = 1900 m, gate of A at A + 4l outboard + 800 m beside =
    # (-27,200, -9,894.3615) entered heading +y (pi/2), B's its mirror image heading -y; the
    # procedure is 4l - 800 + 400 pi. A receiver on A's entry line heading inbound flies
    # straight to the gate, 2,943.363 m, then the procedure: 11,000 m in all.
    instance = instance_from_dict(instance_dict(
        [receiver("R1", position_m=ELEVEN_KM_FROM_A, heading_rad=np.pi / 2)], travel=travel))
    g = gates(instance)
    np.testing.assert_allclose(g.gate_m, [[-27200.0, -9894.3615], [27200.0, 9894.3615]],
                               atol=1e-4)
    np.testing.assert_allclose(g.gate_heading_rad, [np.pi / 2, -np.pi / 2])
    assert g.procedure_m == pytest.approx(4 * 1900 - 800 + 400 * np.pi)
    assert g.pass_time_s(np.array([0, 1]), np.array([2, 2])) == pytest.approx(
        [2 * PERIOD_S, 2.5 * PERIOD_S])
    route = routes(instance, g)
    assert route.distance_m[0, 0] == pytest.approx(11000.0, abs=1e-3)
    assert route.earliest_s[0, 0] == pytest.approx(100.0, abs=1e-5)
    assert route.latest_s[0, 0] == pytest.approx(11000.0 / 60.0, abs=1e-5)
