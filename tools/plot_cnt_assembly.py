#!/usr/bin/python3
"""The nanotube assembly (prm/cnt_assembly_*.prm): the rods' order
parameter S against the local field direction and the fractions of rods
bridging the electrodes and deposited on one, over time, for the AC and
the DC run; and a top view of the rods over the electrode pads at the
start and the end of both runs. Writes doc/data/NAME.csv,
doc/figures/NAME.png and doc/figures/NAME_rods.png.

    tools/plot_cnt_assembly.py RUN_DIR [NAME]

RUN_DIR is the output directory of tests/scenes/cnt_assembly.cc (its
rods_ac.csv, rods_dc.csv, rods_*_axes.csv and parameters.prm; ctest -R
scenes_cnt_assembly writes them to build/tests/scenes/output-cnt-assembly).
NAME defaults to cnt_assembly. The pads are drawn from the run's
`Mesh/Grid arguments` (Grid generator = electrode_box: patches `id : lo :
hi [: centre : R]` on the floor, later ones over earlier ones) and the
rods as segments of their length along their axes.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
run = sys.argv[1]
out_name = sys.argv[2] if len(sys.argv) > 2 else "cnt_assembly"
columns = ["order_parameter", "bridging_fraction", "deposited_fraction"]
rows = []
for mode in ("ac", "dc"):
    for r in csv.DictReader(open(os.path.join(run, "rods_%s.csv" % mode))):
        rows.append([mode, r["time"]] + [r[c] for c in columns])

with open(os.path.join(root, "doc", "data", out_name + ".csv"), "w") as f:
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
fig.savefig(os.path.join(root, "doc", "figures", out_name + ".png"), dpi=120)


def grid_arguments(prm):
    """`Mesh/Grid arguments` of a parameters.prm (the fluid's Mesh)."""
    depth, section = 0, []
    for line in open(prm):
        words = line.split("#")[0].split()
        if not words:
            continue
        if words[0] == "subsection":
            section.append(" ".join(words[1:]))
        elif words[0] == "end":
            section.pop()
        elif (words[0] == "set" and section == ["Mesh"]
              and line.split("=")[0].split()[1:] == ["Grid", "arguments"]):
            return line.split("=", 1)[1].split("#")[0].strip()
    raise SystemExit("no Mesh/Grid arguments in " + prm)


def floats(text):
    return [float(v) for v in text.split(",")]


def pad_map(arguments, nx=400):
    """The pad id on a grid of the floor (0: none), and the box extent."""
    parts = [p.strip() for p in arguments.split(";")]
    lo, hi, _ = [floats(v) for v in parts[0].split(":")]
    ny = int(nx * (hi[1] - lo[1]) / (hi[0] - lo[0]))
    x = np.linspace(lo[0], hi[0], nx)
    y = np.linspace(lo[1], hi[1], ny)
    X, Y = np.meshgrid(x, y)
    ids = np.zeros_like(X)
    for patch in parts[1:]:
        items = [v.strip() for v in patch.split(":")]
        pid, plo, phi = int(items[0]), floats(items[1]), floats(items[2])
        inside = ((X >= plo[0]) & (X <= phi[0]) & (Y >= plo[1])
                  & (Y <= phi[1]))
        if len(items) > 3:
            c, r = floats(items[3]), float(items[4])
            inside &= (X - c[0]) ** 2 + (Y - c[1]) ** 2 <= r * r
        ids[inside] = pid
    return ids, (lo[0], hi[0], lo[1], hi[1])


ids, extent = pad_map(grid_arguments(os.path.join(run, "parameters.prm")))
fig, axes = plt.subplots(1, 2, figsize=(11, 3.4))
for ax, mode in zip(axes, ("ac", "dc")):
    ax.imshow(np.where(ids > 0, 1.0, np.nan), origin="lower", extent=extent,
              cmap="Greys", vmin=0, vmax=2.5, interpolation="nearest")
    data = list(csv.DictReader(open(os.path.join(run,
                                                 "rods_%s_axes.csv" % mode))))
    times = sorted({float(r["time"]) for r in data})
    for t, style, label in ((times[0], ":", "start"),
                            (times[-1], "-", "t = %.1f ms" % (1e3 * times[-1]))):
        for k, r in enumerate(x for x in data if float(x["time"]) == t):
            c = np.array([float(r[v]) for v in ("cx", "cy")])
            n = np.array([float(r[v]) for v in ("nx", "ny")])
            p = np.array([c - 0.5 * n, c + 0.5 * n])
            ax.plot(p[:, 0], p[:, 1], style, color="C%d" % k, lw=2,
                    label=label if k == 0 else None)
            ax.annotate("%.2f" % float(r["cz"]), c, fontsize=7,
                        color="C%d" % k)
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    ax.set_aspect("equal")
    ax.set_title("%s: rods from above (height in um), pads grey"
                 % mode.upper())
    ax.set_xlabel("x (um)")
    ax.set_ylabel("y (um)")
    ax.legend(fontsize=7, loc="upper right")
fig.tight_layout()
fig.savefig(os.path.join(root, "doc", "figures", out_name + "_rods.png"), dpi=120)
