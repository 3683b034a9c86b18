#!/usr/bin/env bash
# The debug preset (AddressSanitizer + UndefinedBehaviorSanitizer, LeakSanitizer at exit) built
# in build-debug/, and the unit and data tests (ctest labels unit, data) run there. Any report
# fails the run: ASan aborts on its first error, UBSan halts (-fno-sanitize-recover=all in the
# preset, halt_on_error=1 here), LSan fails a program that leaks. Suppressions, for libraries
# only (never for our code), are in Testing/Sanitizers/ with the reason for each.
#
# Not run here: the python and app labels (an ASan-built module cannot be loaded into the
# system's Python without preloading the ASan runtime; the programs are covered by the same
# kernels and classes the unit tests run) and paraview (its own chroot build).
#   Testing/run-sanitizers.sh [ctest arguments...]
# Uses ccache when it is installed (CCACHE_DIR as set by the caller).
set -euo pipefail
cd "$(dirname "$0")/.."
suppressions="$PWD/Testing/Sanitizers"
export ASAN_OPTIONS="abort_on_error=1:halt_on_error=1:detect_leaks=1:strict_string_checks=1:\
detect_stack_use_after_return=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$suppressions/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$suppressions/ubsan.supp"
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
mkdir -p build-debug
cmake --preset debug -DMOCAP_DATA_DIR="${MOCAP_DATA_DIR:-}" "${launcher[@]}" \
  > build-debug/configure.log || { cat build-debug/configure.log; exit 1; }
# The build runs each test program once (gtest_discover_tests), under the options above.
cmake --build build-debug -j"$(nproc)"
xvfb-run -a ctest --test-dir build-debug -L '^(unit|data)$' --output-on-failure \
  -j"$(nproc)" "$@"
