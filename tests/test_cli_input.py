"""Bad input through the command line: exit status 2, one line naming the field, no traceback."""

import copy
import json
import subprocess
import sys

import pytest

from aar_opt.cli import main
from tests.helpers import instance_dict, receiver


def _tanker(**changes):
    data = instance_dict()
    data["tankers"][0].update(changes)
    return data


def _receiver(**changes):
    return instance_dict([receiver("R7", **changes)])


def _without(field):
    data = instance_dict()
    del data["receivers"][0][field]
    return data


def _with_unknown():
    data = instance_dict()
    data["receivers"][0]["colour"] = "red"
    return data


def _duplicate():
    return instance_dict([receiver("R1"), receiver("R1")])


def _queue(**changes):
    data = instance_dict()
    data["queue"].update(changes)
    return data


CASES = [
    # (case, instance data, text the one-line message must contain)
    ("unknown format", instance_dict(format="aar-opt/instance@9"), "format"),
    ("missing top field", {k: v for k, v in instance_dict().items() if k != "travel"},
     "travel"),
    ("unknown top field", instance_dict(extra=1), "extra"),
    ("unknown travel", instance_dict(travel="teleport"), "travel"),
    ("gravity not positive", instance_dict(gravity_m_s2=0.0), "gravity_m_s2"),
    ("negative horizon", instance_dict(horizon_passes=-1), "horizon_passes"),
    ("horizon not integer", instance_dict(horizon_passes=2.5), "horizon_passes"),
    ("queue points zero", _queue(points_per_side=0), "points_per_side"),
    ("negative queue offset", _queue(offset_m=-1.0), "offset_m"),
    ("no receivers", instance_dict([]), "receivers"),
    ("tanker speed zero", _tanker(speed_m_s=0.0), "tanker T1: speed_m_s"),
    ("thrust factor one", _tanker(thrust_factor=1.0), "tanker T1: thrust_factor"),
    ("margin below one", _tanker(margin=0.9), "tanker T1: margin"),
    ("refuel time negative", _tanker(refuel_time_s=-5.0), "tanker T1: refuel_time_s"),
    ("tanker centre not a pair", _tanker(center_m=[1.0]), "tanker T1: center_m"),
    ("missing receiver field", _without("fuel_kg"), "receiver R1: missing field 'fuel_kg'"),
    ("unknown receiver field", _with_unknown(), "receiver R1: unknown field 'colour'"),
    ("duplicate id", _duplicate(), "receiver R1: duplicate id"),
    ("negative fuel", _receiver(fuel_kg=-3.0, reserve_kg=0.0), "receiver R7: fuel_kg -3.0"),
    ("fuel above capacity", _receiver(fuel_kg=3500.0), "receiver R7: fuel_kg 3500.0"),
    ("reserve above fuel", _receiver(reserve_kg=1600.0), "receiver R7: reserve_kg 1600.0"),
    ("speed bounds crossed", _receiver(speed_min_m_s=120.0), "receiver R7: speed_min_m_s 120.0"),
    ("turn radius zero", _receiver(turn_radius_m=0.0), "receiver R7: turn_radius_m"),
    ("range negative", _receiver(range_m_per_kg=-400.0), "receiver R7: range_m_per_kg"),
    ("negative loiter burn", _receiver(loiter_burn_kg_s=-0.1), "receiver R7: loiter_burn_kg_s"),
    ("negative release", _receiver(release_s=-1.0), "receiver R7: release_s"),
    ("fuel is a string", _receiver(fuel_kg="1500"), "receiver R7: fuel_kg '1500'"),
    ("fuel is a boolean", _receiver(fuel_kg=True), "receiver R7: fuel_kg True"),
    ("class is a float", _receiver(priority_class=1.5), "receiver R7: priority_class 1.5"),
    ("negative weight", _receiver(weight=-1.0), "receiver R7: weight"),
    ("id not a string", instance_dict([receiver(7)]), "id 7"),
]


def _write(tmp_path, data, name="bad.json"):
    path = tmp_path / name
    path.write_text(json.dumps(data))
    return str(path)


@pytest.mark.parametrize(("case", "data", "expected"), CASES, ids=[c[0] for c in CASES])
def test_bad_instance_rejected_by_info(tmp_path, capsys, case, data, expected):
    status = main(["info", _write(tmp_path, data)])
    err = capsys.readouterr().err
    assert status == 2
    assert expected in err
    assert len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("value", ["NaN", "Infinity", "-Infinity"])
def test_non_finite_numbers_rejected(tmp_path, capsys, value):
    text = json.dumps(instance_dict()).replace('"fuel_kg": 1500.0', f'"fuel_kg": {value}')
    path = tmp_path / "nan.json"
    path.write_text(text)
    assert main(["info", str(path)]) == 2
    assert "receiver R1: fuel_kg" in capsys.readouterr().err


def test_not_json_and_missing_file(tmp_path, capsys):
    path = tmp_path / "broken.json"
    path.write_text("{not json")
    assert main(["info", str(path)]) == 2
    assert "not valid JSON" in capsys.readouterr().err
    assert main(["info", str(tmp_path / "absent.json")]) == 2
    assert "absent.json" in capsys.readouterr().err


def test_usage_error_is_one_line(capsys):
    assert main(["info"]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1


def test_real_process_prints_no_traceback(tmp_path):
    data = copy.deepcopy(_receiver(fuel_kg=3500.0))
    result = subprocess.run(
        [sys.executable, "-m", "aar_opt.cli", "info", _write(tmp_path, data)],
        capture_output=True, text=True, check=False,
    )
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    assert result.stderr.strip() == (
        "aar-opt: error: receiver R7: fuel_kg 3500.0 must be <= capacity_kg 3000.0"
    )
