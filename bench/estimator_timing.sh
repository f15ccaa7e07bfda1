#!/usr/bin/env bash
# Replay harness for the estimator's per-epoch solve time (issue: window size and linear solver).
# Runs rfgo_replay on the simulated urban_canyon drive and, when the shared data is there, on the UrbanNav
# TST drive (real pseudoranges, IMU synthesized from SPAN), at N = 10 and 20 keyframes with each linear
# solver, and prints the solve-time distribution (median, p90, p99 of the fused epochs, from the status CSVs)
# and the replay throughput: seconds of data (first to last output) per second of wall time of the whole
# rfgo_replay run (reading, solving, writing). Columns: median iterations; the solve (Ceres) median, p90, p99;
# the covariance median ("-": a build whose solve time included it); the total per epoch (solve + covariance)
# median and p99; for other builds, their positions' median / max 3D distance from this build's. Every figure of one invocation comes from the same machine
# state: compare configurations (e.g. before/after a change: RFGO_TIMING_TOOLS=old/devel/lib/rfgo) as
# medians and ratios of one run.
# Usage: bench/estimator_timing.sh [BUILD_DIR]   (after scripts/build.sh)
#   RFGO_TIMING_SOLVERS="dense_schur"   linear solvers to run (default: sparse_normal_cholesky dense_schur)
#   RFGO_TIMING_WINDOWS="10 20"         window sizes (default: 10 20)
#   RFGO_TIMING_TOOLS=DIR               other rfgo_replay builds to time in the same run (space-separated)
#   RFGO_TIMING_VARIANT="YAML"          also run this build with YAML appended to each dataset's configuration
#                                       (label "variant"), e.g. "carrier_phase: {enabled: true}"
set -eo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-${RFGO_BUILD_DIR:-$repo/.build}}"
tools="$build/devel/lib/rfgo"
solvers="${RFGO_TIMING_SOLVERS:-sparse_normal_cholesky dense_schur}"
windows="${RFGO_TIMING_WINDOWS:-10 20}"
replays=("$tools")
for extra in ${RFGO_TIMING_TOOLS:-}; do replays+=("$extra"); done
variant="${RFGO_TIMING_VARIANT:-}"
[[ -n "$variant" ]] && replays+=("$tools")  # the last entry: this build with the variant configuration
data="${RFGO_DATA:-$repo/../shared/data}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
ln -s "$repo/config/sim" "$work/sim"  # the variant configurations' relative includes
# The arguments with the variant configuration: the dataset's YAML with RFGO_TIMING_VARIANT appended.
variantArguments() {
  local config="${1#*--config }"; config="${config%% *}"
  local copy="$work/variant_$(basename "$config")"
  { cat "$config"; printf '\n%s\n' "$variant"; } >"$copy"
  echo "${1/--config $config/--config $copy}"
}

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

printf "%-14s %-22s %3s %-7s %6s %5s %12s %9s %9s %9s %12s %10s %11s %s\n" dataset linear_solver N build epochs iter \
  "solve[ms]" "p90[ms]" "p99[ms]" "cov[ms]" "total[ms]" "p99[ms]" "throughput" "vs this"
for entry in "${datasets[@]}"; do
  name="${entry%%|*}"; arguments="${entry#*|}"
  for solver in $solvers; do
    for window in $windows; do
      for index in "${!replays[@]}"; do
        label="build$index"; [[ $index == 0 ]] && label="this"
        run_arguments="$arguments"
        if [[ -n "$variant" && $index == $(( ${#replays[@]} - 1 )) ]]; then
          label="variant"; run_arguments="$(variantArguments "$arguments")"
        fi
        start_ns=$(date +%s%N)
        # shellcheck disable=SC2086
        "${replays[$index]}/rfgo_replay" --quiet $run_arguments --window "$window" --linear-solver "$solver" \
          -o "$work/run$index" 2>/dev/null
        wall_s=$(( $(date +%s%N) - start_ns ))
        read -r epochs median p90 p99 covariance total total_p99 iterations < <(/usr/bin/python3 \
          "$repo/bench/solve_time_stats.py" "$work/run${index}_status.csv")
        throughput=$(/usr/bin/python3 -c "
import csv, sys
rows = list(csv.DictReader(open('$work/run${index}_status.csv')))
span = float(rows[-1]['gps_tow_s']) - float(rows[0]['gps_tow_s']) if rows else 0.0
print(f'{span / ($wall_s * 1e-9):.1f}x')")
        # Other builds: how far their positions are from this build's (median / max 3D) [m].
        difference="-"
        if [[ $index != 0 ]]; then
          difference=$(/usr/bin/python3 "$repo/bench/position_difference.py" "$work/run0.csv" "$work/run$index.csv" |
            sed -n 's/.*median \([0-9.]*\) m.*max \([0-9.]*\) m.*/\1 \/ \2 m/p' || true)
        fi
        printf "%-14s %-22s %3s %-7s %6s %5s %12s %9s %9s %9s %12s %10s %11s %s\n" "$name" "$solver" "$window" "$label" \
          "$epochs" "$iterations" "$median" "$p90" "$p99" "$covariance" "$total" "$total_p99" "$throughput" "$difference"
      done
    done
  done
done
