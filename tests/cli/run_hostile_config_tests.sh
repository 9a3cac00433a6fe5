#!/usr/bin/env bash
# `alphanav run` on the hostile params and launch files of tests/hostile/params:
# each start fails with exit 1 and one line naming the file and what is wrong;
# never a crash (the 30000-digit number was a segfault, rc 139), never a hang or
# runaway memory (the alias bomb grew past 3.5 GB): bounded by timeout and ulimit.
set -u
alphanav="$(realpath "$1")"
hostile="$(realpath "$2")"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }

expect_start_error() {  # expected substring, run arguments...
  local expected="$1"
  shift
  local out rc
  # Under AddressSanitizer (scripts/test-sanitizers.sh sets ASAN_OPTIONS) the limit would refuse ASan's own
  # shadow-memory reservation (terabytes of address space), so there only the timeout bounds a run.
  out="$( (if [ -z "${ASAN_OPTIONS:-}" ]; then ulimit -v 4000000; fi; timeout 30 "$alphanav" run "$@") 2>&1)"
  rc=$?
  if [ $rc -eq 1 ] && grep -qF -- "$expected" <<<"$out"; then pass "$*: exit 1, '$expected'"
  else fail "$*: exit $rc, output: ${out:0:400}"; fi
}

talkers="$(dirname "$hostile")/../../params/talker_listener.yaml"
expect_start_error "key 'period': integer 1111" "$hostile/long_integer_inline.launch.yaml"
expect_start_error "anchors (&name) are not allowed" "$hostile/alias_bomb.launch.yaml"
expect_start_error "1e999 is outside a double's range" "$talkers" --params-file "$hostile/huge_exponent.params.yaml"
expect_start_error "does not fit in 64 bits" "$talkers" --params-file "$hostile/long_integer.params.yaml"
expect_start_error "nested more than 64 levels" "$talkers" --params-file "$hostile/deep_nesting.params.yaml"
expect_start_error "a key must be a plain name" "$talkers" --params-file "$hostile/complex_key.params.yaml"
expect_start_error "is a directory, not a launch file" "$hostile"
expect_start_error "more than max_map_cells (67108864)" "$hostile/../maps/huge_map_server.launch.yaml"
expect_start_error "frame_000.png: a 8-bit PNG; depth frames are 16-bit" "$hostile/../depth/8bit_player.launch.yaml"
expect_start_error "more than max_map_cells 67108864" "$hostile/huge_costmap.launch.yaml"

expect_env_error() {  # expected substring, VAR=value
  local expected="$1" out rc
  out="$(env "$2" timeout 30 "$alphanav" run "$talkers" 2>&1)"
  rc=$?
  if [ $rc -eq 1 ] && grep -qF -- "$expected" <<<"$out"; then pass "$2: exit 1, '$expected'"
  else fail "$2: exit $rc, output: ${out:0:400}"; fi
}
expect_env_error "ALPHANAV_LOG_LEVEL='shout': use debug, info" ALPHANAV_LOG_LEVEL=shout
expect_env_error "FASTRTPS_DEFAULT_PROFILES_FILE='/nonexistent/profiles.xml': no such file" \
  FASTRTPS_DEFAULT_PROFILES_FILE=/nonexistent/profiles.xml
expect_env_error "not a Fast DDS XML profile" "FASTRTPS_DEFAULT_PROFILES_FILE=$hostile/alias_bomb.params.yaml"

# A relative input path in inline launch parameters is relative to the launch file.
out="$(cd / && timeout 30 "$alphanav" run "$hostile/relative_map.launch.yaml" 2>&1)"; rc=$?
corridor="$(realpath "$hostile/../../sim/corridor.yaml")"
if [ $rc -eq 0 ] && grep -q "published .*sim/corridor.yaml" <<<"$out" && [ -f "$corridor" ]; then
  pass "relative yaml_filename resolved from the launch file's folder"
else fail "relative yaml_filename: exit $rc, output: ${out:0:400}"; fi

# Numbers on the command line are finite.
out="$(timeout 10 "$alphanav" plan --map "$hostile/../../sim/corridor.yaml" --start 0.2,0.2 --goal 1,0.2 --tolerance inf 2>&1)"; rc=$?
if [ $rc -eq 2 ] && grep -qF "option --tolerance: 'inf' is not a finite number" <<<"$out"; then pass "--tolerance inf: exit 2"
else fail "--tolerance inf: exit $rc, output: $out"; fi
out="$(timeout 10 "$alphanav" plan --map "$hostile/../../sim/corridor.yaml" --start nan,0.2 --goal 1,0.2 2>&1)"; rc=$?
if [ $rc -eq 2 ] && grep -qF "option --start: 'nan,0.2' is not X,Y (two finite numbers)" <<<"$out"; then pass "--start nan,0.2: exit 2"
else fail "--start nan,0.2: exit $rc, output: $out"; fi

# COMMAND --help prints that command's usage and exits 0; an unknown one is an error.
expect_help() {  # expected substring, unexpected substring, arguments...
  local expected="$1" unexpected="$2" out rc
  shift 2
  out="$(timeout 10 "$alphanav" "$@" 2>&1)"; rc=$?
  if [ $rc -eq 0 ] && grep -qF -- "$expected" <<<"$out" && ! grep -qF -- "$unexpected" <<<"$out"; then
    pass "alphanav $*: exit 0, '$expected'"
  else fail "alphanav $*: exit $rc, output: ${out:0:400}"; fi
}
expect_help "run LAUNCH.yaml" "bench replan" run --help
expect_help "run LAUNCH.yaml" "plan --map" run params/x.yaml -h
expect_help "plan --map MAP" "motor calibrate" plan --help
expect_help "bench replan --map" "bench paper" bench replan --help
expect_help "bench paper" "run LAUNCH" bench --help
expect_help "motor calibrate --pattern" "bench" motor calibrate --help
out="$(timeout 10 "$alphanav" frobnicate --help 2>&1)"; rc=$?
if [ $rc -eq 2 ] && grep -qF "unknown command 'frobnicate'" <<<"$out"; then pass "unknown command --help: exit 2"
else fail "unknown command --help: exit $rc, output: $out"; fi

echo "hostile config: $failures failure(s)"
[ $failures -eq 0 ]
