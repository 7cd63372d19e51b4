#!/usr/bin/python3
"""GMRES iterations per Newton step and wall time per step of the fluid's
preconditioners (doc/fluid.md, "Block preconditioner"), as markdown rows.

    tools/bench_preconditioners.py [--ifem build/ifem] [--ranks 1 2]
        [--preconditioners ilu amg block pcd simple] [--cases cavity dfg dt]
        [--timeout 600] [--set "Section/Entry=value" ...]

Runs `build/ifem` (with `mpirun -np R` for R > 1) on:
- cavity: prm/cavity_re100.prm (steady) at Global refinements 5, 6, 7;
- dfg: prm/dfg_2d2.prm without its refinement boxes at Global
  refinements 1, 2, 3, started from the Poiseuille inflow everywhere at
  full strength (no ramp, Re = 100 from the first step), dt = 0.01,
  10 steps;
- dt: the dfg case at refinement 2 with dt = 0.001, 0.01, 0.1, 5 steps;
- dfg_small_dt (not a default): the dfg case at refinements 1, 2, 3 with
  dt = 0.001, 5 steps, where the time term dominates convection;
- dfg3d (not a default): prm/dfg_3d1z.prm (steady, Re 20) at Global
  refinements 0, 1, 2;
- dfg3d_bdf2 (not a default): prm/dfg_3d1z.prm as BDF2 from its inflow
  profile everywhere, dt = 0.05, 5 steps, `Jacobian reuse = 0.6`, at
  Global refinements 1, 2;
- dfg_fine (not a default): the dfg case at refinements 2, 3, 4 (ML
  solves a pressure block of fewer than 2000 DoFs on its coarse level
  directly, so only levels 3 and up show the AMG of the Schur part).
Each with `Linear solver/Method = gmres` and the preconditioner named
(`Linear solver/Preconditioner`: ilu, amg, block = Cahouet-Chabard, pcd =
pressure convection-diffusion, simple = SIMPLE's C - B' diag(A)^-1 B), or
`direct` for `Linear solver/Method = direct` (the .prm's direct solver).
Prints one markdown table row per run: case, level, DoFs, preconditioner,
ranks, Newton iterations per step, GMRES iterations per Newton step
(statistics.csv linear_iterations / newton_iterations, summed over the
steps), wall time per step (statistics.csv wall_time, the mean over the
steps), and the growth of the iterations against the row one refinement
(or one dt) before. A run that exceeds the timeout or fails is a row
with its reason. Each `--set` entry is added to every run (e.g. `Linear
solver/Operator=matrix-free`, `Nonlinear solver/Residual=matrix-free`).
"""
import argparse
import csv
import os
import re
import subprocess
import sys
import tempfile

INFLOW = "4*1.5*y*(0.41-y)/0.41^2"


def cases(selected):
    """(case, level label, prm, --set entries) per run."""
    runs = []
    if "cavity" in selected:
        for level in (5, 6, 7):
            runs.append(("cavity Re 100", str(level), "prm/cavity_re100.prm",
                         ["Mesh/Global refinements=%d" % level]))
    dfg = ["Mesh/Local refinement boxes=",
           "Boundary conditions/Boundary condition 0/Velocity=%s; 0" % INFLOW,
           "Initial condition/Velocity=%s; 0" % INFLOW,
           "Output/Checkpoint interval=0", "Output/Output interval=0"]

    def dfg_levels(label, levels, dt, steps):
        for level in levels:
            runs.append((label, str(level), "prm/dfg_2d2.prm",
                         dfg + ["Mesh/Global refinements=%d" % level,
                                "Time stepping/Time step=%g" % dt,
                                "Time stepping/End time=%g" % (steps * dt)]))

    if "dfg" in selected:
        dfg_levels("DFG 2D-2, dt 0.01", (1, 2, 3), 0.01, 10)
    if "dfg3d" in selected:
        for level in (0, 1, 2):
            runs.append(("DFG 3D-1Z, steady", str(level), "prm/dfg_3d1z.prm",
                         ["Mesh/Global refinements=%d" % level,
                          "Output/Output interval=0"]))
    if "dfg3d_bdf2" in selected:
        inflow3d = "16*0.45*y*z*(0.41-y)*(0.41-z)/0.41^4; 0; 0"
        for level in (1, 2):
            runs.append(("DFG 3D-1Z, BDF2, dt 0.05", str(level),
                         "prm/dfg_3d1z.prm",
                         ["Mesh/Global refinements=%d" % level,
                          "Time stepping/Scheme=bdf2",
                          "Time stepping/Time step=0.05",
                          "Time stepping/End time=0.25",
                          "Initial condition/Velocity=" + inflow3d,
                          "Nonlinear solver/Jacobian reuse=0.6",
                          "Output/Output interval=0"]))
    if "dfg_fine" in selected:
        dfg_levels("DFG 2D-2, dt 0.01 (fine)", (2, 3, 4), 0.01, 10)
    if "dfg_small_dt" in selected:
        dfg_levels("DFG 2D-2, dt 0.001", (1, 2, 3), 0.001, 5)
    if "dt" in selected:
        for dt in (0.001, 0.01, 0.1):
            runs.append(("DFG 2D-2, level 2", "dt %g" % dt, "prm/dfg_2d2.prm",
                         dfg + ["Mesh/Global refinements=2",
                                "Time stepping/Time step=%g" % dt,
                                "Time stepping/End time=%g" % (5 * dt)]))
    return runs


