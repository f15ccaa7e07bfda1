#!/usr/bin/env python3
"""Solve-time distribution of the fused (RUNNING/DEGRADED) epochs of an rfgo_replay status CSV.

Usage: solve_time_stats.py STATUS_CSV
Prints "EPOCHS MEDIAN_MS P90_MS P99_MS" (nan without fused epochs); the bench scripts format it.
"""
import csv
import sys

rows = [r for r in csv.DictReader(open(sys.argv[1]))
        if r["state"] in ("running", "degraded") and float(r["solve_time_s"]) > 0]
times = sorted(1e3 * float(r["solve_time_s"]) for r in rows)


def pick(q):
    return times[min(len(times) - 1, int(q * len(times)))] if times else float("nan")


print(f"{len(times)} {pick(0.5):.2f} {pick(0.9):.2f} {pick(0.99):.2f}")
