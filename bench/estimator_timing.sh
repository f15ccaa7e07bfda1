#!/usr/bin/env bash
# Replay harness for the estimator's per-epoch solve time (issue: window size and linear solver).
# Runs rfgo_replay on the simulated urban_canyon drive and, when the shared data is there, on the UrbanNav
# TST drive (real pseudoranges, IMU synthesized from SPAN), at N = 10 and 20 keyframes with each linear
# solver, and prints the median and 99th percentile of the solve time from the status CSVs.
# Usage: bench/estimator_timing.sh [BUILD_DIR]   (after scripts/build.sh)
set -eo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-${RFGO_BUILD_DIR:-$repo/.build}}"
tools="$build/devel/lib/rfgo"
data="${RFGO_DATA:-$repo/../shared/data}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

"$tools/rfgo_sim" --scenario "$repo/config/sim/urban_canyon.yaml" --output-dir "$work/urban" >/dev/null
datasets=("urban_canyon|--obs $work/urban/urban_canyon.obs --nav $work/urban/urban_canyon.nav --imu $work/urban/imu.csv --config $repo/config/sim_drive.yaml")
tst="$data/urbannav_hk_20190428_tst"
if [[ -f "$tst/rover_ublox_m8t.obs" ]]; then
  "$tools/rfgo_sim" --reference-imu "span:$tst/ground_truth_span.csv" --output-dir "$work/tst" \
    --noise-yaml "$tst/xsens_imu_noise.yaml" --seed 1 >/dev/null
  datasets+=("urbannav_tst|--obs $tst/rover_ublox_m8t.obs --nav $tst/hksc1180.19n --nav $tst/hksc1180.19b --imu $work/tst/imu.csv --config $repo/config/urbannav_tst.yaml --start 46701 --end 47186")
else
  echo "estimator_timing: shared data not found at $data: UrbanNav TST skipped"
fi

printf "%-14s %-24s %4s %8s %12s %12s %12s\n" dataset linear_solver N epochs "median[ms]" "p90[ms]" "p99[ms]"
for entry in "${datasets[@]}"; do
  name="${entry%%|*}"; arguments="${entry#*|}"
  for solver in sparse_normal_cholesky dense_schur; do
    for window in 10 20; do
      # shellcheck disable=SC2086
      "$tools/rfgo_replay" --quiet $arguments --window "$window" --linear-solver "$solver" -o "$work/run" 2>/dev/null
      read -r epochs median p90 p99 < <(/usr/bin/python3 "$repo/bench/solve_time_stats.py" "$work/run_status.csv")
      printf "%-14s %-24s %4s %8s %12s %12s %12s\n" "$name" "$solver" "$window" "$epochs" "$median" "$p90" "$p99"
    done
  done
done
