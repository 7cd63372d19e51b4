#!/usr/bin/python3
"""Turek-Hron FSI2: the tip displacement history and its periodic values.

Usage: tools/plot_fsi2.py RUN_DIR [--from T] [--to T] [--windows DT]
                          [--cycles] [--png FILE]
Reads RUN_DIR/statistics.csv, prints for A_ux, A_uy, drag and lift the mean,
the amplitude (max - min) / 2 and the frequency (upward crossings of the
mean, interpolated in time) over t >= T (default: the last fifth, as the
benchmark test fsi_turek_hron_fsi2 does), and with --png draws A_uy(t) and
A_ux(t) against the published mean +- amplitude (reference-values.md).
With --windows DT it also prints A_uy's amplitude over consecutive windows
of length DT from t = 0, which shows whether the flapping still grows.
--to T drops the rows after T (a run stopped at T, or one with End time
T: the last fifth is then taken of the rows up to T).
With --cycles it prints every A_uy cycle from t = 0 (between upward zero
crossings): its start, 1/period and amplitude, which compares runs cycle
by cycle while they still grow.
"""
import csv, sys

PUBLISHED = {"A_ux": (-14.58e-3, 12.44e-3, 3.8), "A_uy": (1.23e-3, 80.6e-3, 2.0),
             "drag": (208.83, 73.75, 3.8), "lift": (0.88, 234.2, 2.0)}

run = sys.argv[1]
args = sys.argv[2:]
t_from = float(args[args.index("--from") + 1]) if "--from" in args else None
png = args[args.index("--png") + 1] if "--png" in args else None
windows = float(args[args.index("--windows") + 1]) if "--windows" in args else None
cycles = "--cycles" in args
rows = list(csv.DictReader(open(run + "/statistics.csv")))
if "--to" in args:
    t_to = float(args[args.index("--to") + 1])
    rows = [r for r in rows if float(r["time"]) <= t_to + 1e-9]
t = [float(r["time"]) for r in rows]
if t_from is None:
    t_from = t[len(t) - 1 - (len(t) - 1) // 5]


def periodic(name):
    xs = [(ti, float(r[name])) for ti, r in zip(t, rows) if ti >= t_from]
    v = [x for _, x in xs]
    mean = sum(v) / len(v)
    cross = [t0 + (t1 - t0) * (mean - v0) / (v1 - v0)
             for (t0, v0), (t1, v1) in zip(xs, xs[1:]) if v0 < mean <= v1]
    freq = (len(cross) - 1) / (cross[-1] - cross[0]) if len(cross) > 1 else 0
    return mean, (max(v) - min(v)) / 2, freq


print(f"t in [{t_from:g}, {t[-1]:g}], {len(t)} rows")
print("| value | mean | amplitude | err | frequency | err |")
print("|---|---|---|---|---|---|")
for name, (m0, a0, f0) in PUBLISHED.items():
    if name not in rows[0]:
        continue
    m, a, f = periodic(name)
    print(f"| {name} | {m:.4g} ({m0:g}) | {a:.4g} ({a0:g}) | "
          f"{100 * (a - a0) / a0:+.1f} % | {f:.3f} ({f0:g}) | "
          f"{100 * (f - f0) / f0:+.1f} % |")

if windows:
    print("| t | A_uy amplitude [mm] |")
    print("|---|---|")
    t0 = 0.0
    while t0 < t[-1]:
        v = [float(r["A_uy"]) for ti, r in zip(t, rows) if t0 <= ti < t0 + windows]
        if v:
            print(f"| {t0:g}-{min(t0 + windows, t[-1]):g} | {500 * (max(v) - min(v)):.2f} |")
        t0 += windows

if cycles:
    print("| cycle from t | 1/period [Hz] | A_uy amplitude [mm] |")
    print("|---|---|---|")
    ys = [(ti, float(r["A_uy"])) for ti, r in zip(t, rows)]
    up = [t0 + (t1 - t0) * (-y0) / (y1 - y0)
          for (t0, y0), (t1, y1) in zip(ys, ys[1:]) if y0 < 0 <= y1]
    for c0, c1 in zip(up, up[1:]):
        v = [y for ti, y in ys if c0 <= ti < c1]
        print(f"| {c0:.3f} | {1 / (c1 - c0):.3f} | {500 * (max(v) - min(v)):.2f} |")

if png:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    for ax, name in zip(axes, ["A_uy", "A_ux"]):
        m0, a0, _ = PUBLISHED[name]
        ax.plot(t, [1e3 * float(r[name]) for r in rows], lw=0.8, label="ifem")
        # the published band only once the run has grown into its range
        if max(abs(float(r[name])) for r in rows) > 0.2 * a0:
            for y in (m0 - a0, m0 + a0):
                ax.axhline(1e3 * y, color="k", ls="--", lw=0.6)
        ax.set_ylabel(name + " [mm]")
        ax.set_title(f"published {1e3 * m0:g} +- {1e3 * a0:g} mm", fontsize=8)
    axes[1].set_xlabel("t [s]")
    fig.suptitle("Turek-Hron FSI2, IFEM flag (prm/turek_hron_fsi2.prm)")
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    print("wrote", png)
