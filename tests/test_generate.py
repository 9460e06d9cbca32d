"""The instance generator: determinism, witnesses the validator accepts, the tightness knob."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from aar_opt.cli import main
from aar_opt.diagnose import earliest_slots_in_sequence
from aar_opt.generate import FAMILIES, MAX_DRAWS, RESERVE_MARGIN_KG, generate
from aar_opt.geometry import clearance, racetracks
from aar_opt.instance_format import instance_to_dict, load_instance, save_instance
from aar_opt.slots import build_problem
from aar_opt.validate import validate
from aar_opt.witness import capacity_witness, queues_overflow

SMALL = [("paper", 7, 1), ("paper", 6, 2), ("wave", 12, 1), ("wave", 10, 2), ("stream", 12, 2),
         ("tight", 9, 1), ("tight", 12, 2)]


def _dump(family: str, n: int, k: int, seed: int, tightness: float = 0.0) -> str:
    return json.dumps(instance_to_dict(generate(family, n, k, seed, tightness).instance))


@pytest.mark.parametrize("family", FAMILIES)
def test_same_seed_gives_identical_json_and_other_seeds_differ(family: str) -> None:
    assert _dump(family, 8, 1, 3) == _dump(family, 8, 1, 3)
    assert _dump(family, 8, 1, 3) != _dump(family, 8, 1, 4)


@pytest.mark.parametrize(("family", "n", "k"), SMALL)
def test_witness_is_valid_with_fixed_order_and_capacity(family: str, n: int, k: int) -> None:
    made = generate(family, n, k, seed=1)
    instance = made.instance
    assert (instance.n_receivers, instance.n_tankers) == (n, k)
    assert 1 <= made.draws <= MAX_DRAWS
    verdict = validate(instance, made.witness, "fixed", capacity=True)
    assert verdict.valid, verdict.violations
    assert np.all(instance.receivers.reserve_kg <= verdict.fuel_kg)
    assert int(made.witness.passes.max()) < instance.horizon_passes
    assert clearance(instance).ok


@given(
    family=st.sampled_from(FAMILIES), seed=st.integers(0, 10_000), n=st.integers(1, 10),
    k=st.integers(1, 2), tightness=st.floats(0.0, 1.0),
)
@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
def test_any_generated_instance_has_a_valid_witness(
    family: str, seed: int, n: int, k: int, tightness: float
) -> None:
    made = generate(family, n, k, seed, tightness)
    verdict = validate(made.instance, made.witness, "fixed", capacity=True)
    assert verdict.valid, verdict.violations
    reserve = made.instance.receivers.reserve_kg
    assert np.all(reserve <= verdict.fuel_kg - RESERVE_MARGIN_KG + 1e-9)
    assert np.all(reserve >= 0.0)


@pytest.mark.parametrize("family", FAMILIES)
def test_tightness_moves_reserves_to_the_witness_fuel(family: str) -> None:
    loose, half, full = (generate(family, 10, 1, 2, t) for t in (0.0, 0.5, 1.0))
    # only the reserves change with tightness
    assert np.array_equal(loose.instance.receivers.fuel_kg, full.instance.receivers.fuel_kg)
    assert loose.witness == full.witness
    fuel = validate(full.instance, full.witness).fuel_kg
    r0, r5, r1 = (g.instance.receivers.reserve_kg for g in (loose, half, full))
    np.testing.assert_allclose(r1, fuel - RESERVE_MARGIN_KG, atol=1e-9)
    np.testing.assert_allclose(r5, (r0 + r1) / 2, atol=1e-9)
    assert np.all(r0 <= r1)
    assert full.instance.name.endswith("-t1") and loose.instance.name == f"{family}-n10-k1-s2"


def test_paper_family_matches_the_papers_scenario() -> None:
    made = generate("paper", 11, seed=0)
    instance = made.instance
    r, t = instance.receivers, instance.tankers
    assert instance.n_receivers == 11 and instance.n_tankers == 1
    assert np.all((r.fuel_kg >= 1400.0) & (r.fuel_kg <= 1600.0))
    assert np.all(r.release_s == 0.0) and np.all(np.isnan(r.priority_class))
    assert (t.speed_m_s[0], t.thrust_factor[0], t.refuel_time_s[0]) == (150.0, 1.5, 200.0)
    assert (t.operation_time_s[0], t.margin[0]) == (120.0, 1.1)
    assert np.all(r.speed_min_m_s == 60.0) and np.all(r.speed_max_m_s == 110.0)
    assert np.all(r.turn_radius_m == 800.0) and np.all(r.range_m_per_kg == 400.0)
    assert np.all(r.loiter_burn_kg_s == 0.12) and np.all(r.capacity_kg == 3000.0)
    # tightness 0: the family's 500 kg reserve
    np.testing.assert_allclose(r.reserve_kg, 500.0)
    problem = build_problem(instance)
    first = problem.earliest_s.min(axis=1)
    assert first.max() - first.min() < problem.tracks.period_s[0]


def test_paper_queues_overflow_without_capacity_and_the_witness_avoids_it() -> None:
    problem = build_problem(generate("paper", 11, seed=0).instance)
    assert queues_overflow(problem)
    chosen = capacity_witness(problem)
    assert chosen is not None and np.all(chosen >= 0)
    plain = earliest_slots_in_sequence(problem)
    # the witness takes the plain slots up to where a queue would overflow, then differs
    assert not np.array_equal(chosen, plain)
    assert len(np.unique(chosen)) == problem.n_receivers


def test_wave_has_classes_from_formations_and_filling_queues() -> None:
    made = generate("wave", 100, 2, seed=0)
    r = made.instance.receivers
    assert not np.any(np.isnan(r.priority_class))
    # formations of 2 to 4 receivers share a class and a release time
    _, sizes = np.unique(r.priority_class, return_counts=True)
    assert sizes.min() >= 1 and sizes.max() <= 4 and np.median(sizes) >= 2
    for c in np.unique(r.priority_class):
        assert len(np.unique(r.release_s[r.priority_class == c])) == 1
    assert made.instance.queue_points_per_side == 2
    assert queues_overflow(build_problem(made.instance))


def test_stream_runs_near_the_service_rate() -> None:
    made = generate("stream", 1000, 4, seed=0)
    tracks = racetracks(made.instance)
    times = made.witness.time_s
    # two slots per period per tanker; the witness uses about 90 % of those it spans
    offered = (times.max() - times.min()) / tracks.period_s[0] * 2 * 4
    assert 0.85 < 1000 / offered < 0.95
    verdict = validate(made.instance, made.witness, "fixed", capacity=True)
    assert verdict.valid
    problem = build_problem(made.instance)
    assert len(problem.pairs) < 20 * 1000  # far tankers are out of fuel reach


def test_tight_reserves_sit_within_one_period_of_holding_of_the_witness_fuel() -> None:
    made = generate("tight", 12, 1, seed=0)
    fuel = validate(made.instance, made.witness).fuel_kg
    r = made.instance.receivers
    period = racetracks(made.instance).period_s[0]
    spare = fuel - r.reserve_kg
    assert np.all(spare <= r.loiter_burn_kg_s * period + 1e-9)
    assert np.all(spare >= RESERVE_MARGIN_KG - 1e-9)


def test_too_many_receivers_for_one_tanker_is_reported() -> None:
    with pytest.raises(ValueError, match="family paper: no feasible draw for 60 receivers"):
        generate("paper", 60, 1)


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"family": "ring"}, ValueError, "family 'ring'"),
        ({"receivers": 0}, ValueError, "receivers 0"),
        ({"receivers": 2.5}, TypeError, "receivers 2.5"),
        ({"receivers": True}, TypeError, "receivers True"),
        ({"tankers": 0}, ValueError, "tankers 0"),
        ({"seed": -1}, ValueError, "seed -1"),
        ({"tightness": 1.5}, ValueError, "tightness 1.5"),
        ({"tightness": math.nan}, ValueError, "tightness nan"),
        ({"tightness": "0.5"}, TypeError, "tightness '0.5'"),
    ],
)
def test_bad_arguments_are_rejected(kwargs: dict[str, object], error: type, match: str) -> None:
    arguments: dict[str, object] = {"family": "wave", "receivers": 5, "tankers": 1, "seed": 0,
                                    "tightness": 0.0}
    arguments.update(kwargs)
    with pytest.raises(error, match=match):
        generate(**arguments)  # type: ignore[arg-type]


def test_cli_writes_the_instance_and_prints_a_summary(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "w.json"
    status = main(["generate", "wave", "--receivers", "9", "--tankers", "2", "--seed", "5",
                   "--tightness", "0.25", "-o", str(out)])
    assert status == 0
    made = generate("wave", 9, 2, 5, 0.25)
    assert load_instance(out) == made.instance
    line = capsys.readouterr().out.strip()
    assert line == (f"wave-n9-k2-s5-t0.25: 9 receivers, 2 tankers, {made.draws} draws -> {out}")


@pytest.mark.parametrize(
    ("argv", "word"),
    [
        (["generate", "ring", "--receivers", "5"], "family"),
        (["generate", "wave", "--receivers", "0"], "receivers"),
        (["generate", "wave", "--receivers", "5", "--tankers", "0"], "tankers"),
        (["generate", "wave", "--receivers", "5", "--tightness", "2"], "tightness"),
        (["generate", "wave", "--receivers", "5", "--seed", "-3"], "seed"),
        (["generate", "wave"], "--receivers"),
    ],
)
def test_cli_bad_input_exits_2_with_one_line(
    argv: list[str], word: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    status = main([*argv, "-o", str(tmp_path / "x.json")])
    err = capsys.readouterr().err.strip()
    assert status == 2
    assert len(err.splitlines()) == 1 and word in err
    assert not (tmp_path / "x.json").exists()


INSTANCES = Path(__file__).resolve().parent.parent / "instances"


@pytest.mark.parametrize(
    "path", sorted([*INSTANCES.glob("paper/*.json"), *INSTANCES.glob("*/small/*.json")]),
    ids=lambda p: p.stem,
)
def test_stored_small_instances_are_reproduced_byte_for_byte(path: Path, tmp_path: Path) -> None:
    # file names are <family>-n<N>-k<K>-s<S>[-t<X>]
    family, *fields = path.stem.split("-")
    values = {f[0]: f[1:] for f in fields}
    made = generate(family, int(values["n"]), int(values["k"]), int(values["s"]),
                    float(values.get("t", 0.0)))
    save_instance(made.instance, tmp_path / "x.json")
    assert (tmp_path / "x.json").read_bytes() == path.read_bytes()
