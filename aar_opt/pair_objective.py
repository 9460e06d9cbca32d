"""Each allowed pair's term of an objective, and the objective of a choice of pairs
(or of one slot per receiver).

Every solver prices the allowed pairs the same way; this is that one place. Terms in the
objective's own units: ``total_time`` ``tau - r`` (s), ``weighted_time`` ``w (tau - r)``,
``makespan`` ``tau`` (s), ``mean_fuel`` and ``min_fuel`` ``phi`` (kg).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from aar_opt.options import Objective
from aar_opt.pair_index import pair_index
from aar_opt.slots import Problem

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

# objectives that combine pair terms by their maximum (after the sign of pair_costs)
BOTTLENECK = frozenset({Objective.MIN_FUEL, Objective.MAKESPAN})


def pair_values(problem: Problem, objective: Objective) -> FloatArray:
    """Each allowed pair's term of ``objective`` in its own units (s or kg)."""
    pairs, r = problem.pairs, problem.instance.receivers
    if objective is Objective.TOTAL_TIME:
        return pairs.time_s - r.release_s[pairs.receiver]
    if objective is Objective.WEIGHTED_TIME:
        return r.weight[pairs.receiver] * (pairs.time_s - r.release_s[pairs.receiver])
    if objective is Objective.MAKESPAN:
        return np.array(pairs.time_s)
    return np.array(pairs.fuel_kg)


def pair_costs(problem: Problem, objective: Objective) -> FloatArray:
    """The pair terms in minimisation form (s, or -kg for the fuel objectives).

    Sum objectives add these costs over receivers, bottleneck objectives take their maximum.
    """
    values = pair_values(problem, objective)
    return -values if objective.maximise else values


def objective_of_pairs(problem: Problem, objective: Objective, chosen: IntArray) -> float:
    """Objective (own units and sense) of the chosen pair indices, one per receiver."""
    objective = Objective(objective)
    terms = pair_values(problem, objective)[np.asarray(chosen, dtype=np.int64)]
    if objective is Objective.MEAN_FUEL:
        return float(terms.mean())
    if objective is Objective.MIN_FUEL:
        return float(terms.min())
    if objective is Objective.MAKESPAN:
        return float(terms.max())
    return float(terms.sum())


def schedule_objective(problem: Problem, slot: IntArray, objective: Objective) -> float:
    """The value of ``objective`` (own units and sense) of one slot per receiver."""
    return objective_of_pairs(problem, objective, pair_index(problem, slot))
