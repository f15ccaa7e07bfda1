#!/usr/bin/env python3
"""The difference between two rfgo trajectories of the same data (e.g. two builds or two solver settings):
epochs matched by GPS time, 3D position difference from the ECEF columns. Prints one line:
matched epochs, epochs only in one file, median / p99 / max difference [m], and the epoch of the max.

Usage: bench/position_difference.py BASE.csv OTHER.csv [--limit M]   (exit 1 when max > M, default: no limit)
"""
import csv
import math
import sys


def load(path):
    with open(path) as stream:
        rows = csv.DictReader(line for line in stream if not line.startswith("#"))
        return {(int(r["gps_week"]), round(float(r["gps_tow_s"]), 3)):
                (float(r["ecef_x_m"]), float(r["ecef_y_m"]), float(r["ecef_z_m"])) for r in rows}


def percentile(values, q):
    if not values:
        return float("nan")
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * (len(ordered) - 1) + 0.5))]


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    base, other = load(argv[1]), load(argv[2])
    limit = float(argv[argv.index("--limit") + 1]) if "--limit" in argv else math.inf
    common = sorted(set(base) & set(other))
    differences = [math.dist(base[t], other[t]) for t in common]
    unmatched = len(set(base) ^ set(other))
    worst = max(range(len(common)), key=lambda i: differences[i]) if common else None
    maximum = differences[worst] if common else float("nan")
    print(f"matched {len(common)}  unmatched {unmatched}  median {percentile(differences, 0.5):.4f} m  "
          f"p99 {percentile(differences, 0.99):.4f} m  max {maximum:.4f} m"
          + (f" at TOW {common[worst][1]:.3f}" if common else ""))
    return 1 if (not common or maximum > limit or unmatched) else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
