#!/usr/bin/env bash
# compressedDepth end to end: depth_player publishes a frame as
# image_transport's compressed_depth does (sensor_msgs/CompressedImage,
# "16UC1; compressedDepth png"), costmap_builder reads it with
# depth_transport: compressedDepth, and the costmap's lethal cells are those
# of the same frame sent raw. Both runs record /costmap; costmap_compare.mjs
# (@mcap/core) compares them. Skipped (77) without node.
set -u
alphanav="$(realpath "$1")"
. "$(dirname "${BASH_SOURCE[0]}")/npm_env.sh"
need_npm @mcap/core
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
frames="$work/frames"; mkdir -p "$frames"
cp "$root"/params/worlds/room_frames/{frame_000.png,camera_info.yaml} "$frames/"
fail=0
for transport in raw compressedDepth; do
  cat >"$work/$transport.yaml" <<YAML
components:
  - type: depth_player
    parameters:
      - {folder: "$frames", rate: 2.0, loop: true, publish_tf: true, robot_pose: [-1.5, 0.0, 0.0], depth_transport: $transport}
  - type: costmap_builder
    parameters:
      - use_static_map: false
        width: 4.0
        height: 4.0
        origin_x: -2.0
        origin_y: -2.0
        camera_mount: {xyz: [0.1, 0.0, 0.1], rpy: [0.0, 0.0, 0.0]}
        publish_frequency: 2.0
        depth_transport: $transport
  - type: recorder
    parameters:
      - {topics: [/costmap], output_dir: "$work", bag_name: $transport, duration: 5.0}
YAML
  (cd "$work" && timeout 90 "$alphanav" run "$transport.yaml" >"$transport.log" 2>&1)
  [ $? -eq 0 ] && echo "ok: $transport run" || { echo "FAIL: $transport run: $(tail -5 "$work/$transport.log")"; fail=1; }
done
grep -q "compressedDepth" "$work/compressedDepth.log" && echo "ok: $(grep -m1 'playing' "$work/compressedDepth.log" | sed 's/.*\]: //')"
node "$here/costmap_compare.mjs" "$work"/raw/*.mcap "$work"/compressedDepth/*.mcap --min 1.0 || fail=1
exit $fail
