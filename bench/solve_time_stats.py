#!/usr/bin/env python3
"""Per-epoch time distribution of the fused (RUNNING/DEGRADED) epochs of an rfgo_replay status CSV.

Usage: solve_time_stats.py STATUS_CSV
Prints "EPOCHS SOLVE_MEDIAN_MS SOLVE_P90_MS SOLVE_P99_MS COVARIANCE_MEDIAN_MS TOTAL_MEDIAN_MS TOTAL_P99_MS
MEDIAN_ITERATIONS" (nan without fused epochs); the bench scripts format it. TOTAL is solve + covariance, the
estimator's time per epoch. Status files of builds before the covariance_time_s column counted the covariance
inside solve_time_s: for them the solve and the total are that figure and the covariance is "-".
"""
import csv
import statistics
import sys

rows = [r for r in csv.DictReader(open(sys.argv[1]))
        if r["state"] in ("running", "degraded") and float(r["solve_time_s"]) > 0]
split = bool(rows) and "covariance_time_s" in rows[0]
solve = sorted(1e3 * float(r["solve_time_s"]) for r in rows)
covariance = sorted(1e3 * float(r["covariance_time_s"]) for r in rows) if split else []
total = sorted(1e3 * (float(r["solve_time_s"]) + (float(r["covariance_time_s"]) if split else 0.0)) for r in rows)


def pick(times, q):
    return f"{times[min(len(times) - 1, int(q * len(times)))]:.2f}" if times else "nan"


iterations = statistics.median(int(r["iterations"]) for r in rows) if rows else float("nan")
print(f"{len(solve)} {pick(solve, 0.5)} {pick(solve, 0.9)} {pick(solve, 0.99)} {pick(covariance, 0.5) if split else '-'} "
      f"{pick(total, 0.5)} {pick(total, 0.99)} {iterations:g}")
