#!/usr/bin/env bash
# Runs the alphanav peer (Fast DDS) and the Cyclone DDS peer side by side on
# loopback; both must succeed.
set -u
alphanav_peer="$1"
cyclone_peer="$2"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
# Cyclone on loopback only, unicast discovery of the peers on 127.0.0.1.
export CYCLONEDDS_URI='<CycloneDDS><Domain id="any"><General><Interfaces><NetworkInterface address="127.0.0.1"/></Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>32</MaxAutoParticipantIndex><Peers><Peer address="127.0.0.1"/></Peers></Discovery></Domain></CycloneDDS>'
"$alphanav_peer" &
a=$!
"$cyclone_peer"
c=$?
wait "$a"
r=$?
echo "run_interop: cyclone_peer=$c alphanav_peer=$r"
[ "$c" -eq 0 ] && [ "$r" -eq 0 ]
