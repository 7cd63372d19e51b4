#!/usr/bin/python3
"""Turn one output step of an ifem FSI run into a PNG: the fluid's velocity
magnitude (or vorticity, or pressure) with the solids' deformed meshes drawn
over it.

    tools/pictures.py RUN_DIR [--step N] [--field speed|vorticity|pressure]
                      [--out FILE.png] [--xlim a b] [--ylim a b]
                      [--slice z] [--title TEXT] [--vmax V]

RUN_DIR is a run's `Output directory`: it holds solution-NNNN.pvtu (the
fluid) and one folder per solid NAME with solid-NNNN.vtu (the solid writes
its reference mesh and the displacement; the picture adds the displacement).
By default the last step that both have is drawn. A 3d run is cut by the
plane z = --slice (default: the middle of the fluid box), fluid and solids
alike. Needs Debian's python3-vtk9 and python3-matplotlib; runs offscreen
(no display).
"""
import argparse
import glob
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

import vtk  # noqa: E402
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402


def steps_of(pattern):
    out = {}
    for f in glob.glob(pattern):
        m = re.search(r"-(\d{4,})\.p?vtu$", f)
        if m:
            out[int(m.group(1))] = f
    return out


def read(path):
    if path.endswith(".pvtu"):
        r = vtk.vtkXMLPUnstructuredGridReader()
    else:
        r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def cut(data, z):
    plane = vtk.vtkPlane()
    plane.SetOrigin(0, 0, z)
    plane.SetNormal(0, 0, 1)
    c = vtk.vtkCutter()
    c.SetCutFunction(plane)
    c.SetInputData(data)
    c.Update()
    return c.GetOutput()


def triangles(data):
    """Points (n x 3), triangles (m x 3) of a 2d grid or a cut."""
    tf = vtk.vtkDataSetTriangleFilter() if data.IsA("vtkUnstructuredGrid") \
        else None
    if tf is not None:
        tf.SetInputData(data)
        tf.Update()
        data = tf.GetOutput()
        geo = vtk.vtkGeometryFilter()
        geo.SetInputData(data)
        geo.Update()
        data = geo.GetOutput()
    tri = vtk.vtkTriangleFilter()
    tri.SetInputData(data)
    tri.Update()
    poly = tri.GetOutput()
    pts = vtk_to_numpy(poly.GetPoints().GetData())
    cells = vtk_to_numpy(poly.GetPolys().GetData()).reshape(-1, 4)[:, 1:]
    return poly, pts, cells


def field_values(poly, field):
    pd = poly.GetPointData()
    if field == "pressure":
        return vtk_to_numpy(pd.GetArray("pressure"))
    v = vtk_to_numpy(pd.GetArray("velocity"))
    if field == "speed":
        return np.linalg.norm(v, axis=1)
    raise ValueError(field)


def vorticity(grid):
    g = vtk.vtkGradientFilter()
    g.SetInputData(grid)
    g.SetInputScalars(vtk.vtkDataObject.FIELD_ASSOCIATION_POINTS, "velocity")
    g.SetComputeVorticity(True)
    g.SetVorticityArrayName("vorticity")
    g.Update()
    return g.GetOutput()


def solid_edges(path, z, dim3):
    data = read(path)
    data.GetPointData().SetActiveVectors("displacement")
    w = vtk.vtkWarpVector()
    w.SetInputData(data)
    w.SetScaleFactor(1.0)
    w.Update()
    data = w.GetOutput()
    if dim3:
        data = cut(data, z)
    e = vtk.vtkExtractEdges()
    e.SetInputData(data)
    e.Update()
    lines = e.GetOutput()
    pts = vtk_to_numpy(lines.GetPoints().GetData())
    conn = vtk_to_numpy(lines.GetLines().GetData()).reshape(-1, 3)[:, 1:]
    return pts[conn][:, :, :2]


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--step", type=int, default=None)
    ap.add_argument("--field", default="speed",
                    choices=["speed", "vorticity", "pressure"])
    ap.add_argument("--out", default=None)
    ap.add_argument("--xlim", type=float, nargs=2)
    ap.add_argument("--ylim", type=float, nargs=2)
    ap.add_argument("--slice", type=float, default=None)
    ap.add_argument("--title", default=None)
    ap.add_argument("--vmax", type=float, default=None)
    ap.add_argument("--width", type=float, default=8.0, help="inches")
    ap.add_argument("--dpi", type=int, default=110)
    a = ap.parse_args()

    fluid = steps_of(os.path.join(a.run, "solution-*.pvtu"))
    if not fluid:
        sys.exit(f"pictures.py: no solution-NNNN.pvtu in {a.run}")
    solids = {}
    for d in sorted(glob.glob(os.path.join(a.run, "*", "solid.pvd"))):
        name = os.path.basename(os.path.dirname(d))
        solids[name] = steps_of(os.path.join(os.path.dirname(d),
                                             "solid-*.vtu"))
    common = set(fluid)
    for s in solids.values():
        common &= set(s)
    step = a.step if a.step is not None else max(common or fluid)
    if step not in fluid:
        sys.exit(f"pictures.py: step {step} has no fluid file in {a.run}")

    grid = read(fluid[step])
    bounds = grid.GetBounds()
    dim3 = bounds[5] - bounds[4] > 1e-12
    z = a.slice if a.slice is not None else 0.5 * (bounds[4] + bounds[5])
    data = grid
    if a.field == "vorticity":
        data = vorticity(grid)
    if dim3:
        data = cut(data, z)
    poly, pts, cells = triangles(data)
    if a.field == "vorticity":
        w = vtk_to_numpy(poly.GetPointData().GetArray("vorticity"))
        vals = w[:, 2]
        label = "vorticity (z) [1/s]"
        lim = a.vmax or np.percentile(np.abs(vals), 99)
        kw = dict(cmap="RdBu_r", vmin=-lim, vmax=lim)
    else:
        vals = field_values(poly, a.field)
        label = "|u| [m/s]" if a.field == "speed" else "pressure"
        kw = dict(cmap="viridis")
        if a.vmax:
            kw["vmax"] = a.vmax
    tri = mtri.Triangulation(pts[:, 0], pts[:, 1], cells)

    x0, x1 = a.xlim or (bounds[0], bounds[1])
    y0, y1 = a.ylim or (bounds[2], bounds[3])
    aspect = (y1 - y0) / (x1 - x0)
    fig, ax = plt.subplots(figsize=(a.width,
                                    max(2.0, a.width * aspect * 0.9 + 0.8)))
    tpc = ax.tripcolor(tri, vals, shading="gouraud", **kw)
    fig.colorbar(tpc, ax=ax, label=label, shrink=0.8)
    for name, files in solids.items():
        if step in files:
            segs = solid_edges(files[step], z, dim3)
            ax.add_collection(LineCollection(
                segs, colors="k" if a.field == "vorticity" else "white",
                linewidths=0.3))
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    t = None
    pvd = os.path.join(a.run, "solution.pvd")
    if os.path.exists(pvd):
        m = re.search(r'timestep="([^"]+)"[^>]*file="solution-%04d\.pvtu"'
                      % step, open(pvd).read())
        t = float(m.group(1)) if m else None
    title = a.title or os.path.basename(os.path.normpath(a.run))
    if t is not None:
        title += f", t = {t:g}"
    if dim3:
        title += f", cut z = {z:g}"
    ax.set_title(title)
    fig.tight_layout()
    out = a.out or os.path.join(a.run, f"picture-{step:04d}.png")
    fig.savefig(out, dpi=a.dpi)
    print(out)


if __name__ == "__main__":
    main()
