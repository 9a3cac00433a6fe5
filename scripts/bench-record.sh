#!/usr/bin/env bash
# What recording costs: `alphanav record` of a 30 Hz 640×480 16-bit depth
# stream (the D435's, ≈ 18 MB/s: depth_player replaying params/worlds/room_frames,
# or ../shared/depth when present, in a loop) for SECONDS, with each chunk
# compression; the recorder process' CPU from /proc, in % of one core. Prints JSON.
#   scripts/bench-record.sh [SECONDS]   (default 20)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
alphanav="${ALPHANAV:-$root/build/alphanav}"
seconds="${1:-20}"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
. "$root/tests/lib/wait.sh"
work="$(mktemp -d)"
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null; rm -rf "$work"' EXIT
frames="$root/params/worlds/room_frames"
if [ -d "$root/../shared/depth" ]; then
  frames="$work/frames"; mkdir -p "$frames"; cp "$root/params/worlds/room_frames/camera_info.yaml" "$frames/"
  for f in "$root"/../shared/depth/open3d_redwood_livingroom1_depth_0000*.png "$root"/../shared/depth/open3d_tum_depth.png; do
    [ -f "$f" ] && cp "$f" "$frames/"
  done
fi
cat >"$work/camera.yaml" <<YAML
components:
  - type: depth_player
    parameters:
      - {folder: "$frames", rate: 30.0, loop: true}
YAML
"$alphanav" run "$work/camera.yaml" >"$work/camera.log" 2>&1 &
pids+=($!)
ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }
echo "{"
echo "  \"bench\": \"record_cpu\", \"seconds\": $seconds, \"stream\": \"/camera/camera/depth/image_rect_raw at 30 Hz\","
echo "  \"runs\": ["
first=1
for c in zstd lz4 none; do
  "$alphanav" record -o "$work/bag_$c" --topics /camera/camera/depth/image_rect_raw --compression "$c" \
    >"$work/rec_$c.log" 2>&1 &
  rec=$!
  wait_for 30 log_has "$work/rec_$c.log" "recording /camera" || { cat "$work/rec_$c.log" >&2; exit 1; }
  sleep 2  # the reader matched: the measured window is steady recording, not start-up
  t0=$(date +%s.%N); c0=$(ticks $rec)
  sleep "$seconds"
  c1=$(ticks $rec); t1=$(date +%s.%N)
  kill -INT $rec; wait $rec || true
  count=$(grep -o 'closed: [0-9]* messages' "$work/rec_$c.log" | grep -o '[0-9]*' || echo 0)
  size=$(du -sb "$work/bag_$c" | cut -f1)
  awk -v c="$c" -v t0="$t0" -v t1="$t1" -v c0="$c0" -v c1="$c1" -v n="$count" -v b="$size" -v first="$first" 'BEGIN {
    w = t1 - t0; cpu = 100 * (c1 - c0) / 100 / w;
    printf "%s    {\"compression\": \"%s\", \"cpu_percent_of_one_core\": %.2f, \"messages\": %d, \"bag_mbytes\": %.1f}",
      (first ? "" : ",\n"), c, cpu, n, b / 1e6 }'
  first=0
done
echo ""
echo "  ],"
echo "  \"budget_percent\": 15"
echo "}"
