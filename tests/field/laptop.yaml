# The laptop's half of the field test: the planner, the navigator that drives
# the robot over the link, and the run's report (see robot.yaml).
description: field test, laptop host
components:
  - type: planner_server
    parameters:
      - {algorithm: dstar_lite, policy: diff, costmap_timeout: 1.0}
  - type: navigator
    parameters:
      - {goal: [1.5, 0.0, 0.0], planner_frequency: 2.0, max_linear: 0.25, exit_on_goal: true, goal_timeout: 120.0,
         plan_timeout: 1.0, cmd_vel_lifespan: 0.5}
  - type: run_recorder
    parameters:
      - {world_yaml: $(dirname)/../../params/worlds/room.yaml, output_dir: .}
