"""``aar-opt solve``, ``solvers`` and ``export``: JSON fields, written files and exit codes."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

import aar_opt.solvers.run as run_module
from aar_opt.cli import main
from aar_opt.instance_format import save_instance
from aar_opt.options import Objective, Order, SolveOptions
from aar_opt.slots import Problem
from aar_opt.solvers.base import Features, SolveResult, Status
from aar_opt.solvers.bnb.plan import plan_for
from aar_opt.solvers.highs import new_highs
from tests.helpers import AT_A_PHASE_S, PERIOD_S, REPO, approx, at_a, fixture_path

SUMMARY_FIELDS = {"status", "objective", "bound", "gap", "build_s", "solve_s", "nodes",
                  "solver", "solver_version", "chosen", "reason", "schedule", "objectives",
                  "message"}


@pytest.fixture(scope="module")
def hand_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("hand") / "hand.json"
    save_instance(at_a(points_per_side=2).instance, path)
    return path


def run_json(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, dict]:
    code = main(list(argv))
    return code, json.loads(capsys.readouterr().out)


def test_solve_json_fields_and_schedule_file(hand_file: Path, tmp_path: Path,
                                             capsys: pytest.CaptureFixture[str]) -> None:

    schedule_path = tmp_path / "schedule.json"
    code, summary = run_json(capsys, "solve", str(hand_file), "--solver", "highs", "--json",
                             "-o", str(schedule_path), "--order", "free", "--threads", "1",
                             "--seed", "3", "--gap", "1e-6", "--time-limit", "30")
    assert code == 0
    assert set(summary) >= SUMMARY_FIELDS
    assert summary["status"] == "optimal" and summary["solver"] == "highs"
    # total time of the three slots F, F + T, F + 2T (F the hand instance's phase; test_highs)
    assert summary["objective"] == approx(3 * PERIOD_S + 3 * AT_A_PHASE_S)
    assert summary["objectives"]["total_time_s"] == approx(3 * PERIOD_S + 3 * AT_A_PHASE_S)
    assert summary["objectives"]["makespan_s"] == approx(2 * PERIOD_S + AT_A_PHASE_S)
    assert sorted(a["pass"] for a in summary["schedule"]) == [0, 1, 2]
    assert {a["queue_point"] for a in summary["schedule"]} <= {0, 1, 2}
    assert summary["options"]["order"] == "free" and summary["options"]["seed"] == 3
    written = json.loads(schedule_path.read_text())
    assert written["format"] == "aar-opt/schedule@1"
    assert written["assignments"] == summary["schedule"]
    assert main(["validate", str(hand_file), str(schedule_path), "--order", "free"]) == 0


def test_solve_human_output(hand_file: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["solve", str(hand_file), "--solver", "highs", "--objective", "min_fuel"]) == 0
    out = capsys.readouterr().out
    assert "-> optimal" in out and "min_fuel" in out and "R3" in out


@pytest.mark.parametrize(("argv", "chosen", "report"), [
    (["--no-capacity"], "dp", "results/special/report.md"),
    (["--order", "free", "--no-capacity"], "lap", "results/special/report.md"),
    (["--objective", "mean_fuel"], "bnb", "results/bnb/report.md"),
    (["--solver", "auto", "--order", "classes"], "bnb", "results/bnb_orders/report.md"),
])
def test_solve_without_solver_is_auto_and_says_why(
    hand_file: Path, capsys: pytest.CaptureFixture[str], argv: list[str], chosen: str,
    report: str,
) -> None:
    code, summary = run_json(capsys, "solve", str(hand_file), *argv, "--json")
    assert code == 0 and summary["status"] == "optimal"
    assert summary["solver"] == "auto" and summary["chosen"] == chosen
    assert f"-> {chosen}: " in summary["reason"] and report in summary["reason"]
    if summary["options"]["objective"] == "total_time":  # slots 0, T, 2T (see test_model)
        assert summary["objective"] == approx(3 * PERIOD_S + 3 * AT_A_PHASE_S)
    assert main(["solve", str(hand_file), *argv]) == 0
    captured = capsys.readouterr()
    assert captured.err.startswith("aar-opt: auto: ") and report in captured.err
    assert "auto" in captured.out and "-> optimal" in captured.out


def test_named_solver_is_its_own_choice(hand_file: Path,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    code, summary = run_json(capsys, "solve", str(hand_file), "--solver", "bnb", "--json")
    assert code == 0 and summary["chosen"] == "bnb" and summary["reason"] is None
    assert main(["solve", str(hand_file), "--solver", "bnb"]) == 0
    assert capsys.readouterr().err == ""


def test_infeasible_exits_zero_with_diagnosis(capsys: pytest.CaptureFixture[str]) -> None:
    code, summary = run_json(capsys, "solve", str(fixture_path("infeasible")), "--solver",
                             "highs", "--json")
    assert code == 0
    assert summary["status"] == "infeasible"
    assert summary["schedule"] is None and summary["objective"] is None
    assert "fuel deadline" in summary["message"]


def test_time_limit_without_schedule_exits_one(capsys: pytest.CaptureFixture[str]) -> None:
    code, summary = run_json(capsys, "solve", str(fixture_path("two_tankers")), "--solver",
                             "highs", "--json", "--time-limit", "1e-9")
    assert code == 1
    assert summary["status"] == "time_limit_no_solution" and summary["schedule"] is None


class _Broken:
    """A solver that claims a schedule the validator must reject (every receiver in slot 0)."""

    name = "broken"
    features = Features(exact=False)
    install_hint = "nothing to install"

    def is_available(self) -> bool:
        return True

    def version(self) -> str:
        return "0"

    def supports(self, problem: Problem, options: SolveOptions) -> str | None:
        return None

    def solve(self, problem: Problem, options: SolveOptions) -> SolveResult:
        import numpy as np

        return SolveResult(solver=self.name, solver_version="0", status=Status.FEASIBLE,
                           options=options, objective=0.0,
                           slot=np.zeros(problem.n_receivers, dtype=np.int64))


def test_rejected_schedule_is_an_error_exit_one(
    hand_file: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setattr(run_module, "get_solver", lambda name: _Broken())
    code, summary = run_json(capsys, "solve", str(hand_file), "--solver", "broken", "--json")
    assert code == 1
    assert summary["status"] == "error" and "validator rejects" in summary["message"]
    assert summary["schedule"] is None


@pytest.mark.parametrize("argv", [
    ["solve", "missing.json", "--solver", "highs"],
    ["solve", "{hand}", "--solver", "no-such-solver"],
    ["solve", "{hand}", "--solver", "highs", "--gap", "2"],
    ["solve", "{hand}", "--solver", "highs", "--objective", "speed"],
    ["export", "{hand}", "--format", "xls", "-o", "x"],
])
def test_bad_input_exits_two(hand_file: Path, argv: list[str],
                             capsys: pytest.CaptureFixture[str]) -> None:
    assert main([a.format(hand=hand_file) for a in argv]) == 2
    err = capsys.readouterr().err
    assert err.startswith("aar-opt: error:") and err.count("\n") == 1


def test_a_solver_that_does_not_apply_is_no_result_exit_one(
        hand_file: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # dp does not apply with capacity on: an error answer with the reason (SPEC section 9)
    assert main(["solve", str(hand_file), "--solver", "dp", "--json"]) == 1
    summary = json.loads(capsys.readouterr().out)
    assert summary["status"] == "error" and summary["schedule"] is None
    assert summary["message"] == "dp does not apply: capacity on not supported"


def test_solvers_lists_every_registered_solver(capsys: pytest.CaptureFixture[str]) -> None:
    from aar_opt.solvers.registry import SOLVERS

    code = main(["solvers", "--json"])
    entries = json.loads(capsys.readouterr().out)
    assert code == 0
    assert [e["name"] for e in entries] == list(SOLVERS)
    highs = next(e for e in entries if e["name"] == "highs")
    assert highs["available"] is True and highs["version"].startswith("highspy 1.")
    assert highs["features"]["exact"] is True
    assert set(highs["features"]["orders"]) == {"fixed", "classes", "free"}
    for entry in entries:
        assert entry["available"] or entry["install_hint"]
    assert main(["solvers"]) == 0
    assert "highs" in capsys.readouterr().out


def test_solvers_check_asks_the_libraries(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["solvers", "--check", "--json"]) == 0
    entries = {e["name"]: e for e in json.loads(capsys.readouterr().out)}
    # the library's own version (no package name), and the bundled CBC binary's
    assert entries["highs"]["version"].startswith("1.")
    assert "CBC" in entries["pulp-cbc"]["version"]


@pytest.mark.parametrize("file_format", ["mps", "lp"])
def test_export_milp_reads_back(hand_file: Path, tmp_path: Path, file_format: str,
                                capsys: pytest.CaptureFixture[str]) -> None:

    out = tmp_path / f"hand.{file_format}"
    assert main(["export", str(hand_file), "--format", file_format, "--objective",
                 "mean_fuel", "-o", str(out)]) == 0
    assert "wrote" in capsys.readouterr().out
    h = new_highs()
    h.readModel(str(out))
    h.run()
    # mean fuel 1500 - 0.5 T, written as a maximisation
    assert h.getInfo().objective_function_value == pytest.approx(1500 - 0.5 * PERIOD_S)


def test_export_cpsat_protobuf(hand_file: Path, tmp_path: Path,
                               capsys: pytest.CaptureFixture[str]) -> None:
    from ortools.sat import cp_model_pb2
    from ortools.sat.python import cp_model

    out = tmp_path / "hand.pbtxt"
    assert main(["export", str(hand_file), "--format", "cpsat", "-o", str(out)]) == 0
    assert "ticks_per_unit" in capsys.readouterr().out
    parsed = cp_model_pb2.CpModelProto()
    from google.protobuf import text_format

    text_format.Parse(out.read_text(), parsed)
    model = cp_model.CpModel()
    model.proto.parse_text_format(out.read_text())
    assert len(model.proto.variables) == len(parsed.variables) > 0
    solver = cp_model.CpSolver()
    assert solver.solve(model) == cp_model.OPTIMAL


def test_bnb_json_gives_its_phases_in_the_plan_s_order(capsys: pytest.CaptureFixture[str]) -> None:
    # the phases run are the plan's, then its search (some are skipped once the bound
    # proves the incumbent)
    instance = str(REPO / "instances/wave/medium/wave-n100-k2-s0.json")
    code, summary = run_json(capsys, "solve", instance, "--solver", "bnb", "--order", "classes",
                             "--objective", "mean_fuel", "--json")
    assert code == 0 and summary["status"] == "optimal"
    phases = summary["extra"]["phases"]
    plan = plan_for(Order.CLASSES, True, Objective.MEAN_FUEL)
    planned = [step.name for step in (*plan.build, *plan.steps)] + [plan.search]
    names = [phase["name"] for phase in phases]
    assert names[:3] == planned[:3] and names == [n for n in planned if n in names]
    assert all(phase["time_s"] >= 0 for phase in phases)
    assert sum(phase["time_s"] for phase in phases) <= summary["build_s"] + summary["solve_s"]
    json.dumps(summary, allow_nan=False)  # plain JSON: no NaN or infinity anywhere


def test_solve_json_records_the_process_s_peak_memory(hand_file: Path,
                                                      capsys: pytest.CaptureFixture[str]) -> None:
    # the peak of the process so far, read after the solve: at least what it was before
    before = run_module.peak_rss_mb()
    code, summary = run_json(capsys, "solve", str(hand_file), "--solver", "bnb", "--json")
    assert code == 0
    assert before <= summary["extra"]["peak_rss_mb"] <= run_module.peak_rss_mb()


def test_peak_memory_counts_what_the_process_touched() -> None:
    # a process started from this one (hundreds of MiB) that fills 256 MiB: its peak is its
    # own, not this one's, and grows by that much
    script = ("import numpy as np; from aar_opt.solvers.run import peak_rss_mb; "
              "before = peak_rss_mb(); a = np.ones(256 * 2**20 // 8); print(before, peak_rss_mb())")
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         check=True, cwd=REPO, timeout=120).stdout
    before, after = map(float, out.split())
    assert before < 60 and 250 < after - before < 262
