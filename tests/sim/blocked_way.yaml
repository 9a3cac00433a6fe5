# The planner must recover after "no path": in a corridor (the only way to the
# goal), a box drops across it at t = 2 s, when the robot is still at least 1 m
# short of it, and vanishes at t = 8 s. The robot must stop while the box is
# there (no path: the navigator stops) and reach the goal once it has gone.
# Run by tests/sim/run_blocked_way.sh (exit 0 at the goal).
description: simulated AlphaBot2 in a corridor that a box closes for 6 s
components:
  - type: map_server
    parameters:
      - {yaml_filename: $(dirname)/corridor.yaml}
  - type: simulator
    parameters:
      - world_yaml: $(dirname)/corridor.yaml
        initial_pose: [-2.0, 0.0, 0.0]
        camera.rate: 5.0
        # [x0, y0, x1, y1, height]: wall to wall (into both walls), 0.2 m thick.
        obstacles.boxes: [-0.5, -0.6, -0.3, 0.6, 0.2]
        obstacles.appear_after: [2.0]
        obstacles.disappear_after: [8.0]
  - type: motor_step_controller
    parameters:
      - {driver: sim, step_pause: 0.02, max_linear: 0.3}
  - type: costmap_builder
    parameters:
      - {publish_frequency: 2.0, robot_radius: 0.15, inflation_radius: 0.5, max_range: 3.0, window: 2.0,
         depth_timeout: 1.0, static_match_distance: 0.1, mark_frames: 2, clear_frames: 3}
  - type: planner_server
    parameters:
      # Repairs may take 0.6 x the expansions of the last new plan (the first:
      # about 1470). A "no path" found by a repair within that budget (the ~700
      # cells on the robot's side of the box) must not leave the limit narrowed
      # (issue 16, bug 1): the new plan once the box has gone needs about 1300.
      # With the default 1.0 the narrowed limit is never below a later new plan
      # in this corridor (the robot is nearer the goal than at the first one).
      - {algorithm: dstar_lite, policy: diff, costmap_timeout: 1.0, repair_budget: 0.6, guided_budget: 0.6}
  - type: navigator
    parameters:
      - {goal: [2.0, 0.0, 0.0], planner_frequency: 2.0, max_linear: 0.25, exit_on_goal: true, goal_timeout: 60.0}
  - type: run_recorder
    parameters:
      - {world_yaml: $(dirname)/corridor.yaml, output_dir: .}
