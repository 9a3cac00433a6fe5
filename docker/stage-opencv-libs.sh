#!/usr/bin/env bash
# stage-opencv-libs.sh BINARY DIR: copies the OpenCV libraries BINARY loads,
# and every library they load in turn, into DIR (with each Debian package's
# copyright file under DIR/copyright/), leaving out what every Debian image
# has (libc, libstdc++, libgcc, zlib).
# Why not apt in the runtime stage: Debian's libopencv-core406 links libGLX
# (OpenCV's OpenGL interop, which alphanav never calls), and libglx0 depends on
# Mesa's drivers and LLVM: about 230 MB for a library that is never used. The
# files staged here are Debian's own, from the build stage of the same base.
set -euo pipefail
binary="$1" dir="$2"
mkdir -p "$dir/copyright"
# The package that owns a library: dpkg knows a file by the path it installed,
# which on a merged-/usr system may be the /lib or the /usr/lib spelling.
owner() {
  local real
  real="$(readlink -f "$1")"
  for p in "$1" "$real" "${real#/usr}" "/usr${real#/usr}"; do
    dpkg -S "$p" 2>/dev/null | head -1 | cut -d: -f1 && return 0
  done
  return 0
}
mapfile -t opencv < <(ldd "$binary" | awk '/libopencv_/ {print $3}')
[ ${#opencv[@]} -gt 0 ] || { echo "stage-opencv-libs: $binary loads no OpenCV library" >&2; exit 1; }
for lib in $( { printf '%s\n' "${opencv[@]}"; ldd "${opencv[@]}" | awk '$3 ~ /^\// {print $3}'; } | sort -u); do
  pkg="$(owner "$lib")"
  case "$pkg" in libc6 | libstdc++6 | libgcc-s1 | zlib1g) continue ;; esac
  [ -n "$pkg" ] || { echo "stage-opencv-libs: no package owns $lib" >&2; exit 1; }
  cp -L "$lib" "$dir/"
  [ -f "/usr/share/doc/$pkg/copyright" ] && cp "/usr/share/doc/$pkg/copyright" "$dir/copyright/$pkg"
done
du -sh "$dir"
