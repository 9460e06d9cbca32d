"""The report's section on runs left unproven: the phase of the best bound, the phases out of
time, those not run and why, from hand-made phase records."""

from __future__ import annotations

from aar_opt.options import Objective
from aar_opt.report.analysis import analyse
from aar_opt.report.unproven import best_bound_phase, not_run, unproven_section
from tests.helpers import stored_run

CROWDED = "16 slots at one instant, more than 10: the DP walks their subsets"
PHASES = [
    {"name": "capacity bans", "time_s": 0.2, "bound": None, "outcome": "done", "note": ""},
    {"name": "greedy", "time_s": 0.0, "bound": None, "outcome": "done", "note": ""},
    {"name": "assignment", "time_s": 0.1, "bound": 90.0, "outcome": "done", "note": ""},
    {"name": "priced sequence", "time_s": 0.0, "bound": None,
     "outcome": f"skipped: {CROWDED}", "note": ""},
    {"name": "cost-to-go", "time_s": 0.0, "bound": None, "outcome": f"skipped: {CROWDED}",
     "note": ""},
    {"name": "root chain", "time_s": 30.0, "bound": 95.0, "outcome": "out of time",
     "note": "the chain of slot counts alone"},
    {"name": "classes LP", "time_s": 0.0, "bound": None, "outcome": "skipped: no time left",
     "note": ""},
    {"name": "warm start", "time_s": 0.0, "bound": None,
     "outcome": "skipped: the bound proves the incumbent", "note": ""},
    {"name": "depth-first", "time_s": 80.0, "bound": 94.0, "outcome": "out of time",
     "note": ""},
]


def _rows(lines: list[str]) -> list[str]:
    """The table rows of a section's lines (the table is one multi-line string)."""
    return [line for line in "\n".join(lines).splitlines() if line.startswith("| w")]


def test_the_best_bound_is_the_largest_when_minimising_and_the_least_when_maximising() -> None:
    assert best_bound_phase(PHASES, maximise=False) == "root chain"  # 95 of 90, 95, 94
    assert best_bound_phase(PHASES, maximise=True) == "assignment"  # 90
    assert best_bound_phase(PHASES[:2], maximise=False) == "-"


def test_phases_not_run_are_grouped_by_reason_without_those_a_proof_made_needless() -> None:
    assert not_run(PHASES) == f"priced sequence, cost-to-go: {CROWDED}; classes LP: no time left"


def test_one_row_per_unproven_run_of_seed_zero_with_phases() -> None:
    records = [
        stored_run("w1", "bnb", status="feasible", objective=100.0, bound=95.0, n=2000,
                   extra={"phases": PHASES}),
        stored_run("w1", "bnb", status="feasible", objective=100.0, bound=95.0, n=2000,
                   seed=1, extra={"phases": PHASES}),  # a noise seed: not listed again
        stored_run("w2", "bnb", extra={"phases": PHASES}),  # proved: not listed
        stored_run("w1", "highs", status="feasible", objective=101.0, bound=80.0),  # no phases
    ]
    rows = _rows(unproven_section(analyse(records)))
    assert len(rows) == 1
    cells = [cell.strip() for cell in rows[0].strip("|").split("|")]
    # gap |100 - 95| / 100 = 5 %
    assert cells == ["w1", "2000 x 1", "total_time, fixed, capacity on", "bnb", "feasible",
                     "5 %", "root chain", "root chain, depth-first",
                     f"priced sequence, cost-to-go: {CROWDED}; classes LP: no time left",
                     "root chain: the chain of slot counts alone"]
    assert unproven_section(analyse(records[2:])) == []


def test_a_maximised_objective_takes_its_least_bound() -> None:
    record = stored_run("w1", "bnb", status="feasible", objective=80.0, bound=90.0,
                        kind=Objective.MIN_FUEL, extra={"phases": PHASES})
    (row,) = _rows(unproven_section(analyse([record])))
    assert "| assignment |" in row
