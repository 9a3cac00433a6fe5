# ROS 2 parameter file for the simulated runs: the navigator stays up after
# reaching its goal (and waits for the next one on goal_pose, from RViz,
# Foxglove or the live-view page) instead of ending the run.
#   alphanav run params/sim_demo.yaml --params-file params/keep_running.params.yaml
navigator:
  ros__parameters:
    exit_on_goal: false
    goal_timeout: 0.0
