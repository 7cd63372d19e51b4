#!/usr/bin/python3
"""Stability maps of the IFEM coupling variants (doc/fsi.md, "Stability map").

Two cases, each over rho_s/rho_f in {0.1, 1, 10, 100}, three or four shear
moduli and three time steps:

disc: prm/disc_in_cavity.prm on a coarse mesh (16x16 fluid, disc 320 cells,
      T = 0.5), G in {0.1, 1, 10, 100}, dt in {0.005, 0.01, 0.02};
flag: tests/fsi/stability_flag.prm: prm/turek_hron_fsi1.prm at fluid
      level 1 (3960 DoFs, the flag 35x2 Q2 cells), the channel at rest, the flag released from a bent shape
      (tip 0.02 up, Euler-Bernoulli kinematics u = (-(y - 0.2) w'(x), w(x)),
      w = 0.02 ((x - 0.25)/0.35)^2), 50 steps of dt in {1e-4, 1e-3, 1e-2},
      G in {50, 500, 5000}. Units scaled by 1000: rho_f = 1, mu_f = 1e-3
      (nu_f = 1e-3 as in the benchmark), rho_s = ratio, so G = 500 is the
      benchmark's 0.5e6 Pa at rho_f = 1000 (the same dimensionless problem;
      the fluid's direct solver is ~7x faster in these units).

Usage:
    tools/plot_fsi_stability_map.py BUILD/ifem SCHEME [SCHEME ...]
    tools/plot_fsi_stability_map.py --case flag --csv FILE BUILD/ifem SCHEME...
    tools/plot_fsi_stability_map.py --plot OUT.png CSV|CASE:TABLES.md ...
The first two print a markdown table per scheme (and append one line per
run to FILE: case, scheme, ratio, G, dt, entry, steps run, most coupling
iterations, max |dV/V|, max E/E0, last message); --plot draws one panel per
(case, scheme) found in the CSV files or in markdown files of the printed
tables (given as disc:FILE.md).
Entries: S ran to the end with |dV/V| < 1 % (flag: and the flag's kinetic +
strain energy never above 1.1 times the initial strain energy: nothing
feeds the flag energy, so more is the scheme's); S* ran to the end but
failed that; F-v a node faster than FSI/Maximum velocity (disc 10, flag
50); F-J an inverted element; F-it sub-iterations did not converge; F-N a
fluid Newton failure. (n) = most coupling iterations (subiterated); flag:
F-x:N = stopped in step N.
"""
import csv, os, re, subprocess, sys, tempfile

here = os.path.dirname(os.path.abspath(__file__))
cases = {
    "disc": dict(prm="disc_in_cavity.prm", solid="disc",
                 rhos=["0.1", "1", "10", "100"],
                 Gs=["0.1", "1", "10", "100"],
                 dts=["0.005", "0.01", "0.02"]),
    "flag": dict(prm="../tests/fsi/stability_flag.prm", solid="flag",
                 rhos=["0.1", "1", "10", "100"],
                 Gs=["50", "500", "5000"],
                 dts=["1e-4", "1e-3", "1e-2"]),
}
flag_steps = 50


def args_for(case, scheme, rho, G, dt, out):
    c = cases[case]
    s = c["solid"]
    a = ["--set", "Time stepping/Time step=" + dt,
         "--set", "Output/Write fields=false",
         "--set", "Output/Output directory=" + out,
         "--set", "FSI/Coupling scheme=" + scheme,
         "--set", s + "/Solid/Density=" + rho,
         "--set", s + "/Solid/Shear modulus=" + G]
    if case == "disc":
        a += ["--set", "Mesh/Global refinements=4",
              "--set", "disc/Mesh/Global refinements=2",
              "--set", "Time stepping/End time=0.5",
              "--set", "FSI/Maximum velocity=10",
              "--set", "FSI/Position update=euler"]
        if scheme == "subiterated":
            a += ["--set", "FSI/Max sub-iterations=" +
                  ("200" if rho == "100" else "50")]
    else:
        a += ["--set", "Time stepping/End time=%.10g" %
              (flag_steps * float(dt))]
    return a


def run(ifem, case, scheme, rho, G, dt, writer):
    c = cases[case]
    out = tempfile.mkdtemp(prefix="fsimap")
    prm = os.path.join(here, "..", "prm", c["prm"])
    p = subprocess.run([ifem, prm] + args_for(case, scheme, rho, G, dt, out),
                       capture_output=True, text=True)
    s = c["solid"]
    try:
        rows = list(csv.DictReader(open(os.path.join(out, "statistics.csv"))))
    except OSError:
        rows = []
    its = max([int(float(r["coupling_iterations"])) for r in rows] or [0])
    dv = max([abs(float(r[s + "_volume_change"])) for r in rows] or [0])
    e0 = float(rows[0][s + "_strain_energy"]) if rows else 0
    if e0 > 0:
        er = max((float(r[s + "_kinetic_energy"]) +
                  float(r[s + "_strain_energy"])) / e0 for r in rows)
    else:
        er = 0
    msg = p.stdout + p.stderr
    if p.returncode == 0:
        e = "S" if dv < 0.01 and (case == "disc" or er <= 1.1) else "S*"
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
    stop = [l for l in msg.splitlines() if "run stopped" in l]
    if writer:
        writer.writerow([case, scheme, rho, G, dt, e, max(len(rows) - 1, 0),
                         its, "%.3g" % dv, "%.3g" % er,
                         stop[0][:300] if stop else ""])
    return label(case, scheme, e, its, stop[0] if stop else "")


