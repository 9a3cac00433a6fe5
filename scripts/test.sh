#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (ctest).
# Tests run inside a private network namespace (`unshare -n`, only `lo` up)
# where the kernel allows it, so no DDS traffic leaves the process group and no
# other DDS process on the machine can cross-talk with them; otherwise they run
# with ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST (loopback only) like everything.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${ALPHANAV_BUILD_DIR:-$root/build}"

"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"

export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
ctest_cmd=(ctest --test-dir "$build_dir" --output-on-failure -j "${ALPHANAV_TEST_JOBS:-2}" "$@")

if [ "${ALPHANAV_NO_NETNS:-0}" != 1 ] && unshare -n true 2>/dev/null; then
  echo "test: running ctest in a private network namespace (unshare -n, lo up)"
  exec unshare -n bash -c 'ip link set lo up && exec "$@"' bash "${ctest_cmd[@]}"
elif [ "${ALPHANAV_NO_NETNS:-0}" != 1 ] && unshare -rn true 2>/dev/null; then
  echo "test: running ctest in a private user+network namespace (unshare -rn, lo up)"
  exec unshare -rn bash -c 'ip link set lo up && exec "$@"' bash "${ctest_cmd[@]}"
else
  echo "test: no network namespace available; running with ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST"
  exec "${ctest_cmd[@]}"
fi
