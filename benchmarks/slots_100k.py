"""Benchmark: slots and allowed pairs of a 100,000-receiver stream instance (8 tankers).

Generates ``stream`` instances (the same call as ``aar-opt generate stream --receivers N
--tankers 8 --seed 0``), times ``build_problem`` (best and median of a few runs), measures its
peak traced memory (tracemalloc, numpy buffers included) and the memory the finished pair
arrays keep, per allowed pair, for several sizes to show memory grows with the pairs. Writes
``results/foundation/slots_100k.md``.

    python benchmarks/slots_100k.py [--repeats 3] [--sizes 10000 30000 100000]
"""

from __future__ import annotations

import argparse
import os
import platform
import resource
import statistics
import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np

from aar_opt.generate import generate
from aar_opt.slots import Problem, build_problem

TARGET_S = 5.0
TANKERS = 8
OUT = Path(__file__).resolve().parent.parent / "results" / "foundation" / "slots_100k.md"


def _cpu() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def _kept_bytes(problem: Problem) -> int:
    p = problem.pairs
    return sum(a.nbytes for a in (p.receiver, p.slot, p.time_s, p.fuel_kg, p.hold_s,
                                  p.latest_s, p.start))


def measure(n: int, repeats: int) -> dict[str, float]:
    """Generate a stream instance of n receivers and measure ``build_problem`` on it."""
    start = time.perf_counter()
    made = generate("stream", n, TANKERS, seed=0)
    generate_s = time.perf_counter() - start
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        problem = build_problem(made.instance)
        times.append(time.perf_counter() - start)
    tracemalloc.start()
    problem = build_problem(made.instance)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    pairs = len(problem.pairs)
    return {
        "n": n, "generate_s": generate_s, "best_s": min(times),
        "median_s": statistics.median(times), "slots": len(problem.slots), "pairs": pairs,
        "peak_mb": peak / 2**20, "peak_b_per_pair": peak / pairs,
        "kept_b_per_pair": _kept_bytes(problem) / pairs, "draws": made.draws,
    }


def main() -> int:
    """Run the benchmark, print and write the report; exit 1 if 100k misses the target."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--sizes", type=int, nargs="+", default=[10_000, 30_000, 100_000])
    args = parser.parse_args()
    rows = [measure(n, args.repeats) for n in args.sizes]
    rss_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    largest = rows[-1]
    ok = largest["best_s"] < TARGET_S
    lines = [
        "# Slots and allowed pairs at 100,000 receivers",
        "",
        f"Command: `python benchmarks/slots_100k.py --repeats {args.repeats} --sizes "
        f"{' '.join(map(str, args.sizes))}`; each size is "
        f"`generate(\"stream\", n, {TANKERS}, seed=0)` (as `aar-opt generate stream "
        f"--receivers n --tankers {TANKERS}`), then `build_problem` (path lengths, windows, "
        "slots, allowed pairs, sequence) timed over "
        f"{args.repeats} runs.",
        "",
        f"Machine: {_cpu()}, {os.cpu_count()} cores (shared), Python "
        f"{platform.python_version()}, numpy {np.__version__}, {platform.system()} "
        f"{platform.release()}.",
        "",
        "| n | slots | allowed pairs | pairs / receiver | generate (s) | build best (s) | "
        "build median (s) | peak traced (MiB) | peak bytes / pair | kept bytes / pair |",
        "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(
            f"| {r['n']:,} | {r['slots']:,} | {r['pairs']:,} | {r['pairs'] / r['n']:.1f} | "
            f"{r['generate_s']:.2f} | {r['best_s']:.2f} | {r['median_s']:.2f} | "
            f"{r['peak_mb']:.0f} | {r['peak_b_per_pair']:.0f} | {r['kept_b_per_pair']:.0f} |"
        )
    lines += [
        "",
        f"Target: `build_problem` under {TARGET_S:.0f} s at {largest['n']:,} receivers: "
        f"**{'met' if ok else 'missed'}** ({largest['best_s']:.2f} s best, "
        f"{largest['median_s']:.2f} s median). Process peak RSS (generation, validation of the "
        f"witness and all builds): {rss_mb:.0f} MiB.",
        "",
        "Peak traced memory is everything `build_problem` allocates at its high point, "
        "temporaries included (the n × 2K distance and window matrices and the candidate pairs "
        "before the window and fuel filter); kept bytes are the seven pair arrays the "
        "`Problem` holds (six 8-byte fields per pair plus the CSR offsets). Both stay flat "
        "per pair as n grows: memory is proportional to the allowed pairs, not n × slots "
        f"({largest['n']:,} × {largest['slots']:,} would be "
        f"{largest['n'] * largest['slots']:.2e} cells).",
        "",
    ]
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text("\n".join(lines))
    print("\n".join(lines))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
