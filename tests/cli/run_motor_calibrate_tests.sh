#!/usr/bin/env bash
# `alphanav motor calibrate` as a careless user runs it: bad numbers are refused
# naming the option, and an interrupted pattern leaves the motors off (checked on
# the trace driver's record of every duty change, which ends in 0, 0).
set -u
alphanav="$1"
work="$(mktemp -d)"
pid=""
trap '[ -n "$pid" ] && kill -9 "$pid" 2>/dev/null; rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }

refused() {  # expected substring, arguments...
  local expected="$1"
  shift
  local out rc
  out="$(timeout 20 "$alphanav" motor calibrate "$@" 2>&1)"
  rc=$?
  if [ $rc -ne 0 ] && [ $rc -ne 124 ] && grep -qF -- "$expected" <<<"$out"; then pass "$*: exit $rc, '$expected'"
  else fail "$*: exit $rc, output: $out"; fi
}

refused "--pattern is required" --driver trace
refused "--pattern must be forward or spin" --pattern sideways --driver trace
refused "--speed must be a finite number" --pattern forward --driver trace --speed nan
refused "--speed must be a finite number" --pattern forward --driver trace --speed inf
refused "--speed must be a finite number in [-0.3, 0.3] [m/s] (got 1e9)" --pattern forward --driver trace --speed 1e9
refused "--speed must not be 0" --pattern spin --driver trace --speed 0
refused "--max-wheel-speed must be a finite number in [0.01, 10]" --pattern forward --driver trace --max-wheel-speed 0
refused "--min-duty must be a finite number in [0, 0.95]" --pattern forward --driver trace --min-duty 1
refused "--wheel-separation must be a finite number in [0.01, 2]" --pattern spin --driver trace --wheel-separation 0
refused "--trim-left must be a finite number in [0.5, 1.5]" --pattern forward --driver trace --trim-left nan
refused "--steps must be 1..1000 (got 0)" --pattern forward --driver trace --steps 0
refused "--driver must be sim, tb6612 or trace" --pattern forward --driver bogus
refused "--trace-out goes with --driver trace" --pattern forward --driver sim --trace-out "$work/x.csv"

# A finished pattern: the trace drives, then ends with both duties 0.
out="$(timeout 60 "$alphanav" motor calibrate --pattern forward --steps 2 --driver trace --trace-out "$work/done.csv" 2>&1)"
rc=$?
if [ $rc -eq 0 ] && grep -q "motors stopped" <<<"$out" && [ "$(tail -1 "$work/done.csv" | cut -d, -f2-)" = "0,0" ] &&
   grep -qv "^t,\|,0,0$" "$work/done.csv"; then pass "2 steps: drove, then motors off"
else fail "2 steps: exit $rc, output: $out, trace: $(cat "$work/done.csv" 2>/dev/null)"; fi

# SIGINT (and SIGTERM) mid-pattern: motors off, said at INFO, exit 128 + signal.
for sig in INT TERM; do
  "$alphanav" motor calibrate --pattern spin --steps 1000 --driver trace --trace-out "$work/$sig.csv" >"$work/$sig.log" 2>&1 &
  pid=$!
  deadline=$((SECONDS + 30))
  until grep -q "^driving" "$work/$sig.log" || [ $SECONDS -ge $deadline ]; do sleep 0.05; done
  kill -"$sig" "$pid"
  deadline=$((SECONDS + 30))
  while kill -0 "$pid" 2>/dev/null && [ $SECONDS -lt $deadline ]; do sleep 0.05; done
  wait "$pid"
  rc=$?
  pid=""
  want=130
  [ "$sig" = TERM ] && want=143
  if [ $rc -eq $want ] && grep -q "motors stopped" "$work/$sig.log" &&
     [ "$(tail -1 "$work/$sig.csv" | cut -d, -f2-)" = "0,0" ]; then pass "SIG$sig mid-pattern: exit $rc, motors off"
  else fail "SIG$sig mid-pattern: exit $rc, log: $(cat "$work/$sig.log"), trace tail: $(tail -2 "$work/$sig.csv" 2>/dev/null)"; fi
done

echo "motor calibrate: $failures failure(s)"
[ $failures -eq 0 ]
