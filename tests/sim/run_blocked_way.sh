#!/usr/bin/env bash
# The planner recovers after "no path", end to end (tests/sim/blocked_way.yaml):
# a box closes the corridor, the only way to the goal, from t = 2 s to t = 8 s.
# The robot must stand still while the box is there (no path: the navigator
# stops it) and reach the goal once it has gone. A planner that stays broken
# after one "no path" keeps failing, and the run ends at goal_timeout (exit 3).
set -u
source "$(dirname "${BASH_SOURCE[0]}")/sim_test_env.sh"
probe="$(realpath "$2")"
"$alphanav" run "$dir/blocked_way.yaml" >run.log 2>&1 &
world=$!
fail=0
dropped() { ! alive $world || log_has run.log "obstacle dropped"; }
wait_for 60 dropped && alive $world || { echo "FAIL: the box never dropped"; cat run.log; exit 1; }
# From the drop on, the robot must come to a stand (2 s of node time) in front of the box.
"$probe" still 2.0 60 >still.txt
still_rc=$?
cat still.txt
wait $world
rc=$?
[ $rc -eq 0 ] && grep -q "navigator\]: goal reached" run.log && echo "ok: goal reached after the box had gone" ||
  { echo "FAIL: exit $rc, goal not reached after the box had gone"; fail=1; }
stamp() { awk -F'[][]' -v p="$1" '$0 ~ p { print $4; exit }' run.log; }
t_drop=$(stamp "obstacle dropped")
t_gone=$(stamp "obstacle removed")
[ -n "$t_drop" ] && [ -n "$t_gone" ] && echo "ok: box dropped at $t_drop, removed at $t_gone" ||
  { echo "FAIL: drop '$t_drop' / removal '$t_gone' not logged"; fail=1; }
# dds_probe: "still at (X, Y) from t = A to B", node time; at time scale 1 node time is the log's wall time.
read -r sx since until < <(sed -n 's/.*still at (\([-0-9.]*\), [-0-9.]*) from t = \([0-9.]*\) to \([0-9.]*\)/\1 \2 \3/p' still.txt)
if [ $still_rc -eq 0 ] && [ -n "${until:-}" ] && [ -n "$t_gone" ] &&
  awk -v a="$since" -v b="$until" -v d="$t_drop" -v g="$t_gone" -v x="$sx" 'BEGIN { exit !(a >= d && b <= g && x < -0.5 - 0.15) }'; then
  echo "ok: stood still at x = $sx (the box begins at x = -0.5) from $since to $until, while the box was there"
else
  echo "FAIL: the robot did not stand still in front of the box while it was there"; fail=1
fi
grep -q "planning failed, stopping" run.log && echo "ok: the navigator stopped on the failed plan" ||
  { echo "FAIL: no failed plan logged while the way was closed"; fail=1; }
grep -q "collisions 0" run.log && echo "ok: no collisions" || { echo "FAIL: collisions"; fail=1; }
[ -s run_report.json ] && grep -q '"reached":true' run_report.json && echo "ok: run_report.json says reached" ||
  { echo "FAIL: run_report.json does not say reached"; fail=1; }
[ $fail -eq 0 ] || cat run.log
exit $fail
