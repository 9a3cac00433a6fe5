#!/usr/bin/env bash
# Proves docker/Dockerfile without a Docker engine or Docker Hub: a Debian 12
# base image made with mmdebstrap from Debian's own mirror, `buildah bud
# --isolation chroot`, then the image's `alphanav --help` and the sim demo as
# the non-root user. ARCH=arm64 does the same for the Pi under qemu-user-static
# (the aarch64 binfmt handler is registered only for the run). Run as root.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
arch="${ARCH:-amd64}"
work="${WORK:-/var/tmp/alphanav-verify-$arch}"
mkdir -p "$work"
export DEBIAN_FRONTEND=noninteractive
# binfmt_misc is left as found: installing qemu-user-static/binfmt-support
# registers every qemu handler, so remember what was there before and, at
# exit, remove every handler this run added (and unmount it if we mounted it).
binfmt=/proc/sys/fs/binfmt_misc
binfmt_mounted_by_us=0
binfmt_before=""
if [ "$arch" = arm64 ]; then
  if ! mountpoint -q "$binfmt"; then mount -t binfmt_misc binfmt_misc "$binfmt"; binfmt_mounted_by_us=1; fi
  binfmt_before="$(ls "$binfmt")"
fi
cleanup() {
  [ "$arch" = arm64 ] || return 0
  for entry in "$binfmt"/*; do
    name="$(basename "$entry")"
    case "$name" in register|status) continue ;; esac
    grep -qx "$name" <<<"$binfmt_before" || echo -1 > "$entry" || true
  done
  [ $binfmt_mounted_by_us = 0 ] || umount "$binfmt" || true
}
trap cleanup EXIT

need=(buildah mmdebstrap)
[ "$arch" = arm64 ] && need+=(qemu-user-static binfmt-support arch-test)
missing=()
for p in "${need[@]}"; do dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p"); done
[ ${#missing[@]} -eq 0 ] || { apt-get update -qq && apt-get install -y -qq --no-install-recommends "${missing[@]}"; }
if [ "$arch" = arm64 ]; then
  [ -e "$binfmt/qemu-aarch64" ] || update-binfmts --enable qemu-aarch64
  echo 1 > "$binfmt/qemu-aarch64"
fi

t0=$(date +%s)
base="localhost/debian-bookworm-minbase-$arch"
# A base committed earlier for another architecture (buildah records the host's) is made anew.
if [ "$(buildah inspect --type image --format '{{.OCIv1.Architecture}}' "$base" 2>/dev/null)" != "$arch" ]; then
  buildah rmi "$base" >/dev/null 2>&1 || true
  [ -s "$work/base.tar" ] ||
    mmdebstrap --variant=minbase --architectures="$arch" --include=ca-certificates bookworm "$work/base.tar" \
      http://deb.debian.org/debian
  # A rootfs tarball, not an image archive: unpack it into a scratch container and commit that.
  b=$(buildah from scratch)
  tar -xf "$work/base.tar" -C "$(buildah mount "$b")"
  buildah umount "$b" >/dev/null
  buildah config --arch "$arch" --os linux --cmd /bin/bash "$b"
  buildah commit --rm "$b" "$base"
fi
exclude=interop_cyclone
# Under qemu-user, DDS between participants does not work (see the Dockerfile): single-process tests
# only, and not the real-time e2e runs (the sim demo itself runs in the image below).
[ "$arch" = amd64 ] || exclude="$exclude|test_dds|test_costmap_builder|test_costmap_demo|test_planner_server|test_motor_component|test_navigator|test_simulator:simulator:|^cli$|planner_two_process|sim_"
buildah bud --isolation chroot --pull-never --arch "$arch" --build-arg BASE="$base" --build-arg CTEST_EXCLUDE="$exclude" \
  -f "$root/docker/Dockerfile" -t "localhost/alphanav:$arch" "$root"
t1=$(date +%s)
echo "verify: built localhost/alphanav:$arch in $((t1 - t0)) s"
buildah images --format '{{.Name}}:{{.Tag}} {{.Size}}' | grep "alphanav:$arch"

ctr=$(buildah from "localhost/alphanav:$arch")
trap 'buildah rm "$ctr" >/dev/null; cleanup' EXIT
buildah run --isolation chroot --user alphanav "$ctr" -- alphanav --help | head -3
buildah run --isolation chroot --user alphanav --env ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST "$ctr" -- \
  alphanav run /opt/alphanav/params/sim_demo.yaml
echo "verify: the sim demo ran inside the image ($arch) as user alphanav"
