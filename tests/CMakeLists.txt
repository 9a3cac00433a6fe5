find_package(Catch2 REQUIRED)
include(Catch)

add_library(alphanav_catch_main OBJECT catch_main.cpp)
target_link_libraries(alphanav_catch_main PUBLIC Catch2::Catch2)

# Every test sees loopback-only discovery (see scripts/test.sh for the netns).
set(ALPHANAV_TEST_ENV "ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST")
set(ALPHANAV_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "the shared data folder (tests skip without it)")

# Every test executable (and script test) gets a DDS domain of its own, and the
# cases of one executable run one at a time (RESOURCE_LOCK): ctest runs them
# in parallel, and tests that share topic names must not hear each other.
set_property(GLOBAL PROPERTY alphanav_next_domain 10)
function(alphanav_test_domain out)
  get_property(d GLOBAL PROPERTY alphanav_next_domain)
  math(EXPR next "${d} + 1")
  set_property(GLOBAL PROPERTY alphanav_next_domain ${next})
  set(${out} ${d} PARENT_SCOPE)
endfunction()

# alphanav_add_catch_test(NAME SOURCES sources... LIBS libs...)
function(alphanav_add_catch_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE alphanav_catch_main ${T_LIBS} alphanav_warnings)
  target_compile_definitions(${name} PRIVATE ALPHANAV_SHARED_DIR="${ALPHANAV_SHARED_DIR}")
  alphanav_test_domain(domain)
  # One ENVIRONMENT value only: catch_discover_tests flattens list values.
  # ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST is set by catch_main.cpp (and scripts/test.sh).
  catch_discover_tests(${name} TEST_PREFIX "${name}: "
    EXTRA_ARGS --warn NoTests  # a filter that matches nothing (e.g. a name cut at a ";") fails
    PROPERTIES ENVIRONMENT "ROS_DOMAIN_ID=${domain}" RESOURCE_LOCK ${name} TIMEOUT 120)
endfunction()

# alphanav_script_test(NAME TIMEOUT command...)
function(alphanav_script_test name timeout)
  add_test(NAME ${name} COMMAND ${ARGN})
  alphanav_test_domain(domain)
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${ALPHANAV_TEST_ENV};ROS_DOMAIN_ID=${domain}" TIMEOUT ${timeout})
endfunction()

# --- backbone -----------------------------------------------------------------
alphanav_add_catch_test(test_type_hash SOURCES runtime/test_type_hash.cpp LIBS alphanav_msgs)
alphanav_add_catch_test(test_json_value SOURCES json/test_json_value.cpp LIBS alphanav_json)
alphanav_add_catch_test(test_mcap SOURCES mcap/test_mcap.cpp LIBS alphanav_mcap)
alphanav_add_catch_test(test_depth_filters SOURCES depth_filters/test_depth_filters.cpp
  LIBS alphanav_depth_filters alphanav_map_io)
alphanav_add_catch_test(test_foxglove_protocol
  SOURCES foxglove_protocol/test_protocol.cpp foxglove_protocol/test_send_queue.cpp LIBS alphanav_foxglove)
alphanav_add_catch_test(test_runtime_config
  SOURCES runtime/test_names.cpp runtime/test_parameters.cpp runtime/test_qos.cpp runtime/test_launch.cpp
          runtime/test_clock.cpp
  LIBS alphanav_runtime)

alphanav_add_catch_test(test_action_goals SOURCES runtime/test_action_goals.cpp LIBS alphanav_action_goals)
alphanav_add_catch_test(test_action_server SOURCES runtime/test_action_server.cpp runtime/test_action_wire.cpp
  LIBS alphanav_runtime)

alphanav_add_catch_test(test_registry SOURCES runtime/test_registry.cpp LIBS alphanav_components)
string(REPLACE ";" "," component_names "${ALPHANAV_COMPONENTS}")
target_compile_definitions(test_registry PRIVATE ALPHANAV_COMPONENT_NAMES="${component_names}")

alphanav_add_catch_test(test_dds SOURCES runtime/test_dds.cpp runtime/test_discovery_info.cpp
          runtime/test_service_client.cpp runtime/test_service_server.cpp runtime/test_worker.cpp
          runtime/test_parameter_services.cpp runtime/test_serialized_subscription.cpp runtime/test_topic_graph.cpp
  LIBS alphanav_runtime)

