#!/usr/bin/python3
"""Cost of the IFEM step on the disc-in-cavity scene (doc/benchmarks.md, FSI).

Runs prm/disc_in_cavity.prm (explicit, Heun, direct solver) for 10 steps at
three refinements (fluid 16x16 / 32x32 / 64x64, disc 320 / 1280 / 5120
(80 / 320 / 1280 cells, LEVELS) on 1 and 2 ranks, reads the TimerOutput summary and
prints a markdown table of wall time per step split into solid (Eq. 13a),
coupling (locate, gradient at the solid points, spread, interpolate) and
fluid (the solve), with DoFs and solid nodes. With --plot it also draws
doc/figures/fsi_error_vs_wall.png from the path-convergence data of
doc/fsi.md (max centroid-path difference to the next finer level, t <= 2.7)
against the wall time of a run to t = 2.7 (measured s/step x steps).
Usage: tools/plot_fsi_benchmark.py BUILD/ifem [--plot]
"""
import os, re, subprocess, sys, tempfile

ifem = sys.argv[1]
here = os.path.dirname(os.path.abspath(__file__))
prm = os.path.join(here, "..", "prm", "disc_in_cavity.prm")
# (fluid global refinements, disc refinements, dt)
LEVELS = [(4, 2, 0.04), (5, 3, 0.02), (6, 4, 0.01)]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1",
           OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def run(level, np):
    fr, sr, dt = level
    out = tempfile.mkdtemp(prefix="fsibench")
    cmd = ([] if np == 1 else ["mpirun", "--oversubscribe", "-np", str(np)])
    cmd += [ifem, prm, "--set", "Mesh/Global refinements=%d" % fr,
            "--set", "disc/Mesh/Global refinements=%d" % sr,
            "--set", "Time stepping/Time step=%g" % dt,
            "--set", "Time stepping/End time=%g" % (10 * dt),
            "--set", "Output/Write fields=false",
            "--set", "Output/Output directory=" + out]
    txt = subprocess.run(cmd, capture_output=True, text=True, env=env).stdout
    sec = {}
    for m in re.finditer(r"\|\s*([a-z][^|]*?)\s*\|\s*(\d+)\s*\|\s*([0-9.e+-]+)s", txt):
        sec[m.group(1)] = float(m.group(3))
    dofs = int(re.search(r"(\d+) DoFs;", txt).group(1))
    nodes = int(re.search(r"'disc' (\d+) nodes", txt).group(1))
    solid = sec.get("solid: FSI force (13a)", 0)
    coupling = (sec.get("coupling: gradient at solid points", 0) - solid
                + sec.get("coupling: locate solid nodes", 0)
                + sec.get("coupling: spread (13b)", 0)
                + sec.get("coupling: interpolate (13e)", 0))
    fluid = sec.get("fluid: solve (13c-d)", 0)
    return dofs, nodes, solid / 10, coupling / 10, fluid / 10


rows = []
print("| fluid cells | DoFs | solid nodes | dt | ranks | solid s/step | "
      "coupling s/step | fluid s/step | total s/step |")
print("|---|---|---|---|---|---|---|---|---|")
for level in LEVELS:
    for np in (1, 2):
        d, n, s, c, f = run(level, np)
        rows.append((level, np, s + c + f))
        print("| %dx%d | %d | %d | %g | %d | %.2e | %.2e | %.3f | %.3f |" %
              (2 ** level[0], 2 ** level[0], d, n, level[2], np, s, c, f,
               s + c + f), flush=True)

if "--plot" in sys.argv:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    # doc/fsi.md: max path difference to the next finer level, t <= 2.7
    err = {0: 5.6e-3, 1: 1.2e-3}
    fig, ax = plt.subplots(figsize=(5, 3.6))
    for np, mk in ((1, "o-"), (2, "s--")):
        xs, ys = [], []
        for i in (0, 1):
            level, _, per_step = [r for r in rows if r[0] == LEVELS[i]
                                  and r[1] == np][0]
            xs.append(per_step * 2.7 / level[2])
            ys.append(err[i])
        ax.loglog(xs, ys, mk, label="%d rank%s" % (np, "s" * (np > 1)))
    ax.set_xlabel("wall time to t = 2.7 [s] (shared machine)")
    ax.set_ylabel("max centroid path change to next level")
    ax.set_title("disc in cavity: error against wall time")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(here, "..", "doc", "figures",
                             "fsi_error_vs_wall.png"), dpi=90)
