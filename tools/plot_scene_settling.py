#!/usr/bin/python3
"""Settling velocity of prm/settling_disc.prm against Faxen's terminal
velocity: doc/figures/scene_settling_velocity.png.

    tools/plot_scene_settling.py LABEL=RUN_DIR [LABEL=RUN_DIR ...]
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
# Faxen (1946): cylinder midway between two walls, k = a / h = 0.25
k = 0.25
D_per_U = 4 * math.pi / (math.log(1 / k) - 0.9157 + 1.7244 * k**2
                         - 1.7302 * k**4 + 2.4056 * k**6 - 4.5913 * k**8)
U_t = 0.5 * 50 * math.pi * 0.05**2 / D_per_U

fig, ax = plt.subplots(figsize=(6.5, 3.8))
for arg in sys.argv[1:]:
    label, run = arg.rsplit("=", 1)
    rows = list(csv.DictReader(open(os.path.join(run, "statistics.csv"))))
    ax.plot([float(r["time"]) for r in rows],
            [-float(r["disc_vy"]) * 1e3 for r in rows], label=label)
ax.axhline(U_t * 1e3, color="k", ls="--",
           label=f"Faxen / body-fitted: {U_t * 1e3:.3f}")
ax.set_xlabel("t")
ax.set_ylabel("settling velocity  $-v_y$  [1e-3]")
ax.set_ylim(0, 12)
ax.legend(fontsize=8, loc="lower right")
ax.set_title("settling_disc: IFEM disc vs Faxen's wall-corrected Stokes drag")
fig.tight_layout()
fig.savefig(os.path.join(root, "doc", "figures",
                         "scene_settling_velocity.png"), dpi=100)
