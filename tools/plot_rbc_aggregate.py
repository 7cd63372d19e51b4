#!/usr/bin/python3
"""The four-cell aggregate's cluster count against the sheared strain, one
line per run (doc/blood_scenes.md, section 2).

    tools/plot_rbc_aggregate.py LABEL:RATE=RUN_DIR ... [--png FILE] [--csv FILE]

RUN_DIR is a run's output directory (its statistics.csv with the columns
time and rbc_clusters), RATE its shear rate in 1/s (the strain is RATE *
time), LABEL the legend's text. Writes the figure (default
doc/figures/rbc_aggregate_rates.png) and the steps at which each run's
count changes (default doc/data/rbc_aggregate_rates.csv: label, rate,
strain, clusters).
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(run_dir):
    path = os.path.join(run_dir, "statistics.csv")
    if not os.path.isfile(path):
        raise SystemExit("plot_rbc_aggregate.py: no statistics.csv in " + run_dir)
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows or "rbc_clusters" not in rows[0]:
        raise SystemExit("plot_rbc_aggregate.py: " + path
                         + " has no column rbc_clusters")
    return ([float(r["time"]) for r in rows],
            [float(r["rbc_clusters"]) for r in rows])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", help="LABEL:RATE=RUN_DIR")
    parser.add_argument("--png", default="doc/figures/rbc_aggregate_rates.png")
    parser.add_argument("--csv", default="doc/data/rbc_aggregate_rates.csv")
    args = parser.parse_args()

    fig, axes = plt.subplots(len(args.runs), 1, sharex=True,
                             figsize=(7, 1.3 * len(args.runs) + 0.8))
    if len(args.runs) == 1:
        axes = [axes]
    table = []
    for ax, spec in zip(axes, args.runs):
        try:
            name, run_dir = spec.split("=", 1)
            label, rate = name.rsplit(":", 1)
            rate = float(rate)
        except ValueError:
            raise SystemExit("plot_rbc_aggregate.py: expected LABEL:RATE=RUN_DIR,"
                             " got " + spec)
        time, clusters = read(run_dir)
        strain = [rate * t for t in time]
        ax.step(strain, clusters, where="post", color="C0")
        ax.set_ylim(0.5, 4.5)
        ax.set_yticks([1, 2, 3, 4])
        ax.axvspan(6, 10, color="0.92", zorder=0)
        ax.text(0.01, 0.8, label, transform=ax.transAxes, fontsize=9)
        # the steps where the count changes (and the run's ends): the step
        # function the figure draws
        table += [(label, rate, strain[k], clusters[k])
                  for k in range(len(strain))
                  if k in (0, len(strain) - 1) or clusters[k] != clusters[k - 1]]
    axes[-1].set_xlabel("sheared strain gammadot t (the tests' window shaded)")
    axes[len(axes) // 2].set_ylabel("clusters")
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)
    with open(args.csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["label", "rate", "strain", "clusters"])
        for label, rate, s, c in table:
            w.writerow([label, rate, "%.4g" % s, "%d" % c])
    print("wrote", args.png, "and", args.csv)


if __name__ == "__main__":
    main()
