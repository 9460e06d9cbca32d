"""The canonical model of an instance written for outside solvers: MPS, LP or CP-SAT protobuf."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from aar_opt.api.inputs import (
    InstanceLike,
    as_instance,
    input_errors,
    solve_options,
)
from aar_opt.options import (
    DEFAULT_GAP,
    CapacityForm,
    Objective,
    Order,
    Sequencing,
)

EXPORT_FORMATS = ("mps", "lp", "cpsat")
"""The formats :func:`export` writes."""


def export(instance: InstanceLike, format: str, path: str | Path,
           objective: Objective | str = "total_time", order: Order | str = "fixed",
           capacity: bool = True, *, sequencing: Sequencing | str = "disaggregated",
           capacity_form: CapacityForm | str = "interval") -> dict[str, Any]:
    """Write the model of ``instance`` to ``path``.

    ``mps`` and ``lp`` write the canonical MILP (objective in its own sense: the fuel
    objectives maximised, in kg; times in s); ``cpsat`` writes the CP-SAT model protobuf
    (text format when ``path`` ends in ``.txt`` or ``.pbtxt``, binary otherwise) with times
    and fuel scaled to integers (``ticks_per_unit`` in the answer).

    Returns
    -------
    dict
        The model's sizes (``rows``, ``cols``, ``binaries``, ``nonzeros`` and per row family
        for a MILP; ``variables``, ``constraints`` and
        ``ticks_per_unit`` for CP-SAT).

    Examples
    --------
    >>> import os, tempfile
    >>> path = os.path.join(tempfile.mkdtemp(), "paper.mps")
    >>> sizes = export(generate_instance("paper", 5, 1, seed=0), "mps", path)
    >>> os.path.getsize(path) > 0
    True
    """
    from aar_opt.slots import build_problem

    checked = as_instance(instance)
    options = solve_options(objective, order, capacity, None, 1, 0, DEFAULT_GAP, sequencing,
                       capacity_form)
    with input_errors():
        if format not in EXPORT_FORMATS:
            raise ValueError(f"format {format!r} must be one of {', '.join(EXPORT_FORMATS)}")
        problem = build_problem(checked)
        if format == "cpsat":
            from aar_opt.solvers.cpsat import build_cpsat_model

            built = build_cpsat_model(problem, options)
            if not built.model.export_to_file(str(path)):
                raise OSError(f"CP-SAT could not write {path}")
            proto = built.model.proto
            return {"variables": len(proto.variables), "constraints": len(proto.constraints),
                    "ticks_per_unit": built.ticks_per_unit}
        from aar_opt.model import build_model
        from aar_opt.model.export import write_milp

        model = build_model(problem, options)
        write_milp(model, path, format)
        summary: dict[str, Any] = model.summary()
        return summary
