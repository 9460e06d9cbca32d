"""Objectives as a minimised linear cost, and the exact value of a chosen assignment.

The model always minimises ``c @ x + offset``; ``sense`` turns that back into the objective's
own units and sense (fuel in kg, maximised): reported = ``sense * (c @ x + offset)``.

- ``total_time``: ``c[p] = tau_p - r_i``; ``weighted_time``: ``w_i * (tau_p - r_i)``;
- ``mean_fuel``: ``c[p] = -phi_p / n``, sense -1;
- ``min_fuel``: one column z (kg), rows ``z - sum_s phi x[i, s] <= 0`` per receiver, cost -z,
  sense -1;
- ``makespan``: one column z (s), rows ``sum_s tau x[i, s] - z <= 0`` per receiver, cost z.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from aar_opt.model.blocks import (
    ColumnBlock,
    FloatArray,
    RowBlock,
    empty_columns,
    empty_rows,
    receiver_labels,
)
from aar_opt.options import Objective
from aar_opt.slots import Problem


@dataclass(frozen=True, slots=True)
class ObjectiveParts:
    """Cost on the pair columns, auxiliary columns with their cost, extra rows, sense, offset."""

    pair_cost: FloatArray
    columns: ColumnBlock
    column_cost: FloatArray
    rows: RowBlock
    sense: float
    offset: float


def objective_parts(problem: Problem, objective: Objective, first_column: int) -> ObjectiveParts:
    """The linear form of ``objective``; an auxiliary column, if any, is ``first_column``."""
    objective = Objective(objective)
    p, r = problem.pairs, problem.instance.receivers
    n = problem.n_receivers
    wait = p.time_s - r.release_s[p.receiver]
    if objective is Objective.TOTAL_TIME:
        return _linear(wait, 1.0)
    if objective is Objective.WEIGHTED_TIME:
        return _linear(r.weight[p.receiver] * wait, 1.0)
    if objective is Objective.MEAN_FUEL:
        return _linear(-p.fuel_kg / max(n, 1), -1.0)
    z = np.array([first_column], dtype=np.int64)
    rows = np.concatenate((p.receiver, np.arange(n)))
    cols = np.concatenate((np.arange(len(p), dtype=np.int64), np.repeat(z, n)))
    if objective is Objective.MIN_FUEL:
        low = float(p.fuel_kg.min()) if len(p) else 0.0
        high = float(p.fuel_kg.max()) if len(p) else 0.0
        vals = np.concatenate((-p.fuel_kg, np.ones(n)))
        name, cost, sense = "min_fuel_kg", -1.0, -1.0
        prefix = "minfuel"
    else:
        low = float(p.time_s.min()) if len(p) else 0.0
        high = float(p.time_s.max()) if len(p) else 0.0
        vals = np.concatenate((p.time_s, -np.ones(n)))
        name, cost, sense = "makespan_s", 1.0, 1.0
        prefix = "makespan"

    def row_names() -> list[str]:
        return [f"{prefix}_{label}" for label in receiver_labels(problem)]

    block = RowBlock(rows.astype(np.int64), cols, vals, np.full(n, -np.inf), np.zeros(n),
                     row_names)
    columns = ColumnBlock(np.array([low]), np.array([high]), np.zeros(1, dtype=bool),
                          lambda: [name])
    return ObjectiveParts(np.zeros(len(p)), columns, np.array([cost]), block, sense, 0.0)


def _linear(cost: FloatArray, sense: float) -> ObjectiveParts:
    return ObjectiveParts(np.asarray(cost, dtype=np.float64), empty_columns(), np.empty(0),
                          empty_rows(), sense, 0.0)
