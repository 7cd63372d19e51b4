#!/usr/bin/python3
"""DFG 2D-2: error of cD,max, cL,max and St against wall time.

    tools/plot_fluid_dfg.py [-o PNG] [--from T] [--point LABEL=W,E1,E2,E3]
                            LABEL=DIR [LABEL=DIR ...]

Each DIR is the Output directory of a run of prm/dfg_2d2.prm (its
statistics.csv). Over t >= T (default 6) it evaluates cD,max, cL,max and the
Strouhal number St = f D / Ubar (f from the upward crossings of cL - mean,
as tests/fluid/dfg_check.cc), prints a Markdown table (DoFs are read from
DIR/dofs if present), and plots the relative error against the centres of
the 1996 bands (cD,max 3.23, cL,max 1.00, St 0.300) over the total wall time
(the sum of the wall_time column). The default PNG is
doc/figures/fluid_dfg2d2_error_vs_time.png.

--case 3d1z: DFG 3D-1Z instead (steady; runs whose label contains "box"
are drawn as open markers off the refinement line): the last row's cD, cL and dp
against the references 6.18533, 0.009401 (reference-values.md) and 0.1710
(Braack & Richter 2006) over the run's wall time; default PNG
doc/figures/fluid_dfg3d1z_error_vs_time.png.

--point adds a run by its recorded values (the runs of doc/fluid.md whose
statistics.csv is not kept): LABEL=WALL,CD_ERR,CL_ERR,ST_ERR with the errors in
percent, e.g. "level 3=874,3.91,3.30,-2.44". --from may be LABEL=T per run
directory ("--from-run LABEL=T"), so a run can be evaluated over its last
periods.
"""
import argparse
import csv
import os

REF = {"cD_max": 3.23, "cL_max": 1.00, "St": 0.300}


def evaluate(directory, t_from):
    with open(os.path.join(directory, "statistics.csv")) as f:
        rows = list(csv.DictReader(f))
    t = [float(r["time"]) for r in rows]
    cd = [float(r["cD"]) for r in rows]
    cl = [float(r["cL"]) for r in rows]
    idx = [i for i in range(len(t)) if t[i] >= t_from]
    mean = sum(cl[i] for i in idx) / len(idx)
    crossings = []
    for i in idx[1:]:
        if cl[i - 1] - mean < 0 <= cl[i] - mean:
            crossings.append(t[i - 1] + (t[i] - t[i - 1]) * (mean - cl[i - 1])
                             / (cl[i] - cl[i - 1]))
    period = (crossings[-1] - crossings[0]) / (len(crossings) - 1)
    newton = [float(r["newton_iterations"]) for r in rows]
    wall = [float(r["wall_time"]) for r in rows]
    dofs = ""
    if os.path.exists(os.path.join(directory, "dofs")):
        dofs = open(os.path.join(directory, "dofs")).read().strip()
    return {
        "cD_max": max(cd[i] for i in idx),
        "cL_max": max(cl[i] for i in idx),
        "St": 0.1 / period,
        "wall": sum(wall),
        "steps": len(rows),
        "newton": sum(newton) / len(newton),
        "dofs": dofs,
    }


REF_3D = {"cD": 6.18533, "cL": 0.009401, "dp": 0.1710}


