#!/usr/bin/python3
"""Turek-Hron FSI2: error of the limit cycle against the wall time of the run.

Usage: tools/plot_fsi2_error_vs_wall.py [-o PNG] [LABEL=DIR:T_FROM ...]
           [--point LABEL=STEPS:T_END:WALL:AMPLITUDE:FREQUENCY:DRAG_MEAN ...]

For each run (DIR/statistics.csv of prm/turek_hron_fsi2.prm or a variant),
over t >= T_FROM: the A_uy amplitude (max - min) / 2, the A_uy frequency
(upward crossings of the mean) and the mean drag, against the published
80.6e-3, 2.0 Hz and 208.83 (reference-values.md), over the wall time of the
whole run (the sum of the wall_time column). Prints a Markdown table and
draws |error| against wall time (default doc/figures/fsi2_error_vs_wall.png).
--point adds a run by its recorded values (doc/benchmarks.md's table), for
runs whose directories were on another machine.
"""
import argparse
import csv
import os

PUBLISHED = {"A_uy amplitude": 80.6e-3, "A_uy frequency": 2.0,
             "drag mean": 208.83}


def evaluate(directory, t_from):
    with open(os.path.join(directory, "statistics.csv")) as f:
        rows = list(csv.DictReader(f))
    t = [float(r["time"]) for r in rows]
    uy = [(ti, float(r["A_uy"])) for ti, r in zip(t, rows) if ti >= t_from]
    v = [x for _, x in uy]
    mean = sum(v) / len(v)
    cross = [t0 + (t1 - t0) * (mean - v0) / (v1 - v0)
             for (t0, v0), (t1, v1) in zip(uy, uy[1:]) if v0 < mean <= v1]
    freq = (len(cross) - 1) / (cross[-1] - cross[0]) if len(cross) > 1 else 0
    drag = [float(r["drag"]) for ti, r in zip(t, rows) if ti >= t_from]
    return {"A_uy amplitude": (max(v) - min(v)) / 2, "A_uy frequency": freq,
            "drag mean": sum(drag) / len(drag),
            "wall": sum(float(r["wall_time"]) for r in rows),
            "steps": len(rows) - 1, "t_end": t[-1]}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("runs", nargs="*", help="LABEL=DIR:T_FROM")
    parser.add_argument("--point", action="append", default=[],
                        help="LABEL=STEPS:T_END:WALL:AMPLITUDE:FREQUENCY:"
                             "DRAG_MEAN")
    parser.add_argument("-o", "--output",
                        default="doc/figures/fsi2_error_vs_wall.png")
    args = parser.parse_args()
    print("| run | steps | t | wall | A_uy amplitude | err | frequency | err "
          "| drag mean | err |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    results = []
    for point in args.point:
        label, rest = point.rsplit("=", 1)
        steps, t_end, wall, amplitude, freq, drag = map(float, rest.split(":"))
        results.append((label, {"A_uy amplitude": amplitude,
                                "A_uy frequency": freq, "drag mean": drag,
                                "wall": wall, "steps": int(steps),
                                "t_end": t_end}))
    for run in args.runs:
        label, rest = run.split("=", 1)
        directory, t_from = rest.rsplit(":", 1)
        results.append((label, evaluate(directory, float(t_from))))
    for label, r in results:
        err = {k: r[k] / PUBLISHED[k] - 1 for k in PUBLISHED}
        print(f"| {label} | {r['steps']} | {r['t_end']:g} | {r['wall']:.0f} s "
              + "".join(f"| {r[k]:.4g} | {100 * err[k]:+.1f} % "
                        for k in PUBLISHED) + "|")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.5, 4.3))
    for key, marker in zip(PUBLISHED, "osd"):
        ax.loglog([r["wall"] for _, r in results],
                  [max(abs(r[key] / PUBLISHED[key] - 1), 1e-4)
                   for _, r in results], marker=marker, ls="none",
                  label=key)
    for label, r in results:
        ax.annotate(label, (r["wall"], abs(r["A_uy amplitude"]
                                           / PUBLISHED["A_uy amplitude"] - 1)),
                    textcoords="offset points", xytext=(5, -3), fontsize=7)
    ax.axhline(0.10, color="0.6", ls="--", lw=1)
    ax.axhline(0.05, color="0.6", ls=":", lw=1)
    ax.set_xlabel("wall time of the run [s] (2 shared cores, loaded)")
    ax.set_ylabel("|relative error| vs Turek & Hron 2006")
    ax.set_title("FSI2: error against wall time\n"
                 "(grey: the targets, 10 % amplitude --, 5 % frequency :)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.output, dpi=90)


if __name__ == "__main__":
    main()
