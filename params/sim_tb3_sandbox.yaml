# alphanav run params/sim_tb3_sandbox.yaml   (needs ../shared beside the project)
# The sim demo in the TurtleBot3 sandbox that the Nav2 benchmarks use: the
# robot heads straight between two rows of pillars, a box drops into that gap
# when it is 1.2 m away, and it has to go round.
description: simulated AlphaBot2 in Nav2's tb3_sandbox, one box dropping into its way
components:
  - type: map_server
    parameters:
      - {yaml_filename: $(dirname)/../../shared/benchmarks/nav2_maps/tb3_sandbox.yaml}
  - type: simulator
    parameters:
      - world_yaml: $(dirname)/../../shared/benchmarks/nav2_maps/tb3_sandbox.yaml
        initial_pose: [-1.8, -0.55, 0.0]
        camera.rate: 5.0
        obstacles.boxes: [-0.25, -0.75, 0.15, -0.35, 0.2]
        obstacles.trigger_distance: [1.2]
        odometry.linear_scale_error: 0.02
        odometry.yaw_drift: 0.02
  - type: motor_step_controller
    parameters:
      - {driver: sim, step_pause: 0.02, max_linear: 0.3}
  - type: costmap_builder
    parameters:
      - publish_frequency: 2.0
        robot_radius: 0.15
        depth_timeout: 1.0
        static_match_distance: 0.1
        obstacle_layer: {max_range: 3.0, window: 2.0, mark_frames: 2, clear_frames: 3}
        inflation_layer: {inflation_radius: 0.5}
  - type: planner_server
    parameters:
      - {algorithm: dstar_lite, policy: diff, costmap_timeout: 1.0}
  - type: navigator
    parameters:
      - {goal: [1.8, -0.55, 0.0], planner_frequency: 2.0, max_linear: 0.25, exit_on_goal: true, goal_timeout: 150.0}
  - type: run_recorder
    parameters:
      - {world_yaml: $(dirname)/../../shared/benchmarks/nav2_maps/tb3_sandbox.yaml, output_dir: .}
