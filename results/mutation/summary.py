"""Per-module counts of the last mutmut run (mutants/**/*.meta), as results/mutation/README.md
gives them: python results/mutation/summary.py [--survivors]"""

from __future__ import annotations

import json
import subprocess
import sys
from collections import Counter
from pathlib import Path

from mutmut.stats import status_by_exit_code

ROOT = Path(__file__).resolve().parents[2]


def main() -> None:
    print("| module | mutants | killed | survived | no tests | timeout | not checked | score |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    survivors: list[str] = []
    for meta in sorted((ROOT / "mutants" / "aar_opt").rglob("*.py.meta")):
        codes = json.loads(meta.read_text())["exit_code_by_key"]
        if not codes:
            continue
        count = Counter(status_by_exit_code[c] for c in codes.values())
        done = len(codes) - count["not checked"]
        score = f"{100 * count['killed'] / done:.1f} %" if done else "-"
        name = str(meta.relative_to(ROOT / "mutants"))[: -len(".meta")]
        print(f"| {name} | {len(codes)} | {count['killed']} | {count['survived']} | "
              f"{count['no tests']} | {count['timeout']} | {count['not checked']} | {score} |")
        survivors += [k for k, c in codes.items()
                      if status_by_exit_code[c] in ("survived", "no tests")]
    if "--survivors" in sys.argv:
        for key in survivors:
            shown = subprocess.run([str(ROOT / ".venv/bin/mutmut"), "show", key], cwd=ROOT,
                                   capture_output=True, text=True).stdout
            plus = [line[1:].strip() for line in shown.splitlines()
                    if line.startswith("+") and not line.startswith("+++")]
            print(f"{key}\t{' / '.join(plus)}")


if __name__ == "__main__":
    main()
