#!/usr/bin/env bash
# fuzz.sh [SECONDS] [TARGET...] — builds the fuzz targets (fuzz/) with clang,
# libFuzzer, ASan and UBSan in build-fuzz/, seeds each from the shipped files
# (scripts/fuzz-seeds.sh) and runs each for SECONDS (default 60), two at a
# time. The corpus grows in build-fuzz/corpus/<target>/ from run to run; a
# crash, leak, UB report or timeout leaves its input in build-fuzz/findings/
# (copy it into tests/hostile/fuzz/<target>/ once fixed: the replay test keeps
# it). Prints runs, coverage and findings per target; exits 1 on any finding.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
shift || true
all=(fuzz_params_yaml fuzz_launch_yaml fuzz_map_files fuzz_compressed_depth fuzz_mcap fuzz_foxglove_client fuzz_messages)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")
for t in "${targets[@]}"; do
  [[ " ${all[*]} " == *" $t "* ]] || { echo "fuzz.sh: unknown target '$t' (${all[*]})" >&2; exit 2; }
done
"$root/scripts/install-deps.sh" >/dev/null
if ! command -v clang++ >/dev/null || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1 &&
  ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-aarch64.a >/dev/null 2>&1; then
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends clang libclang-rt-dev ||
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends clang libclang-rt-14-dev
fi
build="${ALPHANAV_FUZZ_BUILD:-$root/build-fuzz}"
san="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DALPHANAV_FUZZ=ON \
  -DALPHANAV_BUILD_TESTS=OFF -DCMAKE_C_FLAGS="$san -fsanitize=fuzzer-no-link" \
  -DCMAKE_CXX_FLAGS="$san -fsanitize=fuzzer-no-link" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build "$build" --target fuzz_all -j"${ALPHANAV_JOBS:-2}" >/dev/null
rm -rf "$build/seeds"
"$root/scripts/fuzz-seeds.sh" "$build/seeds" "$build/fuzz"
mkdir -p "$build/findings" "$build/logs"
run_one() {
  local t="$1"
  mkdir -p "$build/corpus/$t"
  # -timeout: one input longer than 10 s is a finding (a hang); -rss_limit_mb: runaway memory is one too.
  "$build/fuzz/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$build/findings/$t-" "$build/corpus/$t" "$build/seeds/$t" >"$build/logs/$t.log" 2>&1 || true
}
running=0
for t in "${targets[@]}"; do
  run_one "$t" &
  running=$((running + 1))
  if [ $running -ge 2 ]; then wait -n; running=$((running - 1)); fi
done
wait
found=0
printf '%-24s %12s %8s %8s %s\n' target runs exec/s cov findings
for t in "${targets[@]}"; do
  log="$build/logs/$t.log"
  runs=$(grep -aoE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo 0)
  speed=$(grep -aoE 'stat::average_exec_per_sec: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo 0)
  cov=$(grep -aoE 'cov: [0-9]+' "$log" | tail -1 | grep -oE '[0-9]+' || echo 0)
  n=$(find "$build/findings" -name "$t-*" | wc -l)
  printf '%-24s %12s %8s %8s %s\n' "$t" "$runs" "$speed" "$cov" "$n"
  if [ "$n" -gt 0 ]; then
    found=1
    grep -aE "ERROR: |runtime error|SUMMARY" "$log" | head -5
  fi
done
exit $found
