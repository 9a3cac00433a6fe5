#!/usr/bin/env bash
# soak.sh [RUNS] [SERVICE_SECONDS] — long runs that a unit test cannot be:
#  1. the sim demo RUNS times (default 20) at --time-scale 4, each in a fresh
#     process: every run that does not reach its goal is reported, with each
#     run's time, peak RSS and plan requests;
#  2. a planner_server under 20 Hz GetPlan requests for SERVICE_SECONDS
#     (default 600) while its costmap changes at 2 Hz (bench flood --rate):
#     its RSS every 10 s, and the growth after warm-up (the first tenth); 0 skips it.
# Hermetic (unshare -n, loopback only). Needs a build (scripts/build.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
runs="${1:-20}" service_s="${2:-600}"
alphanav="${ALPHANAV:-$root/build/alphanav}"
maps="${ALPHANAV_SHARED_DIR:-$root/../shared}/benchmarks/nav2_maps"
[ -x "$alphanav" ] || { echo "soak.sh: no $alphanav (run scripts/build.sh)" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
failed=0
for i in $(seq 1 "$runs"); do
  out="$work/run$i"
  if unshare -n bash -c 'ip link set lo up && exec "$@"' _ timeout 300 "$alphanav" run "$root/params/sim_demo.yaml" \
    --time-scale 4 --output "$out" >"$work/run$i.log" 2>&1; then rc=0; else rc=$?; fi
  line="$(python3 - "$out/run_report.json" <<'PY' 2>/dev/null || echo "no report"
import json, sys
r = json.load(open(sys.argv[1]))
q = r["requests"]
print(f'reached {r["reached"]}, {r["duration_s"]:.1f} s, peak RSS {r["peak_rss_mb"]:.1f} MB, '
      f'replan {q["replan"]}, reuse {q["reuse"]}, failures {r["navigator_failed_requests"]}')
PY
)"
  echo "sim run $i: exit $rc; $line"
  if [ $rc -ne 0 ] || ! grep -q "reached True" <<<"$line"; then
    failed=$((failed + 1))
    tail -5 "$work/run$i.log"
  fi
done
echo "sim demo: $failed of $runs runs failed"
[ "$service_s" -gt 0 ] || exit $((failed > 0))
[ -f "$maps/tb3_sandbox.yaml" ] || { echo "soak.sh: no $maps/tb3_sandbox.yaml: service soak skipped" >&2; exit $((failed > 0)); }
unshare -n bash -c 'ip link set lo up && exec "$@"' _ "$alphanav" bench flood --map "$maps/tb3_sandbox.yaml" \
  --clients 1 --rate 20 --duration "$service_s" --json >"$work/service.json" 2>"$work/service.log" || {
  echo "service soak failed:"; tail -5 "$work/service.log"; failed=$((failed + 1)); }
python3 - "$work/service.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
samples = r["server_rss_samples"]
print(f'service: {r["answered"]} of {r["requests"]} answered ({r["as_expected"]} as expected) in {r["seconds"]:.0f} s, '
      f'rtt p50 {r["rtt_p50_us"]:.0f} us, p99 {r["rtt_p99_us"]:.0f} us')
print("server RSS [s, MB]: " + ", ".join(f"{t:.0f}: {mb:.2f}" for t, mb in samples))
print(f'growth after warm-up: {r["server_rss_growth_mb"]:+.2f} MB ({r["server_rss_warm_mb"]:.2f} -> {r["server_rss_end_mb"]:.2f})')
PY
exit $((failed > 0))
