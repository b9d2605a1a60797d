#!/usr/bin/env bash
# The .deb's install check (docs/packaging.md): in a fresh Debian 12 made with debootstrap,
# install the package with apt (which pulls its dependencies from Debian), run
# `colorscan-cli demo --quick`, then open its model in `colorscan` under a virtual X server.
# Run as root: check-deb-install.sh build/pkg/colorscan_0.1.0_amd64.deb [CHROOT_DIR]
set -euo pipefail

deb=$(realpath "$1")
root=${2:-/tmp/colorscan-deb-check}
mirror=${MIRROR:-http://deb.debian.org/debian}

if [ ! -x "$root/usr/bin/apt-get" ]; then
  echo "check-deb-install: debootstrap bookworm into $root"
  debootstrap --variant=minbase bookworm "$root" "$mirror"
fi
mount -t proc proc "$root/proc" 2>/dev/null && trap 'umount "$root/proc"' EXIT || echo "check-deb-install: /proc not mounted (allowed here?)"
cp "$deb" "$root/tmp/colorscan.deb"
in_root() { chroot "$root" env DEBIAN_FRONTEND=noninteractive LC_ALL=C.UTF-8 HOME=/root "$@"; }

in_root apt-get update -qq
in_root apt-get install -y -qq /tmp/colorscan.deb xvfb xauth
in_root dpkg -L colorscan
in_root colorscan-cli --help > /dev/null
rm -rf "$root/tmp/demo"
in_root colorscan-cli demo --out /tmp/demo --quick
in_root test -s /tmp/demo/model.ply
in_root colorscan --version
# The window must come up and stay up until it is closed (timeout's exit 124), not fail.
set +e
in_root xvfb-run -a timeout 15 colorscan /tmp/demo/model.ply
status=$?
set -e
if [ "$status" -ne 124 ]; then
  echo "check-deb-install: colorscan exited with $status before it was closed"
  exit 1
fi
echo "check-deb-install: passed"
