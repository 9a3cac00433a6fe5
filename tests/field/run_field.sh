#!/usr/bin/env bash
# run_field.sh ALPHANAV MODE FAULT — the robot and the laptop on two hosts:
# two network namespaces ("robot", "laptop"), each with a veth into a third
# ("link") where impaired_link.py carries the frames between them (this
# kernel has no netem: loss, delay and the cut are done there). Nothing else
# in them (no route out); all deleted at exit whatever happens.
#   MODE  subnet            SUBNET discovery, multicast on the link
#         static_peers      ROS_STATIC_PEERS=<the other host>, multicast off on the link
#         discovery_server  ROS_DISCOVERY_SERVER=<robot>:11811 (Fast DDS's fast-discovery-server
#                           on the robot), multicast off on the link
#   FAULT none | loss (10 % of frames each way) | delay (200 ms each way) | partition (all lost for 5 s mid-run)
# The robot runs tests/field/robot.yaml, the laptop laptop.yaml; the run must
# reach its goal. With the partition: the motors stop by their watchdog within
# cmd_timeout (+ scheduling slack) of the cut, no cmd_vel older than
# cmd_max_age is executed, and the run goes on to the goal when the link comes
# back, nothing restarted. Prints the times to stop and to recover.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/../lib/wait.sh"
alphanav="$(realpath "$1")" mode="$2" fault="$3"
cmd_timeout=0.5 slack=0.25  # [s] the watchdog's period plus a loaded machine's scheduling
id="$$"
ns_r="anf-robot-$id" ns_l="anf-laptop-$id" ns_k="anf-link-$id"
if_r="anfr$id" if_l="anfl$id" link_r="anfkr$id" link_l="anfkl$id"
# A /30 of our own, different per test so that parallel tests never meet.
sub=$((id % 250 + 1))
ip_r="10.213.$sub.1" ip_l="10.213.$sub.2"
work="$(mktemp -d)"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done
  for ns in "$ns_r" "$ns_l" "$ns_k"; do ip netns del "$ns" 2>/dev/null; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL ($mode, $fault): $*"
  for f in "$work"/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -40 "$f"; }; done
  exit 1
}

ip netns add "$ns_r" && ip netns add "$ns_l" && ip netns add "$ns_k" || fail "cannot create network namespaces (needs root)"
ip link add "$if_r" netns "$ns_r" type veth peer name "$link_r" netns "$ns_k" &&
  ip link add "$if_l" netns "$ns_l" type veth peer name "$link_l" netns "$ns_k" || fail "cannot create the veth pairs"
for dev in "$link_r" "$link_l"; do ip -n "$ns_k" link set "$dev" promisc on up; done
case "$fault" in
  loss) loss=0.10 delay=0 ;;
  delay) loss=0 delay=0.2 ;;
  none | partition) loss=0 delay=0 ;;
  *) fail "unknown fault '$fault' (none, loss, delay, partition)" ;;
esac
ip netns exec "$ns_k" python3 -u "$here/impaired_link.py" "$link_r" "$link_l" "$loss" "$delay" "$id" >"$work/link.log" 2>&1 &
link=$!
pids+=($link)
wait_for 10 log_has "$work/link.log" "link up" || fail "the link did not start"
for side in r l; do
  ns_var="ns_$side" if_var="if_$side" ip_var="ip_$side"
  ns="${!ns_var}" dev="${!if_var}" addr="${!ip_var}"
  ip -n "$ns" link set lo up
  # Checksums in the frames themselves: a veth leaves them to "hardware", and the frames the link
  # program forwards would arrive with none.
  ip netns exec "$ns" ethtool -K "$dev" tx off >/dev/null || fail "ethtool cannot turn off checksum offload on $dev"
  ip -n "$ns" addr add "$addr/30" dev "$dev"
  ip -n "$ns" link set "$dev" up
  if [ "$mode" = subnet ]; then
    # Multicast goes out on the link only: a route for 224/4 on the veth, no default route.
    ip -n "$ns" route add 224.0.0.0/4 dev "$dev"
  else
    ip -n "$ns" link set "$dev" multicast off
  fi
done
ip -n "$ns_l" -br link show "$if_l" | grep -q "UP" || fail "the link is not up: $(ip -n "$ns_l" -br link show "$if_l")"

# No shared memory between the "hosts" (they share this machine's /dev/shm): UDP only, as two machines.
export FASTRTPS_DEFAULT_PROFILES_FILE="$here/../../params/fastdds_udp_only.xml"
export ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET
unset ROS_STATIC_PEERS ROS_DISCOVERY_SERVER
env_r=() env_l=()
case "$mode" in
  subnet) ;;
  static_peers) env_r=(ROS_STATIC_PEERS="$ip_l") env_l=(ROS_STATIC_PEERS="$ip_r") ;;
  discovery_server)
    command -v fast-discovery-server >/dev/null || fail "fast-discovery-server missing (Debian fastdds-tools)"
    ip netns exec "$ns_r" fast-discovery-server -i 0 -l "$ip_r" -p 11811 >"$work/server.log" 2>&1 &
    pids+=($!)
    wait_for 10 log_has "$work/server.log" "Server is running" || fail "the discovery server did not start"
    env_r=(ROS_DISCOVERY_SERVER="$ip_r:11811") env_l=(ROS_DISCOVERY_SERVER="$ip_r:11811")
    ;;
  *) fail "unknown mode '$mode' (subnet, static_peers, discovery_server)" ;;
