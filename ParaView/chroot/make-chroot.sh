#!/usr/bin/env bash
# Creates (only when missing or outdated) the Debian 12 chroot in which the ParaView plugin is
# built and tested. Debian's python3-paraview conflicts with python3-vtk9/libvtk9-dev, so the
# plugin cannot share the host's package state (Documentation/ParaView.md).
#
# Usage: ParaView/chroot/make-chroot.sh            (root; prints the chroot's path at the end)
# Environment: MOCAP_PARAVIEW_CHROOT (default /var/cache/mocapvtk/bookworm-paraview).
#
# The chroot lives outside any clone at a fixed path, so CI runs on the same machine reuse it.
# It is up to date when its stamp file holds this script's suite and package list. A chroot of
# the same suite with another package list gets the missing packages installed in place (a
# minute, not the half hour of a new one on a busy 2-core machine); anything else is built
# anew beside the old one and swapped in only when complete (an interrupted run leaves no
# half-made chroot behind that would look usable).
set -euo pipefail
root="${MOCAP_PARAVIEW_CHROOT:-/var/cache/mocapvtk/bookworm-paraview}"
suite=bookworm
packages=(paraview-dev paraview python3-paraview build-essential cmake ninja-build xvfb xauth
  mpi-default-dev libdouble-conversion-dev liblz4-dev liblzma-dev libexpat1-dev
  libeigen3-dev libhdf5-dev libcli11-dev nlohmann-json3-dev libgtest-dev ccache)
stamp_text="suite=$suite packages=${packages[*]}"
stamp="$root/etc/mocapvtk-chroot.stamp"

if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$stamp_text" ]; then
  echo "== ParaView chroot up to date: $root"
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "make-chroot.sh: creating $root needs root (debootstrap, chroot)" >&2
  exit 1
fi
if ! command -v debootstrap > /dev/null; then
  echo "make-chroot.sh: debootstrap is not installed (setup.sh installs it)" >&2
  exit 1
fi

mkdir -p "$(dirname "$root")"
exec 9> "$root.lock"
flock 9
# Another run may have finished it while we waited for the lock.
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$stamp_text" ]; then
  echo "== ParaView chroot up to date: $root"
  exit 0
fi

# Installs the packages into the chroot $1, with /proc and /sys mounted in a private mount
# namespace (nothing stays mounted on the host); the output goes to $2.
install_packages() {
  unshare --mount --propagation private bash -c '
    set -e
    root="$1"; shift
    mount -t proc proc "$root/proc"
    mount --rbind /sys "$root/sys"
    chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin \
      DEBIAN_FRONTEND=noninteractive bash -c "apt-get update -q && \
      apt-get install -y -q --no-install-recommends $* && apt-get clean"
  ' install "$1" "${packages[@]}" > "$2" 2>&1
}

start=$(date +%s)
if [ -f "$stamp" ] && [ "$(cut -d' ' -f1 "$stamp")" = "suite=$suite" ]; then
  echo "== ParaView chroot $root: installing the packages its stamp does not list"
  if install_packages "$root" "$root.install.log"; then
    echo "$stamp_text" > "$stamp"
    echo "== ParaView chroot updated in $(($(date +%s) - start)) s: $root"
    exit 0
  fi
  tail -n 30 "$root.install.log" >&2
  echo "== updating failed (log: $root.install.log); making a new chroot" >&2
fi

new="$root.new"
rm -rf --one-file-system "$new"
echo "== debootstrap --variant=minbase $suite $new"
debootstrap --variant=minbase "$suite" "$new" > "$root.debootstrap.log" 2>&1 || {
  tail -n 30 "$root.debootstrap.log" >&2
  echo "make-chroot.sh: debootstrap failed (log: $root.debootstrap.log)" >&2
  exit 1
}
echo "== debootstrap took $(($(date +%s) - start)) s; installing ${packages[*]}"
cp /etc/resolv.conf "$new/etc/resolv.conf" 2> /dev/null || true
install_packages "$new" "$root.install.log" || {
  tail -n 30 "$root.install.log" >&2
  echo "make-chroot.sh: installing the packages failed (log: $root.install.log)" >&2
  exit 1
}
echo "$stamp_text" > "$new/etc/mocapvtk-chroot.stamp"
rm -rf --one-file-system "$root.old"
[ -d "$root" ] && mv "$root" "$root.old"
mv "$new" "$root"
rm -rf --one-file-system "$root.old"
echo "== ParaView chroot ready in $(($(date +%s) - start)) s: $root"
