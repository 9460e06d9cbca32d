"""Export the reference instances as MPS, LP and CP-SAT files, and rewrite ``models/README.md``.

Run from anywhere: ``python models/export_all.py``. For every instance in
``instances/paper/*.json`` and ``instances/*/small/*.json`` it writes, under
``models/<folder of the instance>/``, the canonical MILP as ``<name>.mps`` and ``<name>.lp``
and the CP-SAT model as ``<name>.pb`` (binary ``CpModelProto``), all with the options of
:data:`OPTIONS`; it solves each MILP with HiGHS and lists the optimum, so an outside solver's
answer can be checked against it. ``models/models.json`` holds the same table.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from aar_opt.instance import load_instance
from aar_opt.model import build_model
from aar_opt.model.export import write_milp
from aar_opt.options import SolveOptions
from aar_opt.slots import build_problem
from aar_opt.solvers.cpsat import build_cpsat_model
from aar_opt.solvers.run import solve

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
OPTIONS = SolveOptions()  # total_time, fixed order, capacity on, time-indexed sequencing


def sources() -> list[Path]:
    """The reference instance files, in a stable order."""
    instances = ROOT / "instances"
    return sorted(instances.glob("paper/*.json")) + sorted(instances.glob("*/small/*.json"))


def export_one(path: Path) -> dict[str, object]:
    """Write the three files of one instance; returns its row of the table."""
    problem = build_problem(load_instance(path))
    folder = HERE / path.parent.relative_to(ROOT / "instances")
    folder.mkdir(parents=True, exist_ok=True)
    model = build_model(problem, OPTIONS)
    stem = folder / path.stem
    write_milp(model, stem.with_suffix(".mps"), "mps")
    write_milp(model, stem.with_suffix(".lp"), "lp")
    cpsat = build_cpsat_model(problem, OPTIONS)
    if not cpsat.model.export_to_file(str(stem.with_suffix(".pb"))):
        raise OSError(f"CP-SAT could not write {stem.with_suffix('.pb')}")
    result = solve(problem, "highs", OPTIONS).result
    return {
        "instance": str(path.relative_to(ROOT)),
        "files": str(stem.relative_to(HERE)),
        "rows": model.n_rows, "cols": model.n_cols, "nonzeros": int(model.A.nnz),
        "status": str(result.status),
        "optimum": result.objective if result.status == "optimal" else None,
        "cpsat_ticks_per_s": cpsat.ticks_per_unit,
    }


def readme(rows: list[dict[str, object]]) -> str:
    """The text of ``models/README.md``."""
    lines = [
        "# Reference models",
        "",
        "The reference instances (`instances/paper/*.json`, `instances/*/small/*.json`) as "
        "model files any outside solver can read. Regenerate everything, this README included, "
        "with",
        "",
        "    python models/export_all.py",
        "",
        "Every file was produced with the default options of `aar-opt solve`: objective "
        "`total_time` (minimise the sum over receivers of refuel start minus release, in "
        "seconds), order `fixed` (the paper's refuelling sequence), queue capacity on, "
        "time-indexed (`disaggregated`) sequencing rows. The same file comes from",
        "",
        "    aar-opt export INSTANCE --format mps|lp|cpsat -o FILE",
        "",
        "and other options (`--objective`, `--order`, `--no-capacity`, `--sequencing`, "
        "`--capacity-form`) give the other variants.",
        "",
        "- `<name>.mps`, `<name>.lp`: the canonical MILP of SPEC §5, written by HiGHS. Binary "
        "`x_<receiver>_<tanker>_<side><pass>` is 1 when the receiver refuels on that tanker "
        "pass; rows `once_*` (C1), `slot_*` (C2), `seq_*` / `cls_*` (C3), `cap_*` (C4), and "
        "`minfuel_*` / `makespan_*` for those objectives. C4 is written in the `interval` form "
        "(one row `cap_*` per pass that can bind, over every pair holding at it); "
        "`--capacity-form cumulative` writes the same constraint as running queue counts "
        "(columns `occupancy_*` in [0, m] and rows `capflow_*`, at most two nonzeros per "
        "holding pair), with the same integer points and the same LP bound. The objective is "
        "in its own units "
        "and sense (the fuel objectives are written as maximisation), so the optimum a solver "
        "reports is the objective value itself.",
        "- `<name>.pb`: the CP-SAT model (binary `CpModelProto`); times are integers in ticks "
        "(`cpsat_ticks_per_s` ticks per second), so its optimum is the one below times that "
        "scale, up to rounding.",
        "",
        "`optimum` is HiGHS's (relative gap 1e-6), in seconds; `models.json` holds this table.",
        "",
        "| instance | files | rows | cols | nonzeros | status | optimum (s) | CP-SAT ticks/s |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for row in rows:
        optimum = "-" if row["optimum"] is None else f"{row['optimum']:.6f}"
        lines.append(
            f"| `{row['instance']}` | `{row['files']}.*` | {row['rows']} | {row['cols']} | "
            f"{row['nonzeros']} | {row['status']} | {optimum} | {row['cpsat_ticks_per_s']} |")
    return "\n".join(lines) + "\n"


def main() -> int:
    """Export every reference instance and rewrite the README and ``models.json``."""
    rows = []
    for path in sources():
        rows.append(export_one(path))
        print(f"{rows[-1]['files']}: {rows[-1]['status']} {rows[-1]['optimum']}", flush=True)
    (HERE / "README.md").write_text(readme(rows))
    (HERE / "models.json").write_text(json.dumps(rows, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
