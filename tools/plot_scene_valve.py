#!/usr/bin/python3
"""Tip displacement history of the pulsatile valve (prm/valve_pulsatile.prm):
reads RUN_DIR/statistics.csv, writes doc/data/valve_tip.csv (time, tip_ux,
tip_uy, inflow mean velocity) and doc/figures/scene_valve_tip.png.

    tools/plot_scene_valve.py RUN_DIR [RUN_DIR_3D]
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def load(run):
    rows = list(csv.DictReader(open(os.path.join(run, "statistics.csv"))))
    t = [float(r["time"]) for r in rows]
    ux = [float(r["tip_ux"]) * 1e3 for r in rows]
    uy = [float(r["tip_uy"]) * 1e3 for r in rows]
    return t, ux, uy


t, ux, uy = load(sys.argv[1])
ubar = [0.05 * 0.5 * (1 - math.cos(2 * math.pi * s)) for s in t]
with open(os.path.join(root, "doc", "data", "valve_tip.csv"), "w") as f:
    f.write("time,tip_ux_mm,tip_uy_mm,inflow_mean_velocity\n")
    for i in range(0, len(t), 10):
        f.write(f"{t[i]:.4f},{ux[i]:.5f},{uy[i]:.5f},{ubar[i]:.5f}\n")

fig, ax = plt.subplots(figsize=(7, 3.6))
ax.plot(t, ux, label="2d: tip $u_x$")
ax.plot(t, uy, label="2d: tip $u_y$")
if len(sys.argv) > 2:
    t3, ux3, uy3 = load(sys.argv[2])
    ax.plot(t3, ux3, "--", label="3d: tip $u_x$")
    ax.plot(t3, uy3, "--", label="3d: tip $u_y$")
ax.set_xlabel("t [s]")
ax.set_ylabel("displacement [mm]")
ax2 = ax.twinx()
ax2.plot(t, ubar, ":", color="gray")
ax2.set_ylabel("inflow mean velocity [m/s] (dotted)", color="gray")
ax.legend(loc="upper right", fontsize=8)
ax.set_title("valve_pulsatile: tip of the sheet, 1 Hz pulsatile inflow")
fig.tight_layout()
fig.savefig(os.path.join(root, "doc", "figures", "scene_valve_tip.png"),
            dpi=100)
