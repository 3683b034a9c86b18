#!/usr/bin/env bash
# Build the libFuzzer targets (clang, `fuzz` preset) and run each for a bounded time.
#   Testing/Fuzzing/run.sh [seconds-per-target=120] [target-name-filter]
# Seeds: the files of the target's own format from Data/, the corpus (MOCAP_DATA_DIR) and the
# hostile-input generator (Testing/Hostile, issue 8). Crashes land in build-fuzz/crashes/; each
# target's last lines (executions, coverage) in build-fuzz/logs/. Record results in RECORD.md.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-120}
filter=${2:-}
cmake --preset fuzz > /dev/null
nice cmake --build build-fuzz
mkdir -p build-fuzz/crashes build-fuzz/logs
rm -rf build-fuzz/hostile
build-fuzz/Testing/bin/mocap-make-hostile build-fuzz/hostile > /dev/null
for target in build-fuzz/Testing/fuzz/Fuzz*; do
  name=$(basename "$target")
  [[ -z "$filter" || "$name" == *"$filter"* ]] || continue
  seeds="build-fuzz/seeds/$name"
  mkdir -p "$seeds"
  # seed each target with the files of its own format (the target name says which)
  case "$name" in
    *BVH*) pattern='*.bvh' ;;
    *C3D*) pattern='*.c3d' ;;
    *TRC*) pattern='*.trc' ;;
    *STO*) pattern='*.sto' ;;
    *Sensor*) pattern='*.csv' ;;
    *HDF5*) pattern='*.h5' ;;
    *) pattern='*' ;;
  esac
  find Data build-fuzz/hostile ${MOCAP_DATA_DIR:+"$MOCAP_DATA_DIR"} -type f -name "$pattern" \
    -size -3M -exec cp -n {} "$seeds/" \; 2>/dev/null || true
  echo "== $name for ${seconds}s ($(ls "$seeds" | wc -l) seeds)"
  nice "$target" -max_total_time="$seconds" -max_len=1048576 -rss_limit_mb=2048 -timeout=10 \
    -print_final_stats=1 -artifact_prefix=build-fuzz/crashes/"$name"- "$seeds" \
    > "build-fuzz/logs/$name.log" 2>&1 || echo "   $name stopped with a finding (see the log)"
  grep -E "^#[0-9]+ *(DONE|pulse)|stat::number_of_executed_units|cov:|SUMMARY|ERROR" \
    "build-fuzz/logs/$name.log" | tail -4
done
