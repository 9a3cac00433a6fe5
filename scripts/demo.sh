#!/usr/bin/env bash
# Installs what is missing, builds, and runs the demo.
# Until the simulator lands (issue sim-e2e) the demo is the real talker/listener
# composition over Fast DDS: 5 messages, then a clean exit.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${ALPHANAV_BUILD_DIR:-$root/build}"

"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"

export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"
exec "$build_dir/alphanav" run "$root/params/demo.yaml" "$@"
