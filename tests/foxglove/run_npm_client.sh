#!/usr/bin/env bash
# An independent Foxglove client (the npm packages @foxglove/ws-protocol,
# @foxglove/rosmsg, @foxglove/rosmsg2-serialization) against the running sim
# demo: it decodes every channel from our advertised schemas, publishes a
# goal through clientPublish, calls the planner service and reads
# parameters (client_check.mjs). At twice real time: node time is then not
# wall time, and the server's Time messages must follow /clock.
# Skipped (77) without node or the packages.
set -u
alphanav="$(realpath "$1")"
. "$(dirname "${BASH_SOURCE[0]}")/npm_env.sh"
need_npm @foxglove/ws-protocol
work="$(mktemp -d)"
live_time_scale=2
. "$here/live_sim.sh"
node "$here/client_check.mjs" "ws://127.0.0.1:$live_port/" --timeout-s 120 --expect-time
rc=$?
alive "$live_pid" && echo "ok: the sim demo still runs" || { echo "FAIL: the sim demo died:"; tail -30 "$live_log"; rc=1; }
[ $rc -eq 0 ] || { echo "--- sim demo log (tail)"; tail -40 "$live_log"; }
exit $rc
