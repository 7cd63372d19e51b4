#!/usr/bin/python3
"""The disc's area budget over one turn round the cavity (doc/fsi.md).
Each argument LABEL=DIR names an output directory of
tests/scenes/disc_area_budget (DIR/disc_area_budget.csv and
DIR/statistics.csv). Prints per run: the time of one turn (the centroid's
angle about the primary vortex centre reaching 2 pi), max |dV/V| over it,
and at that time the part of dV/V made by the fluid's own divergence
(int_disc div u_h) and by the kernel's interpolation (the rest), the
minimum gap to the lid. With --plot FILE: dV/V, its fluid part and the gap
against time.
Usage: tools/plot_disc_area.py [--plot FILE] LABEL=DIR ...
"""
import csv, math, sys

plot = None
args = sys.argv[1:]
if args and args[0] == "--plot":
    plot, args = args[1], args[2:]
c = (0.6172, 0.7344)
runs = []
for arg in args:
    label, d = arg.split("=", 1)
    st = list(csv.DictReader(open(d + "/statistics.csv")))
    ang, prev, turn = 0., None, None
    for r in st:
        a = math.atan2(float(r["disc_y"]) - c[1], float(r["disc_x"]) - c[0])
        if prev is not None:
            ang += (a - prev + math.pi) % (2 * math.pi) - math.pi
        prev = a
        if abs(ang) >= 2 * math.pi:
            turn = float(r["time"])
            break
    b = list(csv.DictReader(open(d + "/disc_area_budget.csv")))
    t = [float(r["time"]) for r in b]
    end = turn if turn is not None else t[-1]
    rows = [r for r in b if float(r["time"]) <= end + 1e-12]
    k = max(range(len(rows)), key=lambda i: abs(float(rows[i]["volume_change"])))
    r = rows[k]
    dv, fl = float(r["volume_change"]), float(r["fluid"])
    gap = min(float(x["gap"]) for x in rows)
    print("%-16s turn at t = %s: max |dV/V| = %.3e at t = %.2f (fluid div "
          "%.3e, interpolation %.3e); min gap to the lid %.4f"
          % (label, turn, abs(dv), float(r["time"]), fl, dv - fl, gap))
    runs.append((label, t, [float(x["volume_change"]) for x in b],
                 [float(x["fluid"]) for x in b], [float(x["gap"]) for x in b]))

if plot:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(6, 5.5), sharex=True)
    for i, (label, t, dv, fl, gap) in enumerate(runs):
        col = "C%d" % i
        a1.plot(t, [100 * x for x in dv], col, lw=1.2, label=label + ": dV/V")
        a1.plot(t, [100 * x for x in fl], col, ls="--", lw=0.9,
                label=label + ": int div u_h / V0")
        a2.plot(t, gap, col, lw=1, label=label)
    a1.axhline(1, color="k", lw=0.5, ls=":")
    a1.axhline(-1, color="k", lw=0.5, ls=":")
    a1.set_ylabel("area change [%]")
    a1.legend(fontsize=7)
    a2.set_ylabel("gap disc - lid")
    a2.set_xlabel("t")
    a2.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(plot, dpi=110)
