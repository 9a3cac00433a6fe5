#!/usr/bin/env bash
# run_fuzz_replay.sh BIN_DIR: every fuzz target (built as <target>_replay, no
# libFuzzer) over its seed corpus (scripts/fuzz-seeds.sh) and over the inputs
# fuzzing found that once crashed or hung (tests/hostile/fuzz/<target>/): each
# must run to the end. The regression half of scripts/fuzz.sh.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
bin="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$here/../../scripts/fuzz-seeds.sh" "$work" "$bin" _replay
failures=0
for dir in "$work"/*/; do
  t="$(basename "$dir")"
  inputs=("$dir"*)
  [ -d "$here/fuzz/$t" ] && inputs+=("$here/fuzz/$t"/*)
  if out="$(timeout 120 "$bin/${t}_replay" "${inputs[@]}" 2>&1)"; then
    echo "ok: $t: $(tail -1 <<<"$out")"
  else
    echo "FAIL: $t: $(tail -20 <<<"$out")"
    failures=$((failures + 1))
  fi
done
[ $failures -eq 0 ]
