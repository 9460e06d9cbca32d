"""How many problems of a study each exact solver proves within a given time, from the study's
published result store, through the Python API (needs pandas: ``pip install -e '.[frames]'``).

    python examples/profile_from_store.py results/hard/runs.sqlite -o proved.png

A problem is an instance under one objective, order mode and capacity setting (one panel
each); a run proves it when it ends ``optimal`` or ``infeasible`` with no schedule the
validator rejected. Its time is the model's build plus the solve, in seconds. Only the runs
of the first solver seed count, so that each solver has one run a problem.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.ticker import MaxNLocator

import aar_opt

PROVED = ("optimal", "infeasible")
MARKERS = "osD^vP*X"  # one a solver: at most 8 series a panel


def main(argv: Sequence[str] | None = None) -> Path:
    """Draw the figure of the store named on the command line; returns the file written."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("store", help="a result store (runs.sqlite)")
    parser.add_argument("-o", "--output", default="proved.png", help="PNG file to write")
    args = parser.parse_args(argv)

    runs = aar_opt.runs_table(args.store).to_pandas()
    runs = runs[runs["exact"] & (runs["seed"] == runs["seed"].min())]
    runs = runs.assign(
        setting=runs["objective_kind"] + ", " + runs["order"] + " order, capacity "
        + runs["capacity"].map({True: "on", False: "off"}),
        time_s=runs["build_s"].fillna(0.0) + runs["solve_s"],
        proved=runs["status"].isin(PROVED) & runs["valid"].ne(False))  # null: no schedule
    settings = sorted(runs["setting"].unique())
    solvers = sorted(runs["solver"].unique())
    figure, axes = plt.subplots(1, len(settings), figsize=(5.5 * len(settings) + 2, 4.2),
                                squeeze=False, sharey=True)
    limit_s = runs["time_limit_s"].max()
    for ax, setting in zip(axes[0], settings, strict=True):
        group = runs[runs["setting"] == setting]
        problems = group["instance_sha"].nunique()
        for index, solver in enumerate(solvers):
            times = np.sort(group[(group["solver"] == solver) & group["proved"]]["time_s"])
            # one step up at each proof, level from the last one to the time limit
            ax.step(np.append(times, limit_s), np.append(np.arange(1, len(times) + 1),
                                                         len(times)),
                    where="post", label=solver, color=f"C{index}",
                    marker=MARKERS[index % len(MARKERS)], markevery=slice(0, len(times)),
                    markersize=4)
        ax.set_xscale("log")
        ax.set_title(f"{setting} ({problems} problems)", fontsize=10)
        ax.set_xlabel(f"build + solve time (s; limit {limit_s:g} s)")
        ax.set_ylim(0, problems + 0.5)
        ax.yaxis.set_major_locator(MaxNLocator(integer=True))
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("problems proved")
    axes[0][-1].legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), title="solver")
    figure.tight_layout()
    output = Path(args.output)
    figure.savefig(output, dpi=120)
    plt.close(figure)
    print(f"figure written to {output}")
    return output


if __name__ == "__main__":
    main()
