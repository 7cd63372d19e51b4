#!/usr/bin/python3
"""Time and memory per FSI step for N copies of a disc (doc/benchmarks.md).

    tools/bench_copies.py [--ifem build/ifem] [--steps 10] [--ranks 1] N ...

For each N: a lid-driven cavity (unit box, 64 x 64 stabilized Q1/Q1 cells, Re 100) with
N copies of a disc (R = 0.03, 20 Q1 cells) on a square lattice (spacing
0.8 / side) placed by `disc/Copies/Positions`, morse between the copies
(`Pairs = disc:disc`), explicit coupling, dt = 0.005. Prints N, the solid
nodes, the mean wall time of the steps (statistics.csv wall_time, steps 1
on), the parts of it in the fluid's sections of the driver's timer
(`fluid: ...`), in the other sections (solids, coupling, interaction terms,
statistics) and in the interaction terms alone, and the peak resident
memory (/usr/bin/time -v) of the run.
"""
import argparse
import csv
import math
import os
import re
import subprocess
import sys
import tempfile

PRM = """set Problem type = fsi
set Dimension    = 2
subsection Physical properties
  set Density   = 1
  set Viscosity = 0.01
end
subsection Time stepping
  set Scheme    = bdf1
  set Time step = 0.005
  set End time  = {end}
end
subsection Mesh
  set Grid generator     = hyper_cube
  set Grid arguments     = 0 : 1 : true
  set Global refinements = 6
end
subsection Boundary conditions
  subsection Boundary condition 0
    set Boundary ids = 0, 1, 2
    set Type         = noslip
  end
  subsection Boundary condition 1
    set Boundary ids = 3
    set Type         = dirichlet
    set Velocity     = 1; 0
  end
end
subsection Pressure reference
  set Point = 0, 0
end
subsection Linear solver
  set Method = direct
end
subsection FSI
  set Solids = disc
end
subsection disc
  subsection Mesh
    set Grid generator     = hyper_ball
    set Grid arguments     = 0, 0 : 0.03 : false
    set Global refinements = 1
  end
  subsection Solid
    set Material      = neo-Hookean
    set Shear modulus = 1
    set Poisson ratio = 0.3
    set Density       = 1
  end
  subsection Copies
    set Positions = {positions}
  end
end
{interactions}
subsection Output
  set Output directory = {output}
  set Write fields     = false
end
"""

INTERACTIONS = """subsection Interactions
  set Terms = morse
  subsection morse
    set Pairs             = disc:disc
    set Surface energy    = 0.01
    set Zero force length = 0.01
    set Scaling factor    = 30
    set Cut-off radius    = 0.04
  end
end"""


def lattice(n):
    side = math.ceil(math.sqrt(n))
    step = 0.8 / side
    return "; ".join(
        "%.6f, %.6f" % (0.1 + step * (0.5 + k % side), 0.1 + step * (0.5 + k // side))
        for k in range(n))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("counts", type=int, nargs="+")
    ap.add_argument("--ifem", default="build/ifem")
    ap.add_argument("--steps", type=int, default=10)
    ap.add_argument("--ranks", type=int, default=1)
    args = ap.parse_args()
    print("cells | solid nodes | s per step | fluid | solids, coupling, terms, statistics | interaction terms | peak memory (MB)")
    for n in args.counts:
        work = tempfile.mkdtemp(prefix="bench-copies-")
        out = os.path.join(work, "output")
        prm = os.path.join(work, "copies.prm")
        with open(prm, "w") as f:
            f.write(PRM.format(end=0.005 * args.steps, positions=lattice(n),
                               interactions=INTERACTIONS if n > 1 else "",
                               output=out))
        cmd = ["/usr/bin/time", "-v"]
        if args.ranks > 1:
            cmd += ["mpirun", "--oversubscribe", "-np", str(args.ranks)]
        run = subprocess.run(cmd + [os.path.abspath(args.ifem), prm],
                             capture_output=True, text=True, cwd=work)
        if run.returncode != 0:
            sys.exit(run.stdout[-2000:] + run.stderr[-2000:])
        rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)",
                            run.stderr).group(1)) / 1024.
        with open(os.path.join(out, "statistics.csv")) as f:
            rows = list(csv.DictReader(f))
        walls = [float(r["wall_time"]) for r in rows[1:]]
        sections = {name.strip(): float(t) for name, t in re.findall(
            r"^\| ([^|]+?)\s*\|\s*\d+\s*\|\s*([0-9.e+-]+)s", run.stdout, re.M)}
        fluid = sum(t for k, t in sections.items() if k.startswith("fluid"))
        other = sum(t for k, t in sections.items()
                    if not k.startswith("fluid") and k != "output")
        terms = sections.get("physics: interaction terms", 0.)
        nodes = sum(int(m) for m in re.findall(r"solid '[^']*' (\d+) nodes", run.stdout))
        nodes += sum(int(k) * int(m) for k, m in re.findall(
            r"(\d+) copies of '[^']*' \([^)]*\) of (\d+) nodes", run.stdout))
        steps = len(walls)
        print("%d | %d | %.3g | %.3g | %.3g | %.3g | %.0f" % (
            n, nodes, sum(walls) / steps, fluid / steps, other / steps,
            terms / steps, rss))


if __name__ == "__main__":
    main()
