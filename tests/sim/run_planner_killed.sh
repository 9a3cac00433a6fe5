#!/usr/bin/env bash
# Each component may run in its own process: here the planner_server does.
# Killed mid-run (SIGKILL: no goodbye on the wire), the robot must stop within
# about a second; started again, it must pick up the latched costmap and the
# robot must go on to the goal.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/sim_test_env.sh"
"$alphanav" run "$dir/split_world.yaml" >world.log 2>&1 &
world=$!
"$alphanav" run "$dir/split_planner.yaml" >planner1.log 2>&1 &
planner=$!
sleep 7
kill -9 $planner
killed=$(date +%s.%N)
sleep 4
"$alphanav" run "$dir/split_planner.yaml" >planner2.log 2>&1 &
planner=$!
wait $world
rc=$?
kill -INT $planner; wait $planner
fail=0
[ $rc -eq 0 ] && grep -q "goal reached" world.log && echo "ok: goal reached after the planner came back" ||
  { echo "FAIL: world exit $rc"; fail=1; }
# The navigator logs its progress (epoch seconds in the log line) only while it follows a path.
# The first stop after the kill, and progress lines (logged every 2 s while following a path) in 1.5-4 s after it.
stopped=$(awk -v k="$killed" -F'[][]' '/planning failed, stopping/ { t = $4 + 0; if (t > k) { printf "%.6f\n", t; exit } }' world.log)
moving_after=$(awk -v k="$killed" -F'[][]' '/distance to goal/ { t = $4 + 0; if (t > k + 1.5 && t < k + 4.0) n++ } END { print n + 0 }' world.log)
echo "killed at $killed, first stop at ${stopped:-never}, progress lines 1.5-4 s after the kill: $moving_after"
[ -n "$stopped" ] && awk -v a="$stopped" -v k="$killed" 'BEGIN { exit !(a - k < 1.2) }' && echo "ok: stopped within 1.2 s" ||
  { echo "FAIL: no stop within 1.2 s"; fail=1; }
[ "$moving_after" -eq 0 ] && echo "ok: no driving while the planner was gone" || { echo "FAIL: kept driving"; fail=1; }
[ $fail -eq 0 ] || { cat world.log; cat planner2.log; }
exit $fail
