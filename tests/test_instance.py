import json
import math

import numpy as np
import pytest

from aar_opt.instance_format import (
    FORMAT,
    check_instance,
    instance_from_dict,
    instance_to_dict,
    load_instance,
    save_instance,
)
from tests.helpers import instance_dict, receiver, three_receivers


def test_round_trip_is_exact(tmp_path):
    data = three_receivers()
    data["receivers"][1]["priority_class"] = 2
    instance = instance_from_dict(data)
    path = tmp_path / "i.json"
    save_instance(instance, path)
    assert json.loads(path.read_text()) == data
    assert load_instance(path) == instance


def test_struct_of_arrays_is_read_only():
    instance = instance_from_dict(three_receivers())
    r = instance.receivers
    assert r.position_m.shape == (3, 2)
    assert r.fuel_kg.tolist() == [1500.0, 1450.0, 1550.0]
    assert math.isnan(r.priority_class[0])
    with pytest.raises(ValueError, match="read-only"):
        r.fuel_kg[0] = 1.0


def test_equality_compares_arrays():
    a = instance_from_dict(three_receivers())
    b = instance_from_dict(three_receivers())
    changed = three_receivers()
    changed["receivers"][2]["fuel_kg"] = 1549.0
    assert a == b
    assert a != instance_from_dict(changed)


def test_replace_and_check():
    instance = instance_from_dict(three_receivers())
    assert check_instance(instance.replace(name="other")).name == "other"
    with pytest.raises(ValueError, match="travel 'teleport'"):
        check_instance(instance.replace(travel="teleport"))


def test_indices_by_id():
    instance = instance_from_dict(three_receivers())
    assert instance.receiver_index("R3") == 2
    assert instance.tanker_index("T1") == 0
    with pytest.raises(KeyError, match="R9"):
        instance.receiver_index("R9")


def test_error_names_aircraft_field_and_value():
    data = instance_dict([receiver("R1"), receiver("R7", fuel_kg=-3.0, reserve_kg=0.0)])
    with pytest.raises(ValueError, match=r"receiver R7: fuel_kg -3.0 must be >= 0"):
        instance_from_dict(data)


def test_format_constant():
    assert instance_to_dict(instance_from_dict(instance_dict()))["format"] == FORMAT


def test_ints_accepted_as_numbers():
    data = instance_dict([receiver("R1", fuel_kg=1500, position_m=[0, 0])])
    assert instance_from_dict(data).receivers.fuel_kg.dtype == np.float64
