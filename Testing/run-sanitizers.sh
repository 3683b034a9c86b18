#!/usr/bin/env bash
# The debug preset (AddressSanitizer + UndefinedBehaviorSanitizer) built in build-debug/, and
# the unit and data tests run there; any sanitizer report fails the run. Not yet part of CI
# (see .ci/run). The Python and application tests are not run: an ASan-built module cannot be
# loaded into the system's Python without preloading the ASan runtime.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset debug -DMOCAP_DATA_DIR="${MOCAP_DATA_DIR:-}" > build-debug-configure.log \
  || { cat build-debug-configure.log; exit 1; }
cmake --build build-debug -j"$(nproc)"
ASAN_OPTIONS=abort_on_error=1:halt_on_error=1:detect_leaks=1:strict_string_checks=1 \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  xvfb-run -a ctest --test-dir build-debug -L '^(unit|data)$' --output-on-failure -j"$(nproc)"
