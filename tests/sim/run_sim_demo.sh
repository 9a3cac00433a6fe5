#!/usr/bin/env bash
# The main job end to end: params/sim_demo.yaml must reach its goal (exit 0)
# with both obstacles dropped, the plan repaired because of them, requests
# served by reuse too, and the robot never pushing into an obstacle.
set -u
alphanav="$1"
launch="$2"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
timeout 170 "$alphanav" run "$launch" >"$log" 2>&1
rc=$?
fail=0
check() { if grep -qE -- "$1" "$log"; then echo "ok: $2"; else echo "FAIL: $2"; fail=1; fi; }
[ $rc -eq 0 ] && echo "ok: exit 0" || { echo "FAIL: exit $rc"; fail=1; }
check "navigator\]: goal reached" "goal reached"
[ "$(grep -c 'obstacle dropped' "$log")" -ge 2 ] && echo "ok: two obstacles dropped" || { echo "FAIL: obstacles"; fail=1; }
replans=$(grep -o 'replan [0-9]*' "$log" | tail -1 | awk '{print $2}')
reuses=$(grep -o 'reuse [0-9]*' "$log" | tail -1 | awk '{print $2}')
[ "${replans:-0}" -ge 2 ] && echo "ok: $replans replans" || { echo "FAIL: replans ${replans:-0}"; fail=1; }
[ "${reuses:-0}" -ge 1 ] && echo "ok: $reuses reuses" || { echo "FAIL: reuses ${reuses:-0}"; fail=1; }
check "collisions 0" "no collisions"
[ $fail -eq 0 ] || cat "$log"
exit $fail
