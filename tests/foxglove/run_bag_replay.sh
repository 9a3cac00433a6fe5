#!/usr/bin/env bash
# A bag we did not write replays into the stack: mcap_write.mjs (@mcap/core's
# writer, zstd chunks) turns depth frames (../shared/depth's Redwood frames,
# else params/worlds/room_frames), their camera_info and /tf into a bag;
# `alphanav play --clock` feeds it to costmap_builder (use_sim_time); the
# costmap's lethal cells must be those the same frame gives straight from
# depth_player (the reference run; one frame, so that both end on one scene). Both runs record /costmap with
# `recorder`; costmap_compare.mjs reads them. Skipped (77) without node.
set -u
alphanav="$(realpath "$1")"
. "$(dirname "${BASH_SOURCE[0]}")/npm_env.sh"
need_npm @mcap/core
work_dir
fail=0
shared="$root/../shared/depth"
if [ -f "$shared/open3d_redwood_livingroom1_depth_00000.png" ]; then
  frames="$work/frames"; mkdir -p "$frames"
  cp "$shared"/open3d_redwood_livingroom1_depth_00000.png "$frames/"
  k="525,525,319.5,239.5"  # Open3D's PrimeSenseDefault (shared/depth/README.md)
  printf 'image_width: 640\nimage_height: 480\ncamera_matrix:\n  rows: 3\n  cols: 3\n  data: [525, 0, 319.5, 0, 525, 239.5, 0, 0, 1]\ndistortion_model: plumb_bob\ndistortion_coefficients:\n  rows: 1\n  cols: 5\n  data: [0, 0, 0, 0, 0]\n' \
    >"$frames/camera_info.yaml"
  echo "frames: ../shared/depth (Redwood 00000)"
else
  frames="$work/frames"; mkdir -p "$frames"
  cp "$root"/params/worlds/room_frames/{frame_000.png,camera_info.yaml} "$frames/"
  k="382.6,382.6,319.0,246.3"
  echo "note: ../shared/depth is absent: frames from params/worlds/room_frames"
fi
cat >"$work/costmap.params.yaml" <<'YAML'
costmap_builder:
  ros__parameters:
    use_static_map: false
    width: 8.0
    height: 8.0
    origin_x: -4.0
    origin_y: -4.0
    camera_mount: {xyz: [0.1, 0.0, 0.1], rpy: [0.0, 0.0, 0.0]}
    publish_frequency: 2.0
    depth_timeout: 2.0
    obstacle_layer: {max_range: 4.0, window: 4.0}
YAML
cat >"$work/reference.yaml" <<YAML
components:
  - type: depth_player
    parameters:
      - {folder: "$frames", rate: 2.0, loop: true, publish_tf: true, robot_pose: [0.0, 0.0, 0.0]}
  - type: costmap_builder
    parameters: [costmap.params.yaml]
  - type: recorder
    parameters:
      - {topics: [/costmap], output_dir: "$work", bag_name: reference, duration: 6.0}
YAML
cat >"$work/replay.yaml" <<YAML
use_sim_time: true
components:
  - type: costmap_builder
    parameters: [costmap.params.yaml]
  - type: recorder
    parameters:
      - {topics: [/costmap], output_dir: "$work", bag_name: replay, duration: 6.0}
YAML
node "$here/mcap_write.mjs" "$work/npm.mcap" --frames "$frames" --k "$k" --pose 0,0,0 --rate 2 --seconds 12 || exit 1
"$alphanav" bag info "$work/npm.mcap" | grep -E "Messages|Compression" | tr -s ' '

# The reference: the frames straight from depth_player.
(cd "$work" && timeout 90 "$alphanav" run reference.yaml >reference.log 2>&1)
[ $? -eq 0 ] && echo "ok: reference run" || { echo "FAIL: reference run: $(tail -5 "$work/reference.log")"; fail=1; }
# The replay: the npm-written bag, on its own time.
(cd "$work" && exec timeout 120 "$alphanav" run replay.yaml >replay.log 2>&1) &
replay=$!
pids+=($replay)
wait_for 30 log_has "$work/replay.log" "use_sim_time: waiting for /clock|recording 1 topic"
"$alphanav" play "$work/npm.mcap" --clock >"$work/play.log" 2>&1 &
pids+=($!)
wait "$replay"
rc=$?
[ $rc -eq 0 ] && echo "ok: replay run" || { echo "FAIL: replay run (exit $rc): $(tail -8 "$work/replay.log")"; tail -5 "$work/play.log"; fail=1; }
node "$here/costmap_compare.mjs" "$work"/reference/*.mcap "$work"/replay/*.mcap || fail=1
exit $fail
