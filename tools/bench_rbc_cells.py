#!/usr/bin/python3
"""Cost per FSI step of the red blood cell scenes against the number of cells
(doc/benchmarks.md, "Many cells: red blood cells in shear").

    tools/bench_rbc_cells.py [--ifem build/ifem] [--steps 5] [--ranks 1]
                             [--rate 3] [CASE ...]

CASE is 4 (prm/rbc_aggregate_shear.prm: the four-cell rouleau), 24
(prm/rbc_suspension_shear.prm: 24 cells at 40 % area fraction) or 101 (the
same suspension in a box of 85 x 40 um: 101 cells); default all three. Each
runs `--steps` steps at the shear rate `--rate` (1/s; the walls at -+rate
H / 2, dt = 1 / (40 rate)) without field output. Prints per case the
cells, the fluid DoFs, the mean wall time of the steps (statistics.csv
wall_time, steps 1 on) and its split by the driver's timer sections:
fluid (`fluid: ...`), coupling (`coupling: ...`), interactions (`physics:
interaction terms`), solids (`solid: ...`), the rest (statistics and
monitors), each in s per step and % of the step; the peak resident memory
(/usr/bin/time -v) of the run.
"""
import argparse
import csv
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# case: (.prm, its box height H in um, extra --set entries)
CASES = {
    "4": ("prm/rbc_aggregate_shear.prm", 30., []),
    "24": ("prm/rbc_suspension_shear.prm", 20., []),
    "101": ("prm/rbc_suspension_shear.prm", 40.,
            ["Mesh/Grid arguments=17, 8 : 0, 0 : 85, 40 : true"]),
}

GROUPS = ["fluid", "coupling", "interactions", "solids", "rest"]


def group(section):
    if section.startswith("fluid"):
        return "fluid"
    if section.startswith("coupling"):
        return "coupling"
    if section == "physics: interaction terms":
        return "interactions"
    if section.startswith("solid"):
        return "solids"
    if section == "output":
        return None
    return "rest"


def run_case(args, name):
    prm, height, extra = CASES[name]
    work = tempfile.mkdtemp(prefix="bench-rbc-")
    dt = 1. / (40. * args.rate)
    u0 = args.rate * height / 2.
    sets = extra + [
        "Boundary conditions/Boundary condition 1/Velocity=%.10g; 0" % -u0,
        "Boundary conditions/Boundary condition 2/Velocity=%.10g; 0" % u0,
        "Time stepping/Time step=%.10g" % dt,
        "Time stepping/End time=%.10g" % (dt * args.steps),
        "Output/Write fields=false",
        "Output/Output directory=" + os.path.join(work, "output")]
    cmd = ["/usr/bin/time", "-v"]
    if args.ranks > 1:
        cmd += ["mpirun", "-np", str(args.ranks)]
    cmd += [os.path.abspath(args.ifem), os.path.join(ROOT, prm)]
    for s in sets:
        cmd += ["--set", s]
    run = subprocess.run(cmd, capture_output=True, text=True, cwd=work)
    if run.returncode != 0:
        sys.exit(run.stdout[-2000:] + run.stderr[-2000:])
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)",
                        run.stderr).group(1)) / 1024.
    with open(os.path.join(work, "output", "statistics.csv")) as f:
        rows = list(csv.DictReader(f))
    walls = [float(r["wall_time"]) for r in rows[1:]]
    steps = len(walls)
    parts = dict.fromkeys(GROUPS, 0.)
    for section, t in re.findall(
            r"^\| ([^|]+?)\s*\|\s*\d+\s*\|\s*([0-9.e+-]+)s", run.stdout, re.M):
        g = group(section.strip())
        if g:
            parts[g] += float(t)
    cells = re.search(r"(\d+) copies of 'rbc'", run.stdout)
    dofs = re.search(r"fluid \d+ cells, (\d+) DoFs", run.stdout)
    step = sum(walls) / steps
    return {"cells": int(cells.group(1)) if cells else 1,
            "dofs": int(dofs.group(1)) if dofs else 0,
            "step": step,
            "parts": {g: parts[g] / steps for g in GROUPS},
            "memory": rss}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("cases", nargs="*", default=["4", "24", "101"],
                    choices=sorted(CASES))
    ap.add_argument("--ifem", default=os.path.join(ROOT, "build", "ifem"))
    ap.add_argument("--steps", type=int, default=5)
    ap.add_argument("--ranks", type=int, default=1)
    ap.add_argument("--rate", type=float, default=3.)
    args = ap.parse_args()
    print("| cells | fluid DoFs | s/step | " + " | ".join(
        "%s s/step (%%)" % g for g in GROUPS) + " | peak memory (MB) |")
    print("|---" * (4 + len(GROUPS)) + "|")
    for name in args.cases:
        r = run_case(args, name)
        cols = ["%.3g (%.1f %%)" % (r["parts"][g], 100. * r["parts"][g] / r["step"])
                for g in GROUPS]
        print("| %d | %d | %.3g | %s | %.0f |" % (
            r["cells"], r["dofs"], r["step"], " | ".join(cols), r["memory"]),
            flush=True)


if __name__ == "__main__":
    main()
