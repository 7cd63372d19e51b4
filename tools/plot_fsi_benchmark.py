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
Usage: tools/plot_fsi_benchmark.py BUILD/ifem [--plot] [--solvers LIST]
       [--set ENTRY=VALUE ...]
--table FILE: take the rows from this script's earlier output instead of
running. --solvers: comma-separated of direct, ilu, amg (GMRES with Ifpack ILU or ML
AMG); default direct. --set entries go to every run (e.g. the disc's
Poisson ratio). The plot takes its errors from ERRORS below.
"""
import os, re, subprocess, sys, tempfile

ifem = sys.argv[1]
here = os.path.dirname(os.path.abspath(__file__))
prm = os.path.join(here, "..", "prm", "disc_in_cavity.prm")
# (fluid global refinements, disc refinements, dt)
LEVELS = [(4, 2, 0.02), (5, 3, 0.01), (6, 4, 0.005)]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1",
           OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


solvers, extra, table = ["direct"], [], None
argv = sys.argv[2:]
while argv:
    a = argv.pop(0)
    if a == "--solvers":
        solvers = argv.pop(0).split(",")
    elif a == "--set":
        extra += ["--set", argv.pop(0)]
    elif a == "--table":
        table = argv.pop(0)
SOLVER_SETS = {
    "direct": ["--set", "Linear solver/Method=direct"],
    "ilu": ["--set", "Linear solver/Method=gmres",
            "--set", "Linear solver/Preconditioner=ilu"],
    "amg": ["--set", "Linear solver/Method=gmres",
            "--set", "Linear solver/Preconditioner=amg"]}


def run(level, np, solver="direct"):
    fr, sr, dt = level
    out = tempfile.mkdtemp(prefix="fsibench")
    cmd = ([] if np == 1 else ["mpirun", "--oversubscribe", "-np", str(np)])
    cmd += [ifem, prm, "--set", "Mesh/Global refinements=%d" % fr,
            "--set", "disc/Mesh/Global refinements=%d" % sr,
            "--set", "Time stepping/Time step=%g" % dt,
            "--set", "Time stepping/End time=%g" % (10 * dt),
            "--set", "Output/Write fields=false",
            "--set", "Output/Output directory=" + out]
    cmd += SOLVER_SETS[solver] + extra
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
    import csv
    rows = list(csv.DictReader(open(os.path.join(out, "statistics.csv"))))[1:]
    newton = sum(float(r["newton_iterations"]) for r in rows) / len(rows)
    linear = sum(float(r["linear_iterations"]) for r in rows) / len(rows)
    return dofs, nodes, solid / 10, coupling / 10, fluid / 10, newton, linear


rows = []
# max centroid-path change (t <= 7) of level i to level i + 1 (doc/fsi.md)
ERRORS = {0: 4.03e-2, 1: 1.97e-2}
print("| fluid cells | DoFs | solid nodes | dt | solver | ranks | "
      "Newton/step | GMRES/step | solid s/step | coupling s/step | "
      "fluid s/step | total s/step |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")

def from_table(level, np, solver):
    # a row printed by an earlier run of this script (--table FILE)
    for line in open(table):
        c = [x.strip() for x in line.strip().strip("|").split("|")]
        if (len(c) == 12 and c[0] == "%dx%d" % (2 ** level[0], 2 ** level[0])
                and c[4] == solver and c[5] == str(np)):
            return (int(c[1]), int(c[2]), float(c[8]), float(c[9]),
                    float(c[10]), float(c[6]), float(c[7]))
    raise RuntimeError("no row for %s %d %s in %s" % (level, np, solver, table))


for level in LEVELS:
    for solver in solvers:
        for np in (1, 2):
            d, n, s, c, f, nw, li = (from_table if table else run)(
                level, np, solver)
            rows.append((level, np, s + c + f, solver))
            print("| %dx%d | %d | %d | %g | %s | %d | %.1f | %.1f | %.2e | "
                  "%.2e | %.3f | %.3f |" %
                  (2 ** level[0], 2 ** level[0], d, n, level[2], solver, np,
                   nw, li, s, c, f, s + c + f), flush=True)

if "--plot" in sys.argv:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    # doc/fsi.md (nu 0.49, the levels above, one turn T = 7.2):
    # max |dV/V| over the turn (exact: 0) and the max centroid-path change
    # to the next finer level (t <= 7)
    AREA = [1.322e-2, 7.21e-3, 3.37e-3]
    PATH = [None, None, None]
    for k, v in ERRORS.items():
        PATH[k] = v
    fig, ax = plt.subplots(figsize=(5.4, 3.8))
    k = 0
    for solver in solvers:
        for np, mk in ((1, "o"), (2, "s")):
            col = "C%d" % k
            k += 1
            xs, ya, yp = [], [], []
            for i, level in enumerate(LEVELS):
                r = [r for r in rows if r[0] == level and r[1] == np
                     and r[3] == solver]
                if not r:
                    continue
                xs.append(r[0][2] * 7.2 / level[2])
                ya.append(AREA[i])
                yp.append(PATH[i])
            lab = "%s, %d rank%s" % (solver, np, "s" * (np > 1))
            pts = [(x, y) for x, y in zip(xs, yp) if y]
            if pts:
                ax.loglog(*zip(*pts), mk + "-", color=col,
                          label="path change, " + lab)
            pts = [(x, y) for x, y in zip(xs, ya) if y]
            if pts:
                ax.loglog(*zip(*pts), mk + ":", mfc="none", color=col,
                          label="max |dV/V|, " + lab)
    ax.set_xlabel("wall time of one turn [s] (s/step x steps; loaded machine)")
    ax.set_ylabel("error")
    ax.set_title("disc in cavity: error against wall time", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(here, "..", "doc", "figures",
                             "fsi_error_vs_wall.png"), dpi=90)
