#!/usr/bin/env bash
# End-to-end checks of the `alphanav` CLI as a user runs it: composition,
# two processes over DDS, clean shutdown on SIGINT/SIGTERM, clear errors.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/../lib/wait.sh"
alphanav="$(realpath "$1")"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }

expect_error() {  # name, expected substring, launch-file text
  local name="$1" expected="$2"
  printf '%s\n' "$3" >"$work/$name.yaml"
  local out rc
  out="$("$alphanav" run "$work/$name.yaml" 2>&1)"
  rc=$?
  if [ $rc -ne 0 ] && grep -qF -- "$expected" <<<"$out"; then pass "$name: exit $rc, '$expected'"
  else fail "$name: exit $rc, output: $out"; fi
}

# 1. talker and listener in one container: the listener ends the run.
cat >"$work/both.yaml" <<'Y'
components:
  - type: talker
    parameters: [{period: 0.05}]
  - type: listener
    parameters: [{expected_count: 5}]
Y
out="$(timeout 20 "$alphanav" run "$work/both.yaml" 2>&1)"; rc=$?
if [ $rc -eq 0 ] && grep -q "I heard: \[Hello World: 5\]" <<<"$out"; then pass "composed talker+listener"
else fail "composed talker+listener: exit $rc: $out"; fi

# 2. Two processes: listener container and talker container find each other.
cat >"$work/talker.yaml" <<'Y'
components:
  - type: talker
    namespace: /two_proc
    parameters: [{period: 0.1, message: across}]
Y
cat >"$work/listener.yaml" <<'Y'
components:
  - type: listener
    namespace: /two_proc
    parameters: [{expected_count: 3}]
Y
timeout 30 "$alphanav" run "$work/talker.yaml" >"$work/talker.log" 2>&1 &
tpid=$!
out="$(timeout 20 "$alphanav" run "$work/listener.yaml" 2>&1)"; rc=$?
kill -INT $tpid; wait $tpid; trc=$?
if [ $rc -eq 0 ] && grep -q "I heard: \[across:" <<<"$out"; then pass "two processes over DDS"
else fail "two processes: listener exit $rc: $out"; fi
if [ $trc -eq 0 ] && grep -q "SIGINT" "$work/talker.log"; then pass "SIGINT: clean exit 0"
else fail "SIGINT: talker exit $trc: $(cat "$work/talker.log")"; fi

# 3. SIGTERM also shuts down cleanly and promptly.
"$alphanav" run "$work/talker.yaml" >"$work/term.log" 2>&1 &
pid=$!
wait_for 30 log_has "$work/term.log" "Publishing:" || fail "SIGTERM: the talker never published: $(cat "$work/term.log")"
start=$(date +%s%N)
kill -TERM $pid; wait $pid; rc=$?
ms=$(( ($(date +%s%N) - start) / 1000000 ))
if [ $rc -eq 0 ] && [ $ms -lt 3000 ]; then pass "SIGTERM: exit 0 in ${ms} ms"
else fail "SIGTERM: exit $rc after ${ms} ms"; fi

# 4. Bad input: clear errors naming what was wrong, non-zero exit.
expect_error unknown_type "no_such_component" 'components:
  - type: no_such_component'
expect_error unknown_param "perod" 'components:
  - type: talker
    parameters: [{perod: 1.0}]'
expect_error wrong_type "period" 'components:
  - type: talker
    parameters: [{period: fast}]'
expect_error out_of_range "period" 'components:
  - type: talker
    parameters: [{period: -1.0}]'
expect_error bad_yaml "bad_yaml.yaml" 'components: [ {type: talker'
expect_error missing_params "nothere.params.yaml" 'components:
  - type: talker
    parameters: [nothere.params.yaml]'
out="$("$alphanav" run /nonexistent.yaml 2>&1)"; rc=$?
if [ $rc -ne 0 ] && grep -q "/nonexistent.yaml" <<<"$out"; then pass "missing launch file"
else fail "missing launch file: exit $rc: $out"; fi
out="$("$alphanav" frobnicate 2>&1)"; rc=$?
if [ $rc -ne 0 ] && grep -q "frobnicate" <<<"$out"; then pass "unknown command"
else fail "unknown command: exit $rc: $out"; fi
ROS_DOMAIN_ID=999 "$alphanav" run "$work/talker.yaml" >"$work/dom.log" 2>&1; rc=$?
if [ $rc -ne 0 ] && grep -q "ROS_DOMAIN_ID" "$work/dom.log"; then pass "bad ROS_DOMAIN_ID"
else fail "bad ROS_DOMAIN_ID: exit $rc: $(cat "$work/dom.log")"; fi

