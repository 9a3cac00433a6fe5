#!/usr/bin/env bash
# Bags end to end: the sim demo records itself (zstd) into its --output
# folder; `alphanav bag info` reads it; the npm reader (@mcap/core,
# @mcap/support, @foxglove/rosmsg2-serialization) decodes every message of it
# from its own schemas; `alphanav record` writes lz4 and uncompressed bags
# the reader decodes too; a recorder killed with SIGKILL leaves a bag that
# `bag info` still reads, saying it was not closed; and the sim bag played
# back (--clock) into params/replay_costmap.yaml gives a costmap.
# The npm part skips (77) without node or the packages.
set -u
alphanav="$(realpath "$1")"
probe="$(realpath "$2")"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
. "$here/../lib/wait.sh"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
work="$(mktemp -d)"
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done; wait 2>/dev/null; rm -rf "$work"' EXIT
fail=0
npm_ok=1
command -v node >/dev/null && [ -d "$here/node_modules/@mcap/core" ] || { npm_ok=0; echo "note: node or @mcap/core missing: the npm reader's checks are skipped"; }
mcap_check() { [ $npm_ok -eq 1 ] || return 0; node "$here/mcap_check.mjs" "$@" || fail=1; }
# bag_holds FOLDER BYTES: its .mcap has more than BYTES on disk (chunks are written as they fill).
bag_holds() { [ "$(stat -c %s "$1"/*.mcap 2>/dev/null || echo 0)" -gt "$2" ]; }

# 1. The sim demo records itself.
(cd "$work" && timeout 170 "$alphanav" run "$root/params/sim_demo.yaml" --time-scale 2 --output "$work/out" \
  --params-file "$here/any_port.params.yaml" >"$work/sim.log" 2>&1)
[ $? -eq 0 ] && echo "ok: the sim demo ran to its goal" || { echo "FAIL: the sim demo: $(tail -5 "$work/sim.log")"; fail=1; }
bag="$(ls -d "$work"/out/rosbag2_* 2>/dev/null | head -1)"
if [ -z "$bag" ] || [ ! -f "$bag/metadata.yaml" ]; then
  echo "FAIL: no bag folder with metadata.yaml in --output: $(ls "$work/out")"; exit 1
fi
"$alphanav" bag info "$bag" >"$work/info.txt" 2>&1 || { echo "FAIL: bag info: $(cat "$work/info.txt")"; fail=1; }
grep -q "Closed:            yes" "$work/info.txt" && grep -q "Topic: /costmap | Type: nav_msgs/msg/OccupancyGrid" "$work/info.txt" &&
  grep -q "zstd" "$work/info.txt" && echo "ok: bag info: $(grep Messages "$work/info.txt" | tr -s ' '), $(grep -c 'Topic:' "$work/info.txt") topics, zstd" ||
  { echo "FAIL: bag info says:"; cat "$work/info.txt"; fail=1; }
mcap_check "$bag"/*.mcap --compression zstd \
  --require-topics /costmap,/plan,/tf,/tf_static,/odom,/camera/camera/depth/image_rect_raw,/camera/camera/depth/camera_info,/map

# The costmap's per-frame update time over the bag's depth frames.
"$alphanav" bench costmap --bag "$bag" --json >"$work/bench.json" 2>&1 && grep -q '"runs":[1-9]' "$work/bench.json" &&
  echo "ok: bench costmap --bag: $(cat "$work/bench.json")" || { echo "FAIL: bench costmap --bag: $(cat "$work/bench.json")"; fail=1; }

# 2. alphanav record, lz4 and none, beside a talker.
cat >"$work/talk.yaml" <<'YAML'
components:
  - type: talker
    parameters:
      - {period: 0.05}
YAML
"$alphanav" run "$work/talk.yaml" >"$work/talker.log" 2>&1 &
pids+=($!)
# Until a few chunks are on disk (a deadline, not a fixed span: discovery takes its time on a busy machine).
for c in lz4 none; do
  "$alphanav" record -o "$work/rec_$c" --topics /chatter --compression "$c" --chunk-size 4096 >"$work/rec_$c.log" 2>&1 &
  rec=$!
  wait_for 60 bag_holds "$work/rec_$c" 6000
  kill -INT "$rec"; wait "$rec"
  [ $? -eq 0 ] && [ -f "$work/rec_$c/metadata.yaml" ] && echo "ok: alphanav record --compression $c" ||
    { echo "FAIL: record $c: $(tail -5 "$work/rec_$c.log")"; fail=1; }
  mcap_check "$work/rec_$c"/*.mcap --require-topics /chatter
done

# 3. SIGINT closes the bag properly; after SIGKILL every complete chunk is still read, and the bag says it
#    was not closed.
"$alphanav" record -o "$work/interrupted" --topics /chatter --chunk-size 4096 >"$work/int.log" 2>&1 &
rec=$!
wait_for 60 log_has "$work/int.log" "recording /chatter"
wait_for 60 bag_holds "$work/interrupted" 6000
kill -INT "$rec"; wait "$rec"; rc=$?
"$alphanav" bag info "$work/interrupted" >"$work/int_info.txt" 2>&1
[ $rc -eq 0 ] && grep -q "Closed:            yes" "$work/int_info.txt" && [ -f "$work/interrupted/metadata.yaml" ] &&
  ! grep -q "Messages:          0$" "$work/int_info.txt" &&
  echo "ok: SIGINT: the bag closed properly ($(grep Messages "$work/int_info.txt" | tr -s ' '))" ||
  { echo "FAIL: SIGINT (exit $rc): $(cat "$work/int_info.txt")"; fail=1; }
"$alphanav" record -o "$work/killed" --all --chunk-size 4096 >"$work/killed.log" 2>&1 &
rec=$!
wait_for 60 log_has "$work/killed.log" "recording /chatter"
# Small chunks: a few are on disk within seconds of the talker's 20 messages a second.
wait_for 60 bag_holds "$work/killed" 10000
kill -9 "$rec"; wait "$rec" 2>/dev/null
"$alphanav" bag info "$work/killed"/*.mcap >"$work/killed_info.txt" 2>&1
grep -q "Closed:            NO" "$work/killed_info.txt" && echo "ok: a killed recorder's bag reads, and says it was not closed" ||
  { echo "FAIL: bag info of the killed bag:"; cat "$work/killed_info.txt"; fail=1; }

# 4. Replay: the sim bag, with /clock, into the costmap builder and the planner.
(cd "$work" && exec "$alphanav" run "$root/params/replay_costmap.yaml" --params-file "$here/any_port.params.yaml" \
  >"$work/replay.log" 2>&1) &
pids+=($!)
"$alphanav" play "$bag" --clock --topics /camera/camera/depth/image_rect_raw /camera/camera/depth/camera_info /tf /tf_static /odom /map \
  >"$work/play.log" 2>&1 &
pids+=($!)
"$probe" costmap /costmap 90 && echo "ok: the replayed bag gave a costmap" ||
  { echo "FAIL: no costmap from the replay"; tail -20 "$work/replay.log"; tail -10 "$work/play.log"; fail=1; }
exit $fail
