# alphanav run params/foxglove_server.yaml — the live view alone, in a process
# of its own (a laptop beside the robot, or to measure what it costs): it
# offers whatever the DDS graph has, as the one in the robot's launch file.
description: the Foxglove WebSocket server and the live-view page, alone
components:
  - type: foxglove_server
    parameters:
      - {port: 8765, address: 127.0.0.1}
