#!/usr/bin/env bash
# params/planner_demo.yaml in one process; a GetPlan client written as
# rmw_fastrtps writes one (raw Fast DDS) in another. Then a clean SIGINT.
# The first request goes out once the latched costmap is on the wire (dds_probe),
# not after a guessed time: on a loaded machine the costmap comes later.
set -u
alphanav="$1"
client="$2"
launch="$3"
probe="$4"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
"$alphanav" run "$launch" >"$log" 2>&1 &
server=$!
"$probe" costmap /costmap 60 || { echo "FAIL: no latched costmap within 60 s"; kill -INT $server; wait $server; cat "$log"; exit 1; }
"$client" /plan -1.5 0.0 1.5 1.0
rc=$?
# An unreachable goal (inside the wall): an empty plan, still correlated.
"$client" /plan -1.5 0.0 -1.98 0.0
[ $? -eq 3 ] || { echo "FAIL: no correlated empty reply for a goal in the wall"; rc=1; }
kill -INT $server
wait $server
src=$?
cat "$log"
[ $src -eq 0 ] || { echo "FAIL: server exit $src after SIGINT"; rc=1; }
grep -q "plan request failed: goal cell" "$log" || { echo "FAIL: the failure was not logged"; rc=1; }
exit $rc
