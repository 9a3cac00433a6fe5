#!/usr/bin/env bash
# params/nav2_planner.yaml in one process (goal tolerance 0 from a params file,
# so a goal in the wall is refused rather than moved); a ComputePathToPose
# client written as rcl_action + rmw_fastrtps write one (raw Fast DDS) in
# another. The client starts once the latched costmap is on the wire
# (dds_probe), not after a guessed time. With a fifth argument, that program
# (a Cyclone DDS status reader) runs last, joining after the goals ended.
# Then a clean SIGINT.
set -u
alphanav="$1"
client="$2"
launch="$3"
probe="$4"
late_reader="${5:-}"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
log="$(mktemp)"
params="$(mktemp --suffix=.yaml)"
trap 'rm -f "$log" "$params"' EXIT
printf 'planner_server:\n  ros__parameters:\n    tolerance: 0.0\n' >"$params"
"$alphanav" run "$launch" --params-file "$params" >"$log" 2>&1 &
server=$!
"$probe" costmap /costmap 60 || { echo "FAIL: no latched costmap within 60 s"; kill -INT $server; wait $server; cat "$log"; exit 1; }
"$client" /compute_path_to_pose
rc=$?
if [ -n "$late_reader" ]; then
  . "$(dirname "$0")/../interop/cyclone_env.sh"
  "$late_reader" /compute_path_to_pose || { echo "FAIL: the late Cyclone status reader"; rc=1; }
fi
kill -INT $server
wait $server
src=$?
cat "$log"
[ $src -eq 0 ] || { echo "FAIL: server exit $src after SIGINT"; rc=1; }
grep -q "compute_path_to_pose goal .* aborted: planner_id 'NoSuchPlanner'" "$log" ||
  { echo "FAIL: the INVALID_PLANNER abort was not logged"; rc=1; }
exit $rc
