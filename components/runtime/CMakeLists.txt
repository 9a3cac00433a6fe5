# The node clock (wall time, or scaled for simulation): no DDS, so the
# message conversions can stamp with it too.
add_library(alphanav_clock STATIC src/clock.cpp)
target_include_directories(alphanav_clock PUBLIC include)
target_link_libraries(alphanav_clock PRIVATE alphanav_warnings)

# An action server's goals (rcl_action's state machine, cancel policy, expiry): no DDS.
add_library(alphanav_action_goals STATIC src/action_goals.cpp)
target_include_directories(alphanav_action_goals PUBLIC include)
target_link_libraries(alphanav_action_goals PRIVATE alphanav_warnings)

# The DDS runtime: nodes, pub/sub, services, graph, parameters, launch and the
# container. The only library that talks to Fast DDS.
add_library(alphanav_runtime STATIC
  src/clock_follower.cpp
  src/component.cpp
  src/config_yaml.cpp
  src/container.cpp
  src/context.cpp
  src/discovery.cpp
  src/emergency_stop.cpp
  src/environment.cpp
  src/graph.cpp
  src/launch.cpp
  src/logging.cpp
  src/names.cpp
  src/node.cpp
  src/parameters.cpp
  src/params_file.cpp
  src/parameter_messages.cpp
  src/parameter_services.cpp
  src/publisher.cpp
  src/qos.cpp
  src/ros_distro.cpp
  src/rosout.cpp
  src/participant_info_type.cpp
  src/serialized_client.cpp
  src/serialized_message.cpp
  src/serialized_publisher.cpp
  src/serialized_subscription.cpp
  src/service.cpp
  src/strand.cpp
  src/subscription.cpp
  src/topic_graph.cpp
  src/worker.cpp
)
target_include_directories(alphanav_runtime PUBLIC include)
target_link_libraries(alphanav_runtime
  PUBLIC alphanav_msgs alphanav_clock alphanav_action_goals fastrtps fastcdr Threads::Threads
  PRIVATE yaml-cpp alphanav_warnings)
