#!/usr/bin/python3
"""Normal and sickle cells through a contraction (prm/rbc_contraction.prm,
prm/rbc_contraction_sickle.prm): the flow rate flux_out (the outlet's
volume flux per unit depth, um^2/s) against time for both runs, and the
cells' centroid x against time. Writes doc/data/rbc_contraction.csv
(columns case, time, flux_out, and x of every cell) and
doc/figures/rbc_contraction.png.

    tools/plot_rbc_contraction.py NORMAL_RUN_DIR SICKLE_RUN_DIR

Each RUN_DIR is the output directory of one run (its statistics.csv), e.g.
those that tests/scenes/rbc_contraction.cc leaves behind.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")

cases = [("normal", "rbc", sys.argv[1]), ("sickle", "sickle", sys.argv[2])]
rows = []
series = {}
for case, group, run in cases:
    stats = list(csv.DictReader(open(os.path.join(run, "statistics.csv"))))
    cells = sorted({k[:-2] for k in stats[0]
                    if k.startswith(group + "_") and k.endswith("_x")
                    and k[len(group) + 1:-2].isdigit()},
                   key=lambda k: int(k[len(group) + 1:]))
    t = [float(r["time"]) for r in stats]
    q = [float(r["flux_out"]) for r in stats]
    xs = {c: [float(r[c + "_x"]) for r in stats] for c in cells}
    series[case] = (t, q, xs)
    for k, r in enumerate(stats):
        row = {"case": case, "time": r["time"], "flux_out": r["flux_out"]}
        for j, c in enumerate(cells):
            row[f"cell_{j + 1}_x"] = f"{xs[c][k]:.4f}"
        rows.append(row)

os.makedirs(os.path.join(root, "doc", "data"), exist_ok=True)
fields = []
for r in rows:
    fields += [k for k in r if k not in fields]
with open(os.path.join(root, "doc", "data", "rbc_contraction.csv"), "w",
          newline="") as f:
    w = csv.DictWriter(f, fieldnames=fields)
    w.writeheader()
    w.writerows(rows)

fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 3.8))
colors = {"normal": "tab:red", "sickle": "tab:purple"}
for case, (t, q, xs) in series.items():
    ax1.plot(t, q, color=colors[case], label=case)
    for j, (c, x) in enumerate(xs.items()):
        ax2.plot(t, x, color=colors[case], lw=1,
                 label=case if j == 0 else None)
ax2.axhspan(28, 32, color="0.85", label="throat (w = 3 um)")
ax2.axhspan(22, 28, color="0.93")
ax2.axhspan(32, 38, color="0.93")
ax1.set_xlabel("t [s]")
ax1.set_ylabel("flow rate flux_out [um^2/s]")
ax1.axhline(0, color="k", lw=0.5)
ax2.set_xlabel("t [s]")
ax2.set_ylabel("cell centroid x [um]")
ax1.legend(fontsize=8)
ax2.legend(fontsize=8)
fig.suptitle("rbc_contraction: normal (deformable) and sickle (rigid, "
             "sticky) cells at the same driving pressure", fontsize=10)
fig.tight_layout()
os.makedirs(os.path.join(root, "doc", "figures"), exist_ok=True)
fig.savefig(os.path.join(root, "doc", "figures", "rbc_contraction.png"),
            dpi=100)
