#!/usr/bin/env bash
# Installs what is missing, builds, and runs the demo: params/sim_demo.yaml, a
# simulated AlphaBot2 crossing a room while two obstacles drop onto its path
# (the seed paper's experiment); it exits 0 when the goal is reached.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${ALPHANAV_BUILD_DIR:-$root/build}"

"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"

export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"
exec "$build_dir/alphanav" run "$root/params/sim_demo.yaml" "$@"
