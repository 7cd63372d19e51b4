#!/usr/bin/python3
"""Turek-Hron FSI1: error of drag and A_uy against wall time (doc/benchmarks.md).

The rows are those of doc/fsi_scenes.md section 4 (runs on the loaded
2-core machine; the first with KLU to T = 6, the others with
MUMPS and the lagged Jacobian, dt 0.04): fluid h at the flag, DoFs, wall
seconds of the whole run, drag and A_uy. Usage: tools/plot_fsi1_error_vs_wall.py [PNG]
"""
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

DRAG, AUY = 14.295, 0.8209e-3
ROWS = [  # label, DoFs, wall [s], drag, A_uy
    ("h 0.0063 (KLU, T 6)", 15384, 1330, 15.256, 0.935e-3),
    ("h 0.0031", 33165, 518, 14.919, 0.691e-3),
    ("h 0.0016", 74067, 1215, 14.683, 0.8117e-3),
    ("h 0.0016 + cylinder ring (.prm, T 5)", 117075, 938, 14.559, 0.8227e-3),
]
png = sys.argv[1] if len(sys.argv) > 1 else "doc/figures/fsi1_error_vs_wall.png"
fig, ax = plt.subplots(figsize=(6.5, 4.2))
walls = [r[2] for r in ROWS]
ax.loglog(walls, [100 * abs(r[3] - DRAG) / DRAG for r in ROWS], "o", label="drag")
ax.loglog(walls, [100 * abs(r[4] - AUY) / AUY for r in ROWS], "s", label="A_uy")
for r in ROWS:
    ax.annotate(f"{r[0]}\n{r[1]} DoFs", (r[2], 100 * abs(r[3] - DRAG) / DRAG),
                fontsize=7, xytext=(4, 4), textcoords="offset points")
ax.axhline(2, color="k", lw=0.6, ls=":")
ax.axhline(5, color="gray", lw=0.6, ls=":")
ax.set_xlabel("wall time of the run [s] (loaded machine)")
ax.set_ylabel("|error| [%]")
ax.set_title("Turek-Hron FSI1, immersed flag: targets 2 % (drag), 5 % (A_uy)",
             fontsize=9)
ax.legend()
fig.tight_layout()
fig.savefig(png, dpi=90)
print("wrote", png)
