#!/usr/bin/env bash
# Builds planner_core's unit tests for aarch64 (the Pi) with Debian's cross
# compiler and runs them under qemu-user: D* Lite's exact costs depend on how
# the target rounds (one rounding per value, no fused multiply-add), so this
# checks the Pi's arithmetic without a Pi. Minutes, not the hour an emulated
# image build takes. Extra arguments go to the test binary.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${ALPHANAV_AARCH64_DIR:-$root/build-aarch64}"
need=(g++-aarch64-linux-gnu qemu-user libeigen3-dev catch2)
missing=()
for p in "${need[@]}"; do dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
mkdir -p "$out/include"
# Only Catch2 from the host's include tree: a plain -I/usr/include would put
# the host's C library headers before the cross compiler's.
ln -sfn /usr/include/catch2 "$out/include/catch2"
src="$root/planner_core/src"
tests="$root/tests"
aarch64-linux-gnu-g++ -O3 -DNDEBUG -std=c++17 -ffp-contract=off -static \
  -I"$root/planner_core/include" -I"$root/components/costmap_2d/include" -I/usr/include/eigen3 -I"$out/include" \
  "$tests/catch_main.cpp" "$tests/planner_core/test_costmap.cpp" "$tests/planner_core/test_errors.cpp" \
  "$tests/planner_core/test_policy.cpp" "$tests/planner_core/test_dstar_properties.cpp" \
  "$src/grid_geometry.cpp" "$src/costmap.cpp" "$root/components/costmap_2d/src/inflation.cpp" "$src/planner.cpp" "$src/astar.cpp" "$src/dstar_lite.cpp" \
  "$src/dstar_lite_guided.cpp" "$src/replanning_policy.cpp" -o "$out/test_planner_core"
qemu-aarch64 "$out/test_planner_core" "$@"
