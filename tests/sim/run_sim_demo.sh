#!/usr/bin/env bash
# The main job end to end: params/sim_demo.yaml must reach its goal (exit 0)
# with both obstacles dropped, the plan repaired because of them, requests
# served by reuse too, and the robot never pushing into an obstacle.
set -u
alphanav="$(realpath "$1")"
launch="$(realpath "$2")"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
work="$(mktemp -d)"
log="$work/log"
trap 'rm -rf "$work"' EXIT
(cd "$work" && timeout 170 "$alphanav" run "$launch" >"$log" 2>&1)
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
# run_report.json agrees with the stats the navigator counted.
report="$work/run_report.json"
if [ -s "$report" ] && [ -s "$work/run.png" ]; then
  echo "ok: run_report.json and run.png written"
  rep=$(grep -o '"replan":{"count":[0-9]*' "$report" | grep -o '[0-9]*$')
  [ -n "$rep" ] && [ $(( rep - replans )) -le 1 ] && [ $(( replans - rep )) -le 1 ] &&
    echo "ok: report replans $rep ~ navigator $replans" || { echo "FAIL: report replans '$rep' vs $replans"; fail=1; }
  grep -q '"true_obstacles_lethal":' "$report" && echo "ok: map accuracy reported" || { echo "FAIL: no map accuracy"; fail=1; }
  cat "$report"
else
  echo "FAIL: no run_report.json / run.png"; fail=1
fi
[ $fail -eq 0 ] || cat "$log"
exit $fail
