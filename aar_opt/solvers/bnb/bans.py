"""Capacity bans made before the search: pairs no schedule can use because of capacity.

Each rule reads the pairs still allowed and names those that would leave more receivers
holding than the queues have places; banning them lowers latest arrivals, so every rule runs
to a fixed point (:func:`fixed_point`). The counting rule holds in every order, the sequence
rule in the fixed order only.

References:

- M. W. P. Savelsbergh (1994), Preprocessing and probing techniques for mixed integer
  programming problems, ORSA J. Comput. 6(4), 445-454: fixing variables that no feasible
  solution can use.
"""

from __future__ import annotations

from bisect import insort
from collections.abc import Callable

import numpy as np

from aar_opt.slots import TIME_TOL_S, Problem
from aar_opt.solvers.bnb.tables import INF, BoolArray, Tables

BAN_ROUNDS = 20  # fixed-point rounds of a ban rule: later rounds rarely ban anything more


def fixed_point(alive: BoolArray, over: Callable[[BoolArray], BoolArray],
                rounds: int = BAN_ROUNDS) -> BoolArray:
    """The pairs left once ``over`` (the pairs a rule bans, given those allowed) bans none
    of them any more, or after ``rounds`` rounds, starting from ``alive``."""
    for _ in range(rounds):
        out = alive & over(alive)
        if not out.any():
            break
        alive = alive & ~out
    return alive


def counting_bans(problem: Problem, tables: Tables, alive: BoolArray) -> BoolArray:
    """Pairs no schedule (any order) can use because of capacity, from ``alive`` on.

    At a pair's time tau, the receivers whose latest no-hold arrival over their pairs is
    before tau and that no earlier slot serves are holding; at most as many as there are
    usable slots before tau can be served earlier, and no instant holds more than ``m``
    per queue. Pairs breaking this are banned; the pairs left are returned.
    """
    tb, p = tables, problem
    limit = tb.capacity * 2 * p.instance.n_tankers
    latest, tau, who = p.pairs.latest_s, p.pairs.time_s, p.pairs.receiver
    holds = (np.asarray(tb.fa) <= np.asarray(tb.fp)).astype(np.int64)
    before = np.searchsorted(p.slots.time_s, tau - TIME_TOL_S)  # slots before tau
    starts = p.pairs.start[:-1]
    threshold = tau - 2 * TIME_TOL_S

    def over(alive: BoolArray) -> BoolArray:
        usable = np.zeros(len(p.slots) + 1, dtype=np.int64)  # slots some pair may take
        usable[1:][p.pairs.slot[alive]] = 1
        earlier = np.cumsum(usable)[before]
        arrival = np.maximum.reduceat(np.where(alive, latest, -INF), starts)
        arrived = np.searchsorted(np.sort(arrival), threshold) - (arrival[who] < threshold)
        return np.asarray(arrived - earlier + holds > limit)

    return fixed_point(alive, over)


def sequence_bans(problem: Problem, tables: Tables, order: list[int],
                  alive: BoolArray) -> BoolArray:
    """Pairs no fixed-order schedule (receivers in ``order``) can use because of capacity,
    from ``alive`` on.

    When the receiver at position j refuels at tau, every later receiver refuels at tau or
    after; one whose latest no-hold arrival over its pairs is before tau is holding at tau
    somewhere, and no instant sees more than m holders per queue. A pair that would leave
    more than ``m`` times the number of queues holding is banned; the pairs left are
    returned.
    """
    tb, p = tables, problem
    limit = tb.capacity * 2 * p.instance.n_tankers
    latest, tau = p.pairs.latest_s, p.pairs.time_s
    holds = (np.asarray(tb.fa) <= np.asarray(tb.fp)).astype(np.int64)

    def over(alive: BoolArray) -> BoolArray:
        arrival = np.full(tb.n, -INF)
        for d, i in enumerate(order):
            lo, hi = tb.start[i], tb.start[i + 1]
            if alive[lo:hi].any():
                arrival[d] = latest[lo:hi][alive[lo:hi]].max()
        out = np.zeros(len(tau), dtype=bool)
        later: list[float] = []
        for d in range(tb.n - 1, -1, -1):
            i = order[d]
            lo, hi = tb.start[i], tb.start[i + 1]
            waiting = np.searchsorted(np.asarray(later), tau[lo:hi] - 2 * TIME_TOL_S)
            out[lo:hi] = waiting + holds[lo:hi] > limit
            insort(later, arrival[d])
        return out

    return fixed_point(alive, over)
