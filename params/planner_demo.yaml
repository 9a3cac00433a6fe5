# alphanav run params/planner_demo.yaml
# A planning service any ROS 2 user can call with nothing else running:
#   ros2 service call /plan nav_msgs/srv/GetPlan \
#     "{start: {header: {frame_id: map}, pose: {position: {x: -1.5, y: 0.0}}},
#       goal: {header: {frame_id: map}, pose: {position: {x: 1.5, y: 1.0}}}, tolerance: 0.1}"
#   ros2 topic echo /planner/stats
# map_server serves the room of params/worlds (for the TurtleBot3 sandbox of the
# seed paper use planner_demo_tb3.yaml), the costmap builder inflates it (no
# camera needed), and planner_server answers GetPlan with D* Lite.
description: GetPlan service on a static map
components:
  - type: map_server
    parameters:
      - {yaml_filename: $(dirname)/worlds/room.yaml}
  - type: costmap_builder
    parameters:
      - {publish_frequency: 1.0}
  - type: planner_server
    parameters:
      - {algorithm: dstar_lite, policy: diff}
