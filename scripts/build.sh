#!/usr/bin/env bash
# Configures and builds alphanav (Release) into build/; the CLI is build/alphanav.
# Extra arguments go to cmake's configure step (e.g. -DALPHANAV_TSAN=ON).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${ALPHANAV_BUILD_DIR:-$root/build}"
jobs="${ALPHANAV_JOBS:-$(nproc)}"
# ccache keys on paths relative to the checkout, so clones and worktrees share one cache.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"

cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE="${CMAKE_BUILD_TYPE:-Release}" "$@"
cmake --build "$build_dir" -j "$jobs"
echo "build: $build_dir/alphanav"
