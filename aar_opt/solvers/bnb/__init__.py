"""The project's own exact branch-and-bound: :mod:`.search` (tree, dominance, solver class)
and :mod:`.bounds` (the Lagrangian dynamic-programming bound of fixed order)."""

from aar_opt.solvers.bnb.search import BranchAndBound

__all__ = ["BranchAndBound"]
