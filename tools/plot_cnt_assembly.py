#!/usr/bin/python3
"""The nanotube assembly (prm/cnt_assembly_*.prm): the rods' order
parameter S against the local field direction and the fractions of rods
bridging the electrodes and deposited on one, over time, for the AC and
the DC run. Writes doc/data/cnt_assembly.csv and
doc/figures/cnt_assembly.png.

    tools/plot_cnt_assembly.py RUN_DIR

RUN_DIR is the output directory of tests/scenes/cnt_assembly.cc (its
rods_ac.csv and rods_dc.csv; ctest -R scenes_cnt_assembly writes them to
build/tests/scenes/output-cnt-assembly).
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
run = sys.argv[1]
columns = ["order_parameter", "bridging_fraction", "deposited_fraction"]
rows = []
for mode in ("ac", "dc"):
    for r in csv.DictReader(open(os.path.join(run, "rods_%s.csv" % mode))):
        rows.append([mode, r["time"]] + [r[c] for c in columns])

with open(os.path.join(root, "doc", "data", "cnt_assembly.csv"), "w") as f:
    w = csv.writer(f)
    w.writerow(["mode", "time_s"] + columns)
    w.writerows(rows)

fig, axes = plt.subplots(1, 3, figsize=(12, 3.6), sharex=True)
for mode, style in (("ac", "-"), ("dc", "--")):
    t = [1e3 * float(r[1]) for r in rows if r[0] == mode]
    for ax, k, name in zip(axes, range(3), ("order parameter S",
                                            "bridging fraction",
                                            "deposited fraction")):
        ax.plot(t, [float(r[2 + k]) for r in rows if r[0] == mode], style,
                label=mode.upper())
        ax.set_title(name)
        ax.set_xlabel("t (ms)")
axes[0].axhline(0.8, color="grey", lw=0.5)
axes[0].legend()
fig.tight_layout()
fig.savefig(os.path.join(root, "doc", "figures", "cnt_assembly.png"), dpi=120)
