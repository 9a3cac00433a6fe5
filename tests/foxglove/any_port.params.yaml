# ROS 2 parameter file for tests that run a launch file with a foxglove_server:
# any free port, so that tests running at once do not fight over 8765.
foxglove_server:
  ros__parameters:
    port: 0
