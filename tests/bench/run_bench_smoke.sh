#!/usr/bin/env bash
# The bench and plan commands end to end on small workloads: exact results
# (a mismatch makes the bench exit 3), stable JSON keys, clear usage errors.
# Timing is never asserted here; the benches themselves are the speed proof.
set -u
alphanav="$1"
shared="$2"
if [ ! -d "$shared/benchmarks" ]; then
  echo "skipped: shared data $shared/benchmarks is absent"
  exit 0
fi
m="$shared/benchmarks/movingai"
n="$shared/benchmarks/nav2_maps"
failures=0
check() {  # name, command...
  local name="$1"; shift
  local out rc
  out="$("$@" 2>&1)"; rc=$?
  if [ $rc -eq 0 ]; then echo "ok: $name"; else echo "FAIL: $name (exit $rc): $out"; failures=$((failures + 1)); fi
  LAST="$out"
}
has() {  # name, fixed string
  if grep -qF -- "$2" <<<"$LAST"; then echo "ok: $1"; else echo "FAIL: $1: no '$2' in: $LAST"; failures=$((failures + 1)); fi
}

for algo in dstar_lite astar dijkstra; do
  check "movingai arena2 $algo" "$alphanav" bench movingai --map "$m/dao/arena2.map" --algo $algo --every 60 --json
  has "movingai json $algo" '"mismatches":0'
  has "movingai json keys $algo" '"scenarios":[{"index":0,"start":['
done
check "replan tb3 (3 pairs)" "$alphanav" bench replan --map "$n/tb3_sandbox.yaml" \
  --events "$n/scenarios/tb3_sandbox_events.tsv" --pairs 3 --json
has "replan json" '"mismatches":0}'
has "replan kinds" '"kind":"event2"'
has "replan runs" '"dijkstra_always":['
for catch_up in "" --no-catch-up; do
  check "replan tb3 noisy events $catch_up" "$alphanav" bench replan --map "$n/tb3_sandbox.yaml" \
    --events "$n/scenarios/tb3_sandbox_events.tsv" --pairs 3 --runs dstar_lite,astar_diff --noisy-events $catch_up --json
  has "replan noisy json $catch_up" '"noisy_events":true'
  has "replan noisy optimal $catch_up" '"mismatches":0}'
done
check "paper (2 pairs)" "$alphanav" bench paper --shared "$shared" --pairs 2
has "paper table" "Table III"
check "costmap bench" "$alphanav" bench costmap --shared "$shared" --iterations 4 --json
has "costmap json" '"cases":[{"name":"synthetic_640x480","width":640,"height":480,"p50_us":'
# The depth filters: at 2 m the chain must remove the noise's extra lethal cells and their flicker.
check "filters bench" "$alphanav" bench filters --shared "$shared" --frames 12 --runs 2
if python3 - "$LAST" <<'PY'; then echo "ok: filters help at 2 m"; else echo "FAIL: filters at 2 m: $LAST"; failures=$((failures + 1)); fi
import json, sys
q = {r["distance_m"]: r for r in json.loads(sys.argv[1])["quality"]}[2]
assert q["precision_filtered"] > q["precision_raw"] and q["recall_filtered"] >= 0.99, q
assert q["flipped_cells_per_frame_filtered"] < q["flipped_cells_per_frame_raw"], q
assert q["changed_frames_filtered"] < q["changed_frames_raw"], q
PY
bad_filters_out="$("$alphanav" bench filters --filters spatial,tmporal 2>&1)"
grep -qF "'tmporal' is not one of" <<<"$bad_filters_out" && echo "ok: unknown filter named" ||
  { echo "FAIL: unknown filter: $bad_filters_out"; failures=$((failures + 1)); }
check "service bench" "$alphanav" bench service --map "$n/tb3_sandbox.yaml" --requests 10 --paced 2 --json
has "service json" '"name":"reuse_max","count":10,"rtt_p50_us":'
has "service unchanged windows" '"name":"unchanged_window_max","count":10,"rtt_p50_us":'
has "service server cpu" '"server_cpu_us":'
# A flood of good and bad requests from 4 clients, 10 in flight each: every one answered as expected.
check "flood" "$alphanav" bench flood --map "$n/tb3_sandbox.yaml" --requests 200 --json
has "flood all answered" '"requests":800,"answered":800,"as_expected":800'
has "flood plans after" '"plans_after_flood":true'
check "plan metres" "$alphanav" plan --map "$n/tb3_sandbox.yaml" --start=-1.5,-0.5 --goal 1.5,0.5 --json
has "plan json" '"path":[['

# Bad input: exit code 2 and a message naming what was wrong.
bad() {  # name, expected text, command...
  local name="$1" want="$2"; shift 2
  local out rc
  out="$("$@" 2>&1)"; rc=$?
  if [ $rc -ne 0 ] && grep -qF -- "$want" <<<"$out"; then echo "ok: $name"; else
    echo "FAIL: $name (exit $rc): $out"; failures=$((failures + 1)); fi
}
bad "unknown algo" "bfs" "$alphanav" plan --map "$n/tb3_sandbox.yaml" --start 0,0 --goal 1,1 --algo bfs
bad "start outside" "--start" "$alphanav" plan --map "$n/tb3_sandbox.yaml" --start 50,0 --goal 1,1
bad "bad pair" "'1;2'" "$alphanav" plan --map "$n/tb3_sandbox.yaml" --start '1;2' --goal 1,1
bad "unknown option" "--frob" "$alphanav" bench movingai --map "$m/dao/arena2.map" --frob
bad "missing map" "/nonexistent.map" "$alphanav" bench movingai --map /nonexistent.map
bad "goal in a wall" "goal" "$alphanav" plan --map "$m/dao/arena2.map" --start 5,112 --goal 0,0

[ $failures -eq 0 ] && echo "all bench smoke checks passed"
[ $failures -eq 0 ]
