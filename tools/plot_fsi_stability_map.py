#!/usr/bin/python3
"""Stability map of the IFEM coupling variants (doc/fsi.md, "Stability map").

Runs prm/disc_in_cavity.prm on a coarse mesh (16x16 fluid, disc 320 cells,
T = 0.5) for rho_s/rho_f in {0.1, 1, 10, 100}, shear modulus G in {0.1, 1,
10, 100} and dt in {0.005, 0.01, 0.02}, and prints a markdown table per
scheme. Usage:
    tools/plot_fsi_stability_map.py BUILD/ifem SCHEME [SCHEME ...]
Entries: S ran to T with |dV/V| < 1 %; S* ran to T, |dV/V| >= 1 %; F-v a
node faster than 10; F-J an inverted element; F-it sub-iterations did not
converge; F-N a fluid Newton failure. (n) = most coupling iterations.
"""
import csv, os, subprocess, sys, tempfile

ifem = sys.argv[1]
schemes = sys.argv[2:] or ["explicit", "semi-implicit", "subiterated"]
prm = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "prm",
                   "disc_in_cavity.prm")
rhos = ["0.1", "1", "10", "100"]
Gs = ["0.1", "1", "10", "100"]
dts = ["0.005", "0.01", "0.02"]


def run(scheme, rho, G, dt):
    out = tempfile.mkdtemp(prefix="fsimap")
    args = [ifem, prm, "--set", "Mesh/Global refinements=4",
            "--set", "disc/Mesh/Global refinements=2",
            "--set", "Time stepping/End time=0.5",
            "--set", "Time stepping/Time step=" + dt,
            "--set", "Output/Write fields=false",
            "--set", "Output/Output directory=" + out,
            "--set", "FSI/Maximum velocity=10",
            "--set", "FSI/Position update=euler",
            "--set", "FSI/Coupling scheme=" + scheme,
            "--set", "disc/Solid/Density=" + rho,
            "--set", "disc/Solid/Shear modulus=" + G]
    if scheme == "subiterated":
        args += ["--set", "FSI/Max sub-iterations=" +
                 ("200" if rho == "100" else "50")]
    p = subprocess.run(args, capture_output=True, text=True)
    rows = list(csv.DictReader(open(os.path.join(out, "statistics.csv"))))
    its = max(int(float(r["coupling_iterations"])) for r in rows)
    dv = max(abs(float(r["disc_volume_change"])) for r in rows)
    msg = p.stdout + p.stderr
    if p.returncode == 0:
        e = "S" if dv < 0.01 else "S*"
    elif "faster than" in msg or "blown up" in msg:
        e = "F-v"
    elif "inverts" in msg or "J <= 0" in msg or "inverted" in msg:
        e = "F-J"
    elif "sub-iterations did not converge" in msg:
        e = "F-it"
    elif "Newton" in msg:
        e = "F-N"
    else:
        e = "F(" + str(p.returncode) + ")"
    if scheme == "subiterated":
        e += " (%d)" % its
    return e


for scheme in schemes:
    print("\n%s (entries: dt = %s)\n" % (scheme, " / ".join(dts)))
    print("| rho_s/rho_f | " + " | ".join("G = " + g for g in Gs) + " |")
    print("|---|" + "---|" * len(Gs))
    for rho in rhos:
        cells = [" / ".join(run(scheme, rho, G, dt) for dt in dts) for G in Gs]
        print("| " + rho + " | " + " | ".join(cells) + " |", flush=True)
