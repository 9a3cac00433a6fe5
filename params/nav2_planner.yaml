# alphanav run params/nav2_planner.yaml
# The planner as Nav2's planner_server answers bt_navigator: the
# nav2_msgs/action/ComputePathToPose action on /compute_path_to_pose (and
# GetPlan on /plan), planner_plugins GridBased (D* Lite with the diff policy, also
# GetPlan's) and AStar (A*, the same policy), and ComputePathThroughPoses,
# goal tolerance 0.5 m as NavFn's, results kept 10 s (Nav2 Jazzy's). A goal with
# use_start: false starts at base_link's pose in the costmap's frame (/tf).
#   ros2 action send_goal /compute_path_to_pose nav2_msgs/action/ComputePathToPose \
#     "{goal: {header: {frame_id: map}, pose: {position: {x: 1.5, y: 1.0}}},
#       start: {header: {frame_id: map}, pose: {position: {x: -1.5, y: 0.0}}}, use_start: true}"
# Here map_server serves the room of params/worlds and the costmap builder
# inflates it (no camera needed).
description: ComputePathToPose action and GetPlan service on a static map
components:
  - type: map_server
    parameters:
      - {yaml_filename: $(dirname)/worlds/room.yaml}
  - type: costmap_builder
    parameters:
      - {publish_frequency: 1.0}
  - type: planner_server
    parameters:
      - {algorithm: dstar_lite, policy: diff, action_name: compute_path_to_pose,
         planner_plugins: [GridBased, AStar], GridBased: {algorithm: dstar_lite}, AStar: {algorithm: astar},
         tolerance: 0.5, action_server_result_timeout: 10.0, robot_base_frame: base_link}