def run(ifem, prm, entries, preconditioner, ranks, timeout, extra=()):
    out = tempfile.mkdtemp(prefix="bench_prec_")
    command = ([] if ranks == 1 else ["mpirun", "-np", str(ranks)])
    command += [ifem, prm]
    solver = (["Linear solver/Method=direct"] if preconditioner == "direct"
              else ["Linear solver/Method=gmres",
                    "Linear solver/Preconditioner=" + preconditioner])
    for e in entries + solver + list(extra) + ["Output/Output directory=" + out]:
        command += ["--set", e]
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMP_NUM_THREADS="1")
    try:
        p = subprocess.run(command, capture_output=True, text=True,
                           timeout=timeout, env=env)
    except subprocess.TimeoutExpired:
        return None, "timeout %d s" % timeout, command
    if p.returncode != 0:
        last = (p.stderr.strip() or p.stdout.strip()).splitlines()
        return None, "failed: " + (last[-1] if last else "?"), command
    dofs = re.search(r"(\d+) (?:fluid )?DoFs", p.stdout + p.stderr)
    with open(os.path.join(out, "statistics.csv")) as f:
        rows = list(csv.DictReader(f))
    newton = sum(float(r["newton_iterations"]) for r in rows)
    linear = sum(float(r["linear_iterations"]) for r in rows)
    walls = [float(r["wall_time"]) for r in rows]
    return {"dofs": dofs.group(1) if dofs else "?",
            "steps": len(rows),
            "newton": newton / len(rows),
            "per_newton": linear / newton if newton else 0.,
            "wall": sum(walls) / len(walls)}, "", command


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ifem", default="build/ifem")
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--preconditioners", nargs="+",
                        default=["ilu", "amg", "block", "pcd"])
    parser.add_argument("--cases", nargs="+", default=["cavity", "dfg", "dt"])
    parser.add_argument("--timeout", type=int, default=600)
    parser.add_argument("--set", action="append", default=[], dest="extra",
                        help="an entry added to every run")
    parser.add_argument("--commands", action="store_true",
                        help="print each run's command line")
    args = parser.parse_args()

    print("| case | level | DoFs | preconditioner | ranks | Newton/step "
          "| GMRES/Newton | growth | wall/step |")
    print("|---|---|---|---|---|---|---|---|---|")
    runs = cases(args.cases)
    for preconditioner in args.preconditioners:
        for ranks in args.ranks:
            previous = {}
            for case, level, prm, entries in runs:
                r, why, command = run(args.ifem, prm, entries, preconditioner,
                                      ranks, args.timeout, args.extra)
                if args.commands:
                    print(" ".join("'%s'" % c if " " in c else c
                                   for c in command), file=sys.stderr)
                if r is None:
                    print("| %s | %s | | %s | %d | | %s | | |"
                          % (case, level, preconditioner, ranks, why))
                    previous.pop(case, None)
                    sys.stdout.flush()
                    continue
                growth = ""
                if case in previous and previous[case] > 0:
                    growth = "%.2f" % (r["per_newton"] / previous[case])
                previous[case] = r["per_newton"]
                print("| %s | %s | %s | %s | %d | %.1f | %.1f | %s | %.3g s |"
                      % (case, level, r["dofs"], preconditioner, ranks,
                         r["newton"], r["per_newton"], growth, r["wall"]))
                sys.stdout.flush()


if __name__ == "__main__":
    main()
