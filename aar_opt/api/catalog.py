"""The registered solvers: whether each can run here, its version and what it takes."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True, slots=True)
class SolverInfo:
    """A registered solver: whether it can run here, its version and what it takes.

    ``kind`` is ``exact``, ``heuristic`` or ``relaxation``; ``version`` the installed
    versions of the packages it needs (``None`` when one is missing; then
    ``install_hint`` says what to install); ``features`` the order modes, objectives,
    capacity settings and MILP row forms it takes; ``trace_source`` where its anytime
    trace comes from (``callbacks``, ``log`` or ``end``).
    """

    name: str
    available: bool
    version: str | None
    kind: str | None
    features: dict[str, Any] | None
    trace_source: str | None
    install_hint: str | None

    @property
    def exact(self) -> bool:
        """True for a method that proves optimality."""
        return self.kind == "exact"


def list_solvers(check: bool = False) -> list[SolverInfo]:
    """Every registered solver, in registry order, available or not (``aar-opt solvers``).

    ``check`` imports each library and asks it for its version (slower) instead of reading
    the installed packages' metadata.

    Examples
    --------
    >>> {s.name: s.available for s in list_solvers()}["highs"]
    True
    """
    from aar_opt.solvers.registry import SOLVERS, solver_entry

    found = []
    for name in SOLVERS:
        entry = solver_entry(name, check)
        f = entry["features"]
        kind = None if f is None else (
            "relaxation" if f["relaxation"] else "exact" if f["exact"] else "heuristic")
        found.append(SolverInfo(name=name, available=entry["available"],
                                version=entry["version"], kind=kind, features=f,
                                trace_source=entry["trace_source"],
                                install_hint=entry.get("install_hint")))
    return found
