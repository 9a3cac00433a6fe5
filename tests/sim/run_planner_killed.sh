#!/usr/bin/env bash
# Each component may run in its own process: here the planner_server does.
# Killed mid-run (SIGKILL: no goodbye on the wire), the robot must stop within
# about a second and stand still while the planner is gone; started again, it
# must pick up the latched costmap and the robot must go on to the goal.
# Every step waits for what it needs (the robot following a path, the stop, the
# robot standing still for 2 s of node time), each with a deadline.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/sim_test_env.sh"
probe="$(realpath "$2")"
"$alphanav" run "$dir/split_world.yaml" >world.log 2>&1 &
world=$!
"$alphanav" run "$dir/split_planner.yaml" >planner1.log 2>&1 &
planner=$!
fail=0
# Mid-run: the navigator has followed a path for a while (two progress lines, 2 s apart).
driving() { ! alive $world || [ "$(log_count world.log 'distance to goal')" -ge 2 ]; }
wait_for 60 driving && alive $world || { echo "FAIL: the robot never followed a path"; cat world.log planner1.log; exit 1; }
kill -9 $planner
killed=$(date +%s.%N)
# The navigator stops once its request goes unanswered, then the robot stands (node time: load-proof).
stopped_after_kill() {
  awk -v k="$killed" -F'[][]' '/planning failed, stopping/ { if ($4 + 0 > k) { found = 1; exit } } END { exit !found }' world.log
}
wait_for 30 stopped_after_kill || { echo "FAIL: no stop logged within 30 s of the kill"; fail=1; }
"$probe" still 2.0 60 && echo "ok: the robot stood still for 2 s while the planner was gone" ||
  { echo "FAIL: the robot did not stand still while the planner was gone"; fail=1; }
restarted=$(date +%s.%N)
"$alphanav" run "$dir/split_planner.yaml" >planner2.log 2>&1 &
planner=$!
wait $world
rc=$?
kill -INT $planner; wait $planner
[ $rc -eq 0 ] && grep -q "goal reached" world.log && echo "ok: goal reached after the planner came back" ||
  { echo "FAIL: world exit $rc"; fail=1; }
# The navigator logs its progress (epoch seconds in the log line) only while it follows a path.
stopped=$(awk -v k="$killed" -F'[][]' '/planning failed, stopping/ { t = $4 + 0; if (t > k) { printf "%.6f\n", t; exit } }' world.log)
moving_while_gone=$(awk -v a="${stopped:-0}" -v b="$restarted" -F'[][]' '/distance to goal/ { t = $4 + 0; if (t > a && t < b) n++ } END { print n + 0 }' world.log)
echo "killed at $killed, first stop at ${stopped:-never}, restarted at $restarted, progress lines in between: $moving_while_gone"
[ -n "$stopped" ] && awk -v a="$stopped" -v k="$killed" 'BEGIN { exit !(a - k < 1.2) }' && echo "ok: stopped within 1.2 s" ||
  { echo "FAIL: no stop within 1.2 s"; fail=1; }
[ "$moving_while_gone" -eq 0 ] && echo "ok: no driving while the planner was gone" || { echo "FAIL: kept driving"; fail=1; }
[ $fail -eq 0 ] || { cat world.log; cat planner2.log; }
exit $fail