# What script tests wait for on the DDS graph (a latched costmap, the robot standing still), with a deadline.
add_executable(dds_probe support/dds_probe.cpp)
target_link_libraries(dds_probe PRIVATE alphanav_runtime alphanav_warnings)
# Sets a node's string parameter as rclcpp's parameter client does (raw Fast DDS).
add_executable(raw_param_set support/raw_param_set.cpp)
target_link_libraries(raw_param_set PRIVATE alphanav_runtime alphanav_warnings)

alphanav_script_test(cli 180 ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_tests.sh $<TARGET_FILE:alphanav>)
alphanav_script_test(cli_motor_calibrate 120 ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_motor_calibrate_tests.sh $<TARGET_FILE:alphanav>)

add_subdirectory(interop)

# --- planner core ---------------------------------------------------------------
alphanav_add_catch_test(test_planner_core
  SOURCES planner_core/test_costmap.cpp planner_core/test_errors.cpp planner_core/test_policy.cpp
          planner_core/test_snapshot_history.cpp planner_core/test_indexed_heap.cpp
          planner_core/test_dstar_properties.cpp planner_core/test_policy_recovery.cpp
          planner_core/test_grid_geometry.cpp planner_core/test_policy_noisy_streams.cpp
  LIBS alphanav_planner_core alphanav_costmap_2d)
alphanav_add_catch_test(test_planner_data
  SOURCES planner_core/test_movingai.cpp planner_core/test_nav2_events.cpp
  LIBS alphanav_map_io alphanav_costmap_2d)

alphanav_script_test(bench_smoke 300 ${CMAKE_CURRENT_SOURCE_DIR}/bench/run_bench_smoke.sh $<TARGET_FILE:alphanav>
                     ${ALPHANAV_SHARED_DIR})

# --- costmap: maps ---------------------------------------------------------------
alphanav_add_catch_test(test_map_io SOURCES map_server/test_map_io.cpp LIBS alphanav_map_io)
alphanav_add_catch_test(test_map_server SOURCES map_server/test_map_server.cpp LIBS alphanav_components)
# --- costmap building (costmap_2d) and the simulated world (sim_world) ------------------
alphanav_add_catch_test(test_costmap_2d
  SOURCES costmap_2d/test_obstacle_layer.cpp costmap_2d/test_camera_model.cpp
  LIBS alphanav_sim_world)
alphanav_add_catch_test(test_inflation SOURCES costmap_2d/test_inflation.cpp LIBS alphanav_map_io alphanav_costmap_2d)
alphanav_add_catch_test(test_real_depth SOURCES costmap_2d/test_real_depth.cpp LIBS alphanav_map_io alphanav_sim_world)
alphanav_add_catch_test(test_sim_world SOURCES sim_world/test_height_map.cpp sim_world/test_map_accuracy.cpp
  LIBS alphanav_sim_world)
