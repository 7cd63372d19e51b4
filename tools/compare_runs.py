#!/usr/bin/python3
"""Compares the statistics.csv files of two trees of runs column by column.

    tools/compare_runs.py REFERENCE CANDIDATE [--rel 1e-10] [--abs 1e-14]

Every statistics.csv under REFERENCE (a build's tests/ directory, or a
directory of scene runs) is matched with the file at the same relative path
under CANDIDATE. A value differs when |a - b| > rel * max(|a|, |b|) + abs.
The wall time and the columns named in --skip are not compared. Prints one
line per file (the largest relative difference and its column) and exits 1
if any file is missing or differs.
"""
import argparse
import csv
import math
import os
import sys


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return [], []
    return rows[0], rows[1:]


def compare(ref, cand, rel, abs_tol, skip):
    names_a, rows_a = read(ref)
    names_b, rows_b = read(cand)
    problems = []
    if len(rows_a) != len(rows_b):
        problems.append(f"{len(rows_a)} rows against {len(rows_b)}")
    missing = [n for n in names_a if n not in names_b]
    extra = [n for n in names_b if n not in names_a]
    if missing:
        problems.append("columns missing: " + ", ".join(missing))
    if extra:
        problems.append("columns added: " + ", ".join(extra))
    worst, worst_col, worst_row = 0.0, "", -1
    index_b = {n: i for i, n in enumerate(names_b)}
    for r, (ra, rb) in enumerate(zip(rows_a, rows_b)):
        for i, name in enumerate(names_a):
            if name in skip or name not in index_b:
                continue
            j = index_b[name]
            if i >= len(ra) or j >= len(rb):
                continue
            try:
                a, b = float(ra[i]), float(rb[j])
            except ValueError:
                if ra[i] != rb[j]:
                    problems.append(f"row {r} {name}: '{ra[i]}' vs '{rb[j]}'")
                continue
            if math.isnan(a) and math.isnan(b):
                continue
            d = abs(a - b)
            scale = max(abs(a), abs(b))
            if d > rel * scale + abs_tol:
                q = d / scale if scale > 0 else math.inf
                if q > worst:
                    worst, worst_col, worst_row = q, name, r
    if worst_col:
        problems.append(
            f"largest relative difference {worst:.3e} in '{worst_col}' "
            f"(row {worst_row})")
    return problems


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("reference")
    p.add_argument("candidate")
    p.add_argument("--rel", type=float, default=1e-10)
    p.add_argument("--abs", type=float, default=1e-14)
    p.add_argument("--skip", default="wall_time",
                   help="comma-separated columns not compared")
    p.add_argument("--name", default="statistics.csv")
    args = p.parse_args()
    skip = set(s for s in args.skip.split(",") if s)
    failed = 0
    n = 0
    for root, _, files in os.walk(args.reference):
        for f in sorted(files):
            if f != args.name:
                continue
            ref = os.path.join(root, f)
            relpath = os.path.relpath(ref, args.reference)
            cand = os.path.join(args.candidate, relpath)
            n += 1
            if not os.path.exists(cand):
                print(f"MISSING {relpath}")
                failed += 1
                continue
            problems = compare(ref, cand, args.rel, args.abs, skip)
            if problems:
                failed += 1
                print(f"DIFFERS {relpath}: " + "; ".join(problems))
            else:
                print(f"same    {relpath}")
    print(f"{n} files, {failed} missing or different "
          f"(rel {args.rel:g}, abs {args.abs:g})")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
