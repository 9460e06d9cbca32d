"""Instances and schedules to and from their JSON files (SPEC section 9), and generated
instances."""

from __future__ import annotations

from pathlib import Path

from aar_opt import instance_format as _instance_format
from aar_opt.api.inputs import (
    InstanceLike,
    as_instance,
    as_schedule,
    input_errors,
)
from aar_opt.generate import Generated
from aar_opt.generate import generate as _generate
from aar_opt.instance import Instance
from aar_opt.result import Result
from aar_opt.schedule import Schedule


def load_instance(path: str | Path) -> Instance:
    """Read and check an ``aar-opt/instance@1`` JSON file.

    Raises
    ------
    InputError
        Unreadable file or JSON, or a bad field (the message names the aircraft and value).
    """
    return as_instance(path)


def save_instance(instance: Instance, path: str | Path) -> None:
    """Write ``instance`` as ``aar-opt/instance@1`` JSON (checked first: :class:`InputError`)."""
    checked = as_instance(instance)
    with input_errors():
        _instance_format.save_instance(checked, path)


def load_schedule(path: str | Path, instance: InstanceLike) -> Schedule:
    """Read an ``aar-opt/schedule@1`` JSON file against ``instance`` (ids to indices).

    A broken schedule (a receiver missing or twice) loads: :func:`validate_schedule` reports it.
    :class:`InputError` for what cannot be read (unknown ids, wrong kinds, a bad side).
    """
    return as_schedule(path, as_instance(instance))


def save_schedule(result: Result, path: str | Path) -> None:
    """Write the validated schedule of ``result`` as ``aar-opt/schedule@1`` JSON (slot times
    and queue points as the validator derives them, and the validator's objectives), the
    file ``aar-opt solve -o`` writes. :class:`InputError` when the result has no schedule."""
    document = result.schedule_document()
    with input_errors():
        if document is None:
            raise ValueError(f"no schedule to write to {path} ({result.status})")
        import json

        Path(path).write_text(json.dumps(document, indent=1) + "\n")


def generate_instance(family: str, receivers: int, tankers: int = 1, seed: int = 0,
             tightness: float = 0.0) -> Instance:
    """A seeded instance of a family, feasible by construction (a witness schedule exists).

    Parameters
    ----------
    family : str
        ``"paper"``, ``"wave"``, ``"stream"`` or ``"tight"``.
    receivers, tankers : int
        Fleet sizes (>= 1).
    seed : int
        >= 0; the same arguments give the same instance.
    tightness : float
        In [0, 1]: 0 leaves the family's fuel reserves, 1 sets each receiver's reserve to
        its fuel (kg) at refuel start in the witness schedule.

    Raises
    ------
    InputError
        A bad argument (named), or no feasible draw found.

    Examples
    --------
    >>> instance = generate_instance("paper", 5, 1, seed=0)
    >>> instance.name, instance.n_receivers, instance.n_tankers
    ('paper-n5-k1-s0', 5, 1)
    """
    return generate_with_witness(family, receivers, tankers, seed, tightness).instance


def generate_with_witness(family: str, receivers: int, tankers: int = 1, seed: int = 0,
                          tightness: float = 0.0) -> Generated:
    """As :func:`generate_instance`, with the witness schedule that makes the instance feasible
    (``witness``, valid in the fixed order with capacity) and the number of seeded draws
    the generator took (``draws``).

    Examples
    --------
    >>> made = generate_with_witness("paper", 5, 1, seed=0)
    >>> validate_schedule(made.instance, made.witness).valid
    True
    """
    with input_errors():
        return _generate(family, receivers, tankers, seed, tightness)
