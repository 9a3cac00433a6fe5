#!/usr/bin/env bash
# The e2e run in Nav2's tb3_sandbox world (params/sim_tb3_sandbox.yaml), which
# lives in ../shared: skipped with a message when that is absent.
set -u
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
if [ ! -f "$root/../shared/benchmarks/nav2_maps/tb3_sandbox.yaml" ]; then
  echo "skipped: $root/../shared/benchmarks/nav2_maps/tb3_sandbox.yaml is absent"
  exit 0
fi
exec "$(dirname "${BASH_SOURCE[0]}")/run_sim_demo.sh" "$1" "$root/params/sim_tb3_sandbox.yaml" 1