# 5. --params-file on the command line applies ROS 2 params files by node name.
cat >"$work/extra.params.yaml" <<'Y'
/**:
  ros__parameters:
    max_count: 2
    period: 0.05
Y
out="$(timeout 20 "$alphanav" run "$work/talker.yaml" --params-file "$work/extra.params.yaml" 2>&1)"; rc=$?
if [ $rc -eq 0 ] && grep -q "Publishing: 'across: 2'" <<<"$out" && ! grep -q "across: 3" <<<"$out"; then
  pass "--params-file"
else fail "--params-file: exit $rc: $out"; fi

# The real-robot launch: every parameter is valid; without a GPIO chip it stops with the hint.
out="$("$alphanav" run "$(dirname "$0")/../../params/alphabot2.yaml" 2>&1)"; rc=$?
if [ $rc -ne 0 ] && grep -q "gpiochip0" <<<"$out" && grep -q -- "--device" <<<"$out"; then pass "alphabot2.yaml: clear GPIO error"
else fail "alphabot2.yaml: exit $rc: $out"; fi

# 6. --output DIR: the run's files go into DIR (created, parents too); failures to write exit non-zero.
world="$(cd "$(dirname "$0")/../../params/worlds" && pwd)/room.yaml"
cat >"$work/recorded.yaml" <<Y
components:
  - type: talker
    namespace: /recorded
    parameters: [{period: 0.05}]
  - type: listener
    namespace: /recorded
    parameters: [{expected_count: 3}]
  - type: run_recorder
    parameters: [{world_yaml: $world}]
Y
out="$(cd "$work" && timeout 30 "$alphanav" run "$work/recorded.yaml" --output "$work/runs/first" 2>&1)"; rc=$?
if [ $rc -eq 0 ] && [ -s "$work/runs/first/run_report.json" ] && [ -s "$work/runs/first/run.png" ] &&
   [ ! -e "$work/run_report.json" ] && [ ! -e "$work/run.png" ]; then pass "--output: report and picture in DIR"
else fail "--output: exit $rc, $(ls -R "$work/runs" 2>&1): $out"; fi
touch "$work/a_file"
out="$("$alphanav" run "$work/recorded.yaml" --output "$work/a_file/sub" 2>&1)"; rc=$?
if [ $rc -ne 0 ] && grep -qF -- "$work/a_file/sub" <<<"$out"; then pass "--output: a folder that cannot be made, named"
else fail "--output under a file: exit $rc: $out"; fi
out="$("$alphanav" run "$work/talker.yaml" --output "$work/runs/none" 2>&1)"; rc=$?
if [ $rc -ne 0 ] && grep -q "no run_recorder" <<<"$out" && [ ! -e "$work/runs/none" ]; then
  pass "--output: a launch that writes nothing is an error"
else fail "--output without run_recorder: exit $rc: $out"; fi
# The folder is replaced by a file during the run: the report cannot be written, the exit is not 0.
cat >"$work/recorded_forever.yaml" <<Y
components:
  - type: talker
    namespace: /recorded_forever
  - type: run_recorder
    parameters: [{world_yaml: $world, output_dir: $work/runs/lost}]
Y
"$alphanav" run "$work/recorded_forever.yaml" >"$work/lost.log" 2>&1 &
pid=$!
wait_for 30 log_has "$work/lost.log" "running 2 component" || fail "unwritable report: never ran: $(cat "$work/lost.log")"
rm -rf "$work/runs/lost" && touch "$work/runs/lost"
kill -INT $pid; wait $pid; rc=$?
if [ $rc -ne 0 ] && grep -q "ERROR" "$work/lost.log" && grep -qF "$work/runs/lost" "$work/lost.log"; then
  pass "a report that cannot be written: exit $rc, error names the folder"
else fail "unwritable report: exit $rc: $(cat "$work/lost.log")"; fi

components="$("$alphanav" components)"
grep -q "^talker" <<<"$components" && grep -q "^listener" <<<"$components" && pass "components" ||
  fail "components: $components"

[ $failures -eq 0 ] && echo "all CLI checks passed" || echo "$failures CLI check(s) failed"
[ $failures -eq 0 ]