def label(case, scheme, e, its, stop):
    """The table entry: E, E (n) for a sub-iterated run, E:N for a flag run
    that stopped in step N."""
    m = re.search(r"fsi: step ([0-9]+)", stop)
    if case == "flag" and m and e.startswith("F"):
        return e + ":" + m.group(1)
    if scheme == "subiterated" and not e.startswith("F"):
        return e + " (%d)" % its
    return e


def make_maps(argv):
    case, csvfile = "disc", None
    while argv and argv[0].startswith("--"):
        if argv[0] == "--case":
            case = argv[1]
        elif argv[0] == "--csv":
            csvfile = argv[1]
        argv = argv[2:]
    ifem = argv[0]
    schemes = argv[1:] or ["explicit", "semi-implicit", "subiterated"]
    c = cases[case]
    f = open(csvfile, "a", newline="") if csvfile else None
    writer = csv.writer(f) if f else None
    for scheme in schemes:
        print("\n%s (entries: dt = %s)\n" % (scheme, " / ".join(c["dts"])))
        print("| rho_s/rho_f | " + " | ".join("G = " + g for g in c["Gs"])
              + " |")
        print("|---|" + "---|" * len(c["Gs"]))
        for rho in c["rhos"]:
            cells = [" / ".join(run(ifem, case, scheme, rho, G, dt, writer)
                                for dt in c["dts"]) for G in c["Gs"]]
            print("| " + rho + " | " + " | ".join(cells) + " |", flush=True)
            if f:
                f.flush()


def plot(out, files):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch, Rectangle
    colours = {"S": "#4daf4a", "S*": "#ffff99", "F-v": "#e41a1c",
               "F-J": "#984ea3", "F-it": "#ff7f00", "F-N": "#377eb8"}
    res = {}
    for fn in files:
        if ":" in fn:  # CASE:FILE.md, tables as printed by make_maps
            case, fn = fn.split(":", 1)
            c, scheme = cases[case], None
            for line in open(fn):
                w = line.split()
                if len(w) > 2 and w[1] == "(entries:":
                    scheme = w[0]
                elif scheme and line.startswith("| ") and \
                        line.split("|")[1].strip() in c["rhos"]:
                    cells = [x.strip() for x in line.split("|")[1:-1]]
                    for G, cell in zip(c["Gs"], cells[1:]):
                        for dt, e in zip(c["dts"], cell.split(" / ")):
                            res[(case, scheme, cells[0], G, dt)] = \
                                e.split()[0].split(":")[0] if e.split() \
                                else ""
            continue
        for r in csv.reader(open(fn)):
            res[(r[0], r[1], r[2], r[3], r[4])] = r[5]
    panels = []
    for case in ["disc", "flag"]:
        for scheme in ["explicit", "semi-implicit", "subiterated",
                       "implicit"]:
            if any(k[0] == case and k[1] == scheme for k in res):
                panels.append((case, scheme))
    ncol = 4
    nrow = (len(panels) + ncol - 1) // ncol
    fig, axes = plt.subplots(nrow, ncol, figsize=(3.2 * ncol, 2.9 * nrow),
                             squeeze=False)
    for ax in axes.flat:
        ax.set_axis_off()
    for ax, (case, scheme) in zip(axes.flat, panels):
        c = cases[case]
        ax.set_axis_on()
        nd = len(c["dts"])
        for i, rho in enumerate(c["rhos"]):
            for j, G in enumerate(c["Gs"]):
                for k, dt in enumerate(c["dts"]):
                    e = res.get((case, scheme, rho, G, dt))
                    col = colours.get(e, "#dddddd")
                    ax.add_patch(Rectangle((j + k / nd, i), 1 / nd, 1,
                                           facecolor=col, edgecolor="grey",
                                           linewidth=0.3))
        for j in range(len(c["Gs"]) + 1):
            ax.axvline(j, color="black", linewidth=1)
        for i in range(len(c["rhos"]) + 1):
            ax.axhline(i, color="black", linewidth=1)
        ax.set_xlim(0, len(c["Gs"]))
        ax.set_ylim(0, len(c["rhos"]))
        ax.set_xticks([j + 0.5 for j in range(len(c["Gs"]))])
        ax.set_xticklabels(c["Gs"], fontsize=8)
        ax.set_yticks([i + 0.5 for i in range(len(c["rhos"]))])
        ax.set_yticklabels(c["rhos"], fontsize=8)
        ax.set_xlabel("G (each cell: dt = %s)" % ", ".join(c["dts"]),
                      fontsize=7)
        ax.set_ylabel("rho_s / rho_f", fontsize=8)
        ax.set_title("%s: %s" % (case, scheme), fontsize=9)
    fig.legend(handles=[Patch(facecolor=v, edgecolor="grey", label=k)
                        for k, v in colours.items()]
               + [Patch(facecolor="#dddddd", edgecolor="grey",
                        label="not run")],
               loc="lower center", ncol=len(colours) + 1, fontsize=8)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    fig.savefig(out, dpi=80)


if __name__ == "__main__":
    if len(sys.argv) > 2 and sys.argv[1] == "--plot":
        plot(sys.argv[2], sys.argv[3:])
    else:
        make_maps(sys.argv[1:])
