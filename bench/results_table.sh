#!/usr/bin/env bash
# The README's results table, measured: 2D RMSE of WLS and of the estimator with every loss on UrbanNav TST
# (real pseudoranges, IMU synthesized from the SPAN reference), the simulated scenarios, and the per-epoch
# solve time at N = 20. Every figure comes from the tools (rfgo_sim, rfgo_replay, rfgo_spp, rfgo_eval) run
# here, in one run, so that a change can be measured before and after.
# Usage: bench/results_table.sh [BUILD_DIR]   (after scripts/build.sh; TST rows need ../shared/data)
set -eo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-${RFGO_BUILD_DIR:-$repo/.build}}"
tools="$build/devel/lib/rfgo"
data="${RFGO_DATA:-$repo/../shared/data}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export PATH="/usr/bin:$PATH"

# 2D RMSE [m] of one estimate from rfgo_eval's metrics.csv.
rmse() {  # rmse REFERENCE ESTIMATE [rfgo_eval options...]
  local reference="$1" estimate="$2"; shift 2
  rm -rf "$work/eval"
  "$tools/rfgo_eval" --reference "$reference" --estimate "x=$estimate" --output-dir "$work/eval" "$@" >/dev/null
  /usr/bin/python3 - "$work/eval/metrics.csv" <<'PY'
import csv, sys
row = next(csv.DictReader(open(sys.argv[1])))
key = "rmse_2d_m"
print(f"{float(row[key]):.2f}")
PY
}

# Median and p99 solve time [ms] of the fused epochs of a replay's status CSV.
solve_times() {
  local epochs median p90 p99 _
  read -r epochs median p90 p99 _ < <(/usr/bin/python3 "$repo/bench/solve_time_stats.py" "$1")
  echo "$median / $p99"
}

# Fraction [%] of the epochs of a status CSV that are fused (valid, not GNSS-only).
fused_percent() {
  /usr/bin/python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
fused = sum(1 for r in rows if r["valid"] == "1" and r["gnss_only"] == "0")
print(f"{100.0 * fused / max(1, len(rows)):.1f}")
PY
}

printf "| data | method | 2D RMSE [m] | solve median / p99 [ms] |\n| --- | --- | --- | --- |\n"

tst="$data/urbannav_hk_20190428_tst"
if [[ -f "$tst/rover_ublox_m8t.obs" && -z "${RFGO_RESULTS_SIM_ONLY:-}" ]]; then
  "$tools/rfgo_sim" --reference-imu "span:$tst/ground_truth_span.csv" --output-dir "$work/tst" \
    --noise-yaml "$tst/xsens_imu_noise.yaml" --seed 1 >/dev/null
  span="span:$tst/ground_truth_span.csv"
  nav=(--nav "$tst/hksc1180.19n" --nav "$tst/hksc1180.19b")
  "$tools/rfgo_spp" "$tst/rover_ublox_m8t.obs" "$tst/hksc1180.19n" "$tst/hksc1180.19b" -s GC -q -o "$work/tst_wls.pos" \
    ${RFGO_SPP_ARGS:-} >/dev/null 2>&1
  printf "| UrbanNav TST | WLS (rfgo_spp) | %s | |\n" "$(rmse "$span" "pos:$work/tst_wls.pos")"
  # huber/cauchy/tukey at the configuration's scale (1.2 sigma, as Barron); tukey_4.685 at its 95 %-efficiency constant.
  for method in l2 huber cauchy tukey tukey_4.685 barron adaptive; do
    extra=(--loss "$method")
    [[ $method == adaptive ]] && extra=(--adaptive)
    [[ $method == tukey_4.685 ]] && extra=(--loss tukey --scale 4.685)
    "$tools/rfgo_replay" --quiet --obs "$tst/rover_ublox_m8t.obs" "${nav[@]}" --imu "$work/tst/imu.csv" \
      --config "$repo/config/urbannav_tst.yaml" --start 46701 --end 47186 "${extra[@]}" -o "$work/tst_$method" 2>/dev/null
    printf "| UrbanNav TST | %s | %s | %s |\n" "$method" "$(rmse "$span" "rfgo:$work/tst_$method.csv")" \
      "$(solve_times "$work/tst_${method}_status.csv")"
  done
elif [[ -z "${RFGO_RESULTS_SIM_ONLY:-}" ]]; then
  echo "results_table: shared data not found at $data: UrbanNav TST skipped" >&2
fi

for scenario in urban_canyon open_sky tunnel_outage; do
  "$tools/rfgo_sim" --scenario "$repo/config/sim/$scenario.yaml" --output-dir "$work/$scenario" >/dev/null
  truth="rfgo:$work/$scenario/ground_truth.csv"
  inputs=(--obs "$work/$scenario/$scenario.obs" --nav "$work/$scenario/$scenario.nav" --imu "$work/$scenario/imu.csv"
          --config "$repo/config/sim_drive.yaml")
  losses=(barron)
  [[ $scenario == urban_canyon ]] && losses=(l2 barron)
  # The first ground-truth time of week at which the vehicle moves faster than 1 m/s.
  first_motion=$(/usr/bin/python3 - "$work/$scenario/ground_truth.csv" <<'PY'
import csv, sys, math
rows = list(csv.DictReader(line for line in open(sys.argv[1]) if not line.startswith("#")))
moving = (r for r in rows if math.hypot(float(r["vel_east_m_per_s"]), float(r["vel_north_m_per_s"])) > 1.0)
print(next(moving, rows[-1])["gps_tow_s"])
PY
)
  for loss in "${losses[@]}"; do
    "$tools/rfgo_replay" --quiet "${inputs[@]}" --loss "$loss" -o "$work/${scenario}_$loss" 2>/dev/null
    whole=$(rmse "$truth" "rfgo:$work/${scenario}_$loss.csv" --reference-step 1)
    moving=$(rmse "$truth" "rfgo:$work/${scenario}_$loss.csv" --reference-step 1 --start-tow "$first_motion")
    printf "| sim %s | %s (fused %s %% of epochs) | %s (from the first motion: %s) | %s |\n" "$scenario" "$loss" \
      "$(fused_percent "$work/${scenario}_${loss}_status.csv")" "$whole" "$moving" \
      "$(solve_times "$work/${scenario}_${loss}_status.csv")"
  done
done
