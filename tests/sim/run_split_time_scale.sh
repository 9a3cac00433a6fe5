#!/usr/bin/env bash
# A split run at twice real time: the planner_server in one process with
# use_sim_time, the world (simulator, costmap, navigator ...) in another
# started 3 s later at --time-scale 2. Without following /clock the planner's
# node time would run 3 s ahead of the world's and every costmap would look
# 3 s old to it (costmap_timeout 1 s): the robot would never get a plan.
# Following /clock, the run completes.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/sim_test_env.sh"
planner_launch="${2:-$dir/split_planner_sim_time.yaml}"  # split_planner.yaml shows the failure
"$alphanav" run "$planner_launch" --time-scale 2 >planner.log 2>&1 &
planner=$!
planner_start=$(date +%s%N)
# The world starts once the planner process is up (its components made), and no
# sooner than 3 s after the planner's start: that head start is the clock offset
# under test, not a guess at how long starting takes.
planner_up_3s_ago() {
  log_has planner.log "running [0-9]+ component" && [ $(( $(date +%s%N) - planner_start )) -ge 3000000000 ]
}
wait_for 60 planner_up_3s_ago || { echo "FAIL: the planner did not come up"; cat planner.log; exit 1; }
"$alphanav" run "$dir/split_world.yaml" --time-scale 2 >world.log 2>&1 &
world=$!
wait $world
rc=$?
kill -INT $planner; wait $planner
fail=0
[ $rc -eq 0 ] && grep -q "goal reached" world.log && echo "ok: goal reached" || { echo "FAIL: world exit $rc"; fail=1; }
grep -q "following /clock" planner.log && echo "ok: the planner followed /clock" ||
  { echo "FAIL: the planner did not follow /clock"; fail=1; }
# On its own clock the planner would be the 3 s head start ahead: every costmap would look
# at least that old. A loaded machine may make one genuinely late by a second or so.
oldest=$(grep -o 'costmap is [0-9.]* s old' planner.log | awk '{ if ($3 > m) m = $3 } END { print m + 0 }')
awk -v a="$oldest" 'BEGIN { exit !(a < 2.5) }' && echo "ok: no costmap looked as old as the clock offset (oldest seen: $oldest s)" ||
  { echo "FAIL: the planner saw a costmap $oldest s old: not on the world's clock"; grep -m3 "costmap_timeout" planner.log; fail=1; }
[ $fail -eq 0 ] || { tail -30 world.log; tail -30 planner.log; }
exit $fail
