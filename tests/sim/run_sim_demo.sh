#!/usr/bin/env bash
# The main job end to end: params/sim_demo.yaml must reach its goal (exit 0)
# with both obstacles dropped, the plan repaired because of them, requests
# served mostly by reuse, and the robot never pushing into an obstacle.
set -u
any_port="$(cd "$(dirname "${BASH_SOURCE[0]}")/../foxglove" && pwd)/any_port.params.yaml"  # foxglove_server on a free port
alphanav="$(realpath "$1")"
launch="$(realpath "$2")"
drops="${3:-2}"  # obstacles the launch file drops onto the path
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
work="$(mktemp -d)"
log="$work/log"
trap 'rm -rf "$work"' EXIT
# At twice real time: the run checks the node clock too (every component on it).
t0=$(date +%s.%N)
(cd "$work" && timeout 170 "$alphanav" run "$launch" --time-scale 2 \
  --params-file "$any_port" >"$log" 2>&1)
rc=$?
wall=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
fail=0
check() { if grep -qE -- "$1" "$log"; then echo "ok: $2"; else echo "FAIL: $2"; fail=1; fi; }
[ $rc -eq 0 ] && echo "ok: exit 0" || { echo "FAIL: exit $rc"; fail=1; }
check "navigator\]: goal reached" "goal reached"
[ "$(grep -c 'obstacle dropped' "$log")" -ge "$drops" ] && echo "ok: $drops obstacle(s) dropped" || { echo "FAIL: obstacles"; fail=1; }
replans=$(grep -o 'replan [0-9]*' "$log" | tail -1 | awk '{print $2}')
reuses=$(grep -o 'reuse [0-9]*' "$log" | tail -1 | awk '{print $2}')
# Each dropped box on the path forces a repair; how many more follow depends on how
# many frames it takes to fill the box in (the camera rate, i.e. the CPU), not asserted.
[ "${replans:-0}" -ge "$drops" ] && echo "ok: $replans replans (>= $drops, one per dropped box)" ||
  { echo "FAIL: replans ${replans:-0} < $drops dropped boxes"; fail=1; }
[ "${reuses:-0}" -ge 1 ] && echo "ok: $reuses reuses" || { echo "FAIL: reuses ${reuses:-0}"; fail=1; }
check "collisions 0" "no collisions"
# run_report.json agrees with the stats the navigator counted.
report="$work/run_report.json"
if [ -s "$report" ] && [ -s "$work/run.png" ]; then
  echo "ok: run_report.json and run.png written"
  num() { grep -o "\"$1\":[-0-9.e+]*" "$report" | head -1 | cut -d: -f2; }
  rep=$(num replan); reu=$(num reuse); ini=$(num initial); dev=$(num deviation); err=$(num error)
  [ -n "$rep" ] && [ $(( rep - replans )) -le 1 ] && [ $(( replans - rep )) -le 1 ] &&
    echo "ok: report replans $rep ~ navigator $replans" || { echo "FAIL: report replans '$rep' vs $replans"; fail=1; }
  grep -q '"reached":true' "$report" && echo "ok: report says reached" || { echo "FAIL: report not reached"; fail=1; }
  listed=$(grep -o '"reason":"[a-z]*"' "$report" | wc -l)
  [ "$listed" -eq $(( ini + rep + reu + dev + err )) ] && echo "ok: every request listed ($listed)" ||
    { echo "FAIL: $listed requests listed, counts say $(( ini + rep + reu + dev + err ))"; fail=1; }
  for k in duration_s distance_m planning_ms_total planning_ms_max cpu_s peak_rss_mb precision recall update_ms_mean; do
    [ -n "$(num $k)" ] && echo "ok: $k = $(num $k)" || { echo "FAIL: no $k in the report"; fail=1; }
  done
  # The paper's point: with the obstacles seen, most requests need no search at all.
  total=$(( ini + rep + reu + dev + err ))
  [ $(( 2 * reu )) -gt "$total" ] && echo "ok: $reu of $total requests served by reuse" ||
    { echo "FAIL: only $reu of $total requests served by reuse"; fail=1; }
  # Node time ran faster than the wall clock (2x asked; allow a loaded CI machine).
  awk -v d="$(num duration_s)" -v w="$wall" 'BEGIN { exit !(d >= 1.3 * w) }' &&
    echo "ok: $(num duration_s) s of node time in $wall s wall" || { echo "FAIL: $(num duration_s) s node time in $wall s wall"; fail=1; }
  # The camera saw the dropped boxes: most true obstacles it observed are in the costmap.
  awk -v r="$(num recall)" 'BEGIN { exit !(r >= 0.8) }' && echo "ok: recall $(num recall) >= 0.8" ||
    { echo "FAIL: recall $(num recall)"; fail=1; }
  cat "$report"
else
  echo "FAIL: no run_report.json / run.png"; fail=1
fi
[ $fail -eq 0 ] || cat "$log"
exit $fail
