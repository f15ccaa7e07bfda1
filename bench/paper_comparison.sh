#!/usr/bin/env bash
# The paper's comparison (docs/benchmark.md), in one run: rfgo_benchmark on UrbanNav TST (real pseudoranges,
# IMU synthesized from the SPAN reference), the simulated urban_canyon and the Boulder walk (real IMU), and,
# with --grid, the §V-B grid search on TST. Reports go to OUT (default .benchmark/): OUT/<dataset>/report.md.
# Usage: bench/paper_comparison.sh [OUT] [--grid]     (after scripts/build.sh; TST and walk need ../shared/data)
set -eo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$repo/.benchmark}"
tools="${RFGO_BUILD_DIR:-$repo/.build}/devel/lib/rfgo"
data="${RFGO_DATA:-$repo/../shared/data}"
export PATH="/usr/bin:$PATH"
mkdir -p "$out"

tst="$data/urbannav_hk_20190428_tst"
if [[ -f "$tst/rover_ublox_m8t.obs" ]]; then
  "$tools/rfgo_sim" --reference-imu "span:$tst/ground_truth_span.csv" --output-dir "$out/tst_imu" \
    --noise-yaml "$tst/xsens_imu_noise.yaml" --seed 1 >/dev/null
  tst_inputs=(--obs "$tst/rover_ublox_m8t.obs" --nav "$tst/hksc1180.19n" --nav "$tst/hksc1180.19b" --imu "$out/tst_imu/imu.csv"
              --reference "span:$tst/ground_truth_span.csv" --config "$repo/config/urbannav_tst.yaml")
  nice -n 10 "$tools/rfgo_benchmark" "${tst_inputs[@]}" --start-tow 46701 --end-tow 47186 --output-dir "$out/tst" \
    --title "UrbanNav HK TST" --quiet --data-description "UrbanNav HK 2019-04-28 TST: real u-blox M8T GPS+BeiDou \
pseudoranges and Dopplers; the IMU is SYNTHESIZED from the SPAN reference (rfgo_sim --reference-imu, Xsens MTi-10 noise, \
seed 1): the dataset has no IMU"
  if [[ "${2:-}" == --grid ]]; then
    # 340 runs of the whole reference span at N = 20, both cores, niced: about 50 minutes (docs/benchmark.md).
    nice -n 10 "$tools/rfgo_benchmark" "${tst_inputs[@]}" --start-tow 46701 --end-tow 47186 --window 20 --grid-search \
      --threads 2 --output-dir "$out/tst_grid" --title "UrbanNav HK TST, TOW 46701-47186, N = 20"
  fi
else
  echo "paper_comparison: $tst not found: TST skipped" >&2
fi

nice -n 10 "$tools/rfgo_benchmark" --scenario "$repo/config/sim/urban_canyon.yaml" --config "$repo/config/sim_drive.yaml" \
  --output-dir "$out/urban_canyon" --title "simulated urban_canyon" --quiet \
  --data-description "rfgo_sim urban_canyon (25 % NLOS by reflection geometry, MEMS IMU), ground truth at 10 Hz scored on the 1 s grid"

walk="$data/walk_20250828_boulder"
if [[ -f "$walk/rover.ubx" ]]; then
  # Every satellite of rover.ubx (GPS LNAV + CNAV, Galileo, BeiDou: 19 per epoch), as config/walk_boulder.yaml
  # is tuned for; convbin's rover.obs/rover.nav hold ephemerides for 4 satellites only (docs/gnss_ubx.md).
  nice -n 10 "$tools/rfgo_benchmark" --ubx "$walk/rover.ubx" --imu "$walk/imu.csv" \
    --reference "pos:$walk/reference_rtk.pos" --remove-mean-offset --config "$repo/config/walk_boulder.yaml" \
    --output-dir "$out/walk" --title "Boulder walk" --quiet --data-description "walk_20250828_boulder: hand-held u-blox \
log rover.ubx decoded by rfgo (GPS LNAV + CNAV, Galileo, BeiDou at 4 Hz, 19 satellites per epoch), REAL IMU at \
~150 Hz; reference: the receiver's own RTK solution, scored after removing each method's mean ENU offset (the reference \
has a constant datum offset, data README). RTKLIB SPP needs RINEX and is left out."
else
  echo "paper_comparison: $walk not found: walk skipped" >&2
fi
