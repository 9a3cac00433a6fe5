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
need=(buildah mmdebstrap)
[ "$arch" = arm64 ] && need+=(qemu-user-static binfmt-support)
missing=()
for p in "${need[@]}"; do dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p"); done
[ ${#missing[@]} -eq 0 ] || { apt-get update -qq && apt-get install -y -qq --no-install-recommends "${missing[@]}"; }

binfmt_registered=0
cleanup() {
  if [ $binfmt_registered = 1 ] && [ -e /proc/sys/fs/binfmt_misc/qemu-aarch64 ]; then
    echo -1 > /proc/sys/fs/binfmt_misc/qemu-aarch64 || true
  fi
}
trap cleanup EXIT
if [ "$arch" = arm64 ] && [ ! -e /proc/sys/fs/binfmt_misc/qemu-aarch64 ]; then
  mountpoint -q /proc/sys/fs/binfmt_misc || mount -t binfmt_misc binfmt_misc /proc/sys/fs/binfmt_misc
  update-binfmts --enable qemu-aarch64 && binfmt_registered=1
fi

t0=$(date +%s)
base="localhost/debian-bookworm-minbase-$arch"
if ! buildah inspect --type image "$base" >/dev/null 2>&1; then
  mmdebstrap --variant=minbase --architectures="$arch" --include=ca-certificates bookworm "$work/base.tar" \
    http://deb.debian.org/debian
  # A rootfs tarball, not an image archive: unpack it into a scratch container and commit that.
  b=$(buildah from scratch)
  tar -xf "$work/base.tar" -C "$(buildah mount "$b")"
  buildah umount "$b" >/dev/null
  buildah config --cmd /bin/bash "$b"
  buildah commit --rm "$b" "$base"
fi
buildah bud --isolation chroot --arch "$arch" --build-arg BASE="$base" -f "$root/docker/Dockerfile" \
  -t "localhost/alphanav:$arch" "$root"
t1=$(date +%s)
echo "verify: built localhost/alphanav:$arch in $((t1 - t0)) s"
buildah images --format '{{.Name}}:{{.Tag}} {{.Size}}' | grep "alphanav:$arch"

ctr=$(buildah from "localhost/alphanav:$arch")
trap 'buildah rm "$ctr" >/dev/null; cleanup' EXIT
buildah run --isolation chroot --user alphanav "$ctr" -- alphanav --help | head -3
buildah run --isolation chroot --user alphanav --env ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST "$ctr" -- \
  alphanav run /opt/alphanav/params/sim_demo.yaml
echo "verify: the sim demo ran inside the image ($arch) as user alphanav"
