"""The restricted Dantzig-Wolfe master of the class chain with capacity: the least-cost mix
of given schedules whose capacity use meets the rows ``A x <= m``.

The Lagrangian dual of the chain (the best bound the ascent of :mod:`.chain_ascent` can reach) is
this LP over every schedule of the chain. Any mix that meets the rows costs at least every
Lagrangian bound: for multipliers ``lam >= 0``, the chain's least priced cost, less
``m * sum(lam)``, is at most the mix's cost plus ``lam (A x - m) <= 0``. So a mix of the
schedules met so far that meets capacity and costs less than the prune level shows that no
multipliers prove the incumbent: the ascent is futile, and only branching can. The branching
on class boundaries (:mod:`.class_branching`) also splits where the master's mix disagrees.

References:

- G. B. Dantzig, P. Wolfe (1960), Decomposition principle for linear programs, Oper. Res. 8(1),
  101-111.
- A. M. Geoffrion (1974), Math. Programming Study 2, 82-114: the Lagrangian dual equals this
  master over all of the chain's schedules.
- M. E. Lubbecke, J. Desrosiers (2005), Selected topics in column generation, Oper. Res. 53(6),
  1007-1023: restricted masters and the bounds they give.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.optimize
import scipy.sparse

from aar_opt.solvers.bnb.tables import FloatArray, Tables

OVERFILL_PRICE = 1e3  # cost of a unit of overfill in the master, per unit of the largest
# pair cost: it keeps the master feasible when no schedule of the node meets capacity
FILL_TOLERANCE = 1e-7  # overfill of a mix still read as meeting capacity (the LP's own
# feasibility tolerance is 1e-7)


@dataclass(frozen=True, slots=True)
class Mix:
    """The master's ``weights`` per schedule (summing to 1), the mix's ``cost`` (objective
    units, overfill not included) and whether it meets capacity (``within``)."""

    weights: FloatArray
    cost: float
    within: bool


def master_schedules(schedules: list[list[int]], incumbent: list[int] | None,
                     banned: bytearray) -> list[list[int]]:
    """The schedules a node's master mixes: ``schedules`` (pair indices) but the empty ones,
    and the ``incumbent`` when the node's bans ``banned`` leave all its pairs."""
    mixed = [s for s in schedules if s]
    if incumbent is not None and not any(banned[e] for e in incumbent):
        mixed.append(list(incumbent))
    return mixed


def restricted_master(tables: Tables, rows: scipy.sparse.csr_array, m: int,
                      schedules: list[list[int]]) -> Mix:
    """The least-cost mix of ``schedules`` (lists of pair indices, none empty) whose use of
    the rows ``rows`` is at most ``m``, overfill priced at ``OVERFILL_PRICE``; equal weights
    when the LP fails."""
    n, k = len(tables.cost), len(schedules)
    pairs = np.concatenate([np.asarray(p, dtype=np.int64) for p in schedules])
    which = np.repeat(np.arange(k), [len(p) for p in schedules])
    use = scipy.sparse.csc_array((np.ones(len(pairs)), (pairs, which)), shape=(n, k))
    fill = scipy.sparse.csr_array(rows @ use)
    touched = np.flatnonzero(np.diff(fill.indptr))
    r = len(touched)
    cost = np.array([tables.cost_array[p].sum() for p in schedules])
    price = OVERFILL_PRICE * max(float(np.abs(tables.cost_array).max()), 1.0)
    found = scipy.optimize.linprog(
        np.concatenate((cost, np.full(r, price))),
        A_ub=scipy.sparse.hstack((fill[touched], -scipy.sparse.eye_array(r)), format="csr"),
        b_ub=np.full(r, float(m)),
        A_eq=np.concatenate((np.ones(k), np.zeros(r)))[None, :], b_eq=[1.0],
        bounds=(0, None), method="highs")
    weights = np.asarray(found.x[:k]) if found.success else np.full(k, 1.0 / k)
    over = fill[touched] @ weights - m
    return Mix(weights, float(cost @ weights), bool(over.max(initial=0.0) <= FILL_TOLERANCE))
