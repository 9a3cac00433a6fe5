#!/usr/bin/env bash
# Failure injection: the camera goes silent mid-run. The costmap stops being
# refreshed (depth_timeout), the planner refuses the stale costmap, and the
# navigator stops the robot: it must end close to where the camera died.
set -u
any_port="$(cd "$(dirname "${BASH_SOURCE[0]}")/../foxglove" && pwd)/any_port.params.yaml"  # foxglove_server on a free port
alphanav="$1"
launch="$2"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cat >"$work/failure.params.yaml" <<'Y'
simulator:
  ros__parameters:
    camera.stop_after: 8.0
navigator:
  ros__parameters:
    goal_timeout: 18.0
Y
cd "$work"  # the run writes its bag here
timeout 60 "$alphanav" run "$launch" --params-file "$work/failure.params.yaml" \
  --params-file "$any_port" >"$work/log" 2>&1
rc=$?
fail=0
[ $rc -eq 3 ] && echo "ok: gave up (exit 3)" || { echo "FAIL: exit $rc"; fail=1; }
stop=$(grep -o 'with the robot at ([^)]*)' "$work/log" | sed 's/.*robot at (//; s/)$//')
final=$(grep -o 'final pose ([^,]*, [^,]*' "$work/log" | sed 's/final pose (//')
echo "camera died at: $stop; final: $final"
if [ -n "$stop" ] && [ -n "$final" ]; then
  awk -v a="$stop" -v b="$final" 'BEGIN { split(a, p, ", "); split(b, q, ", ");
    d = sqrt((p[1]-q[1])^2 + (p[2]-q[2])^2); printf "moved %.2f m after the camera died\n", d; exit !(d < 0.6) }' ||
    { echo "FAIL: the robot kept driving"; fail=1; }
else
  echo "FAIL: poses not logged"; fail=1
fi
grep -q "planning failed, stopping" "$work/log" && echo "ok: the navigator stopped on the failing plan" ||
  { echo "FAIL: no planning failure logged"; fail=1; }
[ $fail -eq 0 ] || cat "$work/log"
exit $fail
