#!/usr/bin/env bash
# Every program over every capture file of a corpus folder (default ../shared/data): one row a
# file, one column a program, each cell the exit status (0 done, 1 refused with a message,
# anything else a defect: 2 is bad usage, >= 128 a crash or a timeout). The messages go to
# OUT/log/<program>/<file>.txt so each refusal can be read; the table is OUT/summary.md.
#   Testing/run-corpus.sh [CORPUS] [OUT]        (after ./setup.sh; about 5 min on 2 cores)
set -uo pipefail
cd "$(dirname "$0")/.."
corpus="${1:-${MOCAP_DATA_DIR:-../shared/data}}"
out="${2:-results/corpus}"
bin=build/bin
[ -d "$corpus" ] || { echo "run-corpus.sh: no corpus folder $corpus" >&2; exit 2; }
[ -x "$bin/mocap-info" ] || { echo "run-corpus.sh: no build in build/: run ./setup.sh" >&2; exit 2; }
rm -rf "$out" && mkdir -p "$out/log" "$out/files"
work=$(mktemp -d) && trap 'rm -rf "$work"' EXIT

programs=(info info-json convert-h5 convert-csv convert-c3d convert-trc convert-bvh index
          fill angles edit figure)
run_one() { # program file -> exit status; output files in $work
  local p=$1 f=$2
  case $p in
    info) "$bin/mocap-info" "$f" ;;
    info-json) "$bin/mocap-info" --json "$f" ;;
    convert-*) "$bin/mocap-convert" "$f" "$work/out.${p#convert-}" ;;
    index) "$bin/mocap-index" --explain "$f" "$work/index.png" ;;
    fill) "$bin/mocap-fill" "$f" "$work/filled.h5" --report "$work/gaps.csv" ;;
    angles) "$bin/mocap-angles" "$f" "$work/angles.csv" ;;
    edit) "$bin/mocap-edit" "$f" "$work/edited.h5" cut 0:1 ;;
    figure) env -u DISPLAY "$bin/mocap-figure" "$f" -o "$work/figure.png" ;;
  esac
}

{
  printf '| file |'; for p in "${programs[@]}"; do printf ' %s |' "$p"; done; echo
  printf '|---|'; for _ in "${programs[@]}"; do printf -- '---|'; done; echo
} > "$out/summary.md"
declare -A failures
mapfile -d '' files < <(find "$corpus" -type f \( -iname '*.bvh' -o -iname '*.c3d' -o \
  -iname '*.trc' -o -iname '*.sto' -o -iname '*.csv' -o -iname '*.h5' \) -print0 | sort -z)
for f in "${files[@]}"; do
  name=${f#"$corpus"/}
  row="| $name |"
  for p in "${programs[@]}"; do
    mkdir -p "$out/log/$p"
    log="$out/log/$p/$(echo "$name" | tr '/ ' '__').txt"
    timeout 300 bash -c "$(declare -f run_one); bin='$bin' work='$work' run_one '$p' \"\$0\"" \
      "$f" > "$log" 2>&1
    rc=$?
    row+=" $rc |"
    [ "$rc" -ge 2 ] && failures[$p]+="$name (exit $rc); "
    [ "$p" = figure ] && [ "$rc" = 0 ] && cp "$work/figure.png" \
      "$out/files/$(echo "$name" | tr '/ ' '__').png"
    rm -f "$work"/*
  done
  echo "$row" >> "$out/summary.md"
done
cat "$out/summary.md"
echo
echo "${#files[@]} files; logs in $out/log, figures in $out/files"
status=0
for p in "${!failures[@]}"; do
  echo "DEFECT $p: ${failures[$p]}"
  status=1
done
exit $status
