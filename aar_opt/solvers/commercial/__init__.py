"""The commercial MILP solvers of the optional extra ``commercial`` (``gurobi``, ``xpress``,
``cplex``): what they share beyond :class:`~aar_opt.solvers.callback_milp.CallbackMilp`.

Each package installs with a size-limited licence: gurobipy's pip licence takes at most 2000
variables and 2000 linear constraints, the Xpress Community licence at most 5000 rows and
columns together, CPLEX Community Edition at most 1000 variables and 1000 constraints (each
limit checked against the library's own refusal: Gurobi error 10010, Xpress error 120, CPLEX
error 1016). Whether the licence in use is limited is read at run time, once per process:
the library solves a model of one column (the licence works) and one just over the limit (a
refusal there means a limited licence). A model over the limit of a limited licence is a
refusal of :meth:`CommercialMilp.supports` naming the limit, not a failed run.
"""

from __future__ import annotations

import importlib.util
import logging
from dataclasses import dataclass

from aar_opt.model import MilpModel, build_model
from aar_opt.options import SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.callback_milp import CallbackMilp

logger = logging.getLogger(__name__)

@dataclass(frozen=True, slots=True)
class SizeLimit:
    """The model size a size-limited licence takes: columns, rows, or both together.

    ``None`` where the licence sets no such limit; ``licence`` names the licence.
    """

    licence: str
    max_cols: int | None = None
    max_rows: int | None = None
    max_rows_plus_cols: int | None = None

    def refusal(self, n_rows: int, n_cols: int, at_least: bool = False) -> str | None:
        """Why a model of ``n_rows`` rows and ``n_cols`` columns (``at_least`` that many)
        exceeds the limit; ``None`` when it fits."""
        if ((self.max_cols is not None and n_cols > self.max_cols)
                or (self.max_rows is not None and n_rows > self.max_rows)
                or (self.max_rows_plus_cols is not None
                    and n_rows + n_cols > self.max_rows_plus_cols)):
            size = f"{n_cols} columns" if at_least and not n_rows else \
                f"{n_cols} columns, {n_rows} rows"
            return (f"the model ({'at least ' if at_least else ''}{size}) is over the size "
                    f"limit of {self.licence}: {self.describe()}")
        return None

    def describe(self) -> str:
        """The limit in words."""
        parts = []
        if self.max_cols is not None:
            parts.append(f"at most {self.max_cols} columns")
        if self.max_rows is not None:
            parts.append(f"at most {self.max_rows} rows")
        if self.max_rows_plus_cols is not None:
            parts.append(f"at most {self.max_rows_plus_cols} rows and columns together")
        return " and ".join(parts)

    def just_over(self) -> int:
        """A column count (with no rows) that the limit refuses."""
        limits = [v for v in (self.max_cols, self.max_rows_plus_cols) if v is not None]
        return min(limits) + 1


@dataclass(frozen=True, slots=True)
class Licence:
    """What the licence in use allows: whether it works at all, and whether it is limited.

    ``message`` is the library's error where the licence fails.
    """

    works: bool
    limited: bool
    message: str = ""


_licences: dict[str, Licence] = {}  # per solver name: the licence probed in this process


class CommercialMilp(CallbackMilp):
    """A commercial library: available when it imports and its licence solves a model; a
    model over a limited licence's size is refused."""

    size_limit = SizeLimit("")

    def is_available(self) -> bool:
        """True when the package imports and its licence solves a one-column model."""
        return importlib.util.find_spec(self.module) is not None and self.licence().works

    def licence(self) -> Licence:
        """The licence in use, probed once per process."""
        if self.name not in _licences:
            _licences[self.name] = self._probe_licence()
        return _licences[self.name]

    def _probe_licence(self) -> Licence:
        error = self.probe(1)
        if error is not None:
            logger.debug("%s: no working licence: %s", self.name, error)
            return Licence(works=False, limited=False, message=error)
        over = self.probe(self.size_limit.just_over())
        if over is not None and not self.is_size_error(over):
            logger.debug("%s: the size probe failed otherwise: %s", self.name, over)
        return Licence(works=True, limited=over is not None, message=over or "")

    def probe(self, n_cols: int) -> str | None:
        """Solve ``min sum x`` over ``n_cols`` binaries; the library's error, ``None`` on
        success."""
        raise NotImplementedError

    def is_size_error(self, message: str) -> bool:
        """Whether ``message`` (from :meth:`probe`) is the licence's size refusal."""
        raise NotImplementedError

    def library_size(self, model: MilpModel) -> tuple[int, int]:
        """(rows, columns) of ``model`` as the library receives it."""
        return model.n_rows, model.n_cols

    def supports(self, problem: Problem, options: SolveOptions) -> str | None:
        """A refusal naming the limit when the licence is limited and the model is over it.

        The pair columns alone decide a large problem without building its model.
        """
        if not self.licence().limited:
            return None
        limit = self.size_limit
        too_many_pairs = limit.refusal(0, len(problem.pairs), at_least=True)
        if too_many_pairs is not None:
            return too_many_pairs
        return limit.refusal(*self.library_size(build_model(problem, options)))
