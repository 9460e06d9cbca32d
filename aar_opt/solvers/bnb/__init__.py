"""The project's own exact branch-and-bound over (receiver, slot) assignments.

Depth-first over receivers, each node fixing one allowed pair for the next receiver:
in sequence order for ``fixed``; for ``classes`` class by class and, within a class (and
for ``free``), by earliest allowed slot time. Children are tried best bound first. The
``free`` order with capacity and a sum objective instead branches on the root's LP, best
bound first with plunges.

Where what is:

- :mod:`.search`: one run assembled from the modules below for the order mode, and the
  ``bnb`` solver class :class:`BranchAndBound`.
- :mod:`.tree`: the generic depth-first loop (incumbent, prune level, gap floor, node
  count, deadline, open bound) over the ``Brancher`` and ``Dominance`` protocols.
- :mod:`.tables`: per-pair and per-bucket lists, time buckets, capacity as pass intervals.
- :mod:`.occupancy`: slots taken, queue occupancy, banned pairs along the path; the
  capacity ban that holds in every order.
- :mod:`.fixed`: the fixed order's brancher: capacity look-ahead sweep, cost-to-go,
  Lagrangian use, fixed-order capacity bans. :mod:`.bounds`: its Lagrangian DP of buckets;
  :mod:`.fixed_prices`: capacity priced into its exact sequence DP.
  :mod:`.sweep`: the memoised earliest sweep (fixed and virtual receivers).
  :mod:`.dominance`: the fixed order's dominance of equal states.
- :mod:`.open_order`: the ``classes`` / ``free`` brancher over an ordered list of node
  bounds; :mod:`.classes` (virtual sweep, class chain) and :mod:`.remaining` (matching of
  the remaining receivers) are those bounds. :mod:`.class_sets`: the exact class chain
  (:mod:`.class_cells`: a class's assignments by the slots it ends on), whose root DP runs
  over buckets (:mod:`.bucket_chain`) where the classes are small.
- :mod:`.prices`: the LP relaxations with capacity that ``classes`` and ``free`` solve with
  HiGHS at the root; :mod:`.priced`: the root step that prices the bounds by them;
  :mod:`.ascent`: the Lagrangian ascent of the capacity multipliers over the class chain;
  :mod:`.class_branching`: branching on class boundaries, each node bounded by an ascent;
  :mod:`.master`: the restricted Dantzig-Wolfe master over the ascent's schedules, which
  picks a split and shows when an ascent cannot prove the incumbent;
  :mod:`.lp_tree`: the free order's branch-and-bound on that LP; :mod:`.class_windows`:
  the classes order's incumbents from it, each class held to a chain schedule's window.
- :mod:`.incumbent`: greedy, taking a given path, the warm start from the fixed order.
- :mod:`.kernels`: Kuhn matchings on bitmasks, bottleneck threshold, dense assignment.
"""

from aar_opt.solvers.bnb.search import BranchAndBound

__all__ = ["BranchAndBound"]