alphanav_add_catch_test(test_costmap_builder SOURCES costmap/test_costmap_builder.cpp LIBS alphanav_components)
target_include_directories(test_costmap_builder PRIVATE ${PROJECT_SOURCE_DIR}/components)
target_compile_definitions(test_costmap_builder PRIVATE ALPHANAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(make_demo_frames costmap/make_demo_frames.cpp)
target_link_libraries(make_demo_frames PRIVATE alphanav_map_io alphanav_sim_world alphanav_warnings)
alphanav_add_catch_test(test_costmap_demo SOURCES costmap/test_costmap_demo.cpp LIBS alphanav_components)
target_compile_definitions(test_costmap_demo PRIVATE ALPHANAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
alphanav_add_catch_test(test_camera_messages SOURCES ros_conversions/test_camera_messages.cpp
  LIBS alphanav_ros_conversions)
alphanav_add_catch_test(test_transform_buffer SOURCES costmap/test_transform_buffer.cpp LIBS alphanav_tf_buffer)
alphanav_add_catch_test(test_pose_history SOURCES costmap/test_pose_history.cpp LIBS alphanav_tf_buffer)
target_include_directories(test_pose_history PRIVATE ${PROJECT_SOURCE_DIR}/components)
alphanav_add_catch_test(test_costmap_builder_late_frames SOURCES costmap/test_costmap_builder_late_frames.cpp
  LIBS alphanav_components)

# --- planner service ----------------------------------------------------------------
alphanav_add_catch_test(test_planner_server SOURCES planner_server/test_planner_server.cpp
  LIBS alphanav_components alphanav_planner_client)
alphanav_add_catch_test(test_costmap_messages SOURCES ros_conversions/test_costmap_messages.cpp
  LIBS alphanav_ros_conversions alphanav_planner_core)
alphanav_add_catch_test(test_planner_stats SOURCES ros_conversions/test_planner_stats.cpp
  LIBS alphanav_ros_conversions alphanav_planner_core)
add_executable(rmw_style_client planner_server/rmw_style_client.cpp)
target_link_libraries(rmw_style_client PRIVATE alphanav_runtime alphanav_warnings)
alphanav_script_test(planner_two_process 120 ${CMAKE_CURRENT_SOURCE_DIR}/planner_server/run_two_process.sh
                     $<TARGET_FILE:alphanav> $<TARGET_FILE:rmw_style_client> ${PROJECT_SOURCE_DIR}/params/planner_demo.yaml
                     $<TARGET_FILE:dds_probe>)
add_executable(rmw_style_action_client planner_server/rmw_style_action_client.cpp)
target_link_libraries(rmw_style_action_client PRIVATE alphanav_runtime alphanav_warnings)
alphanav_script_test(planner_action 120 ${CMAKE_CURRENT_SOURCE_DIR}/planner_server/run_action.sh
                     $<TARGET_FILE:alphanav> $<TARGET_FILE:rmw_style_action_client>
                     ${PROJECT_SOURCE_DIR}/params/nav2_planner.yaml $<TARGET_FILE:dds_probe>)

# --- motor -------------------------------------------------------------------------
alphanav_add_catch_test(test_motor SOURCES motor/test_step_controller.cpp motor/test_tb6612.cpp
  LIBS alphanav_step_controller)
alphanav_add_catch_test(test_motor_component SOURCES motor/test_motor_component.cpp LIBS alphanav_components alphanav_hardware)
target_compile_definitions(test_motor_component PRIVATE ALPHANAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# --- simulation -------------------------------------------------------------------
alphanav_add_catch_test(test_simulator SOURCES sim/test_simulator.cpp sim/test_odometry_drift.cpp sim/test_obstacle_schedule.cpp
  LIBS alphanav_components)
target_include_directories(test_simulator PRIVATE ${PROJECT_SOURCE_DIR}/components)
alphanav_add_catch_test(test_navigator SOURCES sim/test_navigator.cpp LIBS alphanav_components)
alphanav_add_catch_test(test_path_follower SOURCES navigator/test_path_follower.cpp LIBS alphanav_path_follower)
target_compile_definitions(test_simulator PRIVATE ALPHANAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
alphanav_script_test(sim_demo 200 ${CMAKE_CURRENT_SOURCE_DIR}/sim/run_sim_demo.sh $<TARGET_FILE:alphanav>
                     ${PROJECT_SOURCE_DIR}/params/sim_demo.yaml)
alphanav_script_test(sim_camera_failure 90 ${CMAKE_CURRENT_SOURCE_DIR}/sim/run_camera_failure.sh $<TARGET_FILE:alphanav>
                     ${PROJECT_SOURCE_DIR}/params/sim_demo.yaml)
alphanav_script_test(sim_planner_killed 120 ${CMAKE_CURRENT_SOURCE_DIR}/sim/run_planner_killed.sh $<TARGET_FILE:alphanav>
                     $<TARGET_FILE:dds_probe>)
alphanav_script_test(sim_split_time_scale 150 ${CMAKE_CURRENT_SOURCE_DIR}/sim/run_split_time_scale.sh $<TARGET_FILE:alphanav>)
alphanav_script_test(sim_blocked_way 150 ${CMAKE_CURRENT_SOURCE_DIR}/sim/run_blocked_way.sh $<TARGET_FILE:alphanav>
                     $<TARGET_FILE:dds_probe>)
# The live view (components/foxglove_server): independent npm clients, a real browser, bad clients.
foreach(t npm_client page bad_clients)
  alphanav_script_test(foxglove_${t} 240 ${CMAKE_CURRENT_SOURCE_DIR}/foxglove/run_${t}.sh $<TARGET_FILE:alphanav>)
  set_tests_properties(foxglove_${t} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
alphanav_script_test(bags 300 ${CMAKE_CURRENT_SOURCE_DIR}/foxglove/run_bags.sh $<TARGET_FILE:alphanav> $<TARGET_FILE:dds_probe>)
alphanav_script_test(bag_replay_npm 240 ${CMAKE_CURRENT_SOURCE_DIR}/foxglove/run_bag_replay.sh $<TARGET_FILE:alphanav>)
set_tests_properties(bag_replay_npm PROPERTIES SKIP_RETURN_CODE 77)
alphanav_script_test(compressed_depth 180 ${CMAKE_CURRENT_SOURCE_DIR}/foxglove/run_compressed_depth.sh $<TARGET_FILE:alphanav>)
set_tests_properties(compressed_depth PROPERTIES SKIP_RETURN_CODE 77)
alphanav_script_test(bad_bags 180 ${CMAKE_CURRENT_SOURCE_DIR}/foxglove/run_bad_bags.sh $<TARGET_FILE:alphanav>)
set_tests_properties(bad_bags PROPERTIES SKIP_RETURN_CODE 77)
alphanav_script_test(sim_tb3_sandbox 200 ${CMAKE_CURRENT_SOURCE_DIR}/sim/run_sim_tb3_sandbox.sh $<TARGET_FILE:alphanav>)

# --- hostile input (tests/hostile) -------------------------------------------------
alphanav_add_catch_test(test_map_limits SOURCES map_io/test_map_limits.cpp LIBS alphanav_map_io alphanav_costmap_2d)
target_compile_definitions(test_map_limits PRIVATE ALPHANAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
alphanav_add_catch_test(test_config_yaml SOURCES runtime/test_config_yaml.cpp LIBS alphanav_runtime)
alphanav_script_test(cli_hostile_config 120 ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_hostile_config_tests.sh $<TARGET_FILE:alphanav>
                     ${CMAKE_CURRENT_SOURCE_DIR}/hostile/params)
target_compile_definitions(test_config_yaml PRIVATE ALPHANAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
alphanav_add_catch_test(test_emergency_stop SOURCES runtime/test_emergency_stop.cpp LIBS alphanav_runtime)
add_executable(emergency_exit_peer runtime/emergency_exit_peer.cpp)
target_link_libraries(emergency_exit_peer PRIVATE alphanav_components alphanav_warnings)
alphanav_script_test(emergency_exit 90 ${CMAKE_CURRENT_SOURCE_DIR}/runtime/run_emergency_exit.sh $<TARGET_FILE:emergency_exit_peer>)
alphanav_add_catch_test(test_bad_messages SOURCES hostile/test_bad_messages.cpp LIBS alphanav_components)
alphanav_add_catch_test(test_malformed_cdr SOURCES hostile/test_malformed_cdr.cpp LIBS alphanav_runtime)
target_compile_definitions(test_malformed_cdr PRIVATE ALPHANAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The fuzz targets (fuzz/) over their seeds and the findings kept in hostile/fuzz/.
alphanav_script_test(fuzz_replay 300 ${CMAKE_CURRENT_SOURCE_DIR}/hostile/run_fuzz_replay.sh
                     $<TARGET_FILE_DIR:fuzz_messages_replay>)

# --- field: robot and laptop on two hosts (network namespaces, a lossy link) ----
# Each discovery mode through a 5 s partition, and SUBNET through 10 % loss and 200 ms delay.
foreach(case "subnet partition" "static_peers partition" "discovery_server partition" "subnet loss" "subnet delay")
  string(REPLACE " " "_" case_name "${case}")
  separate_arguments(case_args UNIX_COMMAND "${case}")
  alphanav_script_test(field_${case_name} 240 ${CMAKE_CURRENT_SOURCE_DIR}/field/run_field.sh $<TARGET_FILE:alphanav>
    ${case_args})
endforeach()
