"""How far past a time limit a run may end and still have kept it, imported as
``tests.limits``.

A limit is asserted as a limit kept, never as a speed: on two busy cores (a benchmark beside
the tests) a process may wait seconds for a core after its solver has stopped, so the slack is
generous and does not shrink with short limits.
"""

from __future__ import annotations

# a loaded core: waits for the CPU, a soft limit checked between nodes (CBC through OR-Tools
# ended 2.35 s past a 0.3 s limit with the benchmark and two test processes on two cores)
LIMIT_SLACK_S = 4.0
LIMIT_SLACK_SHARE = 0.5  # long limits: a solver may overrun by a share of the limit


def limit_slack_s(limit_s: float) -> float:
    """The seconds a run with limit ``limit_s`` may end past it: max(4 s, 50 %)."""
    return max(LIMIT_SLACK_S, LIMIT_SLACK_SHARE * limit_s)


def latest_end_s(limit_s: float) -> float:
    """The latest end (s from the start) of a run that kept its limit ``limit_s``."""
    return limit_s + limit_slack_s(limit_s)
