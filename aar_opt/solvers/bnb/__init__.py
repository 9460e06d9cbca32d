"""The project's own exact branch-and-bound over (receiver, slot) assignments.

Depth-first over receivers, each node fixing one allowed pair for the next receiver: in
sequence order for ``fixed``; for ``classes`` class by class and, within a class (and for
``free``), by earliest allowed slot time. Children are tried best bound first. The ``free``
order with capacity and a sum objective instead branches on the root's LP, best bound first
with plunges. Before the search, the phases of the mode's plan (:mod:`.plan`: which, in
which order, with which share of the time limit) bound the root, find incumbents and ban
pairs.

What serves each order (capacity: the queue capacity C4):

- ``fixed``: node bounds: the earliest sweep with a capacity look-ahead (exact without
  capacity for the time objectives); ``mean_fuel``: the exact cost-to-go of the sequence DP;
  the fuel objectives otherwise: the bucket relaxation's Lagrangian DP. Capacity: the
  occupancy of the path, the counting and sequence bans, for ``mean_fuel`` multipliers by an
  ascent over the exact sequence DP. Search: depth-first in sequence order, with dominance.
- ``classes``: node bounds: the exact class chain (the chain of slot counts where it is too
  slow), the virtual sweep (``total_time``, ``makespan``), the matching of the remaining
  receivers. Capacity: the occupancy, the counting bans; sum objectives: the LP's prices in
  the matching and the chain, its reduced-cost bans, an ascent over the exact chain (where
  it is too slow for the nodes: at the root, then branching on class boundaries);
  bottleneck objectives: the LP's threshold and a Lagrangian proof of the incumbent.
  Search: depth-first, class by class.
- ``free``: node bound: the matching of the remaining receivers (least-cost or bottleneck).
  Capacity: the occupancy, the counting bans; sum objectives: the LP's prices and bans;
  bottleneck objectives: the LP's threshold. Search: with capacity and a sum objective the
  LP's branch-and-bound, else depth-first by earliest slot.

The modules, by stage:

============================  ======================================================================
module                        what it holds
============================  ======================================================================
:mod:`.search`                one run: the mode's modules, its plan's phases, the search; the
                              ``bnb`` solver :class:`BranchAndBound`
:mod:`.plan`                  the parameters, the plan of each mode, the phase runner
:mod:`.tables`                per-pair and per-bucket lists, time buckets, capacity as passes
:mod:`.occupancy`             slots taken, queue occupancy, banned pairs along the path
:mod:`.bans`                  the capacity bans (counting, sequence) to a fixed point
:mod:`.heuristics`            greedy, taking a given path, repair, guided, the warm start
:mod:`.tree`                  the generic depth-first loop over the ``Brancher`` protocol
:mod:`.fixed_order`           the fixed order's brancher and its root phases
:mod:`.fixed_dominance`       the fixed order's dominance of equal states
:mod:`.earliest_sweep`        the memoised earliest sweep (fixed and virtual receivers)
:mod:`.bucket_lagrangian`     the fixed order's Lagrangian DP over time buckets
:mod:`.sequence_lagrangian`   capacity priced into the fixed order's exact sequence DP
:mod:`.open_order`            the ``classes`` / ``free`` brancher over a list of node bounds
:mod:`.open_root`             the root phases of ``classes`` / ``free``
:mod:`.remaining_matching`    node bound: matching of the remaining receivers
:mod:`.virtual_sweep`         node bound (``classes``): the sweep over virtual receivers
:mod:`.count_chain`           node bound (``classes``): the chain of slot counts
:mod:`.exact_chain`           node bound (``classes``): the exact class chain
:mod:`.class_cells`           a class's assignments by the slots it ends on (exact chain)
:mod:`.bucket_chain`          the exact chain's root DP over buckets, for small classes
:mod:`.capacity_lp`           the LP relaxations with capacity (HiGHS): prices, threshold
:mod:`.chain_ascent`          the ascent of the capacity multipliers over the exact chain
:mod:`.restricted_master`     the Dantzig-Wolfe master over an ascent's schedules
:mod:`.class_branching`       branching on class boundaries, each node an ascent
:mod:`.class_windows`         ``classes`` incumbents from the free LP within class windows
:mod:`.lp_tree`               the free order's branch-and-bound on its LP
:mod:`.matching_kernels`      Kuhn matchings on bitmasks, bottleneck threshold, assignment
:mod:`.subgradient`           the one subgradient ascent of every Lagrangian bound
============================  ======================================================================
"""

from aar_opt.solvers.bnb.search import BranchAndBound

__all__ = ["BranchAndBound"]
