#!/usr/bin/env bash
# Runs a command inside the ParaView chroot (made by make-chroot.sh), in a private mount
# namespace: /proc, /sys, /dev and the host's /tmp are mounted there, and so are the source tree
# this script belongs to and every --bind folder, each at the same path as on the host, so
# paths in build trees and test arguments mean the same inside and out. Nothing stays mounted
# when the command ends, and several commands can run at once.
#
# Usage: ParaView/chroot/run-in-chroot.sh [--bind DIR]... [--bind-ro DIR]... [--] COMMAND...
# Environment: MOCAP_PARAVIEW_CHROOT (default /var/cache/mocapvtk/bookworm-paraview). The
# MOCAP_* variables pass through; the rest of the environment is reset.
# Exit status: the command's; 77 (ctest's skip code) when the chroot is missing or this is
# not run as root; 2 on bad usage.
set -euo pipefail
root="${MOCAP_PARAVIEW_CHROOT:-/var/cache/mocapvtk/bookworm-paraview}"
source_dir="$(cd "$(dirname "$0")/../.." && pwd)"
binds=("$source_dir")
ro_binds=()
while [ $# -gt 0 ]; do
  case "$1" in
    --bind) binds+=("$(cd "$2" && pwd)"); shift 2 ;;
    --bind-ro) ro_binds+=("$(cd "$2" && pwd)"); shift 2 ;;
    --) shift; break ;;
    -*) echo "run-in-chroot.sh: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
if [ $# -eq 0 ]; then
  echo "usage: run-in-chroot.sh [--bind DIR]... [--bind-ro DIR]... [--] COMMAND..." >&2
  exit 2
fi
if [ ! -f "$root/etc/mocapvtk-chroot.stamp" ]; then
  echo "run-in-chroot.sh: no ParaView chroot at $root (make it with" \
    "ParaView/chroot/make-chroot.sh)" >&2
  exit 77
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "run-in-chroot.sh: entering the ParaView chroot needs root" >&2
  exit 77
fi

env_args=(PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin HOME=/root
  LANG=C.UTF-8 CCACHE_DIR=/var/cache/ccache "CCACHE_BASEDIR=$source_dir" CCACHE_NOHASHDIR=1)
while IFS='=' read -r name _; do
  case "$name" in MOCAP_*) env_args+=("$name=${!name}") ;; esac
done < <(env)

export MOCAP_CHROOT_ROOT="$root" MOCAP_CHROOT_CWD="$PWD"
exec unshare --mount --propagation private bash -c '
  set -e
  root="$MOCAP_CHROOT_ROOT"
  mount -t proc proc "$root/proc"
  mount --rbind /sys "$root/sys"
  mount --rbind /dev "$root/dev"
  mount --bind /tmp "$root/tmp"
  n_rw="$1"; shift
  for ((i = 0; i < n_rw; i++)); do
    mkdir -p "$root$1"; mount --bind "$1" "$root$1"; shift
  done
  n_ro="$1"; shift
  for ((i = 0; i < n_ro; i++)); do
    mkdir -p "$root$1"; mount --bind "$1" "$root$1"
    mount -o remount,bind,ro "$root$1"; shift
  done
  n_env="$1"; shift
  env_args=("${@:1:n_env}"); shift "$n_env"
  cwd="$MOCAP_CHROOT_CWD"
  [ -d "$root$cwd" ] || cwd=/
  exec chroot "$root" /usr/bin/env -i "${env_args[@]}" bash -c "cd \"\$0\" && exec \"\$@\"" \
    "$cwd" "$@"
' run-in-chroot "${#binds[@]}" "${binds[@]}" "${#ro_binds[@]}" ${ro_binds[@]+"${ro_binds[@]}"} \
  "${#env_args[@]}" "${env_args[@]}" "$@"
