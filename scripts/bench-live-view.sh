#!/usr/bin/env bash
# What the live view costs: the CPU of a foxglove_server while one client is
# subscribed to the costmap, the plan, /tf, /odom and the 640×480 depth image
# of the running sim demo, against the same server with no client, in the
# same run. The server runs in a process of its own (params/foxglove_server.yaml)
# so that /proc gives its CPU alone; in the demo's process it costs no more
# (the DDS samples do not even leave the process there). Prints JSON.
#   scripts/bench-live-view.sh [SECONDS]   (default 30 per phase)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
alphanav="${ALPHANAV:-$root/build/alphanav}"
seconds="${1:-30}"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
. "$root/tests/lib/wait.sh"
work="$(mktemp -d)"
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null; rm -rf "$work"' EXIT
cat >"$work/sim.params.yaml" <<'YAML'
foxglove_server:
  ros__parameters: {port: 0}
navigator:
  ros__parameters: {exit_on_goal: false, goal_timeout: 0.0}
YAML
cat >"$work/server.params.yaml" <<'YAML'
foxglove_server:
  ros__parameters: {port: 0}
YAML
(cd "$work" && exec "$alphanav" run "$root/params/sim_demo.yaml" --params-file "$work/sim.params.yaml" >sim.log 2>&1) &
pids+=($!)
# The measured server (the demo has its own, idle: no client connects to it).
(cd "$work" && exec "$alphanav" run "$root/params/foxglove_server.yaml" --params-file "$work/server.params.yaml" \
  >server.log 2>&1) &
server=$!
pids+=($server)
wait_for 60 log_has "$work/server.log" "Foxglove WebSocket server on ws://" || { cat "$work/server.log" >&2; exit 1; }
port="$(grep -oE 'ws://[0-9.]+:[0-9]+' "$work/server.log" | head -1 | grep -oE '[0-9]+$')"
node "$root/tests/foxglove/bench_cpu.mjs" "ws://127.0.0.1:$port/" --pid "$server" --seconds "$seconds"
