# alphanav run params/replay_costmap.yaml, then in another shell:
#   alphanav play BAG --clock
# "Bring your robot's bag": the costmap builder and the planner fed by a
# recording (realsense-ros' topic names, the bag's /tf and /tf_static, and
# its /map when it has one), on the bag's time (use_sim_time: /clock from the
# player), with the live view to watch and tune them (http://127.0.0.1:8765/).
description: costmap + planner on a replayed bag, with the live view
use_sim_time: true
components:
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
  - type: foxglove_server
    parameters:
      - {port: 8765, address: 127.0.0.1}