esac
cd "$work"
ip netns exec "$ns_r" env "${env_r[@]}" "$alphanav" run "$here/robot.yaml" >"$work/robot.log" 2>&1 &
robot=$!
pids+=($robot)
ip netns exec "$ns_l" env "${env_l[@]}" "$alphanav" run "$here/laptop.yaml" --output "$work/out" >"$work/laptop.log" 2>&1 &
laptop=$!
pids+=($laptop)
t_start=$(date +%s.%N)
wait_for 60 log_has "$work/robot.log" "cmd_vel: driving" || fail "the robot never got a command over the link"
t_driving=$(date +%s.%N)

t_cut="" t_heal=""
if [ "$fault" = partition ]; then
  # Cut mid-run: once the first obstacle has dropped in front of the robot (it is driving and about to
  # replan), everything lost both ways. The 5 s is the fault's length, not a wait for anything.
  wait_for 60 log_has "$work/robot.log" "obstacle dropped" || fail "the robot never reached the first obstacle"
  alive "$laptop" || fail "the laptop's run ended before the partition"
  kill -USR1 "$link"
  t_cut=$(date +%s.%N)
  sleep 5
  kill -USR2 "$link"
  t_heal=$(date +%s.%N)
fi

# The laptop's navigator exits when the goal is reached (or given up: goal_timeout).
deadline=$(( $(date +%s) + 150 ))
while alive "$laptop" && [ "$(date +%s)" -lt "$deadline" ]; do sleep 0.2; done
alive "$laptop" && fail "the run did not end within 150 s"
wait "$laptop"; rc=$?
t_end=$(date +%s.%N)
kill -INT "$robot"
wait_for 20 bash -c "! kill -0 $robot 2>/dev/null" || fail "the robot did not shut down on SIGINT"
[ $rc -eq 0 ] || fail "the laptop's run exited $rc"
grep -q '"reached": *true' "$work/out/run_report.json" || fail "goal not reached: $(head -c 400 "$work/out/run_report.json")"

# The motor controller's own account at shutdown.
summary="$(grep -E "motors stopped \(shutdown\); cmd_vel executed" "$work/robot.log" | tail -1)"
[ -n "$summary" ] || fail "no shutdown summary from the motor controller"
oldest=$(sed -E 's/.*oldest when executed ([0-9.]+) s.*/\1/' <<<"$summary")
dropped=$(sed -E 's/.*cmd_max_age ([0-9]+)$/\1/' <<<"$summary")
awk -v o="$oldest" 'BEGIN { exit !(o <= 0.5) }' || fail "a cmd_vel $oldest s old was executed (cmd_max_age 0.5)"

log_time() { sed -E 's/^\[[A-Z]+\] \[([0-9.]+)\].*/\1/'; }
duration=$(awk -v a="$t_driving" -v b="$t_end" 'BEGIN { printf "%.1f", b - a }')
report="field: mode=$mode fault=$fault reached in ${duration} s of driving; cmd_vel oldest executed ${oldest} s, dropped as stale $dropped"
if [ "$fault" = partition ]; then
  t_stop="$(grep -E "no cmd_vel for [0-9.]+ s \(cmd_timeout" "$work/robot.log" | log_time |
    awk -v c="$t_cut" '$1 >= c - 0.1 { print; exit }')"
  [ -n "$t_stop" ] || fail "the motor watchdog never stopped the robot after the cut at $t_cut"
  stop_s=$(awk -v a="$t_cut" -v b="$t_stop" 'BEGIN { printf "%.3f", b - a }')
  awk -v s="$stop_s" -v c="$cmd_timeout" -v k="$slack" 'BEGIN { exit !(s <= c + k) }' ||
    fail "the motors stopped $stop_s s after the cut (cmd_timeout $cmd_timeout + $slack)"
  awk -v a="$t_stop" -v h="$t_heal" 'BEGIN { exit !(a < h) }' || fail "the motors stopped only after the link was back"
  t_again="$(grep -E "cmd_vel: driving" "$work/robot.log" | log_time | awk -v h="$t_heal" '$1 >= h { print; exit }')"
  [ -n "$t_again" ] || fail "the robot never drove again after the link came back"
  recover_s=$(awk -v a="$t_heal" -v b="$t_again" 'BEGIN { printf "%.3f", b - a }')
  # Plans after the partition: the costmap and the plan came back over the link without a restart.
  python3 - "$work/out/run_report.json" "$t_heal" "$t_start" <<'PY' || fail "no plan after the partition"
import json, sys
r = json.load(open(sys.argv[1]))
heal_rel = float(sys.argv[2]) - float(sys.argv[3])  # report times are seconds since the laptop's start (about)
ok = [p for p in r["plans"] if p["reason"] in ("initial", "replan", "reuse") and p["t"] > heal_rel - 1.0]
sys.exit(0 if ok else 1)
PY
  report="$report; stopped ${stop_s} s after the cut, drove again ${recover_s} s after the link returned"
fi
echo "$report"
