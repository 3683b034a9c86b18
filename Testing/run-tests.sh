#!/usr/bin/env bash
# Runs the whole test suite of the build in build/ (made by ./setup.sh) and exits non-zero on
# any failure. Rendering tests need an X server, so ctest runs under Xvfb.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -f build/CTestTestfile.cmake ]; then
  echo "no build in build/: run ./setup.sh first" >&2
  exit 1
fi
cmake --build build -j"$(nproc)"
# == ParaView plugin (issue 14) ==
# Built in its chroot (ParaView/chroot/make-chroot.sh) when there is one; its tests (ctest label
# paraview) skip without it, or fail when MOCAP_REQUIRE_PARAVIEW=1 (as CI sets).
paraview_chroot="${MOCAP_PARAVIEW_CHROOT:-/var/cache/mocapvtk/bookworm-paraview}"
if [ -f "$paraview_chroot/etc/mocapvtk-chroot.stamp" ] && [ "$(id -u)" -eq 0 ]; then
  paraview_start=$(date +%s)
  cmake --build build --target paraview-plugin
  echo "== ParaView plugin built in $(($(date +%s) - paraview_start)) s"
elif [ "${MOCAP_REQUIRE_PARAVIEW:-0}" = 1 ]; then
  echo "no ParaView chroot at $paraview_chroot: run ParaView/chroot/make-chroot.sh as root" >&2
  exit 1
else
  echo "== no ParaView chroot: the ParaView plugin tests will be skipped"
fi
# == end of the ParaView block ==
# -noreset: xvfb-run's server otherwise resets whenever its last client disconnects and refuses
# connections meanwhile, so a test that opened the display just then (tests run in parallel)
# got no display, and VTK's X interactor crashed on it (seen once, in the sanitizer run).
exec xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --test-dir build --output-on-failure \
  -j"$(nproc)" "$@"
