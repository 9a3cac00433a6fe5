#!/usr/bin/env bash
# Runs the alphanav peer (Fast DDS) and the Cyclone DDS peer side by side on
# loopback; both must succeed.
set -u
alphanav_peer="$1"
cyclone_peer="$2"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
. "$(dirname "$0")/cyclone_env.sh"
"$alphanav_peer" &
a=$!
"$cyclone_peer"
c=$?
wait "$a"
r=$?
echo "run_interop: cyclone_peer=$c alphanav_peer=$r"
[ "$c" -eq 0 ] && [ "$r" -eq 0 ]
