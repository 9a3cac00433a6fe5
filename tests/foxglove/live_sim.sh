# Sourced by the live-view tests: starts the sim demo (params/sim_demo.yaml,
# its foxglove_server on a free port, the navigator kept running after its
# goal) in the background, at $live_time_scale (default 1) times real time, and sets
#   live_pid   the alphanav process
#   live_log   its log
#   live_port  the port the Foxglove server bound (from the log)
# or exits 1 naming what went wrong. Needs $alphanav, $work, tests/lib/wait.sh.
live_params="$work/live.params.yaml"
cat >"$live_params" <<'YAML'
foxglove_server:
  ros__parameters:
    port: 0
navigator:
  ros__parameters:
    exit_on_goal: false
    goal_timeout: 0.0
YAML
live_log="$work/live.log"
(cd "$work" && exec "$alphanav" run "$root/params/sim_demo.yaml" --params-file "$live_params" \
  --time-scale "${live_time_scale:-1}" >"$live_log" 2>&1) &
live_pid=$!
trap 'kill "$live_pid" 2>/dev/null; wait "$live_pid" 2>/dev/null; rm -rf "$work"' EXIT
server_up() { log_has "$live_log" "Foxglove WebSocket server on ws://" || ! alive "$live_pid"; }
wait_for 60 server_up
if ! alive "$live_pid"; then
  echo "FAIL: the sim demo ended before its Foxglove server came up:"; tail -30 "$live_log"; exit 1
fi
live_port="$(grep -oE 'Foxglove WebSocket server on ws://[0-9.]+:[0-9]+' "$live_log" | head -1 | grep -oE '[0-9]+$')"
[ -n "$live_port" ] || { echo "FAIL: no port in the log:"; tail -30 "$live_log"; exit 1; }
echo "ok: sim demo up, Foxglove server on port $live_port"
