# The robot's half of the field test (tests/field/run_field.sh): what runs on
# the Pi — the simulated world and camera in place of the real ones, the motor
# controller behind its watchdog, the costmap builder. The planner and the
# navigator are on the laptop (laptop.yaml), across the link.
description: field test, robot host
components:
  - type: map_server
    parameters:
      - {yaml_filename: $(dirname)/../../params/worlds/room.yaml}
  - type: simulator
    parameters:
      - world_yaml: $(dirname)/../../params/worlds/room.yaml
        initial_pose: [-1.5, 0.0, 0.0]
        camera.rate: 5.0
        obstacles.boxes: [0.0, -0.35, 0.3, 0.15, 0.2,   0.8, 0.1, 1.0, 0.8, 0.2]
        obstacles.trigger_distance: [1.0, 1.0]
  - type: motor_step_controller
    parameters:
      - {driver: sim, step_pause: 0.02, max_linear: 0.3, cmd_timeout: 0.5, cmd_max_age: 0.5}
  - type: costmap_builder
    parameters:
      - {publish_frequency: 2.0, robot_radius: 0.15, depth_timeout: 1.0, obstacle_layer: {max_range: 3.0, window: 2.0},
         inflation_layer: {inflation_radius: 0.5}}
