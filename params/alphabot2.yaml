# alphanav run params/alphabot2.yaml — the real robot (the docker image's default command).
# RealSense depth over DDS from realsense-ros (/camera/camera/depth/image_rect_raw + camera_info),
# the costmap builder, the D* Lite planning service, the navigator (send goals with RViz's
# "2D Goal Pose" on /goal_pose) and the motor-step controller on the AlphaBot2's TB6612 (libgpiod).
#
# Pose: dead reckoning of the executed steps (odom -> base_link on /tf), so the planning frame is
# `odom`. With RTAB-Map (or any localisation publishing map -> odom on /tf), set global_frame: map
# on costmap_builder and navigator, and publish_tf: false on the motor controller if RTAB-Map's
# visual odometry provides odom -> base_link.
description: AlphaBot2 + RealSense D435, navigating to goals from RViz
components:
  - type: costmap_builder
    parameters:
      - global_frame: odom
        use_static_map: false
        width: 10.0
        height: 10.0
        origin_x: -5.0
        origin_y: -5.0
        camera_mount: {xyz: [0.09, 0.0, 0.11], rpy: [0.0, 0.0, 0.0]}
        robot_radius: 0.1
        obstacle_layer: {max_range: 3.0, window: 2.5}
        inflation_layer: {inflation_radius: 0.35}
        publish_frequency: 2.0
        depth_timeout: 1.0
  - type: planner_server
    parameters:
      - {algorithm: dstar_lite, policy: diff, costmap_timeout: 1.5}
  - type: navigator
    parameters:
      - {global_frame: odom, planner_frequency: 2.0, max_linear: 0.15, max_angular: 1.0, plan_timeout: 0.5}
  - type: motor_step_controller
    parameters:
      - driver: tb6612
        publish_tf: true
        tb6612.chip: gpiochip0
        estop: ir_gpio
        max_linear: 0.2
        max_angular: 1.5
  # Watch and steer from the lab's Wi-Fi: Foxglove/Lichtblick ws://ROBOT:8765, or http://ROBOT:8765/.
  # Every interface: anyone on the network sees the robot and may send goals (client_topic_whitelist).
  - type: foxglove_server
    parameters:
      - {port: 8765, address: 0.0.0.0}
