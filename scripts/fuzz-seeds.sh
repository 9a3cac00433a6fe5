#!/usr/bin/env bash
# fuzz-seeds.sh OUT BIN_DIR [SUFFIX]: the seed corpus of every fuzz target, in
# OUT/<target>/, from the files the project ships (params, launch files, maps,
# camera_info, ../shared's maps and depth frames when present), fuzz/seeds/,
# and what each binary in BIN_DIR (<target>SUFFIX) writes with ALPHANAV_FUZZ_SEEDS.
# Used by scripts/fuzz.sh and by the replay tests.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$1" bin="$2" suffix="${3:-}"
shared="${ALPHANAV_SHARED_DIR:-$root/../shared}"
targets=(fuzz_params_yaml fuzz_launch_yaml fuzz_map_files fuzz_compressed_depth fuzz_mcap fuzz_foxglove_client fuzz_messages)
for t in "${targets[@]}"; do mkdir -p "$out/$t"; done
shopt -s nullglob
for f in "$root"/params/*.params.yaml "$root"/tests/hostile/params/*.params.yaml; do cp "$f" "$out/fuzz_params_yaml/"; done
for f in "$root"/params/*.yaml "$root"/tests/hostile/*/*.launch.yaml; do
  case "$f" in *.params.yaml) ;; *) cp "$f" "$out/fuzz_launch_yaml/" ;; esac
done
# fuzz_map_files: the first byte picks the parser (0 map yaml, 1 PGM, 2 .map, 3 .scen, 4 camera_info, 5 PNG16).
prefixed() {  # byte, file
  { printf "\\x0$1"; cat "$2"; } >"$out/fuzz_map_files/$1_$(basename "$2")"
}
for f in "$root"/params/worlds/*.yaml "$root"/tests/hostile/maps/*.yaml; do
  case "$f" in *.camera_info.yaml) prefixed 4 "$f" ;; *.launch.yaml) ;; *) prefixed 0 "$f" ;; esac
done
for f in "$root"/params/worlds/*.pgm "$root"/tests/hostile/maps/*.pgm; do prefixed 1 "$f"; done
for f in "$root"/tests/hostile/maps/*.map; do prefixed 2 "$f"; done
maps=("$shared"/benchmarks/movingai/*/*.map)
for f in "${maps[@]:0:3}"; do prefixed 2 "$f"; done
scens=("$shared"/benchmarks/movingai/*/*.scen)
for f in "${scens[@]:0:2}"; do prefixed 3 "$f"; done
for f in "$root"/params/cameras/*.yaml; do prefixed 4 "$f"; done
for f in "$root"/tests/hostile/depth/*.png; do prefixed 5 "$f"; done
cp "$root"/fuzz/seeds/fuzz_foxglove_client/* "$out/fuzz_foxglove_client/"
for t in fuzz_compressed_depth fuzz_mcap fuzz_messages; do
  ALPHANAV_FUZZ_SEEDS="$out/$t" "$bin/$t$suffix" -runs=0 >/dev/null 2>&1 || ALPHANAV_FUZZ_SEEDS="$out/$t" "$bin/$t$suffix" >/dev/null
done
for t in "${targets[@]}"; do
  n=$(find "$out/$t" -type f | wc -l)
  [ "$n" -gt 0 ] || { echo "fuzz-seeds: no seed for $t" >&2; exit 1; }
done
