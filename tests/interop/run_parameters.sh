#!/usr/bin/env bash
# `alphanav run` of the talker + listener; a raw Fast DDS client sets the
# talker's dynamic `message` (again and again, until the readers are done); a
# Cyclone DDS reader of /parameter_events must see the change announced, and
# a Cyclone /rosout reader the talker's next line carrying the new text.
set -u
alphanav="$1"
launch="$2"
setter="$3"
events_reader="$4"
rosout_reader="$5"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
. "$(dirname "$0")/cyclone_env.sh"
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
"$alphanav" run "$launch" >"$log" 2>&1 &
pid=$!
"$setter" /talker message "Hi from the test" &
setter_pid=$!
rc=0
"$events_reader" /talker message "Hi from the test" || { echo "FAIL: no change on /parameter_events"; rc=1; }
"$rosout_reader" talker "Publishing: 'Hi from the test: " || { echo "FAIL: the talker did not take the new message"; rc=1; }
kill "$setter_pid" 2>/dev/null
wait "$setter_pid"
s=$?
[ $s -eq 0 ] || [ $s -eq 143 ] || { echo "FAIL: the parameter set was refused (exit $s)"; rc=1; }
kill -INT "$pid"
wait "$pid" || { echo "FAIL: alphanav exit after SIGINT"; rc=1; }
[ $rc -eq 0 ] || cat "$log"
exit $rc
