# alphanav run params/sim_demo.yaml   (what scripts/demo.sh runs)
# The seed paper's experiment, simulated: the robot drives across the room
# while two obstacles drop onto its path; the depth camera sees them, the
# costmap changes, D* Lite repairs the plan, and the run ends (exit 0) when
# the goal is reached. Every component is the one that runs on the robot,
# except the simulator and the simulated motors behind the step controller.
description: simulated AlphaBot2 crossing a room while two obstacles drop
components:
  - type: map_server
    parameters:
      - {yaml_filename: $(dirname)/worlds/room.yaml}
  - type: simulator
    parameters:
      - world_yaml: $(dirname)/worlds/room.yaml
        initial_pose: [-1.5, 0.0, 0.0]
        camera.rate: 5.0
        # Two boxes [x0, y0, x1, y1, height], each dropping onto the path when
        # the robot comes within 1 m of it: the first blocks the straight line,
        # the second the way around the first.
        obstacles.boxes: [0.0, -0.35, 0.3, 0.15, 0.2,   0.8, 0.1, 1.0, 0.8, 0.2]
        obstacles.trigger_distance: [1.0, 1.0]
        # Wheel odometry drifts (2 % scale, 0.02 rad per metre); map -> odom
        # corrects it as a localizer would, so the TF tree is the robot's.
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
      - {goal: [1.5, 0.0, 0.0], planner_frequency: 2.0, max_linear: 0.25, exit_on_goal: true, goal_timeout: 150.0}
  - type: run_recorder
    parameters:
      - {world_yaml: $(dirname)/worlds/room.yaml, output_dir: .}
  # The run as a ROS 2 bag (MCAP, rosbag2's layout), in --output's folder or here:
  # `alphanav bag info rosbag2_…`, Foxglove opens the .mcap, `alphanav play` replays it.
  - type: recorder
    parameters:
      - {all_topics: true, output_dir: .}
  # Watch it live: Foxglove/Lichtblick "Open connection" ws://127.0.0.1:8765,
  # or a browser at http://127.0.0.1:8765/ (click to send a goal; run with
  # --params-file params/keep_running.params.yaml so that the run outlives the first goal).
  - type: foxglove_server
    parameters:
      - {port: 8765, address: 127.0.0.1}
