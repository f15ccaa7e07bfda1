#!/usr/bin/env bash
# ASan + UBSan run of the test suite: builds everything with scripts/asan_build.sh (clang, its own folder
# .build-asan, -DEIGEN_MALLOC_ALREADY_ALIGNED=1 for Debian's Ceres) and runs every gtest and rostest through
# ctest. Any sanitizer report fails its test (-fno-sanitize-recover, halt_on_error). About 2-3x slower
# than the normal run and a full rebuild: run it before merging a change to memory handling, readers,
# the estimator's problem construction or threading, and on a schedule (nightly), not on every CI run.
# No test may assert wall time (house rule), so the slowdown changes no result.
# Usage: scripts/sanitize.sh [CTEST_ARGS...]    e.g. scripts/sanitize.sh -R 'test_(imu|gnss)_'
set -eo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${RFGO_ASAN_BUILD_DIR:-$repo/.build-asan}"
bash "$repo/scripts/install_deps.sh" "$repo/scripts/debian-packages.txt" "$repo/scripts/debian-packages-sanitizers.txt"
bash "$repo/scripts/asan_build.sh" all tests
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
# Leaks inside libraries we do not own (ROS' static singletons, Python in rostest) are not ours.
export LSAN_OPTIONS="suppressions=$repo/test/sanitizer/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
source "$build_dir/devel/setup.bash"
cd "$build_dir"
nice -n 10 ctest -j "${RFGO_JOBS:-2}" --output-on-failure "$@" 2>&1 | tee "$build_dir/sanitize.log" | tail -40
grep -E "tests passed|tests failed" "$build_dir/sanitize.log" || true
if grep -qE "ERROR: AddressSanitizer|runtime error:|ERROR: LeakSanitizer" "$build_dir/sanitize.log"; then
  echo "sanitize: reports found (see $build_dir/sanitize.log)"
  exit 1
fi
