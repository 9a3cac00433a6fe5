#!/usr/bin/env bash
# A second signal while the shutdown hangs exits at once (130), and the motor
# controller's emergency stop runs first: the log says its motors stopped.
set -u
peer="$1"
. "$(dirname "${BASH_SOURCE[0]}")/../lib/wait.sh"
work="$(mktemp -d)"
pid=""
trap '[ -n "$pid" ] && kill -9 "$pid" 2>/dev/null; rm -rf "$work"' EXIT
"$peer" >"$work/log" 2>&1 &
pid=$!
wait_for 60 log_has "$work/log" "^started" || { echo "FAIL: the peer did not start: $(cat "$work/log")"; exit 1; }
kill -INT "$pid"
wait_for 60 log_has "$work/log" "hanging in on_shutdown" || { echo "FAIL: no hang: $(cat "$work/log")"; exit 1; }
# Ctrl-C again, as a user would, until the process is gone (the watcher ignores a
# repeat within 0.5 s of the first, as one key press can arrive twice).
gone() { kill -INT "$pid" 2>/dev/null; ! alive "$pid"; }
wait_for 60 gone
wait "$pid"
rc=$?
pid=""
if [ $rc -eq 130 ] && grep -q "second signal: exiting immediately" "$work/log" &&
   grep -q "/motor_step_controller motors stopped (second signal)" "$work/log"; then
  echo "ok: second signal: exit 130, motors stopped first"
  exit 0
fi
echo "FAIL: exit $rc, log: $(cat "$work/log")"
exit 1
