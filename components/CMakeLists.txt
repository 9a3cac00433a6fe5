add_subdirectory(runtime)
add_subdirectory(costmap_2d)
add_subdirectory(map_io)
add_subdirectory(ros_conversions)
add_subdirectory(tf_buffer)

# The JSON writer of the bench output and the run report (header only).
add_library(alphanav_json STATIC json/src/json_value.cpp)
target_include_directories(alphanav_json PUBLIC json/include)
target_link_libraries(alphanav_json PRIVATE alphanav_warnings)

add_subdirectory(foxglove)
add_subdirectory(mcap)
add_subdirectory(bag)
add_subdirectory(depth_filters)
add_subdirectory(foxglove_server)

# Every shipped component: one .cpp each, ending in ALPHANAV_REGISTER_COMPONENT.
# An OBJECT library, so every registration is linked into each executable.
set(ALPHANAV_COMPONENTS
  talker
  listener
  map_server
  costmap_builder
  depth_player
  planner_server
  motor_step_controller
  simulator
  navigator
  run_recorder
  foxglove_server
  recorder
  player
)
set(component_sources "")
foreach(c IN LISTS ALPHANAV_COMPONENTS)
  list(APPEND component_sources ${c}/${c}.cpp)
endforeach()
# The GetPlan client helper for C++ nodes (the navigator).
add_library(alphanav_planner_client STATIC planner_server/planner_client.cpp)
target_include_directories(alphanav_planner_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(alphanav_planner_client PUBLIC alphanav_runtime alphanav_ros_conversions PRIVATE alphanav_warnings)

add_library(alphanav_step_controller STATIC motor_step_controller/step_controller.cpp)
target_include_directories(alphanav_step_controller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/motor_step_controller)
target_link_libraries(alphanav_step_controller PUBLIC alphanav_hardware PRIVATE alphanav_warnings)

# The navigator's goal checker and pure pursuit (no DDS).
add_library(alphanav_path_follower STATIC navigator/path_follower.cpp)
target_include_directories(alphanav_path_follower PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/navigator)
target_link_libraries(alphanav_path_follower PRIVATE alphanav_warnings)

# The run picture (run.png): OpenCV drawing (core, imgproc), written with libpng; no DDS.
add_library(alphanav_run_picture STATIC run_recorder/run_picture.cpp)
target_include_directories(alphanav_run_picture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/run_recorder)
target_include_directories(alphanav_run_picture SYSTEM PRIVATE ${OPENCV_INCLUDE_DIR})
target_link_libraries(alphanav_run_picture PUBLIC alphanav_planner_core
  PRIVATE alphanav_map_io ${OPENCV_core_LIBRARY} ${OPENCV_imgproc_LIBRARY} alphanav_warnings)

add_library(alphanav_components OBJECT ${component_sources})
target_link_libraries(alphanav_components PUBLIC alphanav_runtime alphanav_costmap_2d alphanav_sim_world alphanav_ros_conversions alphanav_tf_buffer alphanav_step_controller alphanav_path_follower alphanav_planner_client alphanav_json alphanav_foxglove_transport alphanav_bag alphanav_depth_filters alphanav_run_picture PRIVATE alphanav_warnings)
set(ALPHANAV_COMPONENTS "${ALPHANAV_COMPONENTS}" CACHE INTERNAL "registered component names")

add_subdirectory(cli)
