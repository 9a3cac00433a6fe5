add_executable(alphanav
  main.cpp
  run_command.cpp
  bag_commands.cpp
  options.cpp
  plan_command.cpp
  bench_movingai.cpp
  bench_replan.cpp
  bench_paper.cpp
  bench_costmap.cpp
  bench_service.cpp
  bench_flood.cpp
  planner_child.cpp
  bench_filters.cpp
  motor_calibrate.cpp
  replan_episode.cpp
)
target_link_libraries(alphanav PRIVATE alphanav_components alphanav_costmap_2d alphanav_sim_world alphanav_runtime alphanav_map_io alphanav_planner_client alphanav_json alphanav_bag alphanav_depth_filters alphanav_warnings)
target_compile_definitions(alphanav PRIVATE ALPHANAV_DEFAULT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
set_target_properties(alphanav PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
