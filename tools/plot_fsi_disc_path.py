#!/usr/bin/python3
"""Centroid path of the disc in the cavity (doc/fsi.md): plots disc_x,
disc_y of each statistics.csv given (label=path pairs) into
doc/figures/fsi_disc_path.png, and prints the max distance between
successive paths (matched by time, up to t_max) and each run's max |dV/V|
over one turn about the primary vortex centre (0.6172, 0.7344).
Usage: tools/plot_fsi_disc_path.py T_MAX LABEL=statistics.csv ...
"""
import csv, math, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

t_max = float(sys.argv[1])
runs = []
for arg in sys.argv[2:]:
    label, path = arg.split("=", 1)
    rows = list(csv.DictReader(open(path)))
    t = [float(r["time"]) for r in rows]
    x = [float(r["disc_x"]) for r in rows]
    y = [float(r["disc_y"]) for r in rows]
    dv = [float(r["disc_volume_change"]) for r in rows]
    runs.append((label, t, x, y, dv))


def at(run, s):
    _, t, x, y, _ = run
    for i in range(1, len(t)):
        if t[i] >= s - 1e-12:
            w = (s - t[i - 1]) / (t[i] - t[i - 1])
            return (x[i - 1] + w * (x[i] - x[i - 1]),
                    y[i - 1] + w * (y[i] - y[i - 1]))
    return None


c = (0.6172, 0.7344)
for run in runs:
    label, t, x, y, dv = run
    ang, prev, mx, turn = 0., None, 0., None
    for i in range(len(t)):
        a = math.atan2(y[i] - c[1], x[i] - c[0])
        if prev is not None:
            ang += (a - prev + math.pi) % (2 * math.pi) - math.pi
        prev = a
        if turn is None:
            mx = max(mx, abs(dv[i]))
            if abs(ang) >= 2 * math.pi:
                turn = t[i]
    print("%s: one turn at t = %s, max |dV/V| over it %.2e" % (label, turn, mx))
for a, b in zip(runs, runs[1:]):
    ts = [s for s in a[1] if s <= t_max]
    d = max(math.dist(at(a, s), at(b, s)) for s in ts if at(b, s))
    print("max path distance %s vs %s (t <= %g): %.2e" % (a[0], b[0], t_max, d))

fig, ax = plt.subplots(figsize=(4.6, 4.6))
for label, t, x, y, dv in runs:
    ax.plot(x, y, label=label, lw=1)
ax.plot(*c, "k+")
ax.set_xlim(0, 1); ax.set_ylim(0, 1); ax.set_aspect("equal")
ax.set_xlabel("x"); ax.set_ylabel("y")
ax.set_title("disc centroid path (lid-driven cavity, Re 100)")
ax.legend(fontsize=7, loc="lower left")
fig.tight_layout()
fig.savefig(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..",
                         "doc", "figures", "fsi_disc_path.png"), dpi=90)
