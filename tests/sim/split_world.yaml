# The sim demo without its planner: the planner_server runs in another process
# (split_planner.yaml), so the test can kill it mid-run and bring it back.
description: sim demo, planner in another process
components:
  - type: map_server
    parameters:
      - {yaml_filename: $(dirname)/../../params/worlds/room.yaml}
  - type: simulator
    parameters:
      - world_yaml: $(dirname)/../../params/worlds/room.yaml
        initial_pose: [-1.5, 0.0, 0.0]
        camera.rate: 5.0
        # Two boxes [x0, y0, x1, y1, height], each dropping onto the path when
        # the robot comes within 1 m of it: the first blocks the straight line,
        # the second the way around the first.
        obstacles.boxes: [0.0, -0.35, 0.3, 0.15, 0.2,   0.8, 0.1, 1.0, 0.8, 0.2]
        obstacles.trigger_distance: [1.0, 1.0]
  - type: motor_step_controller
    parameters:
      - {driver: sim, step_pause: 0.02, max_linear: 0.3}
  - type: costmap_builder
    parameters:
      - {publish_frequency: 2.0, robot_radius: 0.15, depth_timeout: 1.0, obstacle_layer: {max_range: 3.0, window: 2.0},
         inflation_layer: {inflation_radius: 0.5}}
  - type: navigator
    parameters:
      - {goal: [1.5, 0.0, 0.0], planner_frequency: 2.0, max_linear: 0.25, exit_on_goal: true, goal_timeout: 90.0, plan_timeout: 0.5}
  - type: run_recorder
    parameters:
      - {world_yaml: $(dirname)/../../params/worlds/room.yaml, output_dir: .}
