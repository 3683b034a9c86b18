#!/usr/bin/env bash
# Configures and builds the ParaView plugin into BUILD_DIR (default build/paraview). Run inside
# the ParaView chroot, through ParaView/chroot/run-in-chroot.sh (the main build's target
# `paraview-plugin` and Testing/run-tests.sh do that).
set -euo pipefail
source_dir="$(cd "$(dirname "$0")/../.." && pwd)"
build_dir="${1:-$source_dir/build/paraview}"
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache
  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
if [ ! -f "$build_dir/build.ninja" ]; then
  cmake -S "$source_dir" -B "$build_dir" -G Ninja -DMOCAP_PARAVIEW_PLUGIN=ON \
    -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 "${launcher[@]}" \
    > "$build_dir.configure.log" 2>&1 || { cat "$build_dir.configure.log"; exit 1; }
fi
nice cmake --build "$build_dir" -j"$(nproc)"
