#!/usr/bin/env bash
# `alphanav run` on the hostile params and launch files of tests/hostile/params:
# each start fails with exit 1 and one line naming the file and what is wrong;
# never a crash (the 30000-digit number was a segfault, rc 139), never a hang or
# runaway memory (the alias bomb grew past 3.5 GB): bounded by timeout and ulimit.
set -u
alphanav="$1"
hostile="$2"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }

expect_start_error() {  # expected substring, run arguments...
  local expected="$1"
  shift
  local out rc
  out="$( (ulimit -v 4000000; timeout 30 "$alphanav" run "$@") 2>&1)"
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

echo "hostile config: $failures failure(s)"
[ $failures -eq 0 ]
