"""The canonical sparse MILP (SPEC §5), built once and passed to every MILP front end.

Split by job: :mod:`.assignment` (pair variables, C1, C2), :mod:`.sequencing` (C3, both
forms), :mod:`.capacity` (C4), :mod:`.objective` (the five objectives), :mod:`.milp` (the
assembled :class:`MilpModel`, decoding), :mod:`.export` (LP/MPS files).
"""

from aar_opt.model.milp import (
    MilpModel,
    build_model,
    chosen_pairs,
    decode,
    exact_objective,
    reported_objective,
)

__all__ = [
    "MilpModel", "build_model", "chosen_pairs", "decode",
    "exact_objective", "reported_objective",
]
