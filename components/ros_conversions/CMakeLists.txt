# ROS 2 messages ↔ alphanav cores (times, poses, OccupancyGrid and Nav2 costmaps ↔ costmaps) and the
# depth camera's messages (CameraInfo, 16UC1 Image).
add_library(alphanav_ros_conversions STATIC src/conversions.cpp src/camera_messages.cpp src/message_checks.cpp
  src/costmap_messages.cpp)
target_include_directories(alphanav_ros_conversions PUBLIC include)
target_link_libraries(alphanav_ros_conversions PUBLIC alphanav_msgs alphanav_map_io alphanav_clock PRIVATE alphanav_warnings)
# The codes alphanav_msgs/PlannerStats carries and their texts.
target_sources(alphanav_ros_conversions PRIVATE src/planner_stats.cpp)