def main_3d(args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    results = []
    print("| run | wall | cD | err | cL | err | dp | err |")
    print("|---|---|---|---|---|---|---|---|")
    for run in args.runs:
        label, directory = run.rsplit("=", 1)
        with open(os.path.join(directory, "statistics.csv")) as f:
            last = list(csv.DictReader(f))[-1]
        r = {k: float(last[k]) for k in REF_3D}
        r["wall"] = float(last["wall_time"])
        results.append((label, r))
        err = {k: r[k] / REF_3D[k] - 1 for k in REF_3D}
        print(f"| {label} | {r['wall']:.0f} s | " + " | ".join(
            f"{r[k]:.6g} | {100 * err[k]:+.2f} %" for k in REF_3D) + " |")
    fig, ax = plt.subplots(figsize=(6.5, 4.3))
    # Runs labelled "box" are extra points, not part of the refinement line.
    line = [(l, r) for l, r in results if "box" not in l]
    extra = [(l, r) for l, r in results if "box" in l]
    for key, marker in (("cD", "o"), ("cL", "s"), ("dp", "^")):
        err = lambda r: max(abs(r[key] / REF_3D[key] - 1), 1e-5)
        lines = ax.loglog([r["wall"] for _, r in line],
                          [err(r) for _, r in line], marker=marker, label=key)
        ax.loglog([r["wall"] for _, r in extra], [err(r) for _, r in extra],
                  ls="none", marker=marker, mfc="none",
                  color=lines[0].get_color())
    for label, r in results:
        ax.annotate(label, (r["wall"], abs(r["cD"] / REF_3D["cD"] - 1)),
                    textcoords="offset points", xytext=(4, -10), fontsize=7)
    # Half widths of the 1996 bands relative to the references.
    ax.axhline(0.10 / 6.18533, color="0.6", ls=":", lw=1)
    ax.axhline(0.001 / 0.009401, color="0.6", ls="--", lw=1)
    ax.axhline(0.005 / 0.1710, color="0.6", ls="-.", lw=1)
    ax.set_xlabel("wall time of the run [s] (2 shared cores, loaded)")
    ax.set_ylabel("|relative error| vs reference")
    ax.set_title("DFG 3D-1Z: error against wall time\n"
                 "(grey: half band widths of cD : , cL --, dp -.)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.output or "doc/figures/fluid_dfg3d1z_error_vs_time.png",
                dpi=90)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("runs", nargs="*", help="LABEL=DIR")
    parser.add_argument("--from", dest="t_from", type=float, default=6.0)
    parser.add_argument("--from-run", action="append", default=[],
                        help="LABEL=T: evaluate that run over t >= T")
    parser.add_argument("--point", action="append", default=[],
                        help="LABEL=WALL,CD_ERR,CL_ERR,ST_ERR (percent)")
    parser.add_argument("-o", "--output", default=None)
    parser.add_argument("--case", choices=("2d2", "3d1z"), default="2d2")
    args = parser.parse_args()
    if args.case == "3d1z":
        return main_3d(args)
    if args.output is None:
        args.output = "doc/figures/fluid_dfg2d2_error_vs_time.png"

    t_from = dict(x.rsplit("=", 1) for x in args.from_run)
    results = []
    for point in args.point:
        label, values = point.rsplit("=", 1)
        wall, *errs = (float(v) for v in values.split(","))
        results.append((label, {"wall": wall, **{
            k: REF[k] * (1 + e / 100) for k, e in zip(REF, errs)}}))
    print("| mesh | DoFs | steps | Newton/step | wall | cD,max | err | "
          "cL,max | err | St | err |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for label, r in results:
        print(f"| {label} (recorded) | | | | {r['wall']:.0f} s | "
              f"{r['cD_max']:.4f} | | {r['cL_max']:.4f} | | {r['St']:.4f} | |")
    for run in args.runs:
        label, directory = run.rsplit("=", 1)
        r = evaluate(directory, float(t_from.get(label, args.t_from)))
        results.append((label, r))
        err = {k: r[k] / REF[k] - 1 for k in REF}
        print(f"| {label} | {r['dofs']} | {r['steps']} | {r['newton']:.2f} | "
              f"{r['wall']:.0f} s | {r['cD_max']:.4f} | "
              f"{100 * err['cD_max']:+.2f} % | {r['cL_max']:.4f} | "
              f"{100 * err['cL_max']:+.2f} % | {r['St']:.4f} | "
              f"{100 * err['St']:+.2f} % |")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    results.sort(key=lambda lr: lr[1]["wall"])
    fig, ax = plt.subplots(figsize=(6.5, 4.3))
    walls = [r["wall"] for _, r in results]
    for key, marker in (("cD_max", "o"), ("cL_max", "s"), ("St", "^")):
        errs = [max(abs(r[key] / REF[key] - 1), 1e-5) for _, r in results]
        ax.loglog(walls, errs, marker=marker, label=key)
    for n, ((label, r), x) in enumerate(zip(results, walls)):
        ax.annotate(label, (x, max(abs(r["cD_max"] / REF["cD_max"] - 1),
                                   1e-5)),
                    textcoords="offset points",
                    xytext=(-60 if n % 2 else 4, 4 if n % 2 else -10),
                    fontsize=7)
    ax.axhline(0.01 / 3.23, color="0.6", ls=":", lw=1)
    ax.axhline(0.01, color="0.6", ls="--", lw=1)
    ax.axhline(0.005 / 0.3, color="0.6", ls="-.", lw=1)
    ax.set_xlabel("wall time of the run [s] (2 shared cores)")
    ax.set_ylabel("|relative error| vs band centre")
    ax.set_title("DFG 2D-2: error against wall time\n"
                 "(grey: half band widths of cD,max : , cL,max --, St -.)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.output, dpi=90)


if __name__ == "__main__":
    main()
