#!/bin/bash
# Live rate of rfgo_node: the simulated urban drive (config/sim/urban_canyon.yaml) with a 400 Hz IMU and
# 10 Hz GNSS, written to a bag and played at 1x (rosbag play --clock, use_sim_time) to rfgo_node; a
# listener prints IMU samples accepted and dropped, the odometry/imu rate and the epoch-to-odometry
# latency median / p99 (bench/node_live_rate.py).
# Usage: bench/node_live_rate.sh [seconds of the drive to play, default 150]
set -euo pipefail
export PATH=/usr/bin:$PATH
here=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-150}
build="${RFGO_BUILD_DIR:-$here/.build}"
set +u; source "$build/devel/setup.bash"; set -u
tools="$build/devel/lib/rfgo"
work=$(mktemp -d /tmp/rfgo_live_rate.XXXXXX)
trap 'kill $(jobs -p) 2>/dev/null || true; wait 2>/dev/null || true; rm -rf "$work"' EXIT
sed -e 's/^  rate_hz: 100$/  rate_hz: 400/' -e 's/^  rate_hz: 1$/  rate_hz: 10/' \
    -e "s|noise_yaml: imu_noise_mems.yaml|noise_yaml: $here/config/sim/imu_noise_mems.yaml|" \
    "$here/config/sim/urban_canyon.yaml" > "$work/urban_400_10.yaml"
grep -q "rate_hz: 400" "$work/urban_400_10.yaml" && grep -q "rate_hz: 10$" "$work/urban_400_10.yaml"
nice -n 10 "$tools/rfgo_sim" --scenario "$work/urban_400_10.yaml" --output-dir "$work/sim" > "$work/sim.log"
"$tools/rfgo_make_bag" --obs "$work/sim/urban_canyon.obs" --nav "$work/sim/urban_canyon.nav" \
    --imu "$work/sim/imu.csv" -o "$work/drive.bag" > "$work/bag.log"
export ROS_MASTER_URI=http://localhost:11391 ROS_LOG_DIR="$work/log"
roscore -p 11391 > "$work/roscore.log" 2>&1 &
for i in $(seq 60); do rosparam list > /dev/null 2>&1 && break; sleep 0.5; done
rosparam set use_sim_time true
"$tools/rfgo_node" _config_file:="$here/config/sim_drive.yaml" > "$work/node.log" 2>&1 &
node_pid=$!
sleep 2
/usr/bin/python3 "$here/bench/node_live_rate.py" $((seconds + 8)) &
listener=$!
sleep 1
rosbag play --clock --rate 1 --duration "$seconds" "$work/drive.bag" > "$work/play.log" 2>&1
wait $listener
echo "rfgo_node CPU time: $(ps -o times= -p $node_pid 2>/dev/null || echo ?) s over ${seconds} s"
grep -c "WARN" "$work/node.log" | sed 's/^/rfgo_node warnings: /' || true
