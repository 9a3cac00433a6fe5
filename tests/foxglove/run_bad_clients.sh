#!/usr/bin/env bash
# Bad clients (bad_clients.mjs) against the running sim demo's foxglove_server:
# the server and the robot keep running, memory stays bounded. Skipped (77)
# without node or the npm packages.
set -u
alphanav="$(realpath "$1")"
. "$(dirname "${BASH_SOURCE[0]}")/npm_env.sh"
need_npm ws
work="$(mktemp -d)"
. "$here/live_sim.sh"
node "$here/bad_clients.mjs" "ws://127.0.0.1:$live_port/" --pid "$live_pid" --timeout-s 180
rc=$?
alive "$live_pid" && echo "ok: the sim demo still runs" || { echo "FAIL: the sim demo died:"; tail -30 "$live_log"; rc=1; }
if log_has "$live_log" "FATAL|terminate called|Segmentation"; then echo "FAIL: the log has a fatal error"; rc=1; fi
# The robot kept driving through it: the navigator reached its goal.
wait_for 120 log_has "$live_log" "navigator\]: goal reached" && echo "ok: the navigator reached its goal meanwhile" ||
  { echo "FAIL: no 'goal reached' in the log"; rc=1; }
[ $rc -eq 0 ] || { echo "--- sim demo log (tail)"; tail -40 "$live_log"; }
exit $rc
