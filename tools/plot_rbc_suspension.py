#!/usr/bin/python3
"""The effective viscosity of the red blood cell suspension against the shear
rate (doc/blood_scenes.md section 4, the paper's Fig. 13).

    tools/plot_rbc_suspension.py RESULT.csv [--mu 1.2e-3]
        [--out doc/figures/rbc_suspension_viscosity.png]
        [--data doc/data/rbc_suspension.csv]

RESULT.csv is the file the runs of tests/scenes/rbc_suspension.cc append
to (`--result`): rate, potential, mean, std, min, max, samples; the last
line per rate and potential counts. Draws mu_eff / mu (plasma mu = --mu)
over the shear rate on log axes, with and without the Morse potential, the
mean over the strain window with the sample standard deviation as error
bar and the least and largest value as a band; writes the table to --data.
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("result")
    ap.add_argument("--mu", type=float, default=1.2e-3)
    ap.add_argument("--out", default="doc/figures/rbc_suspension_viscosity.png")
    ap.add_argument("--data", default="doc/data/rbc_suspension.csv")
    args = ap.parse_args()

    curves = {True: {}, False: {}}
    with open(args.result) as f:
        for row in csv.DictReader(f):
            with_potential = row["potential"].strip() not in ("0", "false")
            curves[with_potential][float(row["rate"])] = {
                k: float(row[k]) for k in ("mean", "std", "min", "max", "samples")}

    with open(args.data, "w") as f:
        f.write("rate,potential,mu_eff_over_mu,std,min,max,samples\n")
        for p in (True, False):
            for r in sorted(curves[p]):
                c = curves[p][r]
                f.write("%g,%d,%.6g,%.3g,%.6g,%.6g,%d\n" % (
                    r, p, c["mean"] / args.mu, c["std"] / args.mu,
                    c["min"] / args.mu, c["max"] / args.mu, c["samples"]))

    fig, ax = plt.subplots(figsize=(6, 4.2))
    for p, label, colour in ((True, "with the Morse potential", "C3"),
                             (False, "hydrodynamics only", "C0")):
        rates = sorted(curves[p])
        if not rates:
            continue
        mean = [curves[p][r]["mean"] / args.mu for r in rates]
        std = [curves[p][r]["std"] / args.mu for r in rates]
        low = [curves[p][r]["min"] / args.mu for r in rates]
        high = [curves[p][r]["max"] / args.mu for r in rates]
        ax.fill_between(rates, low, high, color=colour, alpha=0.15)
        ax.errorbar(rates, mean, yerr=std, marker="o", color=colour,
                    capsize=3, label=label)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("shear rate (1/s)")
    ax.set_ylabel("mu_eff / mu_plasma")
    ax.set_title("24 RBCs at 40 %: mean over strain 2-6 (band: min-max)")
    ax.legend()
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(args.out)


if __name__ == "__main__":
    main()
