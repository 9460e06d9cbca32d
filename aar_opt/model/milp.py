"""The canonical sparse MILP of SPEC §5 and its assembly from the constraint families.

Columns: the pair binaries first (column p is pair p of ``problem.pairs``), then the
sequencing auxiliaries (class boundaries), then the capacity auxiliaries (queue occupancy, in
the cumulative form), then the objective auxiliary (z), if any.
Rows: C1, C2, C3, C4, then the objective rows, each family a contiguous range listed in
:attr:`MilpModel.blocks`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
import scipy.sparse
from numpy.typing import NDArray

from aar_opt.model.assignment import each_receiver_once, pair_columns, slot_at_most_once
from aar_opt.model.blocks import (
    ColumnBlock,
    FloatArray,
    IntArray,
    Names,
    RowBlock,
    empty_columns,
    empty_rows,
)
from aar_opt.model.capacity import capacity_rows
from aar_opt.model.objective import objective_parts
from aar_opt.model.sequencing import sequencing_rows
from aar_opt.options import SolveOptions
from aar_opt.pair_objective import objective_of_pairs
from aar_opt.slots import Problem


@dataclass(frozen=True, slots=True, eq=False)
class MilpModel:
    """``min c @ x + offset`` s.t. ``row_lower <= A x <= row_upper``, column bounds, integrality.

    The objective in its own units and sense is ``sense * (c @ x + offset)``. Columns
    ``0..n_pairs-1`` are ``x`` of ``problem.pairs`` in order; the rest are auxiliary.
    ``blocks`` gives ``(family, first_row, stop_row)`` for each constraint family (``once``,
    ``slot``, ``sequence``, ``capacity``, ``objective``). ``row_names`` / ``col_names`` are
    built on first use (for LP/MPS export).
    """

    c: FloatArray
    offset: float
    sense: float
    A: scipy.sparse.csr_array
    row_lower: FloatArray
    row_upper: FloatArray
    col_lower: FloatArray
    col_upper: FloatArray
    integer: NDArray[np.bool_]
    n_pairs: int
    options: SolveOptions
    blocks: tuple[tuple[str, int, int], ...]
    _row_namers: tuple[Names, ...] = field(repr=False)
    _col_namers: tuple[Names, ...] = field(repr=False)
    _names: dict[str, tuple[str, ...]] = field(default_factory=dict, repr=False)

    @property
    def n_rows(self) -> int:
        """Number of rows M."""
        return len(self.row_lower)

    @property
    def n_cols(self) -> int:
        """Number of columns N."""
        return len(self.c)

    @property
    def row_names(self) -> tuple[str, ...]:
        """One name per row, unique, LP/MPS safe."""
        if "rows" not in self._names:
            self._names["rows"] = _unique([n for namer in self._row_namers for n in namer()])
        return self._names["rows"]

    @property
    def col_names(self) -> tuple[str, ...]:
        """One name per column, unique, LP/MPS safe."""
        if "cols" not in self._names:
            self._names["cols"] = _unique([n for namer in self._col_namers for n in namer()])
        return self._names["cols"]

    def summary(self) -> dict[str, Any]:
        """Sizes: rows, columns, binaries, nonzeros, and rows and nonzeros per family."""
        indptr = self.A.indptr
        return {
            "rows": self.n_rows, "cols": self.n_cols, "binaries": int(self.integer.sum()),
            "nonzeros": int(self.A.nnz),
            "rows_by_family": {name: stop - start for name, start, stop in self.blocks},
            "nonzeros_by_family": {name: int(indptr[stop] - indptr[start])
                                   for name, start, stop in self.blocks},
        }


def _unique(names: list[str]) -> tuple[str, ...]:
    if len(set(names)) == len(names):
        return tuple(names)
    return tuple(f"{name}_{k}" for k, name in enumerate(names))


def build_model(problem: Problem, options: SolveOptions) -> MilpModel:
    """The canonical MILP of ``problem`` for the order mode, capacity (and its form),
    sequencing form and objective of ``options``."""
    e = len(problem.pairs)
    x = pair_columns(problem)
    sequence, seq_columns = sequencing_rows(problem, options.order, options.sequencing, e)
    capacity, cap_columns = (capacity_rows(problem, options.capacity_form, e + len(seq_columns))
                             if options.capacity else (empty_rows(), empty_columns()))
    objective = objective_parts(problem, options.objective,
                                e + len(seq_columns) + len(cap_columns))
    families: list[tuple[str, RowBlock]] = [
        ("once", each_receiver_once(problem)),
        ("slot", slot_at_most_once(problem)),
        ("sequence", sequence),
    ]
    if options.capacity:
        families.append(("capacity", capacity))
    families.append(("objective", objective.rows))
    columns: list[ColumnBlock] = [x, seq_columns, cap_columns, objective.columns]

    offsets = np.cumsum([0] + [len(block) for _, block in families])
    n_rows, n_cols = int(offsets[-1]), sum(len(block) for block in columns)
    row = np.concatenate([block.row + offsets[k] for k, (_, block) in enumerate(families)])
    col = np.concatenate([block.col for _, block in families])
    val = np.concatenate([block.val for _, block in families])
    matrix = scipy.sparse.csr_array((val, (row, col)), shape=(n_rows, n_cols))
    cost = np.concatenate((objective.pair_cost, np.zeros(len(seq_columns) + len(cap_columns)),
                           objective.column_cost))
    model = MilpModel(
        c=cost, offset=objective.offset, sense=objective.sense, A=matrix,
        row_lower=np.concatenate([block.lower for _, block in families]),
        row_upper=np.concatenate([block.upper for _, block in families]),
        col_lower=np.concatenate([block.lower for block in columns]),
        col_upper=np.concatenate([block.upper for block in columns]),
        integer=np.concatenate([block.integer for block in columns]),
        n_pairs=e, options=options,
        blocks=tuple((name, int(offsets[k]), int(offsets[k + 1]))
                     for k, (name, _) in enumerate(families)),
        _row_namers=tuple(block.names for _, block in families),
        _col_namers=tuple(block.names for block in columns),
    )
    for array in (model.c, model.row_lower, model.row_upper, model.col_lower, model.col_upper,
                  model.integer):
        array.flags.writeable = False
    return model


def chosen_pairs(problem: Problem, model: MilpModel, x: FloatArray) -> IntArray:
    """Pair index chosen for each receiver (x > 0.5); ``ValueError`` unless exactly one each."""
    x = np.asarray(x, dtype=np.float64)
    if len(x) != model.n_cols:
        raise ValueError(f"solution has {len(x)} values, the model {model.n_cols} columns")
    picked = np.flatnonzero(x[: model.n_pairs] > 0.5)
    receiver = problem.pairs.receiver[picked]
    counts = np.bincount(receiver, minlength=problem.n_receivers)
    if np.any(counts != 1):
        ids = problem.instance.receivers.ids
        bad = int(np.flatnonzero(counts != 1)[0])
        raise ValueError(f"solution gives receiver {ids[bad]} {counts[bad]} slots, not one")
    chosen = np.empty(problem.n_receivers, dtype=np.int64)
    chosen[receiver] = picked
    return chosen


def decode(problem: Problem, model: MilpModel, x: FloatArray) -> IntArray:
    """Slot index (into ``problem.slots``) per receiver from a solution vector ``x``.

    Raises ``ValueError`` unless the pair columns give exactly one slot per receiver.
    """
    return problem.pairs.slot[chosen_pairs(problem, model, x)]


def reported_objective(model: MilpModel, x: FloatArray) -> float:
    """``sense * (c @ x + offset)``: the objective of ``x`` in its own units and sense."""
    return float(model.sense * (model.c @ np.asarray(x, dtype=np.float64) + model.offset))


def exact_objective(problem: Problem, model: MilpModel, x: FloatArray) -> float:
    """Objective recomputed from the decoded assignment (no rounding noise from ``x``)."""
    return objective_of_pairs(problem, model.options.objective,
                                chosen_pairs(problem, model, x))
