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
detect_stack_use_after_return=1:check_initialization_order=1:verify_asan_link_order=0"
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
start=$(date +%s)
cmake --build build-debug -j"$(nproc)"
echo "== sanitizer build: $(($(date +%s) - start)) s"
# Mesa's GL driver (swrast_dri.so: llvmpipe and softpipe) is dlopen()ed by the GL library and
# dlclose()d when the rendering tests close their display, before LeakSanitizer looks at the
# heap at exit: the blocks the driver still points to from its own globals then look leaked
# (2 x 56 bytes "indirect leak", allocated from "<unknown module>", in every test that draws
# with vtkOpenGLPolyDataMapper; reproduced by a VTK-only program that renders one sphere). With
# the driver preloaded it stays mapped to the end and nothing is reported: no suppression is
# needed, and a real leak in the driver would be reported with its name. (A known LSan limit:
# google/sanitizers#89, #899.) verify_asan_link_order=0 above lets the preload come first.
dri="/usr/lib/$(gcc -print-multiarch)/dri/swrast_dri.so"
preload=()
if [ -f "$dri" ]; then
  preload=(env "LD_PRELOAD=$dri${LD_PRELOAD:+:$LD_PRELOAD}")
else
  echo "== $dri not found: rendering tests may report Mesa's driver as leaking" >&2
fi
start=$(date +%s)
status=0
# -noreset: as in run-tests.sh (a reset server refuses the connections of tests starting then).
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "${preload[@]}" ctest --test-dir build-debug -L '^(unit|data)$' \
  --output-on-failure -j"$(nproc)" "$@" || status=$?
echo "== sanitizer tests: $(($(date +%s) - start)) s, exit $status"
exit "$status"
