#!/usr/bin/python3
"""A cell squeezing through a capillary (prm/rbc_capillary_3d.prm): the
driving pressure dp = p(1, 0, 0) - p(39, 0, 0) and the volume changes of
the cell, its cavity and its membrane against time, and the cell's shape
at four times, cut by the plane z = 0 over the fluid's speed, the
membrane coloured by its von Mises stress. Writes
doc/data/rbc_capillary.csv (time, dp, flux_out, cell_x,
cell_enclosed_volume_change: the volume inside the outer surface, or with
--cavity the cavity's; cell_volume_change: the membrane's) and
doc/figures/rbc_capillary.png.

    tools/plot_rbc_capillary.py RUN_DIR [--empty-dp DP] [--steps a b c d]
        [--cavity]

RUN_DIR is the run's `Output directory` (statistics.csv, solution-NNNN.pvtu
and cell/solid-NNNN.vtu); --empty-dp draws the empty tube's dp at the same
flow rate (the plug-flow level); --steps picks the four output steps
(default: the cell's centre nearest x = 12, 20, 26 and 31 um); --cavity
for a run whose `Enclosed volume boundaries` is the inner surface (0)
instead of the outer one (1, the .prm's).
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pictures  # noqa: E402
import vtk  # noqa: E402
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def membrane_cut(path):
    """The shell's cut by z = 0 at its current position: polygons (n x k x
    2) and their von Mises stress."""
    data = pictures.read(path)
    pd = data.GetPointData()
    s = {c: vtk_to_numpy(pd.GetArray("stress_" + c))
         for c in ("xx", "yy", "zz", "xy", "yz", "xz")}
    vm = np.sqrt(0.5 * ((s["xx"] - s["yy"]) ** 2 + (s["yy"] - s["zz"]) ** 2
                        + (s["zz"] - s["xx"]) ** 2)
                 + 3 * (s["xy"] ** 2 + s["yz"] ** 2 + s["xz"] ** 2))
    arr = vtk.util.numpy_support.numpy_to_vtk(vm, deep=True)
    arr.SetName("von_mises")
    pd.AddArray(arr)
    pd.SetActiveVectors("displacement")
    w = vtk.vtkWarpVector()
    w.SetInputData(data)
    w.Update()
    c = pictures.cut(w.GetOutput(), 0.0)
    polys, values = [], []
    vm_cut = vtk_to_numpy(c.GetPointData().GetArray("von_mises"))
    pts = vtk_to_numpy(c.GetPoints().GetData())
    for i in range(c.GetNumberOfCells()):
        ids = c.GetCell(i).GetPointIds()
        idx = [ids.GetId(k) for k in range(ids.GetNumberOfIds())]
        polys.append(pts[idx][:, :2])
        values.append(vm_cut[idx].mean())
    return polys, np.array(values)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--empty-dp", type=float, default=None)
    ap.add_argument("--steps", type=int, nargs=4, default=None)
    ap.add_argument("--cavity", action="store_true")
    a = ap.parse_args()

    stats = list(csv.DictReader(open(os.path.join(a.run, "statistics.csv"))))
    keys = ["time", "dp", "flux_out", "cell_x",
            "cell_enclosed_volume_change", "cell_volume_change"]
    with open(os.path.join(root, "doc", "data", "rbc_capillary.csv"), "w",
              newline="") as f:
        wr = csv.writer(f)
        wr.writerow(keys)
        for r in stats:
            wr.writerow([r[k] for k in keys])
    t = np.array([float(r["time"]) for r in stats])
    col = {k: np.array([float(r[k]) for r in stats]) for k in keys}

    fluid = pictures.steps_of(os.path.join(a.run, "solution-*.pvtu"))
    solid = pictures.steps_of(os.path.join(a.run, "cell", "solid-*.vtu"))
    steps = sorted(set(fluid) & set(solid))
    if a.steps:
        chosen = a.steps
    else:
        xs = {s: col["cell_x"][s] for s in steps if s < len(stats)}
        chosen = [min(xs, key=lambda s: abs(xs[s] - x))
                  for x in (12, 20, 26, 31)]

    fig = plt.figure(figsize=(11, 7.8))
    ax_p = fig.add_subplot(3, 2, 1)
    ax_v = fig.add_subplot(3, 2, 2)
    ok = t > 0
    ax_p.plot(t[ok], col["dp"][ok], "k-", label="with the cell")
    if a.empty_dp:
        ax_p.axhline(a.empty_dp, color="gray", ls="--",
                     label="empty tube (plug-flow level)")
    for s in chosen:
        ax_p.axvline(t[s], color="tab:blue", lw=0.6)
    ax_p.set_xlabel("t [s]")
    ax_p.set_ylabel("dp [Pa]")
    ax_p.legend(fontsize=8)
    ax_p.set_title("driving pressure at a prescribed flow rate")
    Ve = np.array([float(r["cell_enclosed_volume"]) for r in stats])
    Vm = np.array([float(r["cell_volume"]) for r in stats])
    cell, cavity = (Ve + Vm, Ve) if a.cavity else (Ve, Ve - Vm)
    ax_v.plot(t, 100 * (cell / cell[0] - 1), "k-",
              label="cell (cavity + membrane)")
    ax_v.plot(t, 100 * (cavity / cavity[0] - 1), label="cavity")
    ax_v.plot(t, 100 * (Vm / Vm[0] - 1), label="membrane")
    ax_v.set_xlabel("t [s]")
    ax_v.set_ylabel("volume change [%]")
    ax_v.legend(fontsize=8)
    ax_v.set_title("volumes")

    vmax_speed = None
    for k, s in enumerate(chosen):
        ax = fig.add_subplot(3, 2, 3 + k)
        grid = pictures.cut(pictures.read(fluid[s]), 0.0)
        poly, pts, cells = pictures.triangles(grid)
        speed = pictures.field_values(poly, "speed")
        if vmax_speed is None or vmax_speed == 0:
            vmax_speed = np.percentile(speed, 99.5)
        tri = mtri.Triangulation(pts[:, 0], pts[:, 1], cells)
        tpc = ax.tripcolor(tri, speed, shading="gouraud", cmap="Blues",
                           vmin=0, vmax=vmax_speed)
        polys, vm = membrane_cut(solid[s])
        pc = PolyCollection(polys, array=vm, cmap="inferno",
                            edgecolors="none")
        pc.set_clim(0, 40)
        ax.add_collection(pc)
        ax.set_xlim(4, 36)
        ax.set_ylim(-4.2, 4.2)
        ax.set_aspect("equal")
        ax.set_title(f"t = {t[s]:.3f} s, centre x = {col['cell_x'][s]:.1f} um",
                     fontsize=9)
        if k >= 2:
            ax.set_xlabel("x [um]")
        ax.set_ylabel("y [um]")
    fig.subplots_adjust(left=0.07, right=0.98, top=0.95, bottom=0.16,
                        hspace=0.5, wspace=0.18)
    cax_u = fig.add_axes([0.08, 0.075, 0.38, 0.02])
    cax_s = fig.add_axes([0.57, 0.075, 0.38, 0.02])
    fig.colorbar(tpc, cax=cax_u, orientation="horizontal",
                 label="fluid |u| [um/s]")
    fig.colorbar(pc, cax=cax_s, orientation="horizontal",
                 label="membrane von Mises stress [Pa]")
    out = os.path.join(root, "doc", "figures", "rbc_capillary.png")
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
