"""The Python interface (``aar_opt``'s public names): generate, solve on every installed exact
solver against brute force, validate, simulate, export round trips, and bad input raising
:class:`aar_opt.InputError` naming the field and the aircraft."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

import aar_opt
from aar_opt import InputError, NotApplicableError, Order, Status
from tests.helpers import GENERATED_PREFIX, agree, brute_optima, instance_dict, receiver

# five receivers, one tanker: brute force enumerates it in well under a second
FAMILY, N, K, SEED = "paper", 5, 1, 0
SOURCE = f"{GENERATED_PREFIX}{FAMILY}:{N}:{K}:{SEED}"
TIME_LIMIT_S = 30.0


@pytest.fixture(scope="module")
def instance() -> aar_opt.Instance:
    return aar_opt.generate_instance(FAMILY, N, K, seed=SEED)


@pytest.fixture(scope="module")
def result(instance: aar_opt.Instance) -> aar_opt.Result:
    return aar_opt.solve(instance, solver="highs", time_limit=TIME_LIMIT_S)


def _exact_installed() -> list[aar_opt.SolverInfo]:
    return [s for s in aar_opt.list_solvers() if s.exact and s.available]


def _setting(info: aar_opt.SolverInfo) -> tuple[str, bool]:
    """The solver's case on the test instance: the default (fixed order, capacity on) when
    its features take it, else its first order mode and capacity setting."""
    assert info.features is not None
    orders, capacity = info.features["orders"], info.features["capacity"]
    return ("fixed" if "fixed" in orders else orders[0],
            True if True in capacity else capacity[0])


def test_generate_is_seeded_and_sized(instance: aar_opt.Instance) -> None:
    assert (instance.n_receivers, instance.n_tankers) == (N, K)
    assert aar_opt.generate_instance(FAMILY, N, K, seed=SEED) == instance
    assert aar_opt.generate_instance(FAMILY, N, K, seed=SEED + 1) != instance
    made = aar_opt.generate_with_witness(FAMILY, N, K, seed=SEED)
    assert made.instance == instance and made.draws >= 1
    assert aar_opt.validate_schedule(instance, made.witness).valid


def test_instance_file_round_trip(instance: aar_opt.Instance, tmp_path: Path) -> None:
    path = tmp_path / "paper.json"
    aar_opt.save_instance(instance, path)
    assert aar_opt.load_instance(path) == instance
    assert aar_opt.load_instance(str(path)) == instance


def test_solve_result_fields(result: aar_opt.Result, instance: aar_opt.Instance) -> None:
    assert result.status is Status.OPTIMAL and result.status == "optimal"
    assert result.is_optimal() and result.is_feasible() and not result.is_infeasible()
    assert result.has_result()
    assert result.solver == result.chosen == "highs" and result.reason is None
    assert result.solver_version
    assert result.schedule is not None and len(result.schedule) == N
    assert result.validation is not None and result.validation.valid
    assert result.objectives is not None
    assert agree(result.objective, result.objectives.total_time_s)
    assert result.gap <= result.options.gap + 1e-9
    assert result.build_s >= 0 and result.solve_s >= 0
    assert result.trace and result.trace[-1].t_s >= 0
    assert result.options.time_limit_s == TIME_LIMIT_S
    assert result.to_dict()["schedule"][0]["receiver"] in instance.receivers.ids
    with pytest.raises(dataclasses.FrozenInstanceError):
        result.objective = 0.0  # type: ignore[misc]


def test_auto_says_what_it_chose_and_why(instance: aar_opt.Instance,
                                         result: aar_opt.Result) -> None:
    auto = aar_opt.solve(instance)
    assert auto.solver == "auto" and auto.chosen != "auto"
    assert auto.reason and auto.chosen in auto.reason
    assert auto.is_optimal() and agree(auto.objective, result.objective)


@pytest.mark.parametrize("info", _exact_installed(), ids=lambda s: s.name)
def test_every_installed_exact_solver_finds_the_brute_force_optimum(
    info: aar_opt.SolverInfo, instance: aar_opt.Instance,
) -> None:
    order, capacity = _setting(info)
    for objective in ("total_time", "mean_fuel"):
        expected = brute_optima(SOURCE, Order(order), capacity)[aar_opt.Objective(objective)]
        assert expected is not None  # generated instances are feasible by construction
        solved = aar_opt.solve(instance, solver=info.name, objective=objective, order=order,
                               capacity=capacity, time_limit=TIME_LIMIT_S)
        assert solved.is_optimal(), (solved.status, solved.message)
        assert agree(solved.objective, expected), (objective, solved.objective, expected)
        assert solved.objectives is not None
        assert agree(solved.objectives.value(aar_opt.Objective(objective)), expected)


def test_exact_solvers_agree_with_each_other(instance: aar_opt.Instance) -> None:
    """Within each (order, capacity) case the installed exact solvers take, one optimum."""
    found: dict[tuple[str, bool], dict[str, float]] = {}
    for info in _exact_installed():
        case = _setting(info)
        solved = aar_opt.solve(instance, solver=info.name, order=case[0], capacity=case[1],
                               time_limit=TIME_LIMIT_S)
        found.setdefault(case, {})[info.name] = solved.objective
    assert found[("fixed", True)].keys() >= {"highs", "bnb", "cpsat"}
    for values in found.values():
        first = next(iter(values.values()))
        assert all(agree(v, first) for v in values.values()), values


def test_a_solver_that_does_not_apply_raises_with_the_reason(
    instance: aar_opt.Instance,
) -> None:
    with pytest.raises(NotApplicableError, match="dp does not apply: capacity on"):
        aar_opt.solve(instance, solver="dp")
    with pytest.raises(InputError, match="lap does not apply: order fixed"):
        aar_opt.solve(instance, solver="lap", capacity=False)
    assert aar_opt.solve(instance, solver="dp", capacity=False).is_optimal()


def test_relaxation_gives_a_bound_and_no_schedule(instance: aar_opt.Instance,
                                                  result: aar_opt.Result) -> None:
    relaxed = aar_opt.solve(instance, solver="highs-lp")
    assert relaxed.status is Status.BOUND and relaxed.has_result()
    assert relaxed.schedule is None and not relaxed.is_feasible()
    assert relaxed.bound <= result.objective + 1e-6


def test_validate_accepts_the_schedule_and_rejects_a_tampered_one(
    instance: aar_opt.Instance, result: aar_opt.Result,
) -> None:
    assert result.schedule is not None
    verdict = aar_opt.validate_schedule(instance, result.schedule)
    assert verdict.valid and verdict.objectives is not None
    assert agree(verdict.objectives.total_time_s, result.objective)
    assert aar_opt.validate_schedule(instance, result).valid  # a Result stands for its schedule
    plan = result.schedule
    # receiver 0 moved into receiver 1's slot: two receivers in one slot (C2)
    tanker, side, passes = (np.array(a) for a in (plan.tanker, plan.side, plan.passes))
    tanker[0], side[0], passes[0] = tanker[1], side[1], passes[1]
    tampered = aar_opt.make_schedule(plan.receiver, tanker, side, passes)
    verdict = aar_opt.validate_schedule(instance, tampered)
    assert not verdict.valid
    slot = [v for v in verdict.violations if v.kind == "slot"]
    assert slot and instance.receivers.ids[0] in slot[0].message
    assert instance.receivers.ids[1] in slot[0].message


def test_validate_a_result_checks_the_order_it_was_solved_in(
    instance: aar_opt.Instance,
) -> None:
    free = aar_opt.solve(instance, solver="highs", order="free", capacity=False)
    assert aar_opt.validate_schedule(instance, free).valid
    verdict = aar_opt.validate_schedule(instance, free.schedule, order="fixed", capacity=True)
    # the free optimum of this instance breaks the paper's order (if this ever holds, pick
    # an instance where it does not)
    assert not verdict.valid and {v.kind for v in verdict.violations} <= {"order", "capacity"}


def test_schedule_file_round_trip(instance: aar_opt.Instance, result: aar_opt.Result,
                                  tmp_path: Path) -> None:
    path = tmp_path / "plan.json"
    aar_opt.save_schedule(result, path)
    assert json.loads(path.read_text())["format"] == "aar-opt/schedule@1"
    assert aar_opt.load_schedule(path, instance) == result.schedule
    assert aar_opt.validate_schedule(instance, path).valid


def test_simulate_flies_the_plan(instance: aar_opt.Instance, result: aar_opt.Result) -> None:
    report = aar_opt.simulate(instance, result)
    assert len(report.receivers) == N
    assert all(r.refuelled for r in report.receivers)
    assert report.to_dict()["instance"] == instance.name


def test_simulate_a_docking_failure_replans(instance: aar_opt.Instance,
                                            result: aar_opt.Result) -> None:
    first = instance.receivers.ids[0]
    report = aar_opt.simulate(instance, result, fail_docking=[first])
    assert report.replans and report.to_dict()["replans"][0]["receiver"] == first


@pytest.mark.parametrize("file_format", ["mps", "lp"])
def test_export_reads_back_to_the_same_optimum(instance: aar_opt.Instance,
                                               result: aar_opt.Result, tmp_path: Path,
                                               file_format: str) -> None:
    import highspy

    path = tmp_path / f"paper.{file_format}"
    sizes = aar_opt.export(instance, file_format, path)
    assert sizes["cols"] > 0 and sizes["rows"] > 0
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    h.readModel(str(path))
    h.run()
    assert h.getModelStatus() == highspy.HighsModelStatus.kOptimal
    assert agree(h.getInfo().objective_function_value, result.objective)


def test_export_cpsat(instance: aar_opt.Instance, tmp_path: Path) -> None:
    path = tmp_path / "paper.pbtxt"
    sizes = aar_opt.export(instance, "cpsat", path)
    assert sizes["variables"] > 0 and sizes["ticks_per_unit"] > 0
    assert path.stat().st_size > 0


def test_list_solvers_has_every_solver_with_version_or_hint() -> None:
    listed = {s.name: s for s in aar_opt.list_solvers()}
    assert {"auto", "highs", "bnb", "cpsat", "greedy"} <= listed.keys()
    assert listed["highs"].available and listed["highs"].exact
    assert listed["highs"].version and listed["highs"].version.startswith("highspy 1.")
    assert listed["greedy"].kind == "heuristic" and listed["highs-lp"].kind == "relaxation"
    for info in listed.values():
        assert info.available or info.install_hint


# --------------------------------------------------------------------------- bad input


def _bad_file(tmp_path: Path, **changes: float) -> Path:
    data = instance_dict([receiver("R1"), receiver("R7", **changes)])
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(data))
    return path


def test_bad_instance_file_names_field_and_aircraft(tmp_path: Path) -> None:
    path = _bad_file(tmp_path, fuel_kg=-3.0)
    for call in (aar_opt.load_instance, aar_opt.solve, lambda p: aar_opt.export(p, "mps", p)):
        with pytest.raises(InputError, match=r"^receiver R7: fuel_kg -3\.0 must be >= 0$"):
            call(path)


def test_bad_instance_built_in_code_names_field_and_aircraft(
    instance: aar_opt.Instance, result: aar_opt.Result,
) -> None:
    r = instance.receivers
    fuel = np.array(r.fuel_kg)
    fuel[2] = -1.0
    bad = instance.replace(receivers=dataclasses.replace(r, fuel_kg=fuel))
    message = rf"^receiver {r.ids[2]}: fuel_kg -1\.0 must be >= 0$"
    with pytest.raises(InputError, match=message):
        aar_opt.solve(bad, solver="highs")
    with pytest.raises(InputError, match=message):
        aar_opt.validate_schedule(bad, result)


def test_wrong_kind_is_an_input_error_too(tmp_path: Path) -> None:
    data = instance_dict([receiver("R1"), receiver("R7", fuel_kg="lots")])
    path = tmp_path / "kind.json"
    path.write_text(json.dumps(data))
    with pytest.raises(InputError, match="receiver R7: fuel_kg 'lots' must be a number") as caught:
        aar_opt.load_instance(path)
    assert isinstance(caught.value, ValueError) and isinstance(caught.value.__cause__, TypeError)


@pytest.mark.parametrize(("arguments", "match"), [
    ({"solver": "no-such-solver"}, "unknown solver 'no-such-solver'; valid names: auto, "),
    ({"objective": "speed"}, "objective 'speed' must be one of total_time, "),
    ({"order": "any"}, "order 'any' must be one of fixed, classes, free"),
    ({"gap": 2.0}, r"gap 2\.0 must be in \[0, 1\)"),
    ({"threads": 0}, "threads 0 must be >= 1"),
    ({"time_limit": -1.0}, r"time_limit_s -1\.0 must be > 0"),
])
def test_bad_solve_options(instance: aar_opt.Instance, arguments: dict[str, object],
                           match: str) -> None:
    with pytest.raises(InputError, match=match):
        aar_opt.solve(instance, **arguments)  # type: ignore[arg-type]


def test_bad_files_names_and_ids(instance: aar_opt.Instance, result: aar_opt.Result,
                                 tmp_path: Path) -> None:
    with pytest.raises(InputError, match="absent.json"):
        aar_opt.load_instance(tmp_path / "absent.json")
    with pytest.raises(InputError, match="family 'ocean' must be one of paper, "):
        aar_opt.generate_instance("ocean", 5)
    with pytest.raises(InputError, match="receivers 0 must be >= 1"):
        aar_opt.generate_instance("paper", 0)
    with pytest.raises(InputError, match="format 'xls' must be one of mps, lp, cpsat"):
        aar_opt.export(instance, "xls", tmp_path / "x.xls")
    with pytest.raises(InputError, match="unknown receiver id 'R99'"):
        aar_opt.simulate(instance, result, fail_docking=["R99"])
    document = result.schedule_document()
    assert document is not None
    document["assignments"][0]["receiver"] = "R99"
    path = tmp_path / "plan.json"
    path.write_text(json.dumps(document))
    with pytest.raises(InputError, match="R99"):
        aar_opt.validate_schedule(instance, path)


def test_no_schedule_to_save_or_check(instance: aar_opt.Instance, tmp_path: Path) -> None:
    relaxed = aar_opt.solve(instance, solver="highs-lp")
    with pytest.raises(InputError, match="no schedule"):
        aar_opt.save_schedule(relaxed, tmp_path / "plan.json")
    with pytest.raises(InputError, match="has no schedule"):
        aar_opt.validate_schedule(instance, relaxed)


def test_infeasibility_is_a_status_not_an_exception() -> None:
    from tests.helpers import fixture_path

    solved = aar_opt.solve(fixture_path("infeasible"), solver="highs")
    assert solved.is_infeasible() and solved.has_result() and not solved.is_feasible()
    assert "fuel deadline" in solved.message


def test_the_package_exports_the_api() -> None:
    assert aar_opt.__all__ == aar_opt.api.__all__
    assert all(getattr(aar_opt, name) is getattr(aar_opt.api, name) for name in aar_opt.__all__)
