#!/usr/bin/env bash
# Build the libFuzzer targets (clang, `fuzz` preset) and run each for a bounded time.
#   Testing/Fuzzing/run.sh [seconds-per-target=120] [target-name-filter]
# Seeds: the files of the target's own format from Data/, the corpus (MOCAP_DATA_DIR) and the
# hostile-input generator (Testing/Hostile, issue 8). The seed folder of each target is also its
# corpus (libFuzzer adds what finds new coverage) and is kept between runs. Crashes land in
# build-fuzz/crashes/; each target's log in build-fuzz/logs/; one summary line per target
# (executions, coverage, corpus, findings) is printed at the end. Record results in RECORD.md.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-120}
filter=${2:-}
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake --preset fuzz "${launcher[@]}" > /dev/null
# only the fuzzers and the hostile generator (and the libraries they need), not the whole tree
mapfile -t targets < <(ninja -C build-fuzz -t targets all | sed -n 's/^\(Fuzz[A-Za-z0-9]*\): .*/\1/p')
nice cmake --build build-fuzz --target "${targets[@]}" mocap-make-hostile
mkdir -p build-fuzz/crashes build-fuzz/logs
rm -rf build-fuzz/hostile
build-fuzz/Testing/bin/mocap-make-hostile build-fuzz/hostile > /dev/null
summary=()
for name in "${targets[@]}"; do
  target="build-fuzz/Testing/fuzz/$name"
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
  before=$(ls "$seeds" | wc -l)
  echo "== $name for ${seconds}s ($before seeds)"
  status=0
  nice "$target" -max_total_time="$seconds" -max_len=1048576 -rss_limit_mb=2048 -timeout=10 \
    -print_final_stats=1 -artifact_prefix=build-fuzz/crashes/"$name"- "$seeds" \
    > "build-fuzz/logs/$name.log" 2>&1 || status=$?
  log="build-fuzz/logs/$name.log"
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  coverage=$(grep -oE 'cov: [0-9]+ ft: [0-9]+' "$log" | tail -1)
  findings=$(ls build-fuzz/crashes | grep -c "^$name-" || true)
  line="$name: ${executions:-?} executions, ${coverage:-no coverage line}, corpus $before -> \
$(ls "$seeds" | wc -l) files, exit $status, $findings files in build-fuzz/crashes"
  echo "   $line"
  summary+=("$line")
done
printf '%s\n' "== summary (${seconds}s per target)" "${summary[@]}"
