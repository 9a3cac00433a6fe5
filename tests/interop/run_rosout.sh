#!/usr/bin/env bash
# `alphanav run` of the talker + listener; a Cyclone DDS reader of /rosout
# must get the talker's "Publishing" line with its level, stamp, file,
# function and line; then a clean SIGINT.
set -u
alphanav="$1"
launch="$2"
reader="$3"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
. "$(dirname "$0")/cyclone_env.sh"
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
"$alphanav" run "$launch" >"$log" 2>&1 &
pid=$!
rc=0
"$reader" talker "Publishing: 'Hello World" || { echo "FAIL: no talker line on /rosout"; rc=1; }
kill -INT "$pid"
wait "$pid" || { echo "FAIL: alphanav exit after SIGINT"; rc=1; }
[ $rc -eq 0 ] || cat "$log"
exit $rc
