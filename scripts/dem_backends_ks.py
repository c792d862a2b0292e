#!/usr/bin/env python3
"""Compares two collision logs of the same device (dem.device and dem_lammps.device, issue 19
part 4; docs/dem_lammps.md): per pair type, the collision counts (their difference in units of
the Poisson noise sqrt(N1 + N2)) and the two-sample Kolmogorov-Smirnov statistic D and its
p-value for the impact normal velocity and the peak normal force.

The p-value is the asymptotic Kolmogorov distribution with Stephens's small-sample correction
(Numerical Recipes, 3rd ed., sec. 14.3.3): p = Q_KS((sqrt(n_e) + 0.12 + 0.11/sqrt(n_e)) D),
n_e = n1 n2 / (n1 + n2), Q_KS(x) = 2 sum_{j>=1} (-1)^(j-1) exp(-2 j^2 x^2). Collisions in one
bed are not independent draws (a sphere collides many times), so p overstates the evidence of a
difference; D is the plainer number.

Usage: dem_backends_ks.py A.csv B.csv [--min-rows N] [--require-p P]
  --require-p: exit 1 when a compared distribution's p is below P (a check, for the tests)
Reads the CSV that io.write_csv writes of a collisions table (header cells name[unit]).
"""
import argparse
import csv
import math
import sys


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return {}
    col = {k.split("[")[0]: k for k in rows[0]}
    missing = [c for c in ("pair", "normal_velocity", "max_normal_force") if c not in col]
    if missing:
        sys.exit(f"dem_backends_ks: {path}: no column {', '.join(missing)} (a collisions table "
                 "written by io.write_csv)")
    out = {}
    for line, r in enumerate(rows, start=2):
        try:
            v, f = float(r[col["normal_velocity"]]), float(r[col["max_normal_force"]])
        except (TypeError, ValueError):
            sys.exit(f"dem_backends_ks: {path}:{line}: normal_velocity or max_normal_force is "
                     "not a number")
        out.setdefault(r[col["pair"]], []).append((v, f))
    return out


def q_ks(x):
    if x < 0.2:
        return 1.0
    return max(0.0, min(1.0, 2.0 * sum((-1) ** (j - 1) * math.exp(-2.0 * j * j * x * x)
                                       for j in range(1, 101))))


def ks(a, b):
    a, b = sorted(a), sorted(b)
    i = j = 0
    d = 0.0
    while i < len(a) and j < len(b):
        x = min(a[i], b[j])
        while i < len(a) and a[i] <= x:
            i += 1
        while j < len(b) and b[j] <= x:
            j += 1
        d = max(d, abs(i / len(a) - j / len(b)))
    ne = len(a) * len(b) / (len(a) + len(b))
    return d, q_ks((math.sqrt(ne) + 0.12 + 0.11 / math.sqrt(ne)) * d)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--min-rows", type=int, default=20,
                    help="pair types with fewer collisions in either log are listed, not tested")
    ap.add_argument("--require-p", type=float, default=None)
    args = ap.parse_args()
    A, B = read(args.a), read(args.b)
    worst = 1.0
    print("| pair | N (A) | N (B) | (N_A - N_B) / sqrt(N_A + N_B) | D impact speed | p | "
          "D peak force | p |")
    print("|---|---|---|---|---|---|---|---|")
    for pair in sorted(set(A) | set(B)):
        a, b = A.get(pair, []), B.get(pair, [])
        z = (len(a) - len(b)) / math.sqrt(len(a) + len(b)) if a or b else 0.0
        if min(len(a), len(b)) < args.min_rows:
            print(f"| {pair} | {len(a)} | {len(b)} | {z:+.2f} | (too few) | | | |")
            continue
        dv, pv = ks([x[0] for x in a], [x[0] for x in b])
        df, pf = ks([x[1] for x in a], [x[1] for x in b])
        worst = min(worst, pv, pf)
        print(f"| {pair} | {len(a)} | {len(b)} | {z:+.2f} | {dv:.3f} | {pv:.3g} | {df:.3f} | "
              f"{pf:.3g} |")
    if args.require_p is not None and worst < args.require_p:
        print(f"dem_backends_ks: a distribution differs (p = {worst:.3g} < {args.require_p})",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
