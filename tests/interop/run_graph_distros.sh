#!/usr/bin/env bash
# One binary, both distributions' graph: `alphanav run` with ROS_DISTRO=humble,
# with no ROS_DISTRO (jazzy), and with --ros-distro humble beside
# ROS_DISTRO=jazzy (the flag wins); each time a Cyclone DDS reader compiled for
# that distribution's Gid layout must find the talker node in
# ros_discovery_info, as `ros2 node list` on rmw_cyclonedds would, and the
# chatter writer must carry Jazzy's type hash in its USER_DATA (std_msgs/String's,
# as rosidl computes it) and nothing for Humble.
set -u
alphanav="$1"
launch="$2"
reader_humble="$3"
reader_jazzy="$4"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
. "$(dirname "$0")/cyclone_env.sh"
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
rc=0
# case: the distro the reader speaks, ROS_DISTRO ("" = unset), extra arguments
check() {
  local want="$1" env_distro="$2"
  shift 2
  local user_data=""
  [ "$want" = jazzy ] && user_data="typehash=RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18;"
  if [ -n "$env_distro" ]; then
    ROS_DISTRO="$env_distro" "$alphanav" run "$launch" "$@" >"$log" 2>&1 &
  else
    env -u ROS_DISTRO "$alphanav" run "$launch" "$@" >"$log" 2>&1 &
  fi
  local pid=$!
  local reader="$reader_jazzy"
  [ "$want" = humble ] && reader="$reader_humble"
  if "$reader" talker rt/chatter "$user_data"; then
    echo "ok: a $want-layout reader sees the talker (ROS_DISTRO='$env_distro' $*)"
  else
    echo "FAIL: a $want-layout reader does not see the talker (ROS_DISTRO='$env_distro' $*)"
    rc=1
  fi
  kill -INT "$pid"
  wait "$pid"
  grep -q "speaking the ROS 2 graph of $want" "$log" || { echo "FAIL: the start log does not say $want"; cat "$log"; rc=1; }
}
check humble humble
check jazzy ""
check humble jazzy --ros-distro humble
exit $rc
