#!/usr/bin/env bash
# test-sanitizers.sh [asan|tsan|both] — the ctest suite under sanitizers, in
# their own build folders: asan (ASan + UBSan, every test; build-asan/) and
# tsan (ThreadSanitizer on the DDS runtime's tests; build-tsan/). Hermetic as
# scripts/test.sh (unshare -n, loopback). Not in .ci/run: the two builds and
# the slower runs do not fit its time. Exit 1 when a test fails.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
which="${1:-both}"
jobs="${ALPHANAV_JOBS:-2}"
"$root/scripts/install-deps.sh" >/dev/null
rc=0
# new_delete_type_mismatch=0: Debian's Fast DDS 2.9 deletes its StatisticsReaderImpl (64 bytes) through
# RTPSReader's destructor with the size of another type (56), in every reader's deletion — its bug, not ours.
run_suite() {  # build dir, ctest args...
  local build="$1"; shift
  unshare -n bash -c 'ip link set lo up && exec "$@"' _ env ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST \
    ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:new_delete_type_mismatch=0" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" \
    ctest --test-dir "$build" -j"$jobs" --timeout 900 --output-on-failure "$@" || rc=1
}
if [ "$which" = asan ] || [ "$which" = both ]; then
  san="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$san" \
    -DCMAKE_C_FLAGS="$san" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
  cmake --build "$root/build-asan" -j"$jobs" >/dev/null
  run_suite "$root/build-asan"
fi
if [ "$which" = tsan ] || [ "$which" = both ]; then
  cmake -S "$root" -B "$root/build-tsan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DALPHANAV_TSAN=ON >/dev/null
  cmake --build "$root/build-tsan" -j"$jobs" --target test_dds test_runtime_config >/dev/null
  run_suite "$root/build-tsan" -R "^test_dds|^test_runtime_config"
fi
exit $rc
